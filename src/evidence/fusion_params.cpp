#include "human_friendly_robot/evidence/fusion_params.h"

#include <cmath>

namespace hfr::evidence {

namespace {

void checkUnit(double v, const std::string& name, std::vector<std::string>& e)
{
  if (!(std::isfinite(v) && v >= 0.0 && v <= 1.0)) e.push_back(name + " must be in [0, 1]");
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from)
{
  to.insert(to.end(), from.begin(), from.end());
}

// The Perception's zones feed fixed-size message arrays downstream; a
// generous bound still catches a runaway list in a config file.
constexpr std::size_t MAX_ZONES = 64;

}  // namespace

bool parseTemporalMode(const std::string& text, TemporalMode& mode)
{
  if (text == "per_frame") { mode = TemporalMode::PER_FRAME; return true; }
  if (text == "discounted_memory") { mode = TemporalMode::DISCOUNTED_MEMORY; return true; }
  return false;
}

const char* toString(TemporalMode mode)
{
  return mode == TemporalMode::PER_FRAME ? "per_frame" : "discounted_memory";
}

bool parseCombinationRule(const std::string& text, CombinationRule& rule)
{
  if (text == "dempster") { rule = CombinationRule::DEMPSTER; return true; }
  if (text == "yager") { rule = CombinationRule::YAGER; return true; }
  return false;
}

const char* toString(CombinationRule rule)
{
  return rule == CombinationRule::YAGER ? "yager" : "dempster";
}

std::vector<std::string> FusionParams::validate() const
{
  std::vector<std::string> e;
  if (zones.empty()) e.push_back("zones must not be empty");
  if (zones.size() > MAX_ZONES) e.push_back("zones: at most " + std::to_string(MAX_ZONES) + " zones are supported");
  for (std::size_t i = 0; i < zones.size(); ++i)
    append(e, zones[i].validate("zones[" + std::to_string(i) + "]."));
  if (rule != CombinationRule::DEMPSTER && rule != CombinationRule::YAGER) e.push_back("rule is not a known rule");

  append(e, sonar.validate("sonar."));
  append(e, pir.validate("pir."));
  append(e, motion.validate("motion."));

  checkUnit(decision.human_threshold, "decision.human_threshold", e);
  checkUnit(decision.conflict_threshold, "decision.conflict_threshold", e);
  checkUnit(decision.occupied_threshold, "decision.occupied_threshold", e);
  checkUnit(decision.not_human_threshold, "decision.not_human_threshold", e);
  checkUnit(decision.free_threshold, "decision.free_threshold", e);
  // Thresholds of 0 would decide on no evidence at all.
  if (decision.human_threshold <= 0.0) e.push_back("decision.human_threshold must be > 0");
  if (decision.occupied_threshold <= 0.0) e.push_back("decision.occupied_threshold must be > 0");
  if (decision.free_threshold <= 0.0) e.push_back("decision.free_threshold must be > 0");

  if (temporal.mode != TemporalMode::PER_FRAME && temporal.mode != TemporalMode::DISCOUNTED_MEMORY)
    e.push_back("temporal.mode is not a known mode");
  if (!(std::isfinite(temporal.memory_time_constant_s) && temporal.memory_time_constant_s > 0.0))
    e.push_back("temporal.memory_time_constant_s must be finite and > 0");
  if (!(std::isfinite(temporal.stationary_hold_s) && temporal.stationary_hold_s >= 0.0))
    e.push_back("temporal.stationary_hold_s must be finite and >= 0");
  if (!(std::isfinite(temporal.hold_range_tolerance_m) && temporal.hold_range_tolerance_m > 0.0))
    e.push_back("temporal.hold_range_tolerance_m must be finite and > 0");
  if (!(std::isfinite(temporal.still_person_radius_m) && temporal.still_person_radius_m > 0.0))
    e.push_back("temporal.still_person_radius_m must be finite and > 0");
  if (!(std::isfinite(temporal.still_person_seen_free_s) && temporal.still_person_seen_free_s > 0.0))
    e.push_back("temporal.still_person_seen_free_s must be finite and > 0");
  if (!(std::isfinite(temporal.still_person_release_range_m) && temporal.still_person_release_range_m > 0.0))
    e.push_back("temporal.still_person_release_range_m must be finite and > 0");
  if (!(std::isfinite(temporal.echo_hold_s) && temporal.echo_hold_s >= 0.0))
    e.push_back("temporal.echo_hold_s must be finite and >= 0");
  if (temporal.still_person_release_frames < 1) e.push_back("temporal.still_person_release_frames must be >= 1");

  if (max_untrusted_zones < 0) e.push_back("max_untrusted_zones must be >= 0");
  return e;
}

}  // namespace hfr::evidence
