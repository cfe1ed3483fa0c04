/// @file simulator.h
/// The ROS- and LCM-free simulator core: world, robot, sensors, contacts and
/// run metrics on one fixed-tick clock. A node (or the in-process runner)
/// drives it: step(dt) or runToNextSensorFrame(), publish what comes out (an
/// McuFrame every sensor_period_us, a MotorState every motor_state_period_us),
/// and hand in MotorCommands whenever they arrive (applyCommand). The clock
/// starts at 0 and only moves in whole ticks; McuFrame/MotorState utime is the
/// sim time [us]. Same scenario + seed + command sequence -> identical run.
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/sim/results.h"
#include "human_friendly_robot/sim/robot_model.h"
#include "human_friendly_robot/sim/scenario.h"
#include "human_friendly_robot/sim/sensor_models.h"
#include "human_friendly_robot/sim/sim_params.h"
#include "human_friendly_robot/sim/world.h"

#include <cstdint>
#include <vector>

namespace hfr::sim {

/// What one step produced, in time order (usually zero or one of each).
struct StepOutput
{
  std::vector<McuFrame> sensor_frames;
  std::vector<MotorState> motor_states;
};

/// A trail point: robot and human positions at one time.
struct TrajectorySample
{
  double t_s = 0.0;            ///< [s]
  Pose2 robot;                 ///< true pose [m, m, rad]
  std::vector<Vec2> humans_m;  ///< human centres [m]
};

/// The whole simulation.
class Simulator
{
public:
  /// @param scenario a valid scenario (as loadScenario returns)
  /// @param robot    the robot description the stack uses (body, drive, sensors)
  /// @throws std::invalid_argument on invalid scenario, robot or params, or a
  ///         sonar period that is not a multiple of the sensor period
  Simulator(const Scenario& scenario, const RobotConfig& robot, const SimParams& params = SimParams(),
            const HumanModelParams& human_model = HumanModelParams());

  /// Advances the clock by @p dt_s [s] in whole ticks; the remainder is carried
  /// to the next call, so many small steps lose no time. Negative or NaN: no-op.
  /// @return everything produced during this call (valid until the next step)
  const StepOutput& step(double dt_s);

  /// Advances tick by tick until the next sensor frame has been produced
  /// (lockstep drivers: publish it, wait for the command, applyCommand, repeat).
  const StepOutput& runToNextSensorFrame();

  /// Takes a motor command now; it acts from the next tick on.
  void applyCommand(const MotorCommand& command);

  /// Sim time since the start [us]; 0 before the first step.
  int64_t timeUs() const { return time_us_; }
  /// Sim time since the start [s].
  double timeS() const { return static_cast<double>(time_us_) * 1e-6; }
  /// When the next McuFrame is due [us] (frames come at k * sensor_period_us, k >= 1).
  int64_t nextSensorFrameUs() const;
  /// True once the robot centre has come within goal_tolerance_m of the goal (stays true).
  bool goalReached() const { return metrics_.reached_goal; }
  /// True once duration_s of sim time has elapsed.
  bool timeUp() const { return timeS() >= scenario_.duration_s - 1e-9; }
  /// goalReached() or timeUp(): where a scenario run ends. Stepping on is allowed.
  bool done() const { return goalReached() || timeUp(); }

  /// The scenario being run (a copy).
  const Scenario& scenario() const { return scenario_; }
  /// The robot description the simulated robot and its sensors use.
  const RobotConfig& robotConfig() const { return robot_config_; }
  /// Clock and bookkeeping parameters.
  const SimParams& params() const { return params_; }
  /// Static geometry and humans (ground truth), e.g. for humanInZone().
  const World& world() const { return world_; }
  /// Driver, wheels and encoders.
  const RobotModel& robot() const { return robot_; }
  /// True robot pose in the world frame [m, m, rad].
  const Pose2& robotPose() const { return robot_.pose(); }
  /// True body velocity over the last tick, after contacts [m/s, rad/s].
  RobotMotion robotMotion() const { return motion_; }
  /// Metrics of the run so far (ground truth).
  const RunMetrics& metrics() const { return metrics_; }
  /// Latest sensor frame (empty vectors before the first one).
  const McuFrame& lastSensorFrame() const { return last_frame_; }
  /// Robot and human positions every trajectory_period_us, from t = 0.
  const std::vector<TrajectorySample>& trajectory() const { return trajectory_; }
  /// Results for the run so far (metrics + expect); the caller sets mode, wall time etc.
  RunResult result() const { return makeResult(scenario_, metrics_); }

private:
  void tick();
  void beginOutput();
  void updateMetrics(double dt_s, const Vec2& before_m);
  void makeSensorFrame();
  void recordTrajectory();

  Scenario scenario_;
  RobotConfig robot_config_;
  SimParams params_;
  World world_;
  RobotModel robot_;
  SonarModel sonar_;
  PirModel pir_;
  int64_t time_us_ = 0;
  int64_t target_us_ = 0;
  int64_t frame_count_ = 0;
  int sonar_every_ = 1;  // sensor frames per sonar firing
  bool frame_tick_ = false;  // a sensor period ended in the last tick (frame sent or dropped)
  bool initial_state_sent_ = false;
  RobotMotion motion_;
  RunMetrics metrics_;
  std::vector<char> human_contact_;
  std::vector<char> static_contact_;
  double stall_run_s_ = 0.0;
  McuFrame last_frame_;
  StepOutput out_;
  std::vector<TrajectorySample> trajectory_;
};

}  // namespace hfr::sim
