/// @file robot_config_yaml.h
/// Reads RobotConfig from YAML (config/robot.yaml, or a nodelet's parameters).
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/config/yaml_reader.h"

namespace hfr::config {

/// Reads the keys of a RobotConfig mapping into @p config (absent keys keep
/// their values) and appends RobotConfig::validate() problems to the errors.
/// A present `sonars` or `pirs` list replaces the reference layout's list.
void read(YamlReader& reader, RobotConfig& config);

/// Reads `robot:` of @p root (starting from RobotConfig::reference()).
/// @throws ConfigError listing every problem, each naming @p source.
RobotConfig loadRobotConfig(const YAML::Node& root, const std::string& source);

}  // namespace hfr::config
