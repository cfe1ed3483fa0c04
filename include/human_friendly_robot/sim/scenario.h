/// @file scenario.h
/// A simulator scenario (DESIGN section 5) and its strict YAML loader.
///
/// World frame: origin at the lower-left corner of the world rectangle, x right,
/// y up; metres, seconds, radians. Keys beyond DESIGN section 5 (all optional):
///
/// | key | meaning | default |
/// |---|---|---|
/// | `goal_tolerance_m` | reached when the robot centre is this close to the goal [m] | 0.4 (paper g_rad) |
/// | `humans[].reactive` | social-force walker that gives way to the robot and to others | false |
/// | `expect.max_obstacle_contacts` | obstacle and wall contact events allowed | unchecked |
/// | `expect.min_obstacle_clearance_m` | smallest allowed robot-obstacle gap [m] | unchecked |
/// | `expect.max_time_near_human_s` | allowed time within 0.45 m of a human [s] | unchecked |
/// | `expect.max_stall_s` | longest allowed stall before the goal [s] | unchecked |
/// | `sensors.sonar.*` | SonarModelParams keys (dropout_status: no_echo or fault) | SonarModelParams |
/// | `sensors.pir.*` | PirModelParams keys | PirModelParams |
/// | `sensors.encoders.*` | EncoderParams keys | EncoderParams |
/// | `driver.*` | DriverParams keys | DriverParams |
///
/// `expect.reach_goal: false` means "not required" (nothing is checked), and
/// `expect.max_time_s` bounds time_to_goal_s when the goal was reached.
/// `expect.human_contacts` is the number of human contact events allowed.
/// `humans[].loop: true` walks start -> waypoints... -> start and repeats;
/// otherwise the human stays at the last waypoint. `pause_s` is spent standing
/// at every waypoint (and at the start point when looping).
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/sim/shapes.h"
#include "human_friendly_robot/sim/sim_params.h"

#include <optional>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace hfr::sim {

/// Kind of a static obstacle.
enum class ObstacleType
{
  BOX,
  CIRCLE,
  SEGMENT,
};

/// One static obstacle; only the member of its type is meaningful.
struct ObstacleSpec
{
  ObstacleType type = ObstacleType::BOX;
  Box box;          ///< type BOX: `center`, `size`, `yaw`
  Circle circle;    ///< type CIRCLE: `center`, `radius`
  Segment segment;  ///< type SEGMENT: `from`, `to`
};

/// A warm static thing that a PIR may fire on (radiator, lamp, coffee machine).
struct HeatSourceSpec
{
  Vec2 center_m = Vec2::Zero();  ///< [m]
  double radius_m = 0.2;         ///< [m], > 0 (drawn; PIR visibility uses its edge)
};

/// A human walking a waypoint path.
struct HumanSpec
{
  Vec2 start_m = Vec2::Zero();     ///< [m]
  double radius_m = 0.25;          ///< body radius [m], (0, 1]
  double speed_m_s = 0.8;          ///< walking speed along the path [m/s], [0, 3]
  std::vector<Vec2> waypoints_m;   ///< visited in order [m]; empty = stands at the start
  bool loop = false;               ///< after the last waypoint walk back to the start and repeat
  double pause_s = 0.0;            ///< standing time at each waypoint [s], >= 0
  bool reactive = false;           ///< social-force walker (HumanModelParams)
};

/// A scripted failure during a run (scenario key `faults`).
struct FaultSpec
{
  enum class Kind
  {
    SENSOR_DROPOUT,  ///< `sensor_dropout`: the MCU sends no frames (its seq keeps counting)
    COMMAND_LOSS,    ///< `command_loss`: motor commands never reach the driver
  };
  Kind kind = Kind::SENSOR_DROPOUT;
  double from_s = 0.0;  ///< start, sim time [s], >= 0
  double to_s = 0.0;    ///< end [s], > from_s

  bool active(double t_s) const { return t_s >= from_s && t_s < to_s; }
};

/// What a scenario check asserts; unset members are not checked.
struct ExpectSpec
{
  bool reach_goal = false;                          ///< true: the goal must be reached
  std::optional<double> max_time_s;                 ///< time_to_goal_s <= this [s]
  std::optional<int> human_contacts;                ///< human contact events <= this
  std::optional<double> min_human_clearance_m;      ///< min human gap >= this [m]
  std::optional<int> max_obstacle_contacts;         ///< obstacle contact events <= this
  std::optional<double> min_obstacle_clearance_m;   ///< min obstacle gap >= this [m]
  std::optional<double> max_time_near_human_s;      ///< time_within_0_45m_of_human_s <= this [s]
  std::optional<double> max_stall_s;                ///< max_stall_s <= this [s]
  /// During every fault the robot is stopped (slower than stall_speed_m_s)
  /// at most this long after the fault began, and stays stopped [s].
  std::optional<double> max_fault_stop_s;
};

/// A whole scenario.
struct Scenario
{
  std::string name;                       ///< unique id, [A-Za-z0-9_-]+
  std::string description;
  std::string source;                     ///< file it was loaded from ("" if built in code)
  double duration_s = 60.0;               ///< sim time limit [s], > 0
  int seed = 0;                           ///< all noise and randomness, >= 0
  Vec2 world_size_m = Vec2(8.0, 6.0);     ///< boundary walls around [0, w] x [0, h] [m]
  std::vector<ObstacleSpec> obstacles;
  std::vector<HeatSourceSpec> heat_sources;
  std::vector<HumanSpec> humans;
  Pose2 robot_start;                      ///< [m, m, rad]
  Vec2 goal_m = Vec2(7.0, 3.0);           ///< [m]
  double goal_tolerance_m = 0.4;          ///< paper g_rad [m], > 0
  ExpectSpec expect;
  std::vector<FaultSpec> faults;
  SonarModelParams sonar;
  PirModelParams pir;
  EncoderParams encoders;
  DriverParams driver;

  /// Every problem, each "<key path>: <reason>" (key paths as in the YAML file),
  /// including a robot start (body of @p robot_radius_m) that overlaps an
  /// obstacle, a wall or a human, and humans starting inside obstacles.
  std::vector<std::string> validate(double robot_radius_m) const;
};

/// Parses a scenario from YAML.
/// @param root           the document
/// @param source         file name used in every error message
/// @param robot_radius_m body radius for the overlapping-start check [m]
/// @throws config::ConfigError naming @p source, the key path and the reason of
///         every problem (unknown key, wrong type, missing key, out-of-range
///         value, overlapping start).
Scenario parseScenario(const YAML::Node& root, const std::string& source,
                       double robot_radius_m = RobotConfig().radius_m);

/// Loads @p file (see parseScenario); a missing file or a YAML syntax error is
/// a ConfigError too.
Scenario loadScenario(const std::string& file, double robot_radius_m = RobotConfig().radius_m);

}  // namespace hfr::sim
