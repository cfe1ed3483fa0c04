#include "human_friendly_robot/control/vpf_terms.h"

#include <cmath>
#include <limits>

namespace hfr::control {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::vector<std::string> FieldParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(goal_radius_m)) e.push_back("goal_radius_m must be > 0 m");
  if (!positiveFinite(obstacle_gain)) e.push_back("obstacle_gain must be > 0");
  if (!positiveFinite(human_gain)) e.push_back("human_gain must be > 0");
  if (!(std::isfinite(rotation_gain) && rotation_gain >= 0.0)) e.push_back("rotation_gain must be >= 0");
  if (!(std::isfinite(human_rotation_gain) && human_rotation_gain >= 0.0))
    e.push_back("human_rotation_gain must be >= 0");
  if (std::isfinite(human_gain) && std::isfinite(obstacle_gain) && human_gain < obstacle_gain)
    e.push_back("human_gain must be >= obstacle_gain (humans have priority, eq. 9 vs eq. 8)");
  if (!positiveFinite(obstacle_decay_m)) e.push_back("obstacle_decay_m must be > 0 m");
  if (!positiveFinite(human_decay_m)) e.push_back("human_decay_m must be > 0 m");
  if (!(std::isfinite(human_pass_gain) && human_pass_gain >= 0.0)) e.push_back("human_pass_gain must be >= 0");
  if (!(std::isfinite(human_pass_range_m) && human_pass_range_m >= 0.0))
    e.push_back("human_pass_range_m must be >= 0 m");
  if (!(std::isfinite(human_pass_half_angle_rad) && human_pass_half_angle_rad > 0.0 &&
        human_pass_half_angle_rad <= 0.5 * PI))
    e.push_back("human_pass_half_angle_rad must be in (0, pi/2]");
  if (!(std::isfinite(human_side_behind_min_m_s) && human_side_behind_min_m_s >= 0.0))
    e.push_back("human_side_behind_min_m_s must be >= 0 m/s");
  if (!(std::isfinite(obstacle_ahead_near_human_rad) && obstacle_ahead_near_human_rad >= 0.0 &&
        obstacle_ahead_near_human_rad <= PI))
    e.push_back("obstacle_ahead_near_human_rad must be in [0, pi]");
  if (!(std::isfinite(opposite_obstacle_min_rad) && opposite_obstacle_min_rad >= 0.0 &&
        opposite_obstacle_min_rad <= PI))
    e.push_back("opposite_obstacle_min_rad must be in [0, pi]");
  if (!positiveFinite(min_distance_m)) e.push_back("min_distance_m must be > 0 m");
  if (!(std::isfinite(rotation_hysteresis) && rotation_hysteresis >= 0.0 && rotation_hysteresis < 1.0))
    e.push_back("rotation_hysteresis must be in [0, 1)");
  if (!(std::isfinite(human_rotation_hysteresis) && human_rotation_hysteresis >= 0.0 &&
        human_rotation_hysteresis <= 1.0))
    e.push_back("human_rotation_hysteresis must be in [0, 1]");
  if (!(std::isfinite(rotation_side_memory_s) && rotation_side_memory_s >= 0.0))
    e.push_back("rotation_side_memory_s must be >= 0 s");
  if (!(std::isfinite(human_merge_angle_rad) && human_merge_angle_rad >= 0.0 && human_merge_angle_rad <= PI))
    e.push_back("human_merge_angle_rad must be in [0, pi]");
  if (!(std::isfinite(human_merge_range_m) && human_merge_range_m >= 0.0))
    e.push_back("human_merge_range_m must be >= 0 m");
  for (const std::string& p : obstacle_zone.validate("obstacle_zone")) e.push_back(p);
  return e;
}

double goalDistance(const Vec2& robot_m, const Vec2& goal_m)
{
  // d_goal, eq. 6
  return std::hypot(goal_m.y() - robot_m.y(), goal_m.x() - robot_m.x());
}

double attractiveSpeed(double d_goal_m, double max_speed_m_s, double goal_radius_m)
{
  if (d_goal_m <= 0.0) return 0.0;
  // V_a, eq. 7; -expm1 keeps precision for d_goal << g_rad.
  return 2.0 * max_speed_m_s * -std::expm1(-d_goal_m / goal_radius_m);
}

double repulsiveSpeed(double gain, double d_obs_m, double decay_m, double min_distance_m)
{
  if (d_obs_m == std::numeric_limits<double>::infinity()) return 0.0;
  // NaN fails the comparison and propagates through the formula.
  const double d = (d_obs_m < min_distance_m) ? min_distance_m : d_obs_m;
  // eq. 8-10: gain * (1 / d_obs) * e^(-d_obs / obs_rad)
  return gain / d * std::exp(-d / decay_m);
}

Vec2 attractiveVelocity(const Vec2& goal_local_m, double max_speed_m_s, double goal_radius_m)
{
  const double d_goal = goal_local_m.norm();  // eq. 6 in base_link
  if (!(d_goal > 0.0)) return Vec2::Zero();
  return attractiveSpeed(d_goal, max_speed_m_s, goal_radius_m) / d_goal * goal_local_m;
}

Vec2 repulsiveVelocity(double gain, double d_obs_m, double bearing_rad, double decay_m, double min_distance_m)
{
  return -repulsiveSpeed(gain, d_obs_m, decay_m, min_distance_m) * bearingUnit(bearing_rad);
}

Vec2 rotationalVelocity(double gain, double d_obs_m, double bearing_rad, double decay_m, double min_distance_m,
                        int side)
{
  if (side == 0) return Vec2::Zero();
  return repulsiveSpeed(gain, d_obs_m, decay_m, min_distance_m) * perpendicular(bearingUnit(bearing_rad), side);
}

double goalSide(double bearing_rad, const Vec2& goal_local_m)
{
  const double n = goal_local_m.norm();
  if (!(n > 0.0)) return 0.0;
  const Vec2 o = bearingUnit(bearing_rad);
  return (o.x() * goal_local_m.y() - o.y() * goal_local_m.x()) / n;
}

int RotationSide::select(double now_s, double bearing_rad, const Vec2& goal_local_m, double hysteresis,
                         double memory_s)
{
  // Forget a side that has not been used for a while, or when time went back.
  if (side_ != 0 && (now_s < last_used_s_ || now_s - last_used_s_ > memory_s)) side_ = 0;
  const double s = goalSide(bearing_rad, goal_local_m);
  if (side_ == 0)
    side_ = (s >= 0.0) ? 1 : -1;
  else if (s * side_ < 0.0 && std::fabs(s) > hysteresis)
    side_ = -side_;  // the goal is now clearly on the other side
  last_used_s_ = now_s;
  return side_;
}

int RotationSide::selectPreferred(double now_s, double preference, double hysteresis, double memory_s,
                                  double tie_band, int tie_side)
{
  if (side_ != 0 && (now_s < last_used_s_ || now_s - last_used_s_ > memory_s)) side_ = 0;
  if (side_ == 0)
    side_ = (std::fabs(preference) < tie_band) ? (tie_side >= 0 ? 1 : -1) : (preference > 0.0 ? 1 : -1);
  else if (preference * side_ < 0.0 && std::fabs(preference) > hysteresis)
    side_ = -side_;  // clearly preferred on the other side now
  last_used_s_ = now_s;
  return side_;
}

}  // namespace hfr::control
