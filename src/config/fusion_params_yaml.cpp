#include "human_friendly_robot/config/fusion_params_yaml.h"

namespace hfr::config {

namespace {

using evidence::FusionParams;

void readRule(YamlReader& r, evidence::CombinationRule& rule)
{
  if (!r.has("rule")) return;
  std::string text;
  r.get("rule", text);
  if (!evidence::parseCombinationRule(text, rule)) r.error("rule", "must be 'dempster' or 'yager', got '" + text + "'");
}

void readTemporal(YamlReader& t, evidence::TemporalParams& p)
{
  if (t.has("mode"))
  {
    std::string text;
    t.get("mode", text);
    if (!evidence::parseTemporalMode(text, p.mode))
      t.error("mode", "must be 'per_frame' or 'discounted_memory', got '" + text + "'");
  }
  t.get("memory_time_constant_s", p.memory_time_constant_s);
  t.get("stationary_hold_s", p.stationary_hold_s);
  t.get("hold_range_tolerance_m", p.hold_range_tolerance_m);
  t.get("track_still_people", p.track_still_people);
  t.get("echo_hold_s", p.echo_hold_s);
  t.get("still_person_radius_m", p.still_person_radius_m);
  t.get("still_person_release_range_m", p.still_person_release_range_m);
  t.get("still_person_release_frames", p.still_person_release_frames);
  t.get("still_person_seen_free_s", p.still_person_seen_free_s);
  t.finish();
}

}  // namespace

void read(YamlReader& r, FusionParams& p)
{
  readRule(r, p.rule);
  r.get("max_untrusted_zones", p.max_untrusted_zones);

  if (r.has("zones"))
  {
    p.zones.clear();
    for (YamlReader& z : r.list("zones"))
    {
      evidence::ZoneGeometry g;
      z.require("bearing_min_rad", g.bearing_min_rad);
      z.require("bearing_max_rad", g.bearing_max_rad);
      z.require("range_min_m", g.range_min_m);
      z.require("range_max_m", g.range_max_m);
      z.finish();
      p.zones.push_back(g);
    }
  }

  YamlReader s = r.child("sonar");
  s.get("occupied_mass", p.sonar.occupied_mass);
  s.get("free_mass", p.sonar.free_mass);
  s.get("reliability", p.sonar.reliability);
  s.get("range_tolerance_m", p.sonar.range_tolerance_m);
  s.finish();

  YamlReader q = r.child("pir");
  q.get("triggered_human_mass", p.pir.triggered_human_mass);
  q.get("silent_not_human_mass", p.pir.silent_not_human_mass);
  q.get("reliability", p.pir.reliability);
  q.get("attribute_to_echo_zones", p.pir.attribute_to_echo_zones);
  q.get("share_among_echo_zones", p.pir.share_among_echo_zones);
  q.get("planar_tolerance_m", p.pir.planar_tolerance_m);
  q.get("new_echo_margin_s", p.pir.new_echo_margin_s);
  q.get("explain_by_known_human", p.pir.explain_by_known_human);
  q.finish();

  YamlReader m = r.child("motion");
  m.get("enabled", p.motion.enabled);
  m.get("history_s", p.motion.history_s);
  m.get("max_history_frames", p.motion.max_history_frames);
  m.get("free_margin_m", p.motion.free_margin_m);
  m.get("arc_samples", p.motion.arc_samples);
  m.get("min_free_cones", p.motion.min_free_cones);
  m.get("hold_s", p.motion.hold_s);
  m.get("hold_range_tolerance_m", p.motion.hold_range_tolerance_m);
  m.get("approach", p.motion.approach);
  m.finish();

  YamlReader d = r.child("decision");
  d.get("human_threshold", p.decision.human_threshold);
  d.get("conflict_threshold", p.decision.conflict_threshold);
  d.get("occupied_threshold", p.decision.occupied_threshold);
  d.get("not_human_threshold", p.decision.not_human_threshold);
  d.get("free_threshold", p.decision.free_threshold);
  d.finish();

  YamlReader t = r.child("temporal");
  readTemporal(t, p.temporal);

  r.finish();
  for (const std::string& problem : p.validate()) r.errors().add(r.path(), problem);
}

FusionParams loadFusionParams(const YAML::Node& root, const std::string& source)
{
  ReadErrors errors{source, {}};
  FusionParams p;
  YamlReader top(root, "", errors);
  YamlReader r = top.child("fusion");
  read(r, p);
  if (!errors.empty()) throw ConfigError(errors.items);
  return p;
}

}  // namespace hfr::config
