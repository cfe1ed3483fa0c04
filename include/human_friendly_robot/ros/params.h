/// @file params.h
/// Parameter loading for the nodelets: a private parameter namespace becomes a
/// YAML::Node, which the same strict loaders as the YAML files read (see
/// config/yaml_reader.h). Unknown keys, wrong types and invalid values are
/// logged one per line and refuse the start-up.
#pragma once

#include "human_friendly_robot/config/yaml_reader.h"

#include <ros/node_handle.h>
#include <XmlRpcValue.h>

#include <functional>
#include <string>

namespace hfr {

/// Converts an XmlRpc value (as the parameter server returns it) to YAML.
YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

/// All parameters under @p nh's namespace as one YAML mapping (empty if none).
YAML::Node paramsAsYaml(const ros::NodeHandle& nh);

/// Runs @p read over the parameters of @p nh. Each problem is logged with
/// ROS_ERROR naming the parameter; then ConfigError is thrown (the nodelet
/// loader only logs at debug level, hence the explicit log).
/// @param read fills the params from the top-level reader and calls finish()
void loadParams(const ros::NodeHandle& nh, const std::function<void(config::YamlReader&)>& read);

}  // namespace hfr
