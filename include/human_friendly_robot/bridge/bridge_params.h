/// @file bridge_params.h
/// Every setting of the LCM bridge (private parameter `bridge`, config/bridge.yaml).
#pragma once

#include "human_friendly_robot/bridge/frame_validator.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hfr::bridge {

/// True when traffic on @p url cannot leave this host: not a udpm URL, or a
/// udpm URL whose every `ttl` query value reads as 0 the way LCM reads it
/// (strtol base 0, so "ttl=01" or "ttl=0x1" are not 0) and that has one.
/// Otherwise false with the reason in @p why.
bool lcmUrlStaysOnHost(const std::string& url, std::string& why);

struct BridgeParams
{
  /// LCM provider URL: udpm on the robot (ttl=0 keeps it on this host),
  /// file:// to replay a log, memq:// in unit tests.
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  double frame_period_s = 0.05;        ///< the MCU's frame period (paper: 0.05 s) [s]
  double cmd_vel_timeout_s = 0.25;     ///< no cmd_vel for this long -> zero command [s]
  int sensor_timeout_frames = 3;       ///< no usable frame for this many periods -> zero command
  double motor_state_timeout_s = 0.1;  ///< driver silent this long -> diagnostics ERROR [s]
  double heartbeat_period_s = 1.0;     ///< our HEARTBEAT_HOST period [s]
  double mcu_heartbeat_timeout_s = 3.0;///< MCU heartbeat older than this -> diagnostics WARN [s]
  int32_t driver_timeout_ms = 300;     ///< timeout_ms sent in each motor command [ms]
  double sonar_field_of_view_margin = 1.0; ///< Range.field_of_view = fov_rad * this (REP 117)
  /// Where message stamps come from: false = the host's receive time (the
  /// default: the MCU clock has its own epoch); true = the MCU's / driver's
  /// utime, for peers whose clock is ROS time (the simulator), which makes a
  /// lockstep run independent of when /clock reaches the bridge.
  bool stamp_from_peer_clock = false;
  /// Which clock the cmd_vel and sensor watchdogs (and the commander's view
  /// of "now") run on: false = the host's steady clock (the default, and the
  /// only safe choice on a robot: it also runs when the MCU falls silent);
  /// true = the newest MCU / driver utime received, for the simulator in
  /// lockstep, whose clock stops while it waits for the stack: a host stall
  /// (a descheduled process, swapping) then cannot trip a watchdog and
  /// change the run. The simulated driver still enforces timeout_ms.
  bool watchdogs_on_peer_clock = false;
  ValidatorParams validator;

  /// Sensor watchdog timeout [s].
  double sensorTimeout() const { return sensor_timeout_frames * frame_period_s; }

  /// Every problem, one sentence each naming the field; empty when valid.
  std::vector<std::string> validate() const;
};

}  // namespace hfr::bridge
