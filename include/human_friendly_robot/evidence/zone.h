/// @file zone.h
/// The zones of the detection area (paper Fig. 1): annular sectors around the
/// robot in base_link, each carrying its own frame of discernment
/// {human, object, free}.
#pragma once

#include "human_friendly_robot/common/geometry.h"

#include <cmath>
#include <string>
#include <vector>

namespace hfr::evidence {

/// Number of zones of the reference layout (paper: "the eight grids").
constexpr int REFERENCE_ZONE_COUNT = 8;
/// Inner radius of the reference zones [m]: the reference robot's body radius
/// (RobotConfig::radius_m), nothing can be closer.
constexpr double REFERENCE_ZONE_RANGE_MIN_M = 0.20;
/// Outer radius of the reference zones [m]: body radius + the sonars' and
/// PIRs' 3 m range, measured from the rim where the sensors sit.
constexpr double REFERENCE_ZONE_RANGE_MAX_M = 3.20;

/// One zone: the annular sector of points p in base_link whose bearing
/// atan2(p.y, p.x) lies counter-clockwise from bearing_min_rad to
/// bearing_max_rad and whose distance |p| from the origin lies in
/// [range_min_m, range_max_m]. A sector may cross the +-pi seam (the zone
/// behind the robot does: bearing_min_rad > bearing_max_rad is fine).
struct ZoneGeometry
{
  double bearing_min_rad = 0.0;  ///< start of the sector, in [-pi, pi] [rad]
  double bearing_max_rad = 0.0;  ///< end of the sector, counter-clockwise from the start, in [-pi, pi] [rad]
  double range_min_m = 0.0;      ///< inner radius [m], >= 0
  double range_max_m = 0.0;      ///< outer radius [m], > range_min_m

  /// Angular width, counter-clockwise from bearing_min_rad to bearing_max_rad,
  /// in (0, 2 pi] [rad]. Equal bounds mean the full circle. NaN bounds give NaN.
  double widthRad() const { return sectorWidthRad(bearing_min_rad, bearing_max_rad); }

  /// Bearing of the sector's bisector, wrapped to (-pi, pi] [rad].
  double centerRad() const;

  /// True when @p bearing_rad (any real; wrapped) lies in the sector's angular
  /// extent, bounds included. NaN is never contained.
  bool containsBearing(double bearing_rad) const
  {
    if (!std::isfinite(bearing_rad)) return false;
    double from_min = wrapAngle(bearing_rad) - bearing_min_rad;
    if (from_min < 0.0) from_min += 2.0 * PI;
    // A small slack so that a bearing exactly on a bound is inside despite rounding.
    constexpr double BOUND_SLACK_RAD = 1e-12;
    return from_min <= widthRad() + BOUND_SLACK_RAD || from_min >= 2.0 * PI - BOUND_SLACK_RAD;
  }

  /// True when the point @p p_m (base_link) lies in the zone, bounds included.
  bool contains(const Vec2& p_m) const;
  /// contains() of the point at @p range_m [m] and @p bearing_rad [rad] from the base_link origin.
  /// (Inline, like containsBearing(): the footprints at construction test
  /// every zone against thousands of samples.)
  bool contains(double range_m, double bearing_rad) const
  {
    return range_m >= range_min_m && range_m <= range_max_m && containsBearing(bearing_rad);
  }

  /// Area of the annular sector [m^2].
  double areaM2() const;

  /// Every problem with the values (non-finite, out of range, empty extent);
  /// each sentence starts with @p prefix. Empty when valid.
  std::vector<std::string> validate(const std::string& prefix) const;
};

/// The reference layout: REFERENCE_ZONE_COUNT sectors of 45 deg, zone i
/// centred on bearing i * 45 deg (zone 0 straight ahead, counter-clockwise,
/// like the reference sonars), from REFERENCE_ZONE_RANGE_MIN_M to
/// REFERENCE_ZONE_RANGE_MAX_M. Each reference sonar's cone lies inside one
/// zone, the four 100 deg PIRs together see every zone.
std::vector<ZoneGeometry> referenceZones();

}  // namespace hfr::evidence
