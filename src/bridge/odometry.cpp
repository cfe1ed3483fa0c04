#include "human_friendly_robot/bridge/odometry.h"

#include <cmath>

namespace hfr::bridge {

namespace {

/// b - a on a wrapping int32 counter (the forward distance, signed).
int32_t tickDelta(int32_t a, int32_t b)
{
  return static_cast<int32_t>(static_cast<uint32_t>(b) - static_cast<uint32_t>(a));
}

}  // namespace

Odometry::Odometry(const DriveConfig& drive)
  : kinematics_(drive), rad_per_tick_(2.0 * PI / drive.ticks_per_rev)
{
}

void Odometry::reset()
{
  pose_ = Pose2{};
  twist_ = BodyTwist{};
  has_reference_ = false;
}

OdomUpdate Odometry::update(int32_t left_ticks, int32_t right_ticks, int64_t utime)
{
  if (!has_reference_)
  {
    has_reference_ = true;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    last_utime_ = utime;
    return OdomUpdate::FIRST_SAMPLE;
  }
  const double dl = tickDelta(last_left_, left_ticks) * rad_per_tick_;   // wheel angle [rad]
  const double dr = tickDelta(last_right_, right_ticks) * rad_per_tick_;
  // In double: the difference of two wire values may overflow int64.
  const double dt_s = 1e-6 * (static_cast<double>(utime) - static_cast<double>(last_utime_));
  const bool time_ok = dt_s > 0.0 && dt_s <= 1.0;
  // With a sane dt, the wheels cannot have turned faster than twice their limit.
  const double max_angle = 2.0 * kinematics_.config().max_wheel_speed_rad_s * (time_ok ? dt_s : 1.0);
  if (std::abs(dl) > max_angle || std::abs(dr) > max_angle)
  {
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    last_utime_ = utime;
    return OdomUpdate::IMPLAUSIBLE;
  }
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  last_utime_ = utime;

  // Midpoint integration of the arc travelled.
  const BodyTwist step = kinematics_.toBody({dl, dr});  // [m] and [rad] over the interval
  const double heading = pose_.yaw_rad + 0.5 * step.omega_rad_s;
  pose_.x_m += step.v_m_s * std::cos(heading);
  pose_.y_m += step.v_m_s * std::sin(heading);
  pose_.yaw_rad = wrapAngle(pose_.yaw_rad + step.omega_rad_s);
  if (!time_ok) return OdomUpdate::BAD_TIME;
  twist_ = {step.v_m_s / dt_s, step.omega_rad_s / dt_s};
  return OdomUpdate::OK;
}

}  // namespace hfr::bridge
