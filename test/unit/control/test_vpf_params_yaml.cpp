// The VpfParams YAML loader: overrides, defaults, strictness, validation.
#include "human_friendly_robot/config/vpf_params_yaml.h"

#include <gtest/gtest.h>

#include <string>

using namespace hfr;

namespace {

constexpr double EQ_TOL = 1e-12;  // parsed decimals, no arithmetic

std::string allErrors(const config::ConfigError& e)
{
  std::string s;
  for (const std::string& i : e.errors()) s += i + "\n";
  return s;
}

}  // namespace

TEST(VpfParamsYaml, ReadsNestedKeysAndKeepsDefaults)
{
  const YAML::Node root = YAML::Load(R"(
vpf:
  goal_tolerance_m: 0.15
  field: {human_gain: 0.9, obstacle_zone: {radius_m: 0.8, half_angle_rad: 2.0}, human_pass_range_m: 2.5,
          human_pass_gain: 2.0, human_pass_half_angle_rad: 0.5, obstacle_ahead_near_human_rad: 0.7,
          opposite_obstacle_min_rad: 1.2, human_side_behind_min_m_s: 0.3}
  human_zone: {zone: {radius_m: 0.35}}
  limits: {max_speed_m_s: 0.4, turn_away_from_human: true}
  governor: {enabled: false, human_speed_m_s: 2.0, slide_band_m: 0.2, human_half_angle_rad: 0.5,
             obstacle_stop_for_people: false}
  stuck: {oscillation_flips: 8, escape_enabled: false, follow_jump_m: 0.4}
  gnron: {exponent: 1.5}
  compact_object: {margin_m: 0.3, max_zones: 3, side_margin_m: 0.1, side_half_angle_rad: 1.7, side_from_echoes: true}
  prediction: {enabled: true, horizon_s: 2.5, min_clearance_m: 0.3, body_radius_m: 0.2, turn_samples: 7,
               arrived_only: true, fit_min_s: 0.7, max_fit_rms_m: 0.05, fit_trim_sigma: 3.5, dodge_range_m: 0.9,
               restart_keep_s: 1.2, restart_believed_s: 0.8, max_reverse_speed_m_s: 0.4, reverse_samples: 3,
               standing_range_m: 0.7, standing_horizon_s: 1.5, standing_leave_m: 0.03, standing_stop_cost: 2.0,
               standing_max_fit_cost: 3.0, standing_fit_window_s: 1.5}
  follow: {enabled: true, max_width_m: 3.0, half_angle_rad: 0.5, max_range_m: 1.5, min_speed_m_s: 0.1,
           gap_m: 0.6, gain_1_s: 2.0}
robot: {radius_m: 0.2}
)");
  const control::VpfParams p = config::loadVpfParams(root, "test.yaml", RobotConfig::reference());
  EXPECT_NEAR(p.goal_tolerance_m, 0.15, EQ_TOL);
  EXPECT_NEAR(p.field.human_gain, 0.9, EQ_TOL);
  EXPECT_NEAR(p.field.obstacle_gain, 0.5, EQ_TOL);  // default kept
  EXPECT_NEAR(p.field.obstacle_zone.radius_m, 0.8, EQ_TOL);
  EXPECT_NEAR(p.field.obstacle_zone.half_angle_rad, 2.0, EQ_TOL);
  EXPECT_NEAR(p.field.human_pass_range_m, 2.5, EQ_TOL);
  EXPECT_NEAR(p.field.human_pass_gain, 2.0, EQ_TOL);
  EXPECT_NEAR(p.field.human_pass_half_angle_rad, 0.5, EQ_TOL);
  EXPECT_NEAR(p.field.obstacle_ahead_near_human_rad, 0.7, EQ_TOL);
  EXPECT_NEAR(p.field.opposite_obstacle_min_rad, 1.2, EQ_TOL);
  EXPECT_NEAR(p.field.human_side_behind_min_m_s, 0.3, EQ_TOL);
  EXPECT_NEAR(p.human_zone.zone.radius_m, 0.35, EQ_TOL);
  EXPECT_NEAR(p.limits.max_speed_m_s, 0.4, EQ_TOL);
  EXPECT_TRUE(p.limits.turn_away_from_human);
  EXPECT_FALSE(p.governor.enabled);
  EXPECT_NEAR(p.governor.human_speed_m_s, 2.0, EQ_TOL);
  EXPECT_NEAR(p.governor.slide_band_m, 0.2, EQ_TOL);
  EXPECT_NEAR(p.governor.human_half_angle_rad, 0.5, EQ_TOL);
  EXPECT_FALSE(p.governor.obstacle_stop_for_people);
  EXPECT_TRUE(p.governor.obstacle_stop);  // default kept
  EXPECT_EQ(p.stuck.oscillation_flips, 8);
  EXPECT_FALSE(p.stuck.escape_enabled);
  EXPECT_NEAR(p.stuck.follow_jump_m, 0.4, EQ_TOL);
  EXPECT_NEAR(p.gnron.exponent, 1.5, EQ_TOL);
  EXPECT_NEAR(p.compact_object.margin_m, 0.3, EQ_TOL);
  EXPECT_EQ(p.compact_object.max_zones, 3);
  EXPECT_NEAR(p.compact_object.side_margin_m, 0.1, EQ_TOL);
  EXPECT_NEAR(p.compact_object.side_half_angle_rad, 1.7, EQ_TOL);
  EXPECT_NEAR(p.compact_object.range_step_m, 0.6, EQ_TOL);  // default kept
  EXPECT_TRUE(p.compact_object.side_from_echoes);
  EXPECT_TRUE(p.prediction.enabled);
  EXPECT_NEAR(p.prediction.horizon_s, 2.5, EQ_TOL);
  EXPECT_NEAR(p.prediction.min_clearance_m, 0.3, EQ_TOL);
  EXPECT_NEAR(p.prediction.body_radius_m, 0.2, EQ_TOL);
  EXPECT_EQ(p.prediction.turn_samples, 7);
  EXPECT_TRUE(p.prediction.arrived_only);
  EXPECT_NEAR(p.prediction.fit_min_s, 0.7, EQ_TOL);
  EXPECT_NEAR(p.prediction.max_fit_rms_m, 0.05, EQ_TOL);
  EXPECT_NEAR(p.prediction.fit_trim_sigma, 3.5, EQ_TOL);
  EXPECT_NEAR(p.prediction.dodge_range_m, 0.9, EQ_TOL);
  EXPECT_NEAR(p.prediction.restart_keep_s, 1.2, EQ_TOL);
  EXPECT_NEAR(p.prediction.restart_believed_s, 0.8, EQ_TOL);
  EXPECT_NEAR(p.prediction.max_reverse_speed_m_s, 0.4, EQ_TOL);
  EXPECT_EQ(p.prediction.reverse_samples, 3);
  EXPECT_NEAR(p.prediction.standing_range_m, 0.7, EQ_TOL);
  EXPECT_NEAR(p.prediction.standing_horizon_s, 1.5, EQ_TOL);
  EXPECT_NEAR(p.prediction.standing_leave_m, 0.03, EQ_TOL);
  EXPECT_NEAR(p.prediction.standing_stop_cost, 2.0, EQ_TOL);
  EXPECT_NEAR(p.prediction.standing_max_fit_cost, 3.0, EQ_TOL);
  EXPECT_NEAR(p.prediction.standing_fit_window_s, 1.5, EQ_TOL);
  EXPECT_NEAR(p.prediction.range_sigma_m, 0.03, EQ_TOL);  // default kept
  EXPECT_NEAR(p.prediction.gate_m, 0.6, EQ_TOL);  // default kept
  EXPECT_TRUE(p.follow.enabled);
  EXPECT_NEAR(p.follow.max_width_m, 3.0, EQ_TOL);
  EXPECT_NEAR(p.follow.half_angle_rad, 0.5, EQ_TOL);
  EXPECT_NEAR(p.follow.max_range_m, 1.5, EQ_TOL);
  EXPECT_NEAR(p.follow.min_speed_m_s, 0.1, EQ_TOL);
  EXPECT_NEAR(p.follow.gap_m, 0.6, EQ_TOL);
  EXPECT_NEAR(p.follow.gain_1_s, 2.0, EQ_TOL);
}

