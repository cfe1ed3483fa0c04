#include "human_friendly_robot/evidence/zone.h"

#include <cmath>

namespace hfr::evidence {

double ZoneGeometry::centerRad() const { return sectorCenterRad(bearing_min_rad, bearing_max_rad); }

bool ZoneGeometry::contains(const Vec2& p_m) const
{
  const double r = p_m.norm();
  if (!(r >= range_min_m && r <= range_max_m)) return false;  // no atan2 for points out of range
  return containsBearing(std::atan2(p_m.y(), p_m.x()));
}

double ZoneGeometry::areaM2() const
{
  return 0.5 * widthRad() * (range_max_m * range_max_m - range_min_m * range_min_m);
}

std::vector<std::string> ZoneGeometry::validate(const std::string& prefix) const
{
  std::vector<std::string> e;
  const bool finite = std::isfinite(bearing_min_rad) && std::isfinite(bearing_max_rad) &&
                      std::isfinite(range_min_m) && std::isfinite(range_max_m);
  if (!finite)
  {
    e.push_back(prefix + "bearing and range bounds must be finite");
    return e;
  }
  if (std::fabs(bearing_min_rad) > PI || std::fabs(bearing_max_rad) > PI)
    e.push_back(prefix + "bearing_min_rad and bearing_max_rad must be in [-pi, pi]");
  if (range_min_m < 0.0) e.push_back(prefix + "range_min_m must be >= 0");
  if (range_max_m <= range_min_m) e.push_back(prefix + "range_max_m must be > range_min_m");
  return e;
}

std::vector<ZoneGeometry> referenceZones()
{
  std::vector<ZoneGeometry> zones;
  const double width = 2.0 * PI / REFERENCE_ZONE_COUNT;
  for (int i = 0; i < REFERENCE_ZONE_COUNT; ++i)
  {
    ZoneGeometry z;
    const double center = wrapAngle(i * width);
    z.bearing_min_rad = wrapAngle(center - 0.5 * width);
    z.bearing_max_rad = wrapAngle(center + 0.5 * width);
    z.range_min_m = REFERENCE_ZONE_RANGE_MIN_M;
    z.range_max_m = REFERENCE_ZONE_RANGE_MAX_M;
    zones.push_back(z);
  }
  return zones;
}

}  // namespace hfr::evidence
