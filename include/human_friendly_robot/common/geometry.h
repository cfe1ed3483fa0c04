/// @file geometry.h
/// ROS-free planar vocabulary shared by every core: vectors, poses, angles.
/// Frames follow REP 103 (x forward, y left, z up; angles counter-clockwise).
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace hfr {

/// A point or vector in a plane [m] (or [m/s] for velocities).
using Vec2 = Eigen::Vector2d;

constexpr double PI = 3.14159265358979323846;

/// Wraps an angle into (-pi, pi] [rad]. NaN stays NaN.
inline double wrapAngle(double angle_rad)
{
  // Most angles are already wrapped, and remainder() is slow (it sets the
  // rounding mode): for them it would return the angle itself.
  if (angle_rad > -PI && angle_rad <= PI) return angle_rad;
  if (!std::isfinite(angle_rad)) return angle_rad;
  double a = std::remainder(angle_rad, 2.0 * PI);  // [-pi, pi]
  if (a <= -PI) a += 2.0 * PI;
  return a;
}

/// Signed smallest rotation from @p from_rad to @p to_rad, in (-pi, pi] [rad].
inline double angleDiff(double to_rad, double from_rad)
{
  return wrapAngle(to_rad - from_rad);
}

/// A planar pose: position [m] and heading [rad] of a body frame in a parent frame.
struct Pose2
{
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Vec2 position() const { return Vec2(x_m, y_m); }

  /// Maps a point given in this pose's frame into the parent frame [m].
  Vec2 toParent(const Vec2& p_local) const
  {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return Vec2(x_m + c * p_local.x() - s * p_local.y(), y_m + s * p_local.x() + c * p_local.y());
  }

  /// Maps a point given in the parent frame into this pose's frame [m].
  Vec2 toLocal(const Vec2& p_parent) const
  {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const double dx = p_parent.x() - x_m, dy = p_parent.y() - y_m;
    return Vec2(c * dx + s * dy, -s * dx + c * dy);
  }

  /// Rotates a direction given in this frame into the parent frame.
  Vec2 rotateToParent(const Vec2& v_local) const
  {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return Vec2(c * v_local.x() - s * v_local.y(), s * v_local.x() + c * v_local.y());
  }

  /// Rotates a direction given in the parent frame into this frame.
  Vec2 rotateToLocal(const Vec2& v_parent) const
  {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return Vec2(c * v_parent.x() + s * v_parent.y(), -s * v_parent.x() + c * v_parent.y());
  }

  bool isFinite() const { return std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(yaw_rad); }
};

/// Counter-clockwise extent of the sector from @p min_rad to @p max_rad
/// (max < min crosses the +-pi seam; max == min is the full circle) [rad].
inline double sectorWidthRad(double min_rad, double max_rad)
{
  double w = max_rad - min_rad;
  if (w <= 0.0) w += 2.0 * PI;
  return w;
}

/// Centre bearing of that sector, wrapped [rad].
inline double sectorCenterRad(double min_rad, double max_rad)
{
  return wrapAngle(min_rad + 0.5 * sectorWidthRad(min_rad, max_rad));
}

/// Yaw of the unit quaternion (x, y, z, w) about z [rad] (ZYX convention).
inline double yawFromQuaternion(double x, double y, double z, double w)
{
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

/// @p yaw_rad after a trip through a yaw-only quaternion, as the VPF nodelet
/// reads it from an odometry message: not always the same double. The
/// in-process pipeline uses it so that both take the same decisions.
inline double yawThroughQuaternion(double yaw_rad)
{
  return yawFromQuaternion(0.0, 0.0, std::sin(0.5 * yaw_rad), std::cos(0.5 * yaw_rad));
}

}  // namespace hfr
