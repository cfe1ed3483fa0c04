#include "human_friendly_robot/control/safety_governor.h"

#include "human_friendly_robot/common/geometry.h"

#include <algorithm>
#include <cmath>

namespace hfr::control {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// Below this cos(bearing) a human is beside the robot: forward motion does not
// close the gap, so no cap (and no division by ~0).
constexpr double MIN_APPROACH_COS = 1e-3;

// Does a zone's angular extent overlap +-half_angle around +x?
bool zoneAhead(const ZoneReport& z, double half_angle_rad)
{
  double width = z.bearing_max_rad - z.bearing_min_rad;
  if (!std::isfinite(width)) return true;  // malformed extent: be cautious
  width = std::fmod(width, 2.0 * PI);
  if (width < 0.0) width += 2.0 * PI;
  const double centre = wrapAngle(z.bearing_min_rad + 0.5 * width);
  return std::fabs(centre) <= half_angle_rad + 0.5 * width;
}

void capHuman(const GovernorParams& p, double range_m, double bearing_rad, double robot_radius_m, SpeedCap& cap)
{
  if (!(range_m < std::numeric_limits<double>::infinity()) || !std::isfinite(bearing_rad))
  {
    if (std::isnan(range_m) || std::isnan(bearing_rad))
    {
      cap.max_forward_m_s = 0.0;  // a human we cannot place: do not move
      cap.cause = SpeedLimitCause::HUMAN_SEPARATION;
    }
    return;
  }
  const double c = std::cos(bearing_rad);
  if (c < MIN_APPROACH_COS) return;  // moving forward takes the robot away from it
  if (std::fabs(wrapAngle(bearing_rad)) > p.human_half_angle_rad) return;  // passing them: the VPF's business
  const double v = maxApproachSpeed(p, range_m - robot_radius_m) / c;  // v cos(bearing) <= u
  if (v < cap.max_forward_m_s)
  {
    cap.max_forward_m_s = v;
    cap.cause = SpeedLimitCause::HUMAN_SEPARATION;
  }
}

void capObstacle(const GovernorParams& p, double range_m, double bearing_rad, double robot_radius_m, SpeedCap& cap,
                 SpeedLimitCause cause = SpeedLimitCause::OBSTACLE_STOP)
{
  if (!(range_m < std::numeric_limits<double>::infinity()) || !std::isfinite(bearing_rad)) return;
  const double c = std::cos(bearing_rad);
  if (c < MIN_APPROACH_COS) return;
  const double v = maxObstacleApproachSpeed(p, range_m - robot_radius_m) / c;
  if (v < cap.max_forward_m_s)
  {
    cap.max_forward_m_s = v;
    cap.cause = cause;
  }
}

// A HUMAN echo: the human cap (within human_half_angle_rad) and, with
// obstacle_stop_for_people, the obstacle stop at every bearing.
void capPerson(const GovernorParams& p, double range_m, double bearing_rad, double robot_radius_m, SpeedCap& cap)
{
  capHuman(p, range_m, bearing_rad, robot_radius_m, cap);
  if (p.obstacle_stop && p.obstacle_stop_for_people)
    capObstacle(p, range_m, bearing_rad, robot_radius_m, cap, SpeedLimitCause::HUMAN_STOP);
}

}  // namespace

std::vector<std::string> GovernorParams::validate() const
{
  std::vector<std::string> e;
  if (!(std::isfinite(human_speed_m_s) && human_speed_m_s >= 0.0 && human_speed_m_s <= 10.0))
    e.push_back("human_speed_m_s must be in [0, 10] m/s");
  if (!(std::isfinite(reaction_time_s) && reaction_time_s >= 0.0 && reaction_time_s <= 5.0))
    e.push_back("reaction_time_s must be in [0, 5] s");
  if (!positiveFinite(braking_decel_m_s2)) e.push_back("braking_decel_m_s2 must be > 0 m/s^2");
  if (!(std::isfinite(margin_m) && margin_m >= 0.0)) e.push_back("margin_m must be >= 0 m");
  if (!(std::isfinite(unknown_speed_m_s) && unknown_speed_m_s >= 0.0))
    e.push_back("unknown_speed_m_s must be >= 0 m/s");
  if (!(std::isfinite(unknown_half_angle_rad) && unknown_half_angle_rad > 0.0 && unknown_half_angle_rad <= PI))
    e.push_back("unknown_half_angle_rad must be in (0, pi]");
  if (!(std::isfinite(human_half_angle_rad) && human_half_angle_rad > 0.0 && human_half_angle_rad <= 0.5 * PI))
    e.push_back("human_half_angle_rad must be in (0, pi/2]");
  if (!(std::isfinite(obstacle_margin_m) && obstacle_margin_m >= 0.0)) e.push_back("obstacle_margin_m must be >= 0 m");
  if (!std::isfinite(slide_band_m)) e.push_back("slide_band_m must be finite (< 0 = off)");
  return e;
}

