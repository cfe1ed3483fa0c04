/// @file stuck_detector.h
/// Detection of the classic potential-field failures (Koren & Borenstein 1991,
/// beyond the paper): a local minimum (no progress toward the goal) and
/// oscillation (the turning direction flipping back and forth, e.g. in a
/// narrow passage or in front of an obstacle straight ahead of the goal).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hfr::control {

/// Parameters of stuck detection and of the escape behaviour that follows it.
struct StuckParams
{
  bool enabled = true;                 ///< false: never reports stuck
  double progress_window_s = 8.0;      ///< no-progress time that means "stuck" [s]
  double min_progress_m = 0.15;        ///< getting this much closer to the goal counts as progress [m]
  double oscillation_window_s = 4.0;   ///< window in which turning-direction flips are counted [s]
  int oscillation_flips = 6;           ///< this many flips inside the window means "oscillating" (2..32)
  double oscillation_min_omega_rad_s = 0.2;  ///< |omega| below this has no direction [rad/s]
  bool escape_enabled = true;          ///< false: stuck stops the robot at once (STOPPED(STUCK))
  /// True (the default): while a person is in the human zone A0 (the HUMAN
  /// case of eq. 11) the no-progress clock restarts: giving way to someone is
  /// not a local minimum, and an escape started then leads away from the goal
  /// for nothing (a robot waiting for a person walking back and forth in
  /// front of it wandered off for 25 s). On the two 500-scenario suites of
  /// docs/benchmark.md it raised success from 0.910 / 0.904 to 0.944 / 0.944.
  /// False: people count like any other reason for no progress.
  bool pause_while_yielding = true;
  /// Longest duration of one escape manoeuvre [s] (the whole of it unless
  /// escape_until_progress ends it earlier).
  double escape_time_s = 3.0;
  double escape_speed_m_s = 0.25;      ///< speed of the escape's tangential term [m/s]
  /// True: the escape follows one obstacle's boundary on its side
  /// (BoundaryFollower; V_rot turns the same way) and ends as soon as the
  /// robot is min_progress_m closer to the goal than anywhere in the stuck
  /// window before it (the leave condition of Bug-type boundary following,
  /// Lumelsky & Stepanov 1987), or after escape_time_s. False: a turn along
  /// the nearest obstacle for escape_time_s.
  bool escape_until_progress = true;
  /// With escape_until_progress: the escape term also steers toward (or away
  /// from) the followed obstacle so its clearance stays near this [m], > 0;
  /// without it the robot drifts off the boundary it is meant to follow.
  double follow_clearance_m = 0.35;
  /// With escape_until_progress: an echo within this of the followed
  /// boundary point continues that boundary (BoundaryFollower) [m], > 0.
  /// Sonar echoes along a wall step by up to ~0.4 m between beams; the next
  /// obstacle round a wall's end is usually further.
  double follow_jump_m = 0.5;
  int max_escapes = 2;                 ///< stuck again after this many escapes -> STOPPED(STUCK)

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// What the detector found.
enum class StuckKind : uint8_t
{
  NONE = 0,
  NO_PROGRESS = 1,   ///< local minimum: the goal distance did not shrink for progress_window_s
  OSCILLATION = 2,   ///< turning direction flipped oscillation_flips times within oscillation_window_s
};

/// Watches the distance to the goal and the commanded turn rate. Time is an
/// argument; a step backwards in time restarts the detector.
class StuckDetector
{
public:
  /// @param params  copied; not validated here (VpfParams::validate() does that)
  explicit StuckDetector(const StuckParams& params = StuckParams()) : params_(params) {}

  /// Starts watching afresh at @p now_s with goal distance @p d_goal_m [m].
  void reset(double now_s, double d_goal_m);

  /// Feeds one step: goal distance [m] and the turn rate commanded in this step
  /// [rad/s]. @return the failure seen, NONE while moving well or when disabled.
  /// The detector must be reset() after a failure was handled.
  StuckKind update(double now_s, double d_goal_m, double omega_rad_s);

  /// The smallest goal distance since reset(), to within min_progress_m [m].
  double bestGoalDistance() const { return best_d_goal_m_; }

  /// Turning-direction flips inside the current window.
  int recentFlips(double now_s) const;

private:
  static constexpr int MAX_FLIPS = 32;

  StuckParams params_;
  bool started_ = false;
  double last_s_ = 0.0;
  double best_d_goal_m_ = 0.0;
  double best_time_s_ = 0.0;
  int last_sign_ = 0;
  std::array<double, MAX_FLIPS> flip_times_s_{};
  int flip_count_ = 0;   ///< total flips recorded (ring index = count % MAX_FLIPS)
};

}  // namespace hfr::control
