/// @file vpf_controller.h
/// The velocity potential field controller with human priority (paper
/// section IV, eq. 6-11) plus the safety behaviour beyond the paper
/// (speed-and-separation governor, stuck escape, GNRON). ROS-free: one call
/// per perception frame, time passed in, every intermediate value returned.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/control/boundary_follower.h"
#include "human_friendly_robot/control/echo_history.h"
#include "human_friendly_robot/control/vpf_params.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace hfr::control {

/// The robot as odometry reports it.
struct RobotState
{
  double stamp_s = 0.0;      ///< time of the odometry sample [s]
  Pose2 pose;                ///< base_link in odom [m, rad]
  double v_m_s = 0.0;        ///< measured forward speed along base_link +x [m/s]
  double omega_rad_s = 0.0;  ///< measured yaw rate [rad/s]
};

/// Navigation status (the navigation_status topic).
enum class NavStatus : uint8_t
{
  IDLE = 0,          ///< no goal
  MOVING = 1,        ///< driving toward the goal (also while escaping)
  GOAL_REACHED = 2,  ///< inside the goal tolerance: zero command
  STOPPED = 3,       ///< refused to move: see StopReason; zero command
};

/// Why the controller stopped.
enum class StopReason : uint8_t
{
  NONE = 0,
  STALE_INPUT = 1,           ///< odometry or perception older than max_input_age_s
  UNTRUSTED_PERCEPTION = 2,  ///< perception.trusted false, or a zone with NaN range or bearing
  INVALID_GOAL = 3,          ///< goal with NaN or inf
  INVALID_STATE = 4,         ///< pose, velocity or time with NaN or inf
  STUCK = 5,                 ///< stuck again after max_escapes escapes (or escape disabled)
};

/// Which row of eq. (11) produced V_sum.
enum class VpfCase : uint8_t
{
  ATTRACTION_ONLY = 0,  ///< V_a (nothing in A0 or A1; + V_roth of a person ahead, FieldParams::human_pass_range_m)
  HUMAN = 1,            ///< V_a + V_reph + V_roth: a human in A0 (obstacle terms suppressed)
  OBSTACLE = 2,         ///< V_a + V_rep + V_rot: an obstacle in A1, no human in A0 (+ that V_roth)
};

/// The velocity terms of one step, in base_link [m/s]. Suppressed terms are zero.
struct VpfTerms
{
  /// V_a, eq. 7 (zero while escaping; cut toward humans by governor.shape_attraction)
  Vec2 v_a = Vec2::Zero();
  /// V_rep, eq. 8 (after GNRON scaling; also from the other side of a gap with
  /// field.opposite_obstacle_min_rad)
  Vec2 v_rep = Vec2::Zero();
  Vec2 v_rep_human = Vec2::Zero();  ///< V_rephuman, eq. 9 (summed over distinct people with field.sum_human_terms)
  Vec2 v_rot = Vec2::Zero();        ///< V_rot, eq. 10 (after GNRON scaling)
  Vec2 v_rot_human = Vec2::Zero();  ///< V_roth, eq. 10 for the human (also outside A0: FieldParams::human_pass_range_m)
  Vec2 v_escape = Vec2::Zero();     ///< escape term replacing V_a while escaping
  Vec2 v_sum = Vec2::Zero();        ///< V_sum, eq. 11
};

/// The result of one step.
struct VpfOutput
{
  /// Speed command [m/s]; < 0 (backing up) only with LimitParams::max_reverse_speed_m_s > 0.
  double v_m_s = 0.0;
  double omega_rad_s = 0.0;          ///< yaw rate command [rad/s]
  NavStatus status = NavStatus::IDLE;
  StopReason reason = StopReason::NONE;  ///< NONE unless status is STOPPED
  VpfCase vpf_case = VpfCase::ATTRACTION_ONLY;
  VpfTerms terms;
  double d_goal_m = std::numeric_limits<double>::quiet_NaN();  ///< eq. 6 [m]; NaN without a usable goal
  double human_clearance_m = std::numeric_limits<double>::infinity();     ///< nearest human in A0 [m]
  double obstacle_clearance_m = std::numeric_limits<double>::infinity();  ///< nearest obstacle in A1 [m]
  double gnron_scale = 1.0;          ///< factor applied to V_rep and V_rot [-]
  SpeedCap speed_cap;                ///< governor verdict (applied to v_m_s when forward)
  SpeedCap reverse_cap;              ///< the same for backing up (computed only when v_m_s < 0)
  bool escaping = false;             ///< an escape manoeuvre is running
  bool dodging = false;              ///< the walker prediction replaced the command (PredictionParams)
  /// Predicted clearance from walkers of the command before the governor [m]; +inf without walkers.
  double predicted_clearance_m = std::numeric_limits<double>::infinity();
  int standing_bodies = 0;           ///< echoes the dodge kept clear of as standing bodies (PredictionParams)
  /// Following a walker ahead in a corridor (FollowParams): no human terms,
  /// the speed held to follow_cap_m_s.
  bool following = false;
  double follow_cap_m_s = std::numeric_limits<double>::infinity();  ///< [m/s]; +inf unless following
  StuckKind stuck = StuckKind::NONE; ///< failure detected in this step
};

