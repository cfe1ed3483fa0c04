/// @file vpf_params_yaml.h
/// Reads control::VpfParams from YAML (config/*.yaml, or the vpf nodelet's
/// private parameters turned into a YAML::Node). Key names are the struct's
/// member names; nested structs are nested mappings:
/// @code
/// vpf:
///   goal_tolerance_m: 0.1
///   field: {goal_radius_m: 0.4, obstacle_zone: {radius_m: 1.0, half_angle_rad: 3.14159}}
///   human_zone: {human_speed_m_s: 0.12, zone: {radius_m: 0.30}}
///   limits: {max_speed_m_s: 0.5}
///   governor: {enabled: true}
///   stuck: {enabled: true}
///   gnron: {enabled: true}
/// @endcode
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/control/vpf_params.h"

#include <string>

namespace hfr::config {

/// Reads the keys of a VpfParams mapping into @p params (absent keys keep their
/// values; unknown keys are errors) and appends VpfParams::validate() problems.
void read(YamlReader& reader, control::VpfParams& params);

/// As read() above, but appends VpfParams::validate(robot) problems instead,
/// which include the worst-case human-zone check for @p robot.
void read(YamlReader& reader, control::VpfParams& params, const RobotConfig& robot);

/// Reads `vpf:` of @p root (starting from the in-class defaults) and validates
/// it against @p robot.
/// @throws ConfigError listing every problem, each naming @p source.
control::VpfParams loadVpfParams(const YAML::Node& root, const std::string& source, const RobotConfig& robot);

}  // namespace hfr::config
