/// @file ground_truth.h
/// Ground truth per zone for scoring fusion decisions (tp / fp / fn / tn): is a
/// human body inside a zone around the robot? Zones are annular sectors in
/// base_link with the same meaning as evidence::ZoneGeometry and the bounds of
/// hfr::ZoneReport.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/sim/world.h"

#include <vector>

namespace hfr::sim {

/// Points p of base_link with bearing atan2(p.y, p.x) counter-clockwise from
/// bearing_min_rad to bearing_max_rad (may cross the +-pi seam; equal bounds =
/// full circle) and |p| in [range_min_m, range_max_m].
struct ZoneSector
{
  double bearing_min_rad = 0.0;  ///< [rad]
  double bearing_max_rad = 0.0;  ///< [rad]
  double range_min_m = 0.0;      ///< [m], >= 0
  double range_max_m = 0.0;      ///< [m], > range_min_m

  /// The bounds of a fusion zone report.
  static ZoneSector fromReport(const ZoneReport& zone);
};

/// Distance from @p p_local (base_link) [m] to the nearest point of the sector;
/// 0 inside.
double distanceToSector(const Vec2& p_local_m, const ZoneSector& zone);

/// True when some part of a disc (centre @p center_local_m in base_link, radius
/// @p radius_m) lies in the sector (exact, bounds included).
bool discInSector(const Vec2& center_local_m, double radius_m, const ZoneSector& zone);

/// True when the body of any human of @p world overlaps @p zone with the robot
/// at @p robot (true pose in the world frame).
bool humanInZone(const World& world, const Pose2& robot, const ZoneSector& zone);

/// humanInZone for every zone, in order.
std::vector<bool> humansInZones(const World& world, const Pose2& robot, const std::vector<ZoneSector>& zones);

/// Zones of a Perception (its reported bounds) as sectors.
std::vector<ZoneSector> sectorsOf(const Perception& perception);

}  // namespace hfr::sim