/// Short upper-case names of the enums, for status messages and logs.
const char* toString(NavStatus status);
const char* toString(StopReason reason);
const char* toString(VpfCase vpf_case);

/// The controller. Not thread-safe; one instance per robot.
class VpfController
{
public:
  /// @throws std::invalid_argument listing every problem of params.validate(robot)
  VpfController(const VpfParams& params, const RobotConfig& robot);

  /// One control step. The walker prediction dodges with the tracks of the
  /// frames before this one, moved on to @p now_s: this frame's echoes go
  /// to the tracker in track(), after the command is sent.
  /// @param state       odometry: pose in odom and measured velocity
  /// @param goal_odom   goal position in odom [m]; nullopt = no goal (IDLE).
  ///                    A different goal restarts goal and stuck bookkeeping.
  /// @param perception  the fused perception frame (base_link)
  /// @param now_s       time of this step [s]; the acceleration limit uses the
  ///                    time since the previous step (first step, time going
  ///                    backwards or a gap > max_step_gap_s: ramp from the
  ///                    measured velocity over nominal_period_s)
  /// @return command and diagnostics. STOPPED, GOAL_REACHED and IDLE command
  ///         zero at once (not ramped: the driver brakes at its own limit).
  VpfOutput step(const RobotState& state, const std::optional<Vec2>& goal_odom, const Perception& perception,
                 double now_s);

  /// Gives the last step's echoes to the walker tracker (PredictionParams),
  /// if that step left them; the next step() does it otherwise. Call it
  /// after sending the step's command: the tracker's fits, the largest part
  /// of a step, then lie between frames, not between a frame and its command.
  /// @return whether there was an update to run
  bool track();

  /// Forgets every history (ramp, goal, rotation sides, stuck state).
  void reset();

  /// The validated parameters in use.
  const VpfParams& params() const { return params_; }
  /// The robot the controller was built for (radius, drive limits).
  const RobotConfig& robot() const { return robot_; }
  /// The eq. 3-5 worst case computed for the configured robot.
  const HumanZoneModel& humanZoneModel() const { return human_zone_model_; }
  /// The walker prediction runs: enabled, and for the human-priority VPF
  /// only (it follows HUMAN echoes, which the baseline does not have).
  bool predicting() const { return params_.prediction.enabled && params_.human_priority; }
  /// The people followed for PredictionParams (empty when it is off).
  const WalkerTracker& walkers() const { return walkers_; }
  /// From now on the walkers are @p tracks (odom), given before each step,
  /// instead of the tracker's: the simulator's truth, for measuring what
  /// walker estimation could give (hfr_run --walker-truth). Every track counts as confident.
  void overrideWalkers(std::vector<WalkerTrack> tracks)
  {
    walker_override_ = std::move(tracks);
    has_walker_override_ = true;
  }
  /// The walkers overrideWalkers() gave, or nullptr while the tracker's are used.
  const std::vector<WalkerTrack>* walkerOverride() const
  {
    return has_walker_override_ ? &walker_override_ : nullptr;
  }
  /// overrideObstacleSide(): a person this close to the obstacle's echo is it [m].
  static constexpr double SIDE_TRUTH_MATCH_M = 0.8;
  /// From now on V_rot's side is chosen from the bearing of the nearest of
  /// @p people_m (odom), given before each step, within SIDE_TRUTH_MATCH_M
  /// of the obstacle's echo, instead of the echo's (its sonar's axis): the
  /// simulator's people, for measuring what knowing where a small thing
  /// lies in its cone could give (hfr_run --side-truth).
  void overrideObstacleSide(std::vector<Vec2> people_m)
  {
    side_people_ = std::move(people_m);
    has_side_people_ = true;
  }

private:
  struct Detection
  {
    bool valid = false;
    double clearance_m = std::numeric_limits<double>::infinity();
    double bearing_rad = 0.0;
    int zone = -1;  ///< index in Perception::zones; -1: from the nearest summaries
  };