TEST(VpfParamsYaml, EmptyGivesDefaults)
{
  const control::VpfParams p = config::loadVpfParams(YAML::Load("{}"), "empty", RobotConfig::reference());
  EXPECT_NEAR(p.human_zone.zone.radius_m, 0.30, EQ_TOL);
  EXPECT_NEAR(p.field.goal_radius_m, 0.4, EQ_TOL);
}

TEST(VpfParamsYaml, ReportsEveryProblemWithSourceAndKey)
{
  const YAML::Node root = YAML::Load(R"(
vpf:
  goal_tolerance_m: fast
  field: {human_gain: 0.7, typo_key: 1}
  human_zone: {zone: {radius_m: 0.2}}
  governor: {enabled: yes}
  prediction: {step_s: 5.0, sonar: 1}
  follow: {gap_m: -1.0}
)");
  try
  {
    config::loadVpfParams(root, "vpf.yaml", RobotConfig::reference());
    FAIL() << "expected a ConfigError";
  }
  catch (const config::ConfigError& e)
  {
    const std::string all = allErrors(e);
    EXPECT_EQ(e.errors().size(), 7u) << all;
    EXPECT_NE(all.find("follow.gap_m must be >= 0 m"), std::string::npos) << all;
    EXPECT_NE(all.find("vpf.prediction.sonar: unknown key"), std::string::npos) << all;
    EXPECT_NE(all.find("prediction.step_s must be in (0, horizon_s]"), std::string::npos) << all;
    EXPECT_NE(all.find("vpf.yaml: vpf.goal_tolerance_m: expected a number"), std::string::npos) << all;
    EXPECT_NE(all.find("vpf.field.typo_key: unknown key"), std::string::npos) << all;
    EXPECT_NE(all.find("vpf.governor.enabled: expected true or false"), std::string::npos) << all;
    // the worst-case check names both radii
    EXPECT_NE(all.find("0.200 m is smaller than the worst-case human zone r_0 = 0.299 m"), std::string::npos) << all;
  }
}

TEST(VpfParamsYaml, ReadWithoutRobotSkipsTheRobotChecks)
{
  config::ReadErrors errors{"node", {}};
  config::YamlReader r(YAML::Load("{human_zone: {zone: {radius_m: 0.2}}, limits: {max_speed_m_s: -1}}"), "vpf",
                       errors);
  control::VpfParams p;
  config::read(r, p);
  ASSERT_EQ(errors.items.size(), 1u) << errors.joined();
  EXPECT_NE(errors.items[0].find("limits.max_speed_m_s must be > 0"), std::string::npos);
}
