#include "human_friendly_robot/control/boundary_follower.h"

#include "human_friendly_robot/control/vpf_terms.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::control {

void BoundaryFollower::track(const Pose2& pose, const Perception& perception)
{
  // The point moves only nearer to the robot (an echo's range is exact, its
  // bearing only to a beam width): along a wall to the foot of the
  // perpendicular, round a wall's end to the end. It moves to the same
  // boundary (within follow_jump_m) or to something nearer than the
  // following distance (a wall ahead, an inner corner); farther things, the
  // room's wall beyond a trap's arm, do not take over.
  const double held_m =
      has_point_ ? (point_odom_ - pose.position()).norm() : std::numeric_limits<double>::infinity();
  double best_m = held_m;
  Vec2 best = point_odom_;
  for (const ZoneReport& z : perception.zones)
  {
    if (!std::isfinite(z.range_m) || z.decision == ZoneClass::FREE || z.decision == ZoneClass::HUMAN) continue;
    const Vec2 p = pose.toParent(z.range_m * bearingUnit(z.bearing_rad));
    const bool continues = !has_point_ || (p - point_odom_).norm() <= params_.follow_jump_m ||
                           z.range_m < robot_radius_m_ + params_.follow_clearance_m;
    if (continues && z.range_m < best_m)
    {
      best_m = z.range_m;
      best = p;
    }
  }
  if (best_m < held_m)
  {
    point_odom_ = best;
    has_point_ = true;
  }
}

Vec2 BoundaryFollower::velocity(const Pose2& pose, const Perception& perception, int side, const Vec2& fallback_local)
{
  track(pose, perception);
  Vec2 toward = fallback_local;
  double radial = 0.0;
  if (has_point_)
  {
    toward = pose.toLocal(point_odom_);
    const double clearance_m = toward.norm() - robot_radius_m_;
    const double c = params_.follow_clearance_m;
    radial = std::min(std::max((clearance_m - c) / c, -1.0), 1.0);
  }
  if (!(toward.norm() > 0.0)) toward = Vec2::UnitX();
  toward.normalize();
  return params_.escape_speed_m_s * (perpendicular(toward, side) + radial * toward).normalized();
}

}  // namespace hfr::control
