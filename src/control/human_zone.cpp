#include "human_friendly_robot/control/human_zone.h"

#include <cmath>
#include <limits>

namespace hfr::control {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::vector<std::string> HumanZoneParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(human_active_radius_m) || human_active_radius_m >= 5.0)
    e.push_back("human_active_radius_m must be in (0, 5) m");
  if (!(std::isfinite(human_speed_m_s) && human_speed_m_s >= 0.0 && human_speed_m_s <= 10.0))
    e.push_back("human_speed_m_s must be in [0, 10] m/s");
  if (!(std::isfinite(reaction_time_s) && reaction_time_s >= 0.0 && reaction_time_s <= 5.0))
    e.push_back("reaction_time_s must be in [0, 5] s");
  for (const std::string& p : zone.validate("zone")) e.push_back(p);
  return e;
}

HumanZoneModel computeHumanZone(const HumanZoneParams& params, double robot_radius_m, double max_speed_m_s,
                                double max_accel_m_s2)
{
  HumanZoneModel m;
  const double r_h = params.human_active_radius_m;  // r_h, eq. 2 (rho_h in eq. 3)
  const double v_h = params.human_speed_m_s;
  const double t_r = params.reaction_time_s;
  if (!positiveFinite(robot_radius_m) || !positiveFinite(max_speed_m_s) || !positiveFinite(max_accel_m_s2) ||
      !positiveFinite(r_h) || !std::isfinite(v_h) || v_h < 0.0 || !std::isfinite(t_r) || t_r < 0.0)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return HumanZoneModel{nan, nan, nan, nan, nan, nan};
  }
  const double v_mr = max_speed_m_s;   // V_mr, eq. 4
  const double a_mry = max_accel_m_s2; // a_mry, eq. 4
  m.accel_time_s = v_mr / a_mry;       // t_a
  m.sidestep_m = robot_radius_m + r_h; // r + rho_h, right side of eq. 3-4

  // Eq. 4 solved for dt_1: the ramp covers a t_a^2 / 2, the rest runs at V_mr.
  const double ramp_m = 0.5 * a_mry * m.accel_time_s * m.accel_time_s;
  const double sidestep_time_s = (m.sidestep_m >= ramp_m)
                                     ? m.accel_time_s + (m.sidestep_m - ramp_m) / v_mr
                                     : std::sqrt(2.0 * m.sidestep_m / a_mry);
  m.avoidance_time_s = t_r + sidestep_time_s;  // dt_1

  m.human_travel_m = v_h * m.avoidance_time_s;                          // delta_hx, eq. 5
  m.robot_travel_m = v_mr * t_r + v_mr * v_mr / (2.0 * a_mry);          // delta_mrx1, eq. 5
  m.radius_m = m.human_travel_m + m.robot_travel_m;                     // r_0, eq. 5
  return m;
}

}  // namespace hfr::control
