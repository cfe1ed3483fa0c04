/// @file vpf_terms.h
/// The velocity terms of the velocity potential field, paper eq. (6)-(10), as
/// pure functions of distances and bearings in base_link, and the memory that
/// keeps the rotational term's turning side steady.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/control/zone_shape.h"

#include <string>
#include <vector>

namespace hfr::control {

/// Gains and shapes of eq. (7)-(11).
struct FieldParams
{
  double goal_radius_m = 0.4;           ///< g_rad, eq. 7 [m]
  double obstacle_gain = 0.5;           ///< gain of V_rep, eq. 8 [m^2/s]
  double human_gain = 0.7;              ///< gain of V_rephuman, eq. 9 [m^2/s]
  double rotation_gain = 0.5;           ///< gain of V_rot, eq. 10 [m^2/s]
  double human_rotation_gain = 0.5;     ///< gain of V_roth (eq. 10 applied to the human, eq. 11) [m^2/s]
  /// True: V_roth is scaled by max(0, cos(bearing)) of the person it turns
  /// around (bearing from the heading): full for someone ahead (going round
  /// them), none for someone beside or behind, whom going round only steers
  /// the robot into others or into walls.
  /// False (the default): the paper's V_roth at any bearing. config/vpf.yaml
  /// turns it on (measured there and in docs/benchmark.md).
  bool human_rotation_ahead_only = false;
  /// Beyond the paper: V_roth (eq. 10 form with human_pass_gain, weighted as
  /// human_rotation_ahead_only says) also acts on the nearest HUMAN echo
  /// ahead (within human_pass_half_angle_rad of the heading) outside A0, up
  /// to this clearance [m], while eq. 11 stays in its attraction or obstacle
  /// case: a differential drive must start turning aside from someone walking
  /// at it before the human case begins, and the side it picks is the one the
  /// human case keeps. 0 (the default) = V_roth only inside A0.
  double human_pass_range_m = 0.0;
  double human_pass_gain = 3.0;            ///< gain of that V_roth (eq. 10 form) [m^2/s]
  double human_pass_half_angle_rad = 0.6;  ///< "ahead" for human_pass_range_m [rad], in (0, pi/2]
  /// Beyond the paper: V_roth's side for a HUMAN echo that a believed walker
  /// track explains (vpf/prediction on; the track's centre in the echo's
  /// zone, a body radius beyond the echo to within prediction.gate_m) is the
  /// side behind them (the side they come from) when they walk across the
  /// robot's heading faster than this [m/s], >= 0, and faster across it than
  /// along it: the goal's side can send the robot along ahead of someone
  /// crossing its way. The side is chosen this way when it is chosen; it is
  /// held as human_rotation_hysteresis says. 0 (the default): the goal's side.
  double human_side_behind_min_m_s = 0.0;
  /// Beyond the paper: in the human case the obstacle terms still act for
  /// the nearest obstacle when it is small (at most compact_object.max_zones
  /// neighbouring echo zones, not decided HUMAN: a post, or a person the
  /// PIRs cannot see, not a wall), within this angle of the heading, and
  /// every human in A0 is behind the robot (beyond +-90 deg; a sonar axis
  /// at 90 deg is not) [rad], in [0, pi]: getting away from someone behind,
  /// the robot drove at full speed into a person standing ahead whom fusion
  /// took for an object. 0 (the default): the paper's rule, no obstacle
  /// terms while a human is in A0.
  double obstacle_ahead_near_human_rad = 0.0;
  /// Beyond the paper: wherever the obstacle terms act, V_rep (eq. 8) also
  /// repels from the nearest obstacle (in A1) whose bearing is at least this
  /// far from the nearest one's [rad], in [0, pi]: something on the other
  /// side of the gap the robot drives through. With the nearest alone the
  /// robot swings from one side to the other and passes the second at the
  /// first's distance (the paper's scenario, between the two people once
  /// they have stopped). 0 (the default): the paper's eq. 11, the nearest
  /// obstacle only. V_rot turns round the nearest alone either way.
  double opposite_obstacle_min_rad = 0.0;
  /// obs_rad of eq. 8 and 10 [m]. The paper gives no value; g_rad's 0.4 m keeps
  /// the obstacle field as local as the goal's.
  double obstacle_decay_m = 0.4;
  /// obs_rad of eq. 9 and V_roth [m]: the human's active radius r_h (eq. 2).
  double human_decay_m = 0.4;
  /// Distances below this are clamped to it in eq. 8-10, so that contact gives a
  /// large but finite velocity [m].
  double min_distance_m = 0.02;
  /// A1, the obstacle zone: obstacle terms act only for detections inside it.
  ZoneShape obstacle_zone{1.0, PI};
  /// Turning-side hysteresis: the side of V_rot only flips when the goal lies on
  /// the other side by more than this |sin| of the angle between obstacle and
  /// goal directions [-], in [0, 1) (0.26 = 15 deg).
  double rotation_hysteresis = 0.26;
  /// As rotation_hysteresis, for V_roth [-], in [0, 1]. 1 commits to the side
  /// chosen when the human case began until it has been absent for
  /// rotation_side_memory_s: the robot passes people on one side instead of
  /// re-deciding as the nearest detection jumps between zones.
  double human_rotation_hysteresis = 0.26;
  /// The chosen side is kept for this long after the term stops acting, so a
  /// detection flickering at the zone edge does not re-choose it [s].
  double rotation_side_memory_s = 1.0;
  /// Beyond the paper (which has one human): true sums V_rephuman and V_roth
  /// over every distinct human in A0 and turns the common V_roth side away
  /// from the other humans; false uses the nearest human only.
  bool sum_human_terms = true;
  /// Two HUMAN zone echoes whose bearings differ by at most this [rad] and...
  double human_merge_angle_rad = 0.9;
  /// ...whose ranges differ by at most this [m] are the same person (a body is
  /// often seen by two neighbouring sonars), counted once at the nearer echo.
  double human_merge_range_m = 0.3;

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// d_goal, eq. 6: distance from the robot's centre to the goal [m].
double goalDistance(const Vec2& robot_m, const Vec2& goal_m);

/// |V_a|, eq. 7: 2 V_mr (1 - e^(-d_goal / g_rad)) [m/s]. Note that it tends to
/// 2 V_mr far from the goal; the controller's speed limit V_mr clips it.
/// @return 0 for d_goal <= 0; NaN propagates.
double attractiveSpeed(double d_goal_m, double max_speed_m_s, double goal_radius_m);

/// Magnitude of eq. 8, 9 and 10: gain / d_obs * e^(-d_obs / obs_rad) [m/s].
/// @param d_obs_m  clearance between the robot's rim and the detection [m];
///                 clamped below at @p min_distance_m; +inf gives 0.
double repulsiveSpeed(double gain, double d_obs_m, double decay_m, double min_distance_m);

/// V_a, eq. 7, as a vector in base_link pointing at the goal [m/s]; zero at the goal.
/// @param goal_local_m  goal in base_link [m]
Vec2 attractiveVelocity(const Vec2& goal_local_m, double max_speed_m_s, double goal_radius_m);

/// Unit vector of a bearing in base_link.
inline Vec2 bearingUnit(double bearing_rad) { return Vec2(std::cos(bearing_rad), std::sin(bearing_rad)); }

/// Repulsive term (eq. 8 or 9): magnitude repulsiveSpeed(), pointing from the
/// detection at @p bearing_rad straight away from it [m/s] (base_link).
Vec2 repulsiveVelocity(double gain, double d_obs_m, double bearing_rad, double decay_m, double min_distance_m);

/// @p toward turned by +90 deg for @p side > 0 (counter-clockwise), by -90 deg otherwise.
inline Vec2 perpendicular(const Vec2& toward, int side)
{
  return side > 0 ? Vec2(-toward.y(), toward.x()) : Vec2(toward.y(), -toward.x());
}

/// Rotational term (eq. 10): magnitude repulsiveSpeed(), perpendicular to the
/// detection's direction; @p side +1 turns the direction counter-clockwise
/// (passing the detection on its left), -1 clockwise, 0 gives zero [m/s].
Vec2 rotationalVelocity(double gain, double d_obs_m, double bearing_rad, double decay_m, double min_distance_m,
                        int side);

/// Signed measure of which side of the detection the goal lies: the cross
/// product of the unit vectors toward the detection and toward the goal, in
/// [-1, 1]; > 0 when the goal is counter-clockwise of the detection. 0 when the
/// goal is at the robot.
double goalSide(double bearing_rad, const Vec2& goal_local_m);

/// Keeps the turning side of one rotational term (V_rot or V_roth) steady:
/// it is chosen toward the goal's side and only flips when the goal is clearly
/// (by the hysteresis) on the other side. Time is an argument.
class RotationSide
{
public:
  /// The side (+1 counter-clockwise, -1 clockwise) for this step.
  /// An exact tie (goal straight behind or at the detection) picks +1.
  /// @param now_s  time [s]; going backwards forgets the previous side
  int select(double now_s, double bearing_rad, const Vec2& goal_local_m, double hysteresis, double memory_s);

  /// As select(), with the signed preference @p preference in [-1, 1] given
  /// directly (> 0: counter-clockwise). A new side is +1/-1 by the sign of the
  /// preference; when |preference| is below @p tie_band it is @p tie_side
  /// instead. A held side flips when the preference is against it by more
  /// than @p hysteresis.
  int selectPreferred(double now_s, double preference, double hysteresis, double memory_s, double tie_band,
                      int tie_side);

  /// Forces @p side (+1 or -1) from @p now_s on (an escape manoeuvre's side).
  void force(double now_s, int side)
  {
    side_ = side;
    last_used_s_ = now_s;
  }

  /// The side currently held (0 when none).
  int side() const { return side_; }

  /// Forgets the side.
  void reset() { side_ = 0; }

private:
  int side_ = 0;
  double last_used_s_ = 0.0;
};

}  // namespace hfr::control
