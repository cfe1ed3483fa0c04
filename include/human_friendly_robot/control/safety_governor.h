/// @file safety_governor.h
/// Speed-and-separation monitoring (beyond the paper): the speed toward a
/// detected human ahead (GovernorParams::human_half_angle_rad) is capped so
/// that the robot can stop before contact while the human keeps
/// approaching, and the robot slows where zones are UNKNOWN.
///
/// The stopping model follows ISO/TS 15066 speed and separation monitoring
/// with ISO 13855's human approach speed: for a robot approaching at u [m/s]
/// with reaction time T_r, braking deceleration b and a margin C, contact is
/// avoided when
///   u T_r + u^2 / (2 b) + v_h (T_r + u / b) <= s - C,
/// where s is the clearance between the robot's rim and the human and v_h the
/// human's approach speed. The cap is the largest u that satisfies it.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace hfr::control {

/// Parameters of the governor.
struct GovernorParams
{
  bool enabled = true;                    ///< false: no cap from humans or unknown zones
  double human_speed_m_s = 1.6;           ///< v_h, human approach speed (ISO 13855) [m/s]
  double reaction_time_s = 0.15;          ///< T_r: sensing frame (0.05 s) + pipeline + driver [s]
  double braking_decel_m_s2 = 1.0;        ///< b: the robot's guaranteed braking deceleration [m/s^2]
  double margin_m = 0.05;                 ///< C: clearance left at standstill [m]
  bool slow_in_unknown = true;            ///< cap the speed when an UNKNOWN zone lies ahead
  double unknown_speed_m_s = 0.25;        ///< that cap [m/s]
  double unknown_half_angle_rad = 1.0472; ///< "ahead": zones overlapping +-this around +x [rad] (60 deg)
  /// False: no unknown-zone cap while a human is in A0 (the controller's human
  /// case): getting away from a person who closes in outweighs caution about
  /// a zone fusion cannot decide, driving forward or (when allowed) backing
  /// away. The stopping-distance caps stay.
  bool slow_in_unknown_near_human = true;
  /// A HUMAN echo caps the forward speed only when it lies within +-this of
  /// the heading [rad], in (0, pi/2]; pi/2 (the default): every one ahead
  /// of the robot's side-to-side line. A person beside-ahead is passed, not
  /// driven into, and the human terms steer round them; holding the robot
  /// back for them is what let people walking at it catch it.
  double human_half_angle_rad = 0.5 * PI;
  /// True: the attraction V_a (eq. 7) may not pull the robot toward a detected
  /// human faster than maxApproachSpeed(); its component along each HUMAN
  /// zone's bearing is cut to that cap before V_sum is formed, so near a person
  /// the human terms, not the goal, set the direction. False: the cap only
  /// limits the forward speed after the direction was chosen (the paper's V_sum).
  bool shape_attraction = false;
  /// True: the forward speed toward every zone with an echo that is not HUMAN
  /// (OBJECT, UNKNOWN) is capped so the robot can stop obstacle_margin_m short
  /// of it (same model with a static obstacle, v_h = 0). It only slows the
  /// robot, never steers it, so it keeps obstacle contacts out of the human
  /// case of eq. 11 (obstacle terms suppressed) without weakening human priority.
  bool obstacle_stop = true;
  /// True (with obstacle_stop): a HUMAN echo caps the speed toward it as an
  /// obstacle's does, at every bearing, on top of the human cap within
  /// human_half_angle_rad. A person beside-ahead is still passed, but never
  /// driven into faster than the robot could stop short of a wall.
  bool obstacle_stop_for_people = true;
  double obstacle_margin_m = 0.03;        ///< clearance left in front of an obstacle at standstill [m]
  /// >= 0: V_sum (eq. 11) loses its component toward every echo not decided
  /// HUMAN whose clearance is below obstacle_margin_m + slide_band_m [m], so
  /// the robot turns along what obstacle_stop would halt it at instead of
  /// standing with V_sum pointing into it (a robot pushed into a corner by a
  /// person's repulsion waited there 20 s). < 0 (the default): off, the
  /// paper's V_sum.
  double slide_band_m = -1.0;

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// Which rule limited the speed.
enum class SpeedLimitCause : uint8_t
{
  NONE = 0,              ///< no cap
  HUMAN_SEPARATION = 1,  ///< a detected human (stopping distance)
  UNKNOWN_ZONE = 2,      ///< an UNKNOWN zone ahead
  OBSTACLE_STOP = 3,     ///< an obstacle echo ahead (stopping distance, obstacle_stop)
  HUMAN_STOP = 4,        ///< a HUMAN echo stopped short of as an obstacle (obstacle_stop_for_people)
};

/// The governor's verdict for one perception frame.
struct SpeedCap
{
  double max_forward_m_s = std::numeric_limits<double>::infinity();  ///< cap on v [m/s], >= 0
  SpeedLimitCause cause = SpeedLimitCause::NONE;
};

/// The largest approach speed u [m/s] toward a human at clearance
/// @p clearance_m [m] that still lets the robot stop in time (model above).
/// @return 0 when even standing still cannot keep the margin (or clearance is
///         NaN); +inf for +inf clearance.
double maxApproachSpeed(const GovernorParams& params, double clearance_m);

/// The largest speed u [m/s] toward a static obstacle at clearance
/// @p clearance_m [m] that lets the robot stop obstacle_margin_m short of it
/// after its reaction time (the model above with v_h = 0 and C = obstacle_margin_m).
/// @return 0 when already inside the margin (or NaN); +inf for +inf clearance.
double maxObstacleApproachSpeed(const GovernorParams& params, double clearance_m);

/// Distance [m] the gap closes while the robot, approaching at @p approach_m_s,
/// reacts and brakes to a stop and the human keeps approaching (left side of
/// the model's inequality). Used by tests and diagnostics.
double closingDistance(const GovernorParams& params, double approach_m_s);

/// The forward-speed cap for a differential-drive robot that moves along +x of
/// base_link: for every zone decided HUMAN with an echo within
/// human_half_angle_rad, v cos(bearing) must not exceed maxApproachSpeed(); an
/// UNKNOWN zone ahead caps v at unknown_speed_m_s; with obstacle_stop, v
/// cos(bearing) toward every other echo (and, with obstacle_stop_for_people,
/// every HUMAN one) must not exceed maxObstacleApproachSpeed().
/// If perception.zones is empty, perception.nearest_human is used instead.
/// @param robot_radius_m  to turn ranges from the base_link origin into clearances [m]
/// @return no cap when disabled
SpeedCap computeSpeedCap(const GovernorParams& params, const Perception& perception, double robot_radius_m);

}  // namespace hfr::control