double closingDistance(const GovernorParams& p, double approach_m_s)
{
  const double u = approach_m_s;
  const double t_r = p.reaction_time_s;            // T_r
  const double b = p.braking_decel_m_s2;           // b
  const double v_h = p.human_speed_m_s;            // v_h (ISO 13855)
  // robot: reaction travel + braking distance; human: approach during T_r + stop time
  return u * t_r + u * u / (2.0 * b) + v_h * (t_r + u / b);
}

double maxApproachSpeed(const GovernorParams& p, double clearance_m)
{
  if (std::isnan(clearance_m)) return 0.0;
  if (clearance_m == std::numeric_limits<double>::infinity()) return clearance_m;
  const double b = p.braking_decel_m_s2;
  // u^2 / (2 b) + B u - D <= 0 with B = T_r + v_h / b, D = s - C - v_h T_r.
  const double big_b = p.reaction_time_s + p.human_speed_m_s / b;
  const double d = clearance_m - p.margin_m - p.human_speed_m_s * p.reaction_time_s;
  if (!(d > 0.0)) return 0.0;
  // Positive root written without cancellation: 2 D / (B + sqrt(B^2 + 2 D / b)).
  return 2.0 * d / (big_b + std::sqrt(big_b * big_b + 2.0 * d / b));
}

double maxObstacleApproachSpeed(const GovernorParams& p, double clearance_m)
{
  if (std::isnan(clearance_m)) return 0.0;
  if (clearance_m == std::numeric_limits<double>::infinity()) return clearance_m;
  // u T_r + u^2 / (2 b) <= s - C: the static-obstacle case of the model.
  const double b = p.braking_decel_m_s2;
  const double t_r = p.reaction_time_s;
  const double d = clearance_m - p.obstacle_margin_m;
  if (!(d > 0.0)) return 0.0;
  return 2.0 * d / (t_r + std::sqrt(t_r * t_r + 2.0 * d / b));
}

SpeedCap computeSpeedCap(const GovernorParams& p, const Perception& perception, double robot_radius_m)
{
  SpeedCap cap;
  if (!p.enabled) return cap;
  if (perception.zones.empty())
  {
    if (perception.nearest_human.valid)
      capPerson(p, perception.nearest_human.range_m, perception.nearest_human.bearing_rad, robot_radius_m, cap);
    if (p.obstacle_stop && perception.nearest_obstacle.valid)
      capObstacle(p, perception.nearest_obstacle.range_m, perception.nearest_obstacle.bearing_rad, robot_radius_m,
                  cap);
    return cap;
  }
  bool unknown_ahead = false;
  for (const ZoneReport& z : perception.zones)
  {
    if (z.decision == ZoneClass::HUMAN)
    {
      capPerson(p, z.range_m, z.bearing_rad, robot_radius_m, cap);
      continue;
    }
    if (p.obstacle_stop && z.decision != ZoneClass::FREE)
      capObstacle(p, z.range_m, z.bearing_rad, robot_radius_m, cap);
    if (z.decision == ZoneClass::UNKNOWN && p.slow_in_unknown && zoneAhead(z, p.unknown_half_angle_rad))
      unknown_ahead = true;
  }
  if (unknown_ahead && p.unknown_speed_m_s < cap.max_forward_m_s)
  {
    cap.max_forward_m_s = p.unknown_speed_m_s;
    cap.cause = SpeedLimitCause::UNKNOWN_ZONE;
  }
  return cap;
}

}  // namespace hfr::control
