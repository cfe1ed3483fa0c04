/// @file shapes.h
/// Planar primitives of the simulated world (boxes, circles, segments) with the
/// two queries the simulator needs: ray casting (sonars, PIR line of sight) and
/// signed distance (contacts, clearances, penetration resolution).
/// Everything is in the world frame [m] unless a function says otherwise.
#pragma once

#include "human_friendly_robot/common/geometry.h"

#include <array>
#include <limits>

namespace hfr::sim {

/// "No hit" / "unbounded" distance [m].
constexpr double NO_HIT = std::numeric_limits<double>::infinity();

/// A disc.
struct Circle
{
  Vec2 center_m = Vec2::Zero();  ///< [m]
  double radius_m = 0.0;         ///< [m], > 0
};

/// A line segment of zero thickness (a thin wall).
struct Segment
{
  Vec2 from_m = Vec2::Zero();  ///< [m]
  Vec2 to_m = Vec2::Zero();    ///< [m]
};

/// A solid rectangle, rotated by @c yaw_rad about its centre.
struct Box
{
  Vec2 center_m = Vec2::Zero();  ///< [m]
  Vec2 size_m = Vec2::Zero();    ///< full extents along the box's own x and y [m], > 0
  double yaw_rad = 0.0;          ///< rotation of the box's x axis from the world x axis [rad]

  /// The four corners counter-clockwise, starting at (-x, -y) of the box frame [m].
  std::array<Vec2, 4> corners() const;
};

/// Distance along a ray to a circle's boundary [m].
/// @param origin_m ray origin [m]
/// @param dir      unit direction
/// @param normal   if not null and hit: unit outward surface normal at the hit
/// @return t >= 0, or NO_HIT. An origin inside (or on) the circle returns 0
///         with normal = -dir (the sensor is covered).
double rayCircle(const Vec2& origin_m, const Vec2& dir, const Circle& circle, Vec2* normal = nullptr);

/// Distance along a ray to a segment [m]; a ray parallel to the segment misses.
/// @param normal if not null and hit: unit normal of the segment facing the origin
/// @return t >= 0, or NO_HIT. Degenerate (zero-length) segments never hit.
double raySegment(const Vec2& origin_m, const Vec2& dir, const Vec2& a_m, const Vec2& b_m, Vec2* normal = nullptr);

/// Distance along a ray to a box's boundary [m]; origin inside the box returns 0
/// with normal = -dir. @return t >= 0, or NO_HIT.
double rayBox(const Vec2& origin_m, const Vec2& dir, const Box& box, Vec2* normal = nullptr);

/// Closest point of segment [a, b] to @p p [m]. A zero-length segment gives a.
Vec2 closestPointOnSegment(const Vec2& p_m, const Vec2& a_m, const Vec2& b_m);

/// Signed distance from @p p to the circle's boundary [m]: negative inside.
/// @param away if not null: unit direction from the surface towards p (the way
///             out); at the exact centre (1, 0).
double signedDistance(const Vec2& p_m, const Circle& circle, Vec2* away = nullptr);

/// Distance from @p p to a segment [m] (never negative: a segment has no inside).
/// @param away if not null: unit direction from the closest point towards p; on
///             the segment itself, its left-hand normal.
double signedDistance(const Vec2& p_m, const Segment& segment, Vec2* away = nullptr);

/// Signed distance from @p p to the box's boundary [m]: negative inside.
/// @param away if not null: unit direction out of the box (inside: the nearest face's normal).
double signedDistance(const Vec2& p_m, const Box& box, Vec2* away = nullptr);

/// True when @p p lies inside the box or on its boundary.
bool contains(const Box& box, const Vec2& p_m);

/// Angle between a ray and a surface normal, in [0, pi/2] [rad]: 0 = head-on,
/// pi/2 = grazing. Inputs are unit vectors.
double incidenceRad(const Vec2& dir, const Vec2& normal);

}  // namespace hfr::sim
