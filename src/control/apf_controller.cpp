#include "human_friendly_robot/control/apf_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hfr::control {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();
// |F| below this has no direction: do not turn [m/s].
constexpr double MIN_DIRECTION_M_S = 1e-9;

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

double clamp(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// Same acceleration-limited ramp as the VPF: speeding up limited by up * dt,
// everything else by down * dt.
double ramp(double target, double prev, double up, double down, double dt)
{
  const bool speeding_up = std::fabs(target) > std::fabs(prev) && target * prev >= 0.0;
  const double max_change = (speeding_up ? up : down) * dt;
  return prev + clamp(target - prev, -max_change, max_change);
}

}  // namespace

std::vector<std::string> ApfParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(attraction_gain_1_s)) e.push_back("attraction_gain_1_s must be > 0 1/s");
  if (!positiveFinite(max_attraction_m_s)) e.push_back("max_attraction_m_s must be > 0 m/s");
  if (!(std::isfinite(repulsion_gain_m3_s) && repulsion_gain_m3_s >= 0.0))
    e.push_back("repulsion_gain_m3_s must be >= 0 m^3/s");
  if (!positiveFinite(influence_m)) e.push_back("influence_m must be > 0 m");
  if (!positiveFinite(min_distance_m) || (positiveFinite(influence_m) && min_distance_m >= influence_m))
    e.push_back("min_distance_m must be in (0, influence_m) m");
  if (!positiveFinite(goal_tolerance_m)) e.push_back("goal_tolerance_m must be > 0 m");
  if (!positiveFinite(max_input_age_s)) e.push_back("max_input_age_s must be > 0 s");
  for (const std::string& p : limits.validate()) e.push_back("limits." + p);
  return e;
}

double apfRepulsiveSpeed(const ApfParams& p, double rho_m)
{
  if (!(rho_m < p.influence_m)) return 0.0;  // beyond rho_0 (and +inf, NaN)
  const double rho = std::max(rho_m, p.min_distance_m);
  // Khatib 1986: eta (1/rho - 1/rho_0) / rho^2
  return p.repulsion_gain_m3_s * (1.0 / rho - 1.0 / p.influence_m) / (rho * rho);
}

ApfController::ApfController(const ApfParams& params, const RobotConfig& robot) : params_(params), robot_(robot)
{
  std::vector<std::string> problems = params_.validate();
  const DriveConfig& d = robot_.drive;
  if (!positiveFinite(robot_.radius_m) || !positiveFinite(d.wheel_radius_m) || !positiveFinite(d.wheel_separation_m) ||
      !positiveFinite(d.max_wheel_speed_rad_s))
    problems.push_back(
        "robot radius_m and drive wheel_radius_m, wheel_separation_m, max_wheel_speed_rad_s must be > 0");
  if (!problems.empty())
  {
    std::string what = "invalid ApfParams:";
    for (const std::string& p : problems) what += "\n  " + p;
    throw std::invalid_argument(what);
  }
}

void ApfController::reset()
{
  has_prev_ = false;
  prev_time_s_ = 0.0;
  prev_v_m_s_ = 0.0;
  prev_omega_rad_s_ = 0.0;
}

VpfOutput ApfController::stop(VpfOutput out, NavStatus status, StopReason reason, double now_s)
{
  out.v_m_s = 0.0;
  out.omega_rad_s = 0.0;
  out.status = status;
  out.reason = reason;
  prev_v_m_s_ = 0.0;
  prev_omega_rad_s_ = 0.0;
  has_prev_ = std::isfinite(now_s);
  if (has_prev_) prev_time_s_ = now_s;
  return out;
}

