#include "human_friendly_robot/sim/ground_truth.h"

#include <algorithm>
#include <cmath>

namespace hfr::sim {

namespace {

// Counter-clockwise width from min to max in (0, 2 pi]; equal bounds = full circle.
double width(const ZoneSector& z)
{
  double w = std::fmod(z.bearing_max_rad - z.bearing_min_rad, 2.0 * PI);
  if (w <= 0.0) w += 2.0 * PI;
  return w;
}

bool bearingInside(double bearing, const ZoneSector& z)
{
  double from_min = std::fmod(bearing - z.bearing_min_rad, 2.0 * PI);
  if (from_min < 0.0) from_min += 2.0 * PI;
  return from_min <= width(z) + 1e-12;
}

}  // namespace

ZoneSector ZoneSector::fromReport(const ZoneReport& zone)
{
  return ZoneSector{zone.bearing_min_rad, zone.bearing_max_rad, zone.range_min_m, zone.range_max_m};
}

double distanceToSector(const Vec2& p, const ZoneSector& z)
{
  const double d = p.norm();
  if (d == 0.0 || bearingInside(std::atan2(p.y(), p.x()), z))
    return std::max({0.0, z.range_min_m - d, d - z.range_max_m});
  // Outside the angular extent the nearest sector point lies on a radial edge.
  auto edge = [&](double bearing) {
    const Vec2 u(std::cos(bearing), std::sin(bearing));
    return (p - closestPointOnSegment(p, z.range_min_m * u, z.range_max_m * u)).norm();
  };
  return std::min(edge(z.bearing_min_rad), edge(z.bearing_max_rad));
}

bool discInSector(const Vec2& center_local_m, double radius_m, const ZoneSector& zone)
{
  return distanceToSector(center_local_m, zone) <= radius_m;
}

bool humanInZone(const World& world, const Pose2& robot, const ZoneSector& zone)
{
  for (const HumanState& h : world.humans())
    if (discInSector(robot.toLocal(h.position_m), h.radius_m, zone)) return true;
  return false;
}

std::vector<bool> humansInZones(const World& world, const Pose2& robot, const std::vector<ZoneSector>& zones)
{
  std::vector<bool> out;
  out.reserve(zones.size());
  for (const ZoneSector& z : zones) out.push_back(humanInZone(world, robot, z));
  return out;
}

std::vector<ZoneSector> sectorsOf(const Perception& perception)
{
  std::vector<ZoneSector> out;
  for (const ZoneReport& z : perception.zones) out.push_back(ZoneSector::fromReport(z));
  return out;
}

}  // namespace hfr::sim
