/// @file odometry.h
/// Wheel odometry from the motor driver's encoder ticks (odom -> base_link).
#pragma once

#include "human_friendly_robot/bridge/diff_drive.h"
#include "human_friendly_robot/common/geometry.h"

#include <cstdint>

namespace hfr::bridge {

/// Result of feeding one encoder sample.
enum class OdomUpdate
{
  FIRST_SAMPLE,   ///< stored as the reference; no motion yet
  OK,             ///< pose and twist updated
  BAD_TIME,       ///< driver time did not advance (or jumped > 1 s): pose updated, twist kept
  IMPLAUSIBLE,    ///< tick change faster than the wheels can turn: sample ignored, reference reset
};

class Odometry
{
public:
  explicit Odometry(const DriveConfig& drive);

  /// Integrates the tick change since the previous sample (int32 wrap-around
  /// handled by modular difference) with the driver time @p utime [us].
  /// A change that implies more than twice the wheel speed limit is refused.
  OdomUpdate update(int32_t left_ticks, int32_t right_ticks, int64_t utime);

  /// Pose of base_link in odom (starts at the origin).
  const Pose2& pose() const { return pose_; }
  /// Latest body twist [m/s, rad/s] from the tick rates.
  const BodyTwist& twist() const { return twist_; }
  /// Back to the origin, no reference sample.
  void reset();

private:
  DiffDrive kinematics_;
  double rad_per_tick_;
  Pose2 pose_;
  BodyTwist twist_;
  bool has_reference_ = false;
  int32_t last_left_ = 0;
  int32_t last_right_ = 0;
  int64_t last_utime_ = 0;
};

}  // namespace hfr::bridge
