#include "human_friendly_robot/sim/scenario.h"

#include "human_friendly_robot/config/yaml_reader.h"

#include <cctype>
#include <cmath>
#include <sstream>

namespace hfr::sim {

namespace {

using config::ReadErrors;
using config::YamlReader;

std::string fmt(double v)
{
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string index(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }

const char* typeName(ObstacleType t)
{
  switch (t)
  {
    case ObstacleType::BOX: return "box";
    case ObstacleType::CIRCLE: return "circle";
    case ObstacleType::SEGMENT: return "segment";
  }
  return "?";
}

/// Surface distance from a point to an obstacle [m] (negative inside a box or circle).
double obstacleDistance(const ObstacleSpec& o, const Vec2& p)
{
  switch (o.type)
  {
    case ObstacleType::BOX: return signedDistance(p, o.box);
    case ObstacleType::CIRCLE: return signedDistance(p, o.circle);
    case ObstacleType::SEGMENT: return signedDistance(p, o.segment);
  }
  return NO_HIT;
}

bool finitePoint(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void prefixed(const std::string& prefix, const std::vector<std::string>& items, std::vector<std::string>& out)
{
  for (const auto& i : items) out.push_back(prefix + i);
}

// Strict [x, y] reading for list-of-points keys, which YamlReader has no getter
// for; messages follow YamlReader's wording.
bool readPoint(const YAML::Node& n, Vec2& out, std::string& why)
{
  if (!n.IsSequence() || n.size() != 2)
  {
    why = "expected a list of 2 numbers";
    return false;
  }
  double v[2];
  for (size_t i = 0; i < 2; ++i)
  {
    const std::string s = n[i].IsScalar() ? n[i].Scalar() : "";
    try
    {
      size_t used = 0;
      v[i] = std::stod(s, &used);
      if (used != s.size() || !std::isfinite(v[i])) throw std::invalid_argument(s);
    }
    catch (const std::exception&)
    {
      why = "element " + std::to_string(i) + ": expected a finite number";
      return false;
    }
  }
  out = Vec2(v[0], v[1]);
  return true;
}

void readWaypoints(const YAML::Node& n, const std::string& path, ReadErrors& errors, std::vector<Vec2>& out)
{
  if (!n.IsSequence())
  {
    errors.add(path, "expected a list of [x, y] points");
    return;
  }
  for (size_t i = 0; i < n.size(); ++i)
  {
    Vec2 p;
    std::string why;
    if (readPoint(n[i], p, why))
      out.push_back(p);
    else
      errors.add(index(path, i), why);
  }
}

template <class T>
void getOptional(YamlReader& r, const std::string& key, std::optional<T>& out)
{
  const bool present = r.has(key);
  T v{};
  r.get(key, v);
  if (present) out = v;
}

void readObstacle(YamlReader& o, Scenario& s)
{
  std::string type;
  o.require("type", type);
  ObstacleSpec spec;
  if (type == "box")
  {
    spec.type = ObstacleType::BOX;
    o.require("center", spec.box.center_m);
    o.require("size", spec.box.size_m);
    o.get("yaw", spec.box.yaw_rad);
  }
  else if (type == "circle")
  {
    spec.type = ObstacleType::CIRCLE;
    o.require("center", spec.circle.center_m);
    o.require("radius", spec.circle.radius_m);
  }
  else if (type == "segment")
  {
    spec.type = ObstacleType::SEGMENT;
    o.require("from", spec.segment.from_m);
    o.require("to", spec.segment.to_m);
  }
  else
  {
    if (!type.empty()) o.error("type", "unknown obstacle type '" + type + "', expected box, circle or segment");
    return;  // other keys cannot be judged without a type
  }
  o.finish();
  s.obstacles.push_back(spec);
}

void readHumans(const YAML::Node& root, YamlReader& top, ReadErrors& errors, Scenario& s)
{
  top.list("humans");  // marks the key, reports a non-list
  const YAML::Node list = root["humans"];
  if (!list || !list.IsSequence()) return;
  for (size_t i = 0; i < list.size(); ++i)
  {
    const std::string path = index("humans", i);
    const YAML::Node h = list[i];
    if (!h.IsMap())
    {
      errors.add(path, "expected a mapping");
      continue;
    }
    // waypoints is a list of points: read it here, the rest through YamlReader.
    YAML::Node rest = YAML::Clone(h);
    HumanSpec spec;
    if (h["waypoints"])
    {
      readWaypoints(h["waypoints"], path + ".waypoints", errors, spec.waypoints_m);
      rest.remove("waypoints");
    }
    YamlReader r(rest, path, errors);
    r.require("start", spec.start_m);
    r.get("radius", spec.radius_m);
    r.get("speed", spec.speed_m_s);
    r.get("loop", spec.loop);
    r.get("pause_s", spec.pause_s);
    r.get("reactive", spec.reactive);
    r.finish();
    s.humans.push_back(spec);
  }
}

void readSensors(YamlReader& top, Scenario& s)
{
  YamlReader sensors = top.child("sensors");
  YamlReader so = sensors.child("sonar");
  so.get("rays_per_beam", s.sonar.rays_per_beam);
  so.get("noise_sigma_m", s.sonar.noise_sigma_m);
  so.get("dropout_probability", s.sonar.dropout_probability);
  std::string status;
  so.get("dropout_status", status);
  if (status == "no_echo")
    s.sonar.dropout_status = SonarStatus::NO_ECHO;
  else if (status == "fault")
    s.sonar.dropout_status = SonarStatus::FAULT;
  else if (!status.empty())
    so.error("dropout_status", "must be no_echo or fault, got '" + status + "'");
  so.get("specular_miss", s.sonar.specular_miss);
  so.get("specular_max_incidence_rad", s.sonar.specular_max_incidence_rad);
  so.get("period_s", s.sonar.period_s);
  so.finish();

  YamlReader p = sensors.child("pir");
  p.get("detection_probability", s.pir.detection_probability);
  p.get("motion_threshold_m_s", s.pir.motion_threshold_m_s);
  p.get("relative_motion", s.pir.relative_motion);
  p.get("heat_trigger_probability", s.pir.heat_trigger_probability);
  p.get("spurious_probability", s.pir.spurious_probability);
  p.get("hold_s", s.pir.hold_s);
  p.get("line_of_sight", s.pir.line_of_sight);
  p.get("warmup_s", s.pir.warmup_s);
  p.finish();

  YamlReader en = sensors.child("encoders");
  en.get("noise_ticks", s.encoders.noise_ticks);
  en.get("wheel_slip_sigma", s.encoders.wheel_slip_sigma);
  en.get("speed_noise_rad_s", s.encoders.speed_noise_rad_s);
  en.finish();
  sensors.finish();

  YamlReader d = top.child("driver");
  d.get("lag_time_constant_s", s.driver.lag_time_constant_s);
  d.get("default_timeout_ms", s.driver.default_timeout_ms);
  d.finish();
}

}  // namespace

std::vector<std::string> Scenario::validate(double robot_radius_m) const
{
  std::vector<std::string> e;
  auto need = [&e](bool ok, const std::string& what) {
    if (!ok) e.push_back(what);
  };
  bool name_ok = !name.empty();
  for (char c : name) name_ok = name_ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  need(name_ok, "name: must be a non-empty id of letters, digits, '_' and '-'");
  need(std::isfinite(duration_s) && duration_s > 0.0 && duration_s <= 86400.0, "duration_s: must be in (0, 86400] s");
  need(seed >= 0, "seed: must be >= 0");
  const double w = world_size_m.x(), h = world_size_m.y();
  const bool world_ok = std::isfinite(w) && std::isfinite(h) && w > 0.0 && h > 0.0 && w <= 1000.0 && h <= 1000.0;
  need(world_ok, "world.size: both sides must be in (0, 1000] m");
  if (!world_ok) return e;  // every other check is relative to the world
  auto inside = [w, h](const Vec2& p, double margin) {
    return finitePoint(p) && p.x() >= margin && p.y() >= margin && p.x() <= w - margin && p.y() <= h - margin;
  };

  for (size_t i = 0; i < obstacles.size(); ++i)
  {
    const ObstacleSpec& o = obstacles[i];
    const std::string k = index("obstacles", i);
    switch (o.type)
    {
      case ObstacleType::BOX:
        need(o.box.size_m.x() > 0.0 && o.box.size_m.y() > 0.0, k + ".size: both sides must be > 0 m");
        need(inside(o.box.center_m, 0.0), k + ".center: lies outside the world");
        need(std::isfinite(o.box.yaw_rad), k + ".yaw: must be finite");
        break;
      case ObstacleType::CIRCLE:
        need(std::isfinite(o.circle.radius_m) && o.circle.radius_m > 0.0, k + ".radius: must be > 0 m");
        need(inside(o.circle.center_m, 0.0), k + ".center: lies outside the world");
        break;
      case ObstacleType::SEGMENT:
        need(inside(o.segment.from_m, 0.0), k + ".from: lies outside the world");
        need(inside(o.segment.to_m, 0.0), k + ".to: lies outside the world");
        need((o.segment.to_m - o.segment.from_m).norm() > 1e-6, k + ".to: must differ from from");
        break;
    }
  }
  for (size_t i = 0; i < heat_sources.size(); ++i)
  {
    const std::string k = index("heat_sources", i);
    need(inside(heat_sources[i].center_m, 0.0), k + ".center: lies outside the world");
    need(std::isfinite(heat_sources[i].radius_m) && heat_sources[i].radius_m > 0.0 && heat_sources[i].radius_m <= 5.0,
         k + ".radius: must be in (0, 5] m");
  }

  // Returns "obstacles[j] (type)" of the first obstacle a disc overlaps, or "".
  auto overlapping = [this](const Vec2& c, double r) -> std::string {
    for (size_t j = 0; j < obstacles.size(); ++j)
      if (obstacleDistance(obstacles[j], c) < r)
        return index("obstacles", j) + " (" + typeName(obstacles[j].type) + ")";
    return "";
  };

  for (size_t i = 0; i < humans.size(); ++i)
  {
    const HumanSpec& hu = humans[i];
    const std::string k = index("humans", i);
    const bool radius_ok = std::isfinite(hu.radius_m) && hu.radius_m > 0.0 && hu.radius_m <= 1.0;
    need(radius_ok, k + ".radius: must be in (0, 1] m");
    need(std::isfinite(hu.speed_m_s) && hu.speed_m_s >= 0.0 && hu.speed_m_s <= 3.0,
         k + ".speed: must be in [0, 3] m/s");
    need(std::isfinite(hu.pause_s) && hu.pause_s >= 0.0, k + ".pause_s: must be >= 0 s");
    const double r = radius_ok ? hu.radius_m : 0.0;
    if (!inside(hu.start_m, r))
      e.push_back(k + ".start: the body must lie inside the world");
    else if (const std::string o = overlapping(hu.start_m, r); !o.empty())
      e.push_back(k + ".start: the body overlaps " + o);
    for (size_t j = 0; j < i; ++j)
      if ((humans[j].start_m - hu.start_m).norm() < humans[j].radius_m + r)
        e.push_back(k + ".start: the body overlaps " + index("humans", j));
    for (size_t j = 0; j < hu.waypoints_m.size(); ++j)
      need(inside(hu.waypoints_m[j], 0.0), k + ".waypoints" + "[" + std::to_string(j) + "]: lies outside the world");
  }

  const Vec2 rs = robot_start.position();
  need(std::isfinite(robot_start.yaw_rad), "robot.start: yaw must be finite");
  if (!inside(rs, robot_radius_m))
    e.push_back("robot.start: the robot body (radius " + fmt(robot_radius_m) + " m) must lie inside the world");
  else
  {
    if (const std::string o = overlapping(rs, robot_radius_m); !o.empty())
      e.push_back("robot.start: the robot body (radius " + fmt(robot_radius_m) + " m) overlaps " + o);
    for (size_t i = 0; i < humans.size(); ++i)
      if ((humans[i].start_m - rs).norm() < humans[i].radius_m + robot_radius_m)
        e.push_back("robot.start: the robot body (radius " + fmt(robot_radius_m) + " m) overlaps " +
                    index("humans", i));
  }

  if (!inside(goal_m, 0.0))
    e.push_back("goal: lies outside the world");
  else
    for (size_t j = 0; j < obstacles.size(); ++j)
      if (obstacles[j].type != ObstacleType::SEGMENT && obstacleDistance(obstacles[j], goal_m) <= 0.0)
        e.push_back("goal: lies inside " + index("obstacles", j) + " (" + typeName(obstacles[j].type) + ")");
  need(std::isfinite(goal_tolerance_m) && goal_tolerance_m > 0.0, "goal_tolerance_m: must be > 0 m");

  const ExpectSpec& x = expect;
  if (x.max_time_s)
  {
    need(std::isfinite(*x.max_time_s) && *x.max_time_s > 0.0, "expect.max_time_s: must be > 0 s");
    need(*x.max_time_s <= duration_s, "expect.max_time_s: must not exceed duration_s (" + fmt(duration_s) + " s)");
  }
  need(!x.human_contacts || *x.human_contacts >= 0, "expect.human_contacts: must be >= 0");
  need(!x.max_obstacle_contacts || *x.max_obstacle_contacts >= 0, "expect.max_obstacle_contacts: must be >= 0");
  need(!x.min_human_clearance_m || *x.min_human_clearance_m >= 0.0, "expect.min_human_clearance_m: must be >= 0 m");
  need(!x.min_obstacle_clearance_m || *x.min_obstacle_clearance_m >= 0.0,
       "expect.min_obstacle_clearance_m: must be >= 0 m");
  need(!x.max_time_near_human_s || *x.max_time_near_human_s >= 0.0, "expect.max_time_near_human_s: must be >= 0 s");
  need(!x.max_stall_s || *x.max_stall_s >= 0.0, "expect.max_stall_s: must be >= 0 s");
  need(!x.max_fault_stop_s || *x.max_fault_stop_s >= 0.0, "expect.max_fault_stop_s: must be >= 0 s");
  need(!x.max_fault_stop_s || !faults.empty(), "expect.max_fault_stop_s: needs a faults list");
  for (size_t i = 0; i < faults.size(); ++i)
  {
    const std::string k = "faults[" + std::to_string(i) + "]";
    need(faults[i].from_s >= 0.0 && faults[i].from_s < duration_s, k + ".from_s: must be in [0, duration_s)");
    need(faults[i].to_s > faults[i].from_s, k + ".to_s: must be > from_s");
  }

  prefixed("sensors.sonar.", sonar.validate(), e);
  prefixed("sensors.pir.", pir.validate(), e);
  prefixed("sensors.encoders.", encoders.validate(), e);
  prefixed("driver.", driver.validate(), e);
  return e;
}

Scenario parseScenario(const YAML::Node& root, const std::string& source, double robot_radius_m)
{
  ReadErrors errors{source, {}};
  Scenario s;
  s.source = source;
  if (!root.IsMap())
  {
    errors.add("", "expected a mapping of scenario keys");
    throw config::ConfigError(errors.items);
  }
  YamlReader top(root, "", errors);
  top.require("name", s.name);
  top.get("description", s.description);
  top.require("duration_s", s.duration_s);
  top.get("seed", s.seed);
  YamlReader world = top.child("world", true);
  world.require("size", s.world_size_m);
  world.finish();
  for (YamlReader& o : top.list("obstacles")) readObstacle(o, s);
  for (YamlReader& hs : top.list("heat_sources"))
  {
    HeatSourceSpec spec;
    hs.require("center", spec.center_m);
    hs.get("radius", spec.radius_m);
    hs.finish();
    s.heat_sources.push_back(spec);
  }
  readHumans(root, top, errors, s);
  YamlReader robot = top.child("robot", true);
  std::array<double, 3> start{0.0, 0.0, 0.0};
  robot.require("start", start);
  s.robot_start = Pose2{start[0], start[1], start[2]};
  robot.finish();
  top.require("goal", s.goal_m);
  top.get("goal_tolerance_m", s.goal_tolerance_m);
  YamlReader x = top.child("expect");
  x.get("reach_goal", s.expect.reach_goal);
  getOptional(x, "max_time_s", s.expect.max_time_s);
  getOptional(x, "human_contacts", s.expect.human_contacts);
  getOptional(x, "min_human_clearance_m", s.expect.min_human_clearance_m);
  getOptional(x, "max_obstacle_contacts", s.expect.max_obstacle_contacts);
  getOptional(x, "min_obstacle_clearance_m", s.expect.min_obstacle_clearance_m);
  getOptional(x, "max_time_near_human_s", s.expect.max_time_near_human_s);
  getOptional(x, "max_stall_s", s.expect.max_stall_s);
  getOptional(x, "max_fault_stop_s", s.expect.max_fault_stop_s);
  x.finish();
  for (YamlReader& fr : top.list("faults"))
  {
    FaultSpec f;
    std::string type;
    fr.require("type", type);
    if (type == "sensor_dropout")
      f.kind = FaultSpec::Kind::SENSOR_DROPOUT;
    else if (type == "command_loss")
      f.kind = FaultSpec::Kind::COMMAND_LOSS;
    else if (!type.empty())
      fr.error("type", "must be sensor_dropout or command_loss, got '" + type + "'");
    fr.require("from_s", f.from_s);
    fr.require("to_s", f.to_s);
    fr.finish();
    s.faults.push_back(f);
  }
  readSensors(top, s);
  top.finish();

  // Range and overlap checks only make sense on values that were read.
  if (errors.empty())
    for (const std::string& problem : s.validate(robot_radius_m)) errors.items.push_back(source + ": " + problem);
  if (!errors.empty()) throw config::ConfigError(errors.items);
  return s;
}

Scenario loadScenario(const std::string& file, double robot_radius_m)
{
  return parseScenario(config::loadFileOrThrow(file), file, robot_radius_m);
}

}  // namespace hfr::sim
