#include "human_friendly_robot/control/vpf_params.h"

#include "human_friendly_robot/common/geometry.h"

#include <cmath>
#include <cstdio>

namespace hfr::control {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

void append(const std::string& prefix, const std::vector<std::string>& items, std::vector<std::string>& out)
{
  for (const std::string& i : items) out.push_back(prefix + i);
}

// "0.299 m": three decimals, enough to tell a configured radius from the worst case.
std::string number(double v, const char* unit)
{
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.3f %s", v, unit);
  return buf;
}

}  // namespace

std::vector<std::string> LimitParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(max_speed_m_s)) e.push_back("max_speed_m_s must be > 0 m/s");
  if (!(std::isfinite(max_reverse_speed_m_s) && max_reverse_speed_m_s >= 0.0))
    e.push_back("max_reverse_speed_m_s must be >= 0 m/s");
  if (!positiveFinite(max_accel_m_s2)) e.push_back("max_accel_m_s2 must be > 0 m/s^2");
  if (!positiveFinite(max_decel_m_s2)) e.push_back("max_decel_m_s2 must be > 0 m/s^2");
  if (!positiveFinite(max_angular_speed_rad_s)) e.push_back("max_angular_speed_rad_s must be > 0 rad/s");
  if (!positiveFinite(max_angular_accel_rad_s2)) e.push_back("max_angular_accel_rad_s2 must be > 0 rad/s^2");
  if (!positiveFinite(heading_gain_1_s)) e.push_back("heading_gain_1_s must be > 0 1/s");
  if (!positiveFinite(nominal_period_s)) e.push_back("nominal_period_s must be > 0 s");
  if (!(positiveFinite(max_step_gap_s) && max_step_gap_s >= nominal_period_s))
    e.push_back("max_step_gap_s must be >= nominal_period_s");
  return e;
}

std::vector<std::string> CompactObjectParams::validate() const
{
  std::vector<std::string> e;
  if (!(std::isfinite(margin_m) && margin_m >= 0.0)) e.push_back("margin_m must be >= 0 m");
  if (max_zones < 1) e.push_back("max_zones must be >= 1");
  if (!(std::isfinite(half_angle_rad) && half_angle_rad > 0.0 && half_angle_rad <= PI))
    e.push_back("half_angle_rad must be in (0, pi]");
  if (!(std::isfinite(side_margin_m) && side_margin_m >= 0.0)) e.push_back("side_margin_m must be >= 0 m");
  // Checked against half_angle_rad only when it is used: a user widening
  // "ahead" alone should not have to move "beside" too.
  if (!(std::isfinite(side_half_angle_rad) && side_half_angle_rad > 0.0 && side_half_angle_rad <= PI))
    e.push_back("side_half_angle_rad must be in (0, pi]");
  else if (side_margin_m > 0.0 && side_half_angle_rad < half_angle_rad)
    e.push_back("side_half_angle_rad must be >= half_angle_rad while side_margin_m > 0");
  if (!positiveFinite(range_step_m)) e.push_back("range_step_m must be > 0 m");
  return e;
}

std::vector<std::string> GnronParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(influence_m)) e.push_back("influence_m must be > 0 m");
  if (!positiveFinite(exponent) || exponent > 10.0) e.push_back("exponent must be in (0, 10]");
  return e;
}

std::vector<std::string> FollowParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(max_width_m)) e.push_back("max_width_m must be > 0 m");
  if (!(std::isfinite(half_angle_rad) && half_angle_rad > 0.0 && half_angle_rad <= 0.5 * PI))
    e.push_back("half_angle_rad must be in (0, pi/2]");
  if (!positiveFinite(max_range_m)) e.push_back("max_range_m must be > 0 m");
  if (!(std::isfinite(min_speed_m_s) && min_speed_m_s >= 0.0)) e.push_back("min_speed_m_s must be >= 0 m/s");
  if (!(std::isfinite(gap_m) && gap_m >= 0.0)) e.push_back("gap_m must be >= 0 m");
  if (!positiveFinite(gain_1_s)) e.push_back("gain_1_s must be > 0 1/s");
  return e;
}

std::vector<std::string> VpfParams::validate() const
{
  std::vector<std::string> e;
  append("field.", field.validate(), e);
  append("human_zone.", human_zone.validate(), e);
  append("limits.", limits.validate(), e);
  append("governor.", governor.validate(), e);
  append("stuck.", stuck.validate(), e);
  append("gnron.", gnron.validate(), e);
  append("compact_object.", compact_object.validate(), e);
  append("prediction.", prediction.validate(), e);
  append("follow.", follow.validate(), e);
  if (!positiveFinite(goal_tolerance_m)) e.push_back("goal_tolerance_m must be > 0 m");
  if (!(std::isfinite(goal_reacquire_m) && goal_reacquire_m >= 0.0)) e.push_back("goal_reacquire_m must be >= 0 m");
  if (!positiveFinite(max_input_age_s)) e.push_back("max_input_age_s must be > 0 s");
  if (!std::isfinite(still_person_margin_m)) e.push_back("still_person_margin_m must be finite");
  if (positiveFinite(governor.braking_decel_m_s2) && positiveFinite(limits.max_decel_m_s2) &&
      limits.max_decel_m_s2 < governor.braking_decel_m_s2)
    e.push_back("limits.max_decel_m_s2 must be >= governor.braking_decel_m_s2 (the governor relies on that braking)");
  return e;
}

HumanZoneModel VpfParams::humanZoneModel(const RobotConfig& robot) const
{
  return computeHumanZone(human_zone, robot.radius_m, limits.max_speed_m_s, limits.max_accel_m_s2);
}

std::vector<std::string> VpfParams::validate(const RobotConfig& robot) const
{
  std::vector<std::string> e = validate();
  if (!positiveFinite(robot.radius_m)) e.push_back("robot radius_m must be > 0 m");
  const DriveConfig& d = robot.drive;
  if (!positiveFinite(d.wheel_radius_m) || !positiveFinite(d.wheel_separation_m) ||
      !positiveFinite(d.max_wheel_speed_rad_s))
  {
    e.push_back("robot drive wheel_radius_m, wheel_separation_m and max_wheel_speed_rad_s must be > 0");
  }
  else if (limits.max_speed_m_s > d.max_wheel_speed_rad_s * d.wheel_radius_m * (1.0 + 1e-9))
  {
    e.push_back("limits.max_speed_m_s " + number(limits.max_speed_m_s, "m/s") +
                " exceeds the drive's wheel-speed limit of " +
                number(d.max_wheel_speed_rad_s * d.wheel_radius_m, "m/s"));
  }
  const HumanZoneModel m = humanZoneModel(robot);
  if (std::isnan(m.radius_m))
  {
    e.push_back("human_zone: the worst-case zone (eq. 3-5) cannot be computed from these values");
  }
  else if (human_zone.zone.radius_m < m.radius_m - 1e-9)
  {
    e.push_back("human_zone.zone.radius_m " + number(human_zone.zone.radius_m, "m") +
                " is smaller than the worst-case human zone r_0 = " + number(m.radius_m, "m") +
                " computed for this robot (eq. 3-5: V_mr = limits.max_speed_m_s, a_mry = limits.max_accel_m_s2, "
                "r = robot radius_m)");
  }
  return e;
}

}  // namespace hfr::control
