/// @file fusion_params_yaml.h
/// Reads evidence::FusionParams from YAML (config/fusion.yaml, or the fusion
/// nodelet's private parameters turned into a YAML node).
#pragma once

#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/evidence/fusion_params.h"

#include <string>

namespace hfr::config {

/// Reads the keys of a FusionParams mapping into @p params (absent keys keep
/// their values) and appends FusionParams::validate() problems to the errors.
/// Keys: rule (dempster | yager), max_untrusted_zones, zones (a list of
/// {bearing_min_rad, bearing_max_rad, range_min_m, range_max_m}; a present
/// list replaces the reference zones, every key of an entry is required),
/// sonar {occupied_mass, free_mass, reliability, range_tolerance_m},
/// pir {triggered_human_mass, silent_not_human_mass, reliability,
/// attribute_to_echo_zones, share_among_echo_zones, planar_tolerance_m,
/// new_echo_margin_s, explain_by_known_human}, motion {enabled, history_s,
/// max_history_frames, free_margin_m, arc_samples, min_free_cones, hold_s,
/// hold_range_tolerance_m, approach}, decision {human_threshold,
/// conflict_threshold, occupied_threshold, not_human_threshold,
/// free_threshold}, temporal {mode (per_frame | discounted_memory),
/// memory_time_constant_s, stationary_hold_s, hold_range_tolerance_m,
/// track_still_people, echo_hold_s, still_person_radius_m,
/// still_person_release_range_m, still_person_release_frames,
/// still_person_seen_free_s}. Unknown keys are errors.
void read(YamlReader& reader, evidence::FusionParams& params);

/// Reads `fusion:` of @p root (starting from the in-class defaults).
/// @throws ConfigError listing every problem, each naming @p source.
evidence::FusionParams loadFusionParams(const YAML::Node& root, const std::string& source);

}  // namespace hfr::config
