/// @file bridge_params_yaml.h
/// Reads bridge::BridgeParams from YAML (config/bridge.yaml or the bridge
/// nodelet's private `bridge` parameters).
#pragma once

#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/config/yaml_reader.h"

namespace hfr::config {

/// Reads the keys of a BridgeParams mapping (absent keys keep their values)
/// and appends BridgeParams::validate() problems. Keys: lcm_url,
/// frame_period_s, cmd_vel_timeout_s, sensor_timeout_frames,
/// motor_state_timeout_s, heartbeat_period_s, mcu_heartbeat_timeout_s,
/// driver_timeout_ms, sonar_field_of_view_margin, stamp_from_peer_clock, watchdogs_on_peer_clock, validator
/// {range_tolerance_m, max_utime_jump_s, reset_threshold}.
void read(YamlReader& reader, bridge::BridgeParams& params);

}  // namespace hfr::config
