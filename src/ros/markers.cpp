#include "human_friendly_robot/ros/markers.h"

#include "human_friendly_robot/common/geometry.h"

#include <cmath>

namespace hfr {

namespace {

std_msgs::ColorRGBA color(ZoneClass c, double p_human)
{
  std_msgs::ColorRGBA rgba;
  rgba.a = static_cast<float>(0.25 + 0.5 * std::min(1.0, std::max(0.0, p_human)));
  switch (c)
  {
    case ZoneClass::HUMAN: rgba.r = 0.9f; rgba.g = 0.1f; rgba.b = 0.1f; break;
    case ZoneClass::OBJECT: rgba.r = rgba.g = rgba.b = 0.4f; break;
    case ZoneClass::FREE: rgba.r = 0.1f; rgba.g = 0.8f; rgba.b = 0.2f; break;
    case ZoneClass::UNKNOWN: rgba.r = 0.95f; rgba.g = 0.8f; rgba.b = 0.1f; break;
  }
  return rgba;
}

geometry_msgs::Point point(double r, double a)
{
  geometry_msgs::Point p;
  p.x = r * std::cos(a);
  p.y = r * std::sin(a);
  return p;
}

}  // namespace

void zoneMarkers(const Perception& perception, const std_msgs::Header& header,
                 visualization_msgs::MarkerArray& markers)
{
  constexpr int SEGMENTS = 8;  // per zone arc
  markers.markers.clear();
  for (size_t i = 0; i < perception.zones.size(); ++i)
  {
    const ZoneReport& z = perception.zones[i];
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = "zones";
    m.id = static_cast<int>(i);
    m.type = visualization_msgs::Marker::TRIANGLE_LIST;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = 1.0;
    m.color = color(perception.trusted ? z.decision : ZoneClass::UNKNOWN, z.p_human);
    double width = wrapAngle(z.bearing_max_rad - z.bearing_min_rad);
    if (width <= 0.0) width += 2.0 * PI;
    for (int s = 0; s < SEGMENTS; ++s)
    {
      const double a0 = z.bearing_min_rad + width * s / SEGMENTS;
      const double a1 = z.bearing_min_rad + width * (s + 1) / SEGMENTS;
      const geometry_msgs::Point in0 = point(z.range_min_m, a0), in1 = point(z.range_min_m, a1);
      const geometry_msgs::Point out0 = point(z.range_max_m, a0), out1 = point(z.range_max_m, a1);
      m.points.insert(m.points.end(), {in0, out0, out1, in0, out1, in1});
    }
    markers.markers.push_back(m);

    visualization_msgs::Marker e;
    e.header = header;
    e.ns = "echoes";
    e.id = static_cast<int>(i);
    e.type = visualization_msgs::Marker::SPHERE;
    e.pose.orientation.w = 1.0;
    e.scale.x = e.scale.y = e.scale.z = 0.08;
    e.color = color(z.decision, 1.0);
    if (std::isfinite(z.range_m))
    {
      e.action = visualization_msgs::Marker::ADD;
      e.pose.position = point(z.range_m, z.bearing_rad);
    }
    else
    {
      e.action = visualization_msgs::Marker::DELETE;
    }
    markers.markers.push_back(e);
  }
}

void vpfMarkers(const control::VpfTerms& terms, const std_msgs::Header& header,
                visualization_msgs::MarkerArray& markers)
{
  struct Term
  {
    const Vec2* v;
    float r, g, b;
  };
  const Term list[] = {{&terms.v_a, 0.1f, 0.3f, 0.9f},         {&terms.v_rep, 0.5f, 0.5f, 0.5f},
                       {&terms.v_rep_human, 0.9f, 0.1f, 0.1f}, {&terms.v_rot, 1.0f, 0.6f, 0.0f},
                       {&terms.v_rot_human, 1.0f, 0.4f, 0.0f}, {&terms.v_escape, 0.6f, 0.2f, 0.8f},
                       {&terms.v_sum, 0.0f, 0.0f, 0.0f}};
  markers.markers.clear();
  int id = 0;
  for (const Term& t : list)
  {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = "vpf";
    m.id = id++;
    m.type = visualization_msgs::Marker::ARROW;
    m.pose.orientation.w = 1.0;
    m.scale.x = 0.03;  // shaft diameter
    m.scale.y = 0.06;  // head diameter
    m.color.r = t.r;
    m.color.g = t.g;
    m.color.b = t.b;
    m.color.a = 1.0f;
    if (t.v->norm() < 1e-6 || !t.v->allFinite())
    {
      m.action = visualization_msgs::Marker::DELETE;
    }
    else
    {
      m.action = visualization_msgs::Marker::ADD;
      geometry_msgs::Point from, to;
      to.x = t.v->x();
      to.y = t.v->y();
      m.points = {from, to};
    }
    markers.markers.push_back(m);
  }
}

void walkerMarkers(const control::WalkerTracker& tracker, double body_radius_m, const std_msgs::Header& header,
                   visualization_msgs::MarkerArray& markers)
{
  const std::vector<control::WalkerTrack>& tracks = tracker.tracks();
  for (int k = 0; k < MAX_WALKER_MARKERS; ++k)
  {
    visualization_msgs::Marker body, velocity;
    body.header = velocity.header = header;
    body.ns = velocity.ns = "walkers";
    body.id = 2 * k;
    velocity.id = 2 * k + 1;
    body.action = velocity.action = visualization_msgs::Marker::DELETE;
    if (k < static_cast<int>(tracks.size()))
    {
      const control::WalkerTrack& t = tracks[static_cast<size_t>(k)];
      const bool believed = tracker.confident(t);
      body.action = visualization_msgs::Marker::ADD;
      body.type = visualization_msgs::Marker::CYLINDER;
      body.pose.position.x = t.position_m.x();
      body.pose.position.y = t.position_m.y();
      body.pose.position.z = 0.05;
      body.pose.orientation.w = 1.0;
      body.scale.x = body.scale.y = 2.0 * body_radius_m;
      body.scale.z = 0.1;
      body.color.r = believed ? 0.9f : 0.5f;
      body.color.g = believed ? 0.1f : 0.5f;
      body.color.b = believed ? 0.8f : 0.5f;
      body.color.a = believed ? 0.8f : 0.3f;
      if (believed && t.velocity_m_s.allFinite())
      {
        velocity.action = visualization_msgs::Marker::ADD;
        velocity.type = visualization_msgs::Marker::ARROW;
        velocity.pose.orientation.w = 1.0;
        velocity.scale.x = 0.03;  // shaft diameter
        velocity.scale.y = 0.06;  // head diameter
        velocity.color = body.color;
        velocity.color.a = 1.0f;
        geometry_msgs::Point from, to;
        from.x = t.position_m.x();
        from.y = t.position_m.y();
        to.x = from.x + t.velocity_m_s.x();
        to.y = from.y + t.velocity_m_s.y();
        from.z = to.z = 0.1;
        velocity.points = {from, to};
      }
    }
    markers.markers.push_back(body);
    markers.markers.push_back(velocity);
  }
}

}  // namespace hfr
