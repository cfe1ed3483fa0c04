#include "human_friendly_robot/config/bridge_params_yaml.h"

namespace hfr::config {

void read(YamlReader& r, bridge::BridgeParams& p)
{
  r.get("lcm_url", p.lcm_url);
  r.get("frame_period_s", p.frame_period_s);
  r.get("cmd_vel_timeout_s", p.cmd_vel_timeout_s);
  r.get("sensor_timeout_frames", p.sensor_timeout_frames);
  r.get("motor_state_timeout_s", p.motor_state_timeout_s);
  r.get("heartbeat_period_s", p.heartbeat_period_s);
  r.get("mcu_heartbeat_timeout_s", p.mcu_heartbeat_timeout_s);
  r.get("driver_timeout_ms", p.driver_timeout_ms);
  r.get("sonar_field_of_view_margin", p.sonar_field_of_view_margin);
  r.get("stamp_from_peer_clock", p.stamp_from_peer_clock);
  r.get("watchdogs_on_peer_clock", p.watchdogs_on_peer_clock);
  YamlReader v = r.child("validator");
  v.get("range_tolerance_m", p.validator.range_tolerance_m);
  v.get("max_utime_jump_s", p.validator.max_utime_jump_s);
  v.get("reset_threshold", p.validator.reset_threshold);
  v.finish();
  r.finish();
  for (const std::string& problem : p.validate()) r.errors().add(r.path(), problem);
}

}  // namespace hfr::config
