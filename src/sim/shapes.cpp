#include "human_friendly_robot/sim/shapes.h"

#include <algorithm>
#include <cmath>

namespace hfr::sim {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Rotation of a vector by +yaw (box frame -> world) and -yaw (world -> box frame).
Vec2 rotate(const Vec2& v, double c, double s) { return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y()); }

}  // namespace

std::array<Vec2, 4> Box::corners() const
{
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const Vec2 h = 0.5 * size_m;
  return {center_m + rotate(Vec2(-h.x(), -h.y()), c, s), center_m + rotate(Vec2(h.x(), -h.y()), c, s),
          center_m + rotate(Vec2(h.x(), h.y()), c, s), center_m + rotate(Vec2(-h.x(), h.y()), c, s)};
}

double rayCircle(const Vec2& origin_m, const Vec2& dir, const Circle& circle, Vec2* normal)
{
  const Vec2 m = origin_m - circle.center_m;
  const double b = m.dot(dir);
  const double c = m.squaredNorm() - circle.radius_m * circle.radius_m;
  if (c <= 0.0)
  {
    if (normal) *normal = -dir;
    return 0.0;
  }
  if (b > 0.0) return NO_HIT;  // outside and pointing away
  const double disc = b * b - c;
  if (disc < 0.0) return NO_HIT;
  const double t = -b - std::sqrt(disc);
  if (t < 0.0) return NO_HIT;
  if (normal) *normal = (origin_m + t * dir - circle.center_m) / circle.radius_m;
  return t;
}

double raySegment(const Vec2& origin_m, const Vec2& dir, const Vec2& a_m, const Vec2& b_m, Vec2* normal)
{
  const Vec2 e = b_m - a_m;
  const double denom = cross(dir, e);
  if (std::abs(denom) < 1e-12 * std::max(1.0, e.norm())) return NO_HIT;  // parallel or degenerate
  const Vec2 ao = a_m - origin_m;
  const double t = cross(ao, e) / denom;
  const double s = cross(ao, dir) / denom;
  if (t < 0.0 || s < 0.0 || s > 1.0) return NO_HIT;
  if (normal)
  {
    Vec2 n(-e.y(), e.x());
    n.normalize();
    if (n.dot(dir) > 0.0) n = -n;
    *normal = n;
  }
  return t;
}

double rayBox(const Vec2& origin_m, const Vec2& dir, const Box& box, Vec2* normal)
{
  if (contains(box, origin_m))
  {
    if (normal) *normal = -dir;
    return 0.0;
  }
  const std::array<Vec2, 4> k = box.corners();
  double best = NO_HIT;
  Vec2 n;
  for (int i = 0; i < 4; ++i)
  {
    const double t = raySegment(origin_m, dir, k[i], k[(i + 1) % 4], &n);
    if (t < best)
    {
      best = t;
      if (normal) *normal = n;
    }
  }
  return best;
}

Vec2 closestPointOnSegment(const Vec2& p_m, const Vec2& a_m, const Vec2& b_m)
{
  const Vec2 e = b_m - a_m;
  const double len2 = e.squaredNorm();
  if (len2 <= 0.0) return a_m;
  const double s = std::clamp((p_m - a_m).dot(e) / len2, 0.0, 1.0);
  return a_m + s * e;
}

double signedDistance(const Vec2& p_m, const Circle& circle, Vec2* away)
{
  const Vec2 d = p_m - circle.center_m;
  const double n = d.norm();
  if (away) *away = n > 0.0 ? Vec2(d / n) : Vec2(1.0, 0.0);
  return n - circle.radius_m;
}

double signedDistance(const Vec2& p_m, const Segment& segment, Vec2* away)
{
  const Vec2 cp = closestPointOnSegment(p_m, segment.from_m, segment.to_m);
  const Vec2 d = p_m - cp;
  const double n = d.norm();
  if (away)
  {
    if (n > 0.0)
      *away = d / n;
    else
    {
      const Vec2 e = segment.to_m - segment.from_m;
      *away = e.squaredNorm() > 0.0 ? Vec2(Vec2(-e.y(), e.x()).normalized()) : Vec2(1.0, 0.0);
    }
  }
  return n;
}

double signedDistance(const Vec2& p_m, const Box& box, Vec2* away)
{
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Vec2 q = rotate(p_m - box.center_m, c, -s);  // p in the box frame
  const Vec2 h = 0.5 * box.size_m;
  const Vec2 clamped(std::clamp(q.x(), -h.x(), h.x()), std::clamp(q.y(), -h.y(), h.y()));
  const Vec2 d = q - clamped;
  const double n = d.norm();
  if (n > 0.0)
  {
    if (away) *away = rotate(d / n, c, s);
    return n;
  }
  // Inside: the nearest face decides the way out.
  const double fx = h.x() - std::abs(q.x()), fy = h.y() - std::abs(q.y());
  Vec2 out_local = fx <= fy ? Vec2(q.x() >= 0.0 ? 1.0 : -1.0, 0.0) : Vec2(0.0, q.y() >= 0.0 ? 1.0 : -1.0);
  if (away) *away = rotate(out_local, c, s);
  return -std::min(fx, fy);
}

bool contains(const Box& box, const Vec2& p_m)
{
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const Vec2 q = rotate(p_m - box.center_m, c, -s);
  return std::abs(q.x()) <= 0.5 * box.size_m.x() && std::abs(q.y()) <= 0.5 * box.size_m.y();
}

double incidenceRad(const Vec2& dir, const Vec2& normal)
{
  return std::acos(std::clamp(std::abs(dir.dot(normal)), 0.0, 1.0));
}

}  // namespace hfr::sim