  VpfOutput stop(VpfOutput out, NavStatus status, StopReason reason, double now_s);
  /// The heading error to turn through while V_sum points behind: @p turn_rad,
  /// or the other way round when the shorter turn sweeps the front through
  /// @p person (LimitParams::turn_away_from_human); kept while V_sum stays
  /// behind.
  double turnBehind(double turn_rad, const Detection& person);
  /// The bearing V_rot's side is chosen by: @p obstacle's; for a small
  /// thing with CompactObjectParams::side_from_echoes, where in its cone the
  /// recorded echoes put it; with overrideObstacleSide(), that of the given
  /// person nearest its echo.
  double sideBearing(const RobotState& state, const Perception& perception, const Detection& obstacle) const;
  /// The step after every refusal check passed: goal tolerance, eq. 11, limits.
  VpfOutput move(VpfOutput out, const RobotState& state, const Vec2& goal, const Perception& perception,
                 double now_s);
  /// @p perception with every HUMAN zone (and the nearest human) turned into an obstacle.
  const Perception& withoutHumans(const Perception& perception);
  /// @p perception with every still-person zone an OBJECT still_person_margin_m
  /// nearer (itself when there is none); nearest human and obstacle follow.
  const Perception& stillPeopleAsObstacles(const Perception& perception);
  /// @p perception with every small non-HUMAN echo ahead compact_object.margin_m
  /// and beside side_margin_m nearer (a still person's not: it has its own)
  /// while no zone is HUMAN and no escape runs (itself otherwise).
  const Perception& compactObjectsNearer(const Perception& perception, double now_s);
  /// Echo zones in the run of neighbouring echo zones that holds zone @p i
  /// (ranges stepping by at most compact_object.range_step_m), counted up to max_zones + 1.
  int clusterSize(const Perception& perception, std::size_t i) const;
  /// Factor of V_roth for a person at @p bearing_rad (FieldParams::human_rotation_ahead_only).
  double rotationAheadWeight(double bearing_rad) const;
  /// @p perception seen from the rear (bearings and zones turned by pi), so
  /// that the governor's forward caps become caps on backing up.
  const Perception& mirrored(const Perception& perception);
  /// Nearest human in A0 and nearest obstacle in A1; fills humans_ with the
  /// distinct humans in A0 (nearest first) when field.sum_human_terms.
  /// @p off_wall_human: the nearest human in A0 whose echo is not on a wall
  /// line (walls next to a person are decided HUMAN too), zones only.
  /// @p opposite: the nearest obstacle in A1 on the other side of the nearest
  /// one (field.opposite_obstacle_min_rad; invalid when that is 0).
  void findDetections(const Perception& perception, Detection& human, Detection& obstacle,
                      Detection& off_wall_human, Detection& opposite);
  int freerSide(const Perception& perception) const;
  /// The obstacle terms act in the human case too (FieldParams::obstacle_ahead_near_human_rad).
  bool obstacleTermsNearHuman(const Perception& perception, const Detection& human, const Detection& obstacle) const;
  /// The human case of eq. 11 (V_rephuman, V_roth) into @p terms.
  void humanTerms(const RobotState& state, const Detection& nearest, const Vec2& goal_local,
                  const Perception& perception, double now_s, VpfTerms& terms);
  /// V_roth for the nearest person ahead outside A0 (FieldParams::human_pass_range_m).
  void passTerm(const RobotState& state, const Perception& perception, const Vec2& goal_local, double now_s,
                VpfTerms& terms);
  /// V_roth's side (the one human_side_ holds), chosen by @p preference
  /// when it is chosen (FieldParams::human_rotation_hysteresis).
  int humanSide(double preference, const Perception& perception, double now_s);
  /// Which side V_roth should pass @p person on, in [-1, 1] (> 0: counter-
  /// clockwise): behind a believed walker crossing the robot's heading
  /// (FieldParams::human_side_behind_min_m_s), else the goal's side.
  double humanSidePreference(const RobotState& state, const Perception& perception, const Detection& person,
                             const Vec2& goal_local, double now_s) const;
  /// Calls @p f(track, position, velocity) with base_link position and
  /// velocity [m, m/s] for every walker track the prediction may use now:
  /// confident and not due to be dropped (every overrideWalkers() track).
  template <class F>
  void forEachWalker(const RobotState& state, double now_s, F&& f) const;
  /// Cuts V_a's component toward every HUMAN zone to the governor's approach cap.
  void shapeAttraction(const Perception& perception, Vec2& v_a) const;
  /// Removes V_sum's component toward every non-HUMAN echo inside the governor's slide band.
  void slideAlongObstacles(const Perception& perception, Vec2& v_sum) const;
  /// Replaces the target command (@p v, @p omega) by one clear of the
  /// predicted walkers and the standing bodies (PredictionParams), within
  /// out.speed_cap.
  void dodgeWalkers(const RobotState& state, const Perception& perception, const Vec2& goal_local, double now_s,
                    VpfOutput& out, double& v, double& omega);
  /// Is zone @p i's echo a standing body (PredictionParams::standing_range_m),
  /// its centre at @p centre (base_link), the robot at @p pose (odom) at @p now_s?
  bool standingBody(const Pose2& pose, double now_s, const Perception& perception, std::size_t i, const Vec2& centre,
                    const Vec2& goal_local) const;
  /// The speed that follows the nearest walker ahead in a corridor
  /// (FollowParams), or +inf when there is none to follow.
  double followCap(const RobotState& state, const Perception& perception, const Vec2& goal_local,
                   double now_s) const;
  void limitCommand(const RobotState& state, double now_s, double& v, double& omega);

