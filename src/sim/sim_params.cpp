#include "human_friendly_robot/sim/sim_params.h"

#include "human_friendly_robot/common/geometry.h"

#include <cmath>

namespace hfr::sim {

namespace {

void check(bool ok, const char* what, std::vector<std::string>& out)
{
  if (!ok) out.emplace_back(what);
}

bool probability(double p) { return std::isfinite(p) && p >= 0.0 && p <= 1.0; }
bool nonNegative(double v) { return std::isfinite(v) && v >= 0.0; }
bool positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::vector<std::string> SonarModelParams::validate() const
{
  std::vector<std::string> e;
  check(rays_per_beam >= 1 && rays_per_beam <= 64, "rays_per_beam: must be in [1, 64]", e);
  check(nonNegative(noise_sigma_m), "noise_sigma_m: must be >= 0", e);
  check(probability(dropout_probability), "dropout_probability: must be in [0, 1]", e);
  check(dropout_status == SonarStatus::NO_ECHO || dropout_status == SonarStatus::FAULT,
        "dropout_status: must be no_echo or fault", e);
  check(positive(specular_max_incidence_rad) && specular_max_incidence_rad <= PI / 2.0 + 1e-9,
        "specular_max_incidence_rad: must be in (0, pi/2]", e);
  check(positive(period_s) && period_s <= 10.0, "period_s: must be in (0, 10] s", e);
  return e;
}

std::vector<std::string> PirModelParams::validate() const
{
  std::vector<std::string> e;
  check(probability(detection_probability), "detection_probability: must be in [0, 1]", e);
  check(nonNegative(motion_threshold_m_s), "motion_threshold_m_s: must be >= 0", e);
  check(probability(heat_trigger_probability), "heat_trigger_probability: must be in [0, 1]", e);
  check(probability(spurious_probability), "spurious_probability: must be in [0, 1]", e);
  check(nonNegative(hold_s) && hold_s <= 60.0, "hold_s: must be in [0, 60] s", e);
  check(nonNegative(warmup_s) && warmup_s <= 600.0, "warmup_s: must be in [0, 600] s", e);
  return e;
}

std::vector<std::string> EncoderParams::validate() const
{
  std::vector<std::string> e;
  check(nonNegative(noise_ticks), "noise_ticks: must be >= 0", e);
  check(nonNegative(wheel_slip_sigma) && wheel_slip_sigma < 0.5, "wheel_slip_sigma: must be in [0, 0.5)", e);
  check(nonNegative(speed_noise_rad_s), "speed_noise_rad_s: must be >= 0", e);
  return e;
}

std::vector<std::string> DriverParams::validate() const
{
  std::vector<std::string> e;
  check(nonNegative(lag_time_constant_s) && lag_time_constant_s <= 10.0,
        "lag_time_constant_s: must be in [0, 10] s", e);
  check(default_timeout_ms > 0, "default_timeout_ms: must be > 0", e);
  return e;
}

std::vector<std::string> HumanModelParams::validate() const
{
  std::vector<std::string> e;
  check(positive(relaxation_time_s), "relaxation_time_s: must be > 0", e);
  check(nonNegative(robot_strength_m_s2), "robot_strength_m_s2: must be >= 0", e);
  check(nonNegative(human_strength_m_s2), "human_strength_m_s2: must be >= 0", e);
  check(nonNegative(obstacle_strength_m_s2), "obstacle_strength_m_s2: must be >= 0", e);
  check(positive(range_m), "range_m: must be > 0", e);
  check(probability(anisotropy), "anisotropy: must be in [0, 1]", e);
  check(std::isfinite(max_speed_factor) && max_speed_factor >= 1.0, "max_speed_factor: must be >= 1", e);
  check(positive(waypoint_tolerance_m), "waypoint_tolerance_m: must be > 0", e);
  return e;
}

std::vector<std::string> SimParams::validate() const
{
  std::vector<std::string> e;
  check(tick_us > 0, "tick_us: must be > 0", e);
  if (tick_us > 0)
  {
    check(sensor_period_us > 0 && sensor_period_us % tick_us == 0,
          "sensor_period_us: must be a positive multiple of tick_us", e);
    check(motor_state_period_us > 0 && motor_state_period_us % tick_us == 0,
          "motor_state_period_us: must be a positive multiple of tick_us", e);
    check(trajectory_period_us > 0 && trajectory_period_us % tick_us == 0,
          "trajectory_period_us: must be a positive multiple of tick_us", e);
  }
  check(positive(contact_margin_m), "contact_margin_m: must be > 0", e);
  check(std::isfinite(contact_release_m) && contact_release_m > contact_margin_m,
        "contact_release_m: must be > contact_margin_m", e);
  check(nonNegative(stall_speed_m_s), "stall_speed_m_s: must be >= 0", e);
  check(positive(near_human_m), "near_human_m: must be > 0", e);
  check(nonNegative(approach_speed_m_s), "approach_speed_m_s: must be >= 0", e);
  return e;
}

const char* toString(SonarStatus status)
{
  switch (status)
  {
    case SonarStatus::OK: return "ok";
    case SonarStatus::NO_ECHO: return "no_echo";
    case SonarStatus::FAULT: return "fault";
  }
  return "unknown";
}

}  // namespace hfr::sim
