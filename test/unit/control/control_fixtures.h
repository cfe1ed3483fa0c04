/// @file control_fixtures.h
/// Synthetic inputs shared by the controller tests: eight 45-degree zones
/// (zone 0 straight ahead, counter-clockwise, all FREE), a detection put into
/// one of them, a robot state, the reference robot and common tolerances.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/control/vpf_controller.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace hfr::control::test {

constexpr double EQ_TOL = 1e-9;   // closed-form values
constexpr double CMD_TOL = 1e-9;  // limits are applied exactly
constexpr double DT_S = 0.05;     // the fusion period
constexpr double INF = std::numeric_limits<double>::infinity();

inline const RobotConfig& robot()
{
  static const RobotConfig r = RobotConfig::reference();
  return r;
}

inline Perception eightZones(double stamp_s)
{
  Perception p;
  p.stamp_s = stamp_s;
  p.trusted = true;
  for (int i = 0; i < 8; ++i)
  {
    ZoneReport z;
    const double c = wrapAngle(i * PI / 4.0);
    z.bearing_min_rad = c - PI / 8.0;
    z.bearing_max_rad = c + PI / 8.0;
    z.range_min_m = 0.2;
    z.range_max_m = 3.0;
    z.bearing_rad = c;
    z.decision = ZoneClass::FREE;
    p.zones.push_back(z);
  }
  return p;
}

/// Puts a detection at @p range_m from the base_link origin into the zone that covers @p bearing_rad.
inline void put(Perception& p, ZoneClass decision, double range_m, double bearing_rad)
{
  const int i = static_cast<int>(std::lround(wrapAngle(bearing_rad) / (PI / 4.0)) + 8) % 8;
  p.zones[static_cast<size_t>(i)].decision = decision;
  p.zones[static_cast<size_t>(i)].range_m = range_m;
  p.zones[static_cast<size_t>(i)].bearing_rad = bearing_rad;
}

/// Puts into @p zones what their sonars see from @p pose (odom) of a wall
/// along x at y = @p wall_y_m below the robot: each OBJECT at the range of
/// the wall's nearest point in its cone, on its axis; nothing when the
/// cone's ray nearest the wall's normal is 1.2 rad or more off it.
inline void putWallBelow(Perception& p, const Pose2& pose, double wall_y_m, std::initializer_list<std::size_t> zones)
{
  for (const std::size_t i : zones)
  {
    const SonarConfig& so = robot().sonars[i];
    const double d = pose.toParent(Vec2(so.x_m, so.y_m)).y() - wall_y_m;
    const double off = std::max(0.0, std::fabs(angleDiff(-PI / 2.0, pose.yaw_rad + so.yaw_rad)) - 0.5 * so.fov_rad);
    if (off >= 1.2) continue;
    const Vec2 echo = Vec2(so.x_m, so.y_m) + d / std::cos(off) * Vec2(std::cos(so.yaw_rad), std::sin(so.yaw_rad));
    p.zones[i].decision = ZoneClass::OBJECT;
    p.zones[i].range_m = echo.norm();
    p.zones[i].bearing_rad = std::atan2(echo.y(), echo.x());
  }
}

inline RobotState at(double x, double y, double yaw, double stamp_s, double v = 0.0, double omega = 0.0)
{
  RobotState s;
  s.stamp_s = stamp_s;
  s.pose.x_m = x;
  s.pose.y_m = y;
  s.pose.yaw_rad = yaw;
  s.v_m_s = v;
  s.omega_rad_s = omega;
  return s;
}

}  // namespace hfr::control::test
