#include "human_friendly_robot/sim/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hfr::sim {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

World::World(const Scenario& scenario, const HumanModelParams& human_model)
  : size_m_(scenario.world_size_m),
    obstacles_(scenario.obstacles),
    heat_sources_(scenario.heat_sources),
    human_model_(human_model)
{
  if (!(size_m_.x() > 0.0 && size_m_.y() > 0.0)) throw std::invalid_argument("World: world size must be > 0");
  const double w = size_m_.x(), h = size_m_.y();
  const Vec2 corner[4] = {Vec2(0, 0), Vec2(w, 0), Vec2(w, h), Vec2(0, h)};
  auto addEdge = [this](const Vec2& a, const Vec2& b, HitKind kind, int index) {
    const Vec2 e = b - a;
    edges_.push_back(Edge{a, e, Vec2(-e.y(), e.x()).normalized(), kind, index});
  };
  for (int k = 0; k < 4; ++k) addEdge(corner[k], corner[(k + 1) % 4], HitKind::WALL, k);
  for (size_t i = 0; i < obstacles_.size(); ++i)
  {
    const ObstacleSpec& o = obstacles_[i];
    const int id = static_cast<int>(i);
    if (o.type == ObstacleType::BOX)
    {
      const auto k = o.box.corners();
      for (int j = 0; j < 4; ++j) addEdge(k[j], k[(j + 1) % 4], HitKind::OBSTACLE, id);
      box_ids_.push_back(id);
    }
    else if (o.type == ObstacleType::SEGMENT)
      addEdge(o.segment.from_m, o.segment.to_m, HitKind::OBSTACLE, id);
    else
      circle_ids_.push_back(id);
  }
  for (const HumanSpec& spec : scenario.humans)
  {
    Walker wk;
    wk.spec = spec;
    wk.path.push_back(spec.start_m);
    wk.path.insert(wk.path.end(), spec.waypoints_m.begin(), spec.waypoints_m.end());
    walkers_.push_back(wk);
    HumanState s;
    s.position_m = spec.start_m;
    s.radius_m = spec.radius_m;
    if (wk.path.size() > 1)
    {
      const Vec2 d = wk.path[1] - spec.start_m;
      if (d.norm() > 0.0) s.heading_rad = std::atan2(d.y(), d.x());
    }
    s.standing = wk.path.size() < 2 || spec.speed_m_s <= 0.0;
    humans_.push_back(s);
  }
}

void World::arrive(Walker& w)
{
  w.pause_left_s = w.spec.pause_s;
  ++w.target;
  if (w.target >= w.path.size() && w.spec.loop) w.target = 0;
}

void World::stepScripted(Walker& w, HumanState& h, double dt_s)
{
  const Vec2 before = h.position_m;
  if (w.pause_left_s > 0.0)
    w.pause_left_s -= dt_s;
  else if (w.target < w.path.size() && w.spec.speed_m_s > 0.0)
  {
    const Vec2 to = w.path[w.target] - h.position_m;
    const double d = to.norm();
    const double step = w.spec.speed_m_s * dt_s;
    if (step >= d)
    {
      h.position_m = w.path[w.target];
      arrive(w);
    }
    else
      h.position_m += to * (step / d);
  }
  h.velocity_m_s = (h.position_m - before) / dt_s;
  h.standing = h.velocity_m_s.squaredNorm() < 1e-12;
  if (!h.standing) h.heading_rad = std::atan2(h.velocity_m_s.y(), h.velocity_m_s.x());
}

void World::stepReactive(size_t i, double dt_s, const Vec2& robot_m, double robot_radius_m)
{
  Walker& w = walkers_[i];
  HumanState& h = humans_[i];
  const HumanModelParams& p = human_model_;
  if (w.target < w.path.size() && (w.path[w.target] - h.position_m).norm() < p.waypoint_tolerance_m)
    arrive(w);
  Vec2 desired = Vec2::Zero();
  if (w.pause_left_s > 0.0)
    w.pause_left_s -= dt_s;
  else if (w.target < w.path.size() && w.spec.speed_m_s > 0.0)
  {
    const Vec2 to = w.path[w.target] - h.position_m;
    if (to.norm() > 0.0) desired = to.normalized() * w.spec.speed_m_s;
  }
  // Driving term towards the desired velocity, then exponential repulsions
  // weighted by where the thing is relative to the walking direction.
  Vec2 f = (desired - h.velocity_m_s) / p.relaxation_time_s;
  const Vec2 heading(std::cos(h.heading_rad), std::sin(h.heading_rad));
  auto push = [&](const Vec2& other, double gap_m, double strength) {
    Vec2 n = h.position_m - other;
    const double len = n.norm();
    n = len > 0.0 ? Vec2(n / len) : Vec2(-heading.y(), heading.x());
    const double cos_phi = -n.dot(heading);  // 1: the thing is straight ahead
    const double weight = p.anisotropy + (1.0 - p.anisotropy) * 0.5 * (1.0 + cos_phi);
    const double magnitude = strength * std::exp(-gap_m / p.range_m);
    f += magnitude * weight * n;
    // Giving way: something ahead also pushes sideways, away from the side it
    // is on, so that a head-on encounter resolves instead of stalling.
    if (cos_phi > 0.0)
    {
      const Vec2 right(heading.y(), -heading.x());
      const double side = cross(heading, other - h.position_m) >= 0.0 ? 1.0 : -1.0;
      f += magnitude * cos_phi * side * right;
    }
  };
  push(robot_m, (h.position_m - robot_m).norm() - h.radius_m - robot_radius_m, p.robot_strength_m_s2);
  for (size_t j = 0; j < humans_.size(); ++j)
    if (j != i)
      push(humans_[j].position_m, (h.position_m - humans_[j].position_m).norm() - h.radius_m - humans_[j].radius_m,
           p.human_strength_m_s2);
  for (int k = 0; k < staticCount(); ++k)
  {
    Vec2 away;
    const double gap = staticDistance(k, h.position_m, &away) - h.radius_m;
    if (gap < 5.0 * p.range_m) f += p.obstacle_strength_m_s2 * std::exp(-gap / p.range_m) * away;
  }
  Vec2 v = h.velocity_m_s + f * dt_s;
  const double cap = p.max_speed_factor * std::max(w.spec.speed_m_s, 0.3);
  if (v.norm() > cap) v *= cap / v.norm();
  const Vec2 before = h.position_m;
  h.position_m += v * dt_s;
  resolveStatic(h.position_m, h.radius_m);
  h.velocity_m_s = (h.position_m - before) / dt_s;
  h.standing = h.velocity_m_s.norm() < 1e-3;
  if (!h.standing) h.heading_rad = std::atan2(h.velocity_m_s.y(), h.velocity_m_s.x());
}

