/// @file zone_shape.h
/// Shape of the paper's zones around the robot (Fig. 2): the human zone A0 and
/// the obstacle zone A1, each a sector of a ring around the robot's body.
#pragma once

#include "human_friendly_robot/common/geometry.h"

#include <cmath>
#include <string>
#include <vector>

namespace hfr::control {

/// A zone around the robot in base_link: every point whose clearance from the
/// robot's body (range from the base_link origin minus the robot radius) is at
/// most radius_m and whose bearing lies within +-half_angle_rad of straight
/// ahead. half_angle_rad = pi is a full ring.
struct ZoneShape
{
  double radius_m = 0.30;        ///< extent beyond the robot's rim [m]
  double half_angle_rad = PI;    ///< half opening around +x of base_link [rad], in (0, pi]

  /// True when a detection at @p clearance_m [m] (from the rim) and bearing
  /// @p bearing_rad [rad] lies inside. Negative clearance (inside the body) counts
  /// as inside; NaN or +inf clearance and NaN bearing are outside.
  bool contains(double clearance_m, double bearing_rad) const
  {
    if (!(clearance_m <= radius_m) || !std::isfinite(bearing_rad)) return false;
    return std::fabs(wrapAngle(bearing_rad)) <= half_angle_rad;
  }

  /// Every problem, each sentence starting with @p name (the YAML key of this shape).
  std::vector<std::string> validate(const std::string& name) const
  {
    std::vector<std::string> e;
    if (!(std::isfinite(radius_m) && radius_m > 0.0 && radius_m < 10.0))
      e.push_back(name + ".radius_m must be in (0, 10) m");
    if (!(std::isfinite(half_angle_rad) && half_angle_rad > 0.0 && half_angle_rad <= PI))
      e.push_back(name + ".half_angle_rad must be in (0, pi]");
    return e;
  }
};

}  // namespace hfr::control
