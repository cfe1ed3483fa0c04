#include "human_friendly_robot/bridge/diff_drive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hfr::bridge {

DiffDrive::DiffDrive(const DriveConfig& drive) : drive_(drive)
{
  if (!(drive.wheel_radius_m > 0.0 && drive.wheel_separation_m > 0.0 && drive.max_wheel_speed_rad_s > 0.0 &&
        drive.max_wheel_accel_rad_s2 > 0.0))
    throw std::invalid_argument("DiffDrive: wheel radius, separation and limits must be > 0");
}

WheelSpeeds DiffDrive::toWheels(const BodyTwist& t) const
{
  const double half = 0.5 * drive_.wheel_separation_m;
  return {(t.v_m_s - t.omega_rad_s * half) / drive_.wheel_radius_m,
          (t.v_m_s + t.omega_rad_s * half) / drive_.wheel_radius_m};
}

BodyTwist DiffDrive::toBody(const WheelSpeeds& w) const
{
  const double r = drive_.wheel_radius_m;
  return {0.5 * r * (w.left_rad_s + w.right_rad_s), r * (w.right_rad_s - w.left_rad_s) / drive_.wheel_separation_m};
}

WheelSpeeds DiffDrive::limit(const WheelSpeeds& target, const WheelSpeeds& previous, double dt_s) const
{
  if (!std::isfinite(target.left_rad_s) || !std::isfinite(target.right_rad_s)) return {};
  WheelSpeeds out = target;
  const double peak = std::max(std::abs(out.left_rad_s), std::abs(out.right_rad_s));
  if (peak > drive_.max_wheel_speed_rad_s)
  {
    const double k = drive_.max_wheel_speed_rad_s / peak;
    out.left_rad_s *= k;
    out.right_rad_s *= k;
  }
  if (std::isfinite(dt_s) && dt_s > 0.0 && std::isfinite(previous.left_rad_s) && std::isfinite(previous.right_rad_s))
  {
    const double dl = out.left_rad_s - previous.left_rad_s;
    const double dr = out.right_rad_s - previous.right_rad_s;
    const double step = std::max(std::abs(dl), std::abs(dr));
    const double allowed = drive_.max_wheel_accel_rad_s2 * dt_s;
    if (step > allowed)
    {
      const double k = allowed / step;
      out.left_rad_s = previous.left_rad_s + k * dl;
      out.right_rad_s = previous.right_rad_s + k * dr;
    }
  }
  return out;
}

}  // namespace hfr::bridge