void World::stepHumans(double dt_s, const Vec2& robot_m, double robot_radius_m)
{
  if (dt_s <= 0.0) return;
  for (size_t i = 0; i < humans_.size(); ++i)
  {
    if (walkers_[i].spec.reactive)
      stepReactive(i, dt_s, robot_m, robot_radius_m);
    else
      stepScripted(walkers_[i], humans_[i], dt_s);
  }
}

RayHit World::castRay(const Vec2& origin_m, const Vec2& dir, double max_range_m, bool include_humans) const
{
  RayHit best;
  best.distance_m = max_range_m;
  bool hit = false;
  for (const Edge& ed : edges_)
  {
    const double denom = cross(dir, ed.e);
    if (std::abs(denom) < 1e-12) continue;
    const Vec2 ao = ed.a - origin_m;
    const double t = cross(ao, ed.e) / denom;
    if (t < 0.0 || t >= best.distance_m) continue;
    const double s = cross(ao, dir) / denom;
    if (s < 0.0 || s > 1.0) continue;
    best.distance_m = t;
    best.normal = ed.n.dot(dir) > 0.0 ? Vec2(-ed.n) : ed.n;
    best.kind = ed.kind;
    best.index = ed.index;
    hit = true;
  }
  auto tryCircle = [&](const Circle& c, HitKind kind, int index) {
    Vec2 n;
    const double t = rayCircle(origin_m, dir, c, &n);
    if (t < best.distance_m)
    {
      best.distance_m = t;
      best.normal = n;
      best.kind = kind;
      best.index = index;
      hit = true;
    }
  };
  for (int id : circle_ids_) tryCircle(obstacles_[static_cast<size_t>(id)].circle, HitKind::OBSTACLE, id);
  for (int id : box_ids_)
  {
    const Box& b = obstacles_[static_cast<size_t>(id)].box;
    if ((origin_m - b.center_m).squaredNorm() <= 0.25 * b.size_m.squaredNorm() && contains(b, origin_m))
    {
      best.distance_m = 0.0;
      best.normal = -dir;
      best.kind = HitKind::OBSTACLE;
      best.index = id;
      return best;
    }
  }
  if (include_humans)
    for (size_t i = 0; i < humans_.size(); ++i) tryCircle(humanBody(i), HitKind::HUMAN, static_cast<int>(i));
  if (!hit) best = RayHit();
  return best;
}

bool World::lineOfSight(const Vec2& from_m, const Vec2& to_m, double stop_short_m) const
{
  const Vec2 d = to_m - from_m;
  const double len = d.norm();
  const double reach = len - stop_short_m;
  if (reach <= 0.0) return true;
  return castRay(from_m, d / len, reach, false).kind == HitKind::NONE;
}

double World::staticDistance(int i, const Vec2& p_m, Vec2* away) const
{
  const int n = static_cast<int>(obstacles_.size());
  if (i < n)
  {
    const ObstacleSpec& o = obstacles_[static_cast<size_t>(i)];
    switch (o.type)
    {
      case ObstacleType::BOX: return signedDistance(p_m, o.box, away);
      case ObstacleType::CIRCLE: return signedDistance(p_m, o.circle, away);
      case ObstacleType::SEGMENT: return signedDistance(p_m, o.segment, away);
    }
  }
  // Walls: bottom, right, top, left; the inside is the world rectangle.
  switch (i - n)
  {
    case 0: if (away) *away = Vec2(0, 1); return p_m.y();
    case 1: if (away) *away = Vec2(-1, 0); return size_m_.x() - p_m.x();
    case 2: if (away) *away = Vec2(0, -1); return size_m_.y() - p_m.y();
    default: if (away) *away = Vec2(1, 0); return p_m.x();
  }
}

bool World::resolveStatic(Vec2& center_m, double radius_m) const
{
  bool moved = false;
  for (int pass = 0; pass < 3; ++pass)
  {
    bool any = false;
    for (int i = 0; i < staticCount(); ++i)
    {
      Vec2 away;
      const double d = staticDistance(i, center_m, &away);
      if (d < radius_m)
      {
        center_m += (radius_m - d) * away;
        any = true;
      }
    }
    moved = moved || any;
    if (!any) break;
  }
  return moved;
}

}  // namespace hfr::sim