  VpfParams params_;
  /// params_.governor as it applies while a human is in A0 (slow_in_unknown_near_human).
  GovernorParams governor_near_human_;
  RobotConfig robot_;
  HumanZoneModel human_zone_model_;

  bool has_prev_ = false;
  double prev_time_s_ = 0.0;
  double prev_v_m_s_ = 0.0;
  double prev_omega_rad_s_ = 0.0;

  bool has_goal_ = false;
  Vec2 goal_ = Vec2::Zero();
  bool goal_reached_ = false;
  bool stuck_stopped_ = false;
  bool was_moving_ = false;

  RotationSide obstacle_side_;
  RotationSide human_side_;
  StuckDetector stuck_detector_;
  int escapes_used_ = 0;
  int escape_side_ = 0;
  int turn_side_ = 0;  ///< turnBehind(): +1 counter-clockwise, -1 clockwise, 0 not chosen
  double escape_until_s_ = -std::numeric_limits<double>::infinity();
  /// Leave distance of the running escape: the best d_goal of the stuck
  /// window it began in, less min_progress_m [m].
  double escape_leave_d_goal_m_ = 0.0;
  BoundaryFollower follower_;
  WalkerTracker walkers_;          ///< PredictionParams::enabled only
  /// The last step's inputs for track(), while tracking_pending_.
  Perception tracking_perception_;
  Pose2 tracking_pose_;
  double tracking_s_ = 0.0;
  bool tracking_pending_ = false;
  PredictionScene walker_scene_;               ///< this step's walkers and echoes in base_link (scratch)
  std::vector<WalkerTrack> walker_override_;   ///< overrideWalkers()
  bool has_walker_override_ = false;
  std::vector<Vec2> side_people_;              ///< overrideObstacleSide()
  bool has_side_people_ = false;
  EchoHistory echoes_;                         ///< CompactObjectParams::side_from_echoes
  std::vector<double> raw_range_m_;            ///< this step's zone ranges before any margin, +inf if HUMAN (scratch)

  std::vector<Detection> humans_;  ///< distinct humans in A0 (scratch, sized once)
  std::vector<Detection> obstacles_;  ///< every obstacle in A1 (scratch, field.opposite_obstacle_min_rad)
  Perception no_humans_;           ///< perception with HUMAN turned into OBJECT (human_priority false)
  Perception mirrored_;            ///< perception turned by pi (reverse caps)
  Perception still_people_;        ///< perception with still people as nearer obstacles
  Perception compact_;             ///< perception with small things ahead nearer

};

}  // namespace hfr::control