VpfOutput ApfController::step(const RobotState& state, const std::optional<Vec2>& goal_odom,
                              const Perception& perception, double now_s)
{
  VpfOutput out;
  if (!std::isfinite(now_s)) return stop(out, NavStatus::STOPPED, StopReason::INVALID_STATE, now_s);
  if (!goal_odom) return stop(out, NavStatus::IDLE, StopReason::NONE, now_s);
  if (!goal_odom->allFinite()) return stop(out, NavStatus::STOPPED, StopReason::INVALID_GOAL, now_s);
  if (!state.pose.isFinite() || !std::isfinite(state.v_m_s) || !std::isfinite(state.omega_rad_s) ||
      !std::isfinite(state.stamp_s))
    return stop(out, NavStatus::STOPPED, StopReason::INVALID_STATE, now_s);
  const double age = params_.max_input_age_s;
  if (std::fabs(now_s - state.stamp_s) > age || !(std::fabs(now_s - perception.stamp_s) <= age))
    return stop(out, NavStatus::STOPPED, StopReason::STALE_INPUT, now_s);
  bool ok = perception.trusted;
  for (const ZoneReport& z : perception.zones) ok = ok && !std::isnan(z.range_m) && std::isfinite(z.bearing_rad);
  if (!ok) return stop(out, NavStatus::STOPPED, StopReason::UNTRUSTED_PERCEPTION, now_s);

  const Vec2 goal_local = state.pose.toLocal(*goal_odom);
  out.d_goal_m = goal_local.norm();
  if (out.d_goal_m <= params_.goal_tolerance_m) return stop(out, NavStatus::GOAL_REACHED, StopReason::NONE, now_s);

  VpfTerms& t = out.terms;
  t.v_a = params_.attraction_gain_1_s * goal_local;  // F_att
  if (t.v_a.norm() > params_.max_attraction_m_s) t.v_a *= params_.max_attraction_m_s / t.v_a.norm();
  auto repel = [&](double range_m, double bearing_rad) {
    if (!(range_m < INF)) return;
    const double rho = range_m - robot_.radius_m;  // clearance from the rim
    out.obstacle_clearance_m = std::min(out.obstacle_clearance_m, rho);
    t.v_rep -= apfRepulsiveSpeed(params_, rho) * bearingUnit(bearing_rad);  // F_rep, away from the echo
  };
  if (perception.zones.empty())
  {
    if (perception.nearest_human.valid) repel(perception.nearest_human.range_m, perception.nearest_human.bearing_rad);
    if (perception.nearest_obstacle.valid)
      repel(perception.nearest_obstacle.range_m, perception.nearest_obstacle.bearing_rad);
  }
  for (const ZoneReport& z : perception.zones)
    if (z.decision != ZoneClass::FREE) repel(z.range_m, z.bearing_rad);
  out.vpf_case = t.v_rep.squaredNorm() > 0.0 ? VpfCase::OBSTACLE : VpfCase::ATTRACTION_ONLY;
  t.v_sum = t.v_a + t.v_rep;

  // Same mapping and limits as the VPF, so only the field differs.
  const LimitParams& l = params_.limits;
  const double speed = t.v_sum.norm();
  const double heading = std::atan2(t.v_sum.y(), t.v_sum.x());
  double v = std::cos(heading) > 0.0 ? std::min(speed * std::cos(heading), l.max_speed_m_s) : 0.0;
  double omega = speed > MIN_DIRECTION_M_S ? l.heading_gain_1_s * heading : 0.0;
  double prev_v = prev_v_m_s_, prev_omega = prev_omega_rad_s_;
  double dt = now_s - prev_time_s_;
  if (!has_prev_ || dt < 0.0 || dt > l.max_step_gap_s)
  {
    prev_v = state.v_m_s;
    prev_omega = state.omega_rad_s;
    dt = l.nominal_period_s;
  }
  v = clamp(ramp(v, prev_v, l.max_accel_m_s2, l.max_decel_m_s2, dt), 0.0, l.max_speed_m_s);
  omega = clamp(ramp(omega, prev_omega, l.max_angular_accel_rad_s2, l.max_angular_accel_rad_s2, dt),
                -l.max_angular_speed_rad_s, l.max_angular_speed_rad_s);
  const DriveConfig& d = robot_.drive;
  const double wheel_rad_s = (std::fabs(v) + std::fabs(omega) * 0.5 * d.wheel_separation_m) / d.wheel_radius_m;
  if (wheel_rad_s > d.max_wheel_speed_rad_s)
  {
    const double k = d.max_wheel_speed_rad_s / wheel_rad_s;
    v *= k;
    omega *= k;
  }
  out.v_m_s = v;
  out.omega_rad_s = omega;
  out.status = NavStatus::MOVING;
  has_prev_ = true;
  prev_time_s_ = now_s;
  prev_v_m_s_ = v;
  prev_omega_rad_s_ = omega;
  return out;
}

}  // namespace hfr::control
