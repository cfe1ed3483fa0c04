/// @file diff_drive.h
/// Differential-drive kinematics with the motor driver's limits.
#pragma once

#include "human_friendly_robot/common/robot_config.h"

namespace hfr::bridge {

/// Wheel angular speeds [rad/s], positive drives the robot forward.
struct WheelSpeeds
{
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
};

/// Body twist in base_link: v along x [m/s], omega about z [rad/s].
struct BodyTwist
{
  double v_m_s = 0.0;
  double omega_rad_s = 0.0;
};

class DiffDrive
{
public:
  /// @throws std::invalid_argument if @p drive has a non-positive dimension or limit.
  explicit DiffDrive(const DriveConfig& drive);

  /// Inverse kinematics: wheel speeds that produce @p twist (no limits).
  WheelSpeeds toWheels(const BodyTwist& twist) const;
  /// Forward kinematics.
  BodyTwist toBody(const WheelSpeeds& wheels) const;

  /// Applies the driver's limits to @p target given the last command
  /// @p previous sent @p dt_s ago: both wheels are scaled together so that
  /// |speed| <= max_wheel_speed_rad_s (the path's curvature is kept), then the
  /// change is scaled so that no wheel accelerates faster than
  /// max_wheel_accel_rad_s2. dt_s <= 0 or NaN applies the speed limit only.
  /// NaN targets give zero.
  WheelSpeeds limit(const WheelSpeeds& target, const WheelSpeeds& previous, double dt_s) const;

  const DriveConfig& config() const { return drive_; }

private:
  DriveConfig drive_;
};

}  // namespace hfr::bridge
