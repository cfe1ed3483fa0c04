#include "human_friendly_robot/config/vpf_params_yaml.h"

namespace hfr::config {

namespace {

void readShape(YamlReader& r, control::ZoneShape& s)
{
  r.get("radius_m", s.radius_m);
  r.get("half_angle_rad", s.half_angle_rad);
  r.finish();
}

void readKeys(YamlReader& r, control::VpfParams& p)
{
  r.get("goal_tolerance_m", p.goal_tolerance_m);
  r.get("goal_reacquire_m", p.goal_reacquire_m);
  r.get("max_input_age_s", p.max_input_age_s);
  r.get("human_priority", p.human_priority);
  r.get("still_person_margin_m", p.still_person_margin_m);

  YamlReader f = r.child("field");
  f.get("goal_radius_m", p.field.goal_radius_m);
  f.get("obstacle_gain", p.field.obstacle_gain);
  f.get("human_gain", p.field.human_gain);
  f.get("rotation_gain", p.field.rotation_gain);
  f.get("human_rotation_gain", p.field.human_rotation_gain);
  f.get("human_rotation_ahead_only", p.field.human_rotation_ahead_only);
  f.get("human_pass_range_m", p.field.human_pass_range_m);
  f.get("human_pass_half_angle_rad", p.field.human_pass_half_angle_rad);
  f.get("human_side_behind_min_m_s", p.field.human_side_behind_min_m_s);
  f.get("human_pass_gain", p.field.human_pass_gain);
  f.get("obstacle_ahead_near_human_rad", p.field.obstacle_ahead_near_human_rad);
  f.get("opposite_obstacle_min_rad", p.field.opposite_obstacle_min_rad);
  f.get("obstacle_decay_m", p.field.obstacle_decay_m);
  f.get("human_decay_m", p.field.human_decay_m);
  f.get("min_distance_m", p.field.min_distance_m);
  f.get("rotation_hysteresis", p.field.rotation_hysteresis);
  f.get("rotation_side_memory_s", p.field.rotation_side_memory_s);
  f.get("human_rotation_hysteresis", p.field.human_rotation_hysteresis);
  f.get("sum_human_terms", p.field.sum_human_terms);
  f.get("human_merge_angle_rad", p.field.human_merge_angle_rad);
  f.get("human_merge_range_m", p.field.human_merge_range_m);
  YamlReader a1 = f.child("obstacle_zone");
  readShape(a1, p.field.obstacle_zone);
  f.finish();

  YamlReader h = r.child("human_zone");
  h.get("human_active_radius_m", p.human_zone.human_active_radius_m);
  h.get("human_speed_m_s", p.human_zone.human_speed_m_s);
  h.get("reaction_time_s", p.human_zone.reaction_time_s);
  YamlReader a0 = h.child("zone");
  readShape(a0, p.human_zone.zone);
  h.finish();

  YamlReader l = r.child("limits");
  l.get("max_speed_m_s", p.limits.max_speed_m_s);
  l.get("max_reverse_speed_m_s", p.limits.max_reverse_speed_m_s);
  l.get("turn_away_from_human", p.limits.turn_away_from_human);
  l.get("max_accel_m_s2", p.limits.max_accel_m_s2);
  l.get("max_decel_m_s2", p.limits.max_decel_m_s2);
  l.get("max_angular_speed_rad_s", p.limits.max_angular_speed_rad_s);
  l.get("max_angular_accel_rad_s2", p.limits.max_angular_accel_rad_s2);
  l.get("heading_gain_1_s", p.limits.heading_gain_1_s);
  l.get("nominal_period_s", p.limits.nominal_period_s);
  l.get("max_step_gap_s", p.limits.max_step_gap_s);
  l.finish();

  YamlReader g = r.child("governor");
  g.get("enabled", p.governor.enabled);
  g.get("human_speed_m_s", p.governor.human_speed_m_s);
  g.get("reaction_time_s", p.governor.reaction_time_s);
  g.get("braking_decel_m_s2", p.governor.braking_decel_m_s2);
  g.get("margin_m", p.governor.margin_m);
  g.get("slow_in_unknown", p.governor.slow_in_unknown);
  g.get("unknown_speed_m_s", p.governor.unknown_speed_m_s);
  g.get("unknown_half_angle_rad", p.governor.unknown_half_angle_rad);
  g.get("human_half_angle_rad", p.governor.human_half_angle_rad);
  g.get("slow_in_unknown_near_human", p.governor.slow_in_unknown_near_human);
  g.get("shape_attraction", p.governor.shape_attraction);
  g.get("obstacle_stop", p.governor.obstacle_stop);
  g.get("obstacle_stop_for_people", p.governor.obstacle_stop_for_people);
  g.get("obstacle_margin_m", p.governor.obstacle_margin_m);
  g.get("slide_band_m", p.governor.slide_band_m);
  g.finish();

  YamlReader s = r.child("stuck");
  s.get("enabled", p.stuck.enabled);
  s.get("progress_window_s", p.stuck.progress_window_s);
  s.get("min_progress_m", p.stuck.min_progress_m);
  s.get("oscillation_window_s", p.stuck.oscillation_window_s);
  s.get("oscillation_flips", p.stuck.oscillation_flips);
  s.get("oscillation_min_omega_rad_s", p.stuck.oscillation_min_omega_rad_s);
  s.get("escape_enabled", p.stuck.escape_enabled);
  s.get("pause_while_yielding", p.stuck.pause_while_yielding);
  s.get("escape_time_s", p.stuck.escape_time_s);
  s.get("escape_speed_m_s", p.stuck.escape_speed_m_s);
  s.get("escape_until_progress", p.stuck.escape_until_progress);
  s.get("follow_clearance_m", p.stuck.follow_clearance_m);
  s.get("follow_jump_m", p.stuck.follow_jump_m);
  s.get("max_escapes", p.stuck.max_escapes);
  s.finish();

  YamlReader n = r.child("gnron");
  n.get("enabled", p.gnron.enabled);
  n.get("influence_m", p.gnron.influence_m);
  n.get("exponent", p.gnron.exponent);
  n.finish();

  YamlReader c = r.child("compact_object");
  c.get("margin_m", p.compact_object.margin_m);
  c.get("max_zones", p.compact_object.max_zones);
  c.get("half_angle_rad", p.compact_object.half_angle_rad);
  c.get("side_margin_m", p.compact_object.side_margin_m);
  c.get("side_half_angle_rad", p.compact_object.side_half_angle_rad);
  c.get("range_step_m", p.compact_object.range_step_m);
  c.get("side_from_echoes", p.compact_object.side_from_echoes);
  c.finish();

  YamlReader w = r.child("prediction");
  control::PredictionParams& q = p.prediction;
  w.get("enabled", q.enabled);
  w.get("merge_m", q.merge_m);
  w.get("gate_m", q.gate_m);
  w.get("alpha", q.alpha);
  w.get("beta", q.beta);
  w.get("coast_s", q.coast_s);
  w.get("min_track_age_s", q.min_track_age_s);
  w.get("max_speed_m_s", q.max_speed_m_s);
  w.get("body_radius_m", q.body_radius_m);
  w.get("arrived_only", q.arrived_only);
  w.get("fit_window_s", q.fit_window_s);
  w.get("fit_min_s", q.fit_min_s);
  w.get("range_sigma_m", q.range_sigma_m);
  w.get("max_fit_rms_m", q.max_fit_rms_m);
  w.get("fit_trim_sigma", q.fit_trim_sigma);
  w.get("restart_keep_s", q.restart_keep_s);
  w.get("restart_believed_s", q.restart_believed_s);
  w.get("min_walker_speed_m_s", q.min_walker_speed_m_s);
  w.get("dodge_range_m", q.dodge_range_m);
  w.get("horizon_s", q.horizon_s);
  w.get("step_s", q.step_s);
  w.get("min_clearance_m", q.min_clearance_m);
  w.get("min_static_clearance_m", q.min_static_clearance_m);
  w.get("speed_samples", q.speed_samples);
  w.get("turn_samples", q.turn_samples);
  w.get("max_reverse_speed_m_s", q.max_reverse_speed_m_s);
  w.get("reverse_samples", q.reverse_samples);
  w.get("standing_range_m", q.standing_range_m);
  w.get("standing_max_fit_cost", q.standing_max_fit_cost);
  w.get("standing_fit_window_s", q.standing_fit_window_s);
  w.get("standing_horizon_s", q.standing_horizon_s);
  w.get("standing_leave_m", q.standing_leave_m);
  w.get("standing_stop_cost", q.standing_stop_cost);
  w.finish();

  YamlReader fo = r.child("follow");
  fo.get("enabled", p.follow.enabled);
  fo.get("max_width_m", p.follow.max_width_m);
  fo.get("half_angle_rad", p.follow.half_angle_rad);
  fo.get("max_range_m", p.follow.max_range_m);
  fo.get("min_speed_m_s", p.follow.min_speed_m_s);
  fo.get("gap_m", p.follow.gap_m);
  fo.get("gain_1_s", p.follow.gain_1_s);
  fo.finish();

  r.finish();
}

}  // namespace

void read(YamlReader& r, control::VpfParams& p)
{
  readKeys(r, p);
  for (const std::string& problem : p.validate()) r.errors().add(r.path(), problem);
}

void read(YamlReader& r, control::VpfParams& p, const RobotConfig& robot)
{
  readKeys(r, p);
  for (const std::string& problem : p.validate(robot)) r.errors().add(r.path(), problem);
}

control::VpfParams loadVpfParams(const YAML::Node& root, const std::string& source, const RobotConfig& robot)
{
  ReadErrors errors{source, {}};
  control::VpfParams p;
  YamlReader top(root, "", errors);
  YamlReader r = top.child("vpf");
  read(r, p, robot);
  if (!errors.empty()) throw ConfigError(errors.items);
  return p;
}

}  // namespace hfr::config
