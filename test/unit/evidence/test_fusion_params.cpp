// FusionParams: defaults, validation, the cross-check against the robot, and
// the YAML loader.
#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace hfr::evidence {
namespace {

constexpr double EXACT = 1e-12;

bool mentions(const std::vector<std::string>& problems, const std::string& what)
{
  for (const std::string& p : problems)
    if (p.find(what) != std::string::npos) return true;
  return false;
}

TEST(Unit, FusionParamsDefaultsAreValid)
{
  const FusionParams p;
  EXPECT_TRUE(p.validate().empty());
  EXPECT_TRUE(FusionCycle::problems(p, RobotConfig::reference()).empty());
  EXPECT_EQ(p.temporal.mode, TemporalMode::DISCOUNTED_MEMORY);
  EXPECT_EQ(p.rule, CombinationRule::DEMPSTER);
  EXPECT_NEAR(p.pir.reliability, 0.9, EXACT);  // paper: the PIR failed in ~10 % of experiments
}

TEST(Unit, FusionParamsDefaultZonesMatchReferenceRobot)
{
  const FusionParams p;
  const RobotConfig robot = RobotConfig::reference();
  ASSERT_EQ(p.zones.size(), robot.sonars.size());
  for (std::size_t i = 0; i < p.zones.size(); ++i)
  {
    EXPECT_NEAR(angleDiff(p.zones[i].centerRad(), robot.sonars[i].yaw_rad), 0.0, EXACT);
    EXPECT_NEAR(p.zones[i].range_min_m, robot.radius_m, EXACT);
    EXPECT_NEAR(p.zones[i].range_max_m, robot.radius_m + robot.sonars[i].max_range_m, EXACT);
  }
}

TEST(Unit, FusionParamsValidateReportsEveryProblem)
{
  FusionParams p;
  p.zones.clear();
  p.sonar.reliability = 2.0;
  p.pir.triggered_human_mass = std::nan("");
  p.decision.human_threshold = 0.0;
  p.temporal.memory_time_constant_s = -1.0;
  p.temporal.hold_range_tolerance_m = 0.0;
  p.temporal.echo_hold_s = -0.1;
  p.pir.planar_tolerance_m = -0.01;
  p.pir.new_echo_margin_s = INFINITY;
  p.max_untrusted_zones = -1;
  const std::vector<std::string> e = p.validate();
  EXPECT_TRUE(mentions(e, "zones"));
  EXPECT_TRUE(mentions(e, "sonar.reliability"));
  EXPECT_TRUE(mentions(e, "pir.triggered_human_mass"));
  EXPECT_TRUE(mentions(e, "decision.human_threshold"));
  EXPECT_TRUE(mentions(e, "temporal.memory_time_constant_s"));
  EXPECT_TRUE(mentions(e, "temporal.hold_range_tolerance_m"));
  EXPECT_TRUE(mentions(e, "temporal.echo_hold_s"));
  EXPECT_TRUE(mentions(e, "pir.planar_tolerance_m"));
  EXPECT_TRUE(mentions(e, "pir.new_echo_margin_s"));
  EXPECT_TRUE(mentions(e, "max_untrusted_zones"));
}

// Explaining a firing by the person already known needs the new-echo rule:
// without it a second person in that PIR's view would never get evidence.
TEST(Unit, FusionParamsExplainByKnownHumanNeedsTheNewEchoRule)
{
  FusionParams p;
  p.pir.explain_by_known_human = true;
  EXPECT_TRUE(mentions(p.validate(), "pir.explain_by_known_human needs new_echo_margin_s > 0 s"));
  p.pir.new_echo_margin_s = 0.5;
  EXPECT_TRUE(p.validate().empty());
}

TEST(Unit, FusionCycleRejectsZonesNoSensorSees)
{
  FusionParams p;
  ZoneGeometry far_away;
  far_away.bearing_min_rad = -0.1;
  far_away.bearing_max_rad = 0.1;
  far_away.range_min_m = 5.0;
  far_away.range_max_m = 6.0;
  p.zones.push_back(far_away);
  const std::vector<std::string> e = FusionCycle::problems(p, RobotConfig::reference());
  EXPECT_TRUE(mentions(e, "zones[8] is not seen by any sonar"));
  EXPECT_TRUE(mentions(e, "zones[8] is not seen by any PIR"));
  EXPECT_THROW(FusionCycle(p, RobotConfig::reference()), std::invalid_argument);

  RobotConfig no_sonars = RobotConfig::reference();
  no_sonars.sonars.clear();
  EXPECT_TRUE(mentions(FusionCycle::problems(FusionParams{}, no_sonars), "robot: "));
}

TEST(Unit, FusionParamsEnumNamesRoundTrip)
{
  for (TemporalMode m : {TemporalMode::PER_FRAME, TemporalMode::DISCOUNTED_MEMORY})
  {
    TemporalMode back = m == TemporalMode::PER_FRAME ? TemporalMode::DISCOUNTED_MEMORY : TemporalMode::PER_FRAME;
    ASSERT_TRUE(parseTemporalMode(toString(m), back));
    EXPECT_EQ(back, m);
  }
  for (CombinationRule r : {CombinationRule::DEMPSTER, CombinationRule::YAGER})
  {
    CombinationRule back = r == CombinationRule::YAGER ? CombinationRule::DEMPSTER : CombinationRule::YAGER;
    ASSERT_TRUE(parseCombinationRule(toString(r), back));
    EXPECT_EQ(back, r);
  }
  TemporalMode unchanged = TemporalMode::PER_FRAME;
  EXPECT_FALSE(parseTemporalMode("sometimes", unchanged));
  EXPECT_EQ(unchanged, TemporalMode::PER_FRAME);
}

TEST(Unit, FusionParamsYamlReadsEverySection)
{
  const YAML::Node root = YAML::Load(R"(
fusion:
  rule: yager
  max_untrusted_zones: 2
  zones:
    - {bearing_min_rad: -3.14159, bearing_max_rad: 3.14159, range_min_m: 0.2, range_max_m: 3.2}
  sonar: {occupied_mass: 0.7, free_mass: 0.8, reliability: 0.9, range_tolerance_m: 0.1}
  pir: {triggered_human_mass: 0.6, silent_not_human_mass: 0.2, reliability: 0.85, attribute_to_echo_zones: false,
        share_among_echo_zones: true, planar_tolerance_m: 0.05, new_echo_margin_s: 1.5,
        explain_by_known_human: true}
  motion: {enabled: true, history_s: 0.8, max_history_frames: 16, free_margin_m: 0.1, arc_samples: 7,
           min_free_cones: 3, hold_s: 0.5, hold_range_tolerance_m: 0.25, approach: true}
  decision: {human_threshold: 0.55, conflict_threshold: 0.4, occupied_threshold: 0.45, not_human_threshold: 0.25, free_threshold: 0.6}
  temporal: {mode: per_frame, memory_time_constant_s: 2.0, stationary_hold_s: 5.0, hold_range_tolerance_m: 0.2,
             echo_hold_s: 0.4}
)");
  const FusionParams p = config::loadFusionParams(root, "fusion.yaml");
  EXPECT_EQ(p.rule, CombinationRule::YAGER);
  EXPECT_EQ(p.max_untrusted_zones, 2);
  ASSERT_EQ(p.zones.size(), 1u);
  EXPECT_NEAR(p.zones[0].range_max_m, 3.2, EXACT);
  EXPECT_NEAR(p.sonar.occupied_mass, 0.7, EXACT);
  EXPECT_NEAR(p.sonar.range_tolerance_m, 0.1, EXACT);
  EXPECT_NEAR(p.pir.reliability, 0.85, EXACT);
  EXPECT_FALSE(p.pir.attribute_to_echo_zones);
  EXPECT_TRUE(p.pir.share_among_echo_zones);
  EXPECT_NEAR(p.pir.planar_tolerance_m, 0.05, EXACT);
  EXPECT_NEAR(p.pir.new_echo_margin_s, 1.5, EXACT);
  EXPECT_TRUE(p.pir.explain_by_known_human);
  EXPECT_TRUE(p.motion.enabled);
  EXPECT_NEAR(p.motion.history_s, 0.8, EXACT);
  EXPECT_EQ(p.motion.max_history_frames, 16);
  EXPECT_NEAR(p.motion.free_margin_m, 0.1, EXACT);
  EXPECT_EQ(p.motion.arc_samples, 7);
  EXPECT_EQ(p.motion.min_free_cones, 3);
  EXPECT_NEAR(p.motion.hold_s, 0.5, EXACT);
  EXPECT_NEAR(p.motion.hold_range_tolerance_m, 0.25, EXACT);
  EXPECT_TRUE(p.motion.approach);
  EXPECT_NEAR(p.decision.free_threshold, 0.6, EXACT);
  EXPECT_NEAR(p.decision.conflict_threshold, 0.4, EXACT);
  EXPECT_EQ(p.temporal.mode, TemporalMode::PER_FRAME);
  EXPECT_NEAR(p.temporal.memory_time_constant_s, 2.0, EXACT);
  EXPECT_NEAR(p.temporal.hold_range_tolerance_m, 0.2, EXACT);
  EXPECT_NEAR(p.temporal.echo_hold_s, 0.4, EXACT);
}

TEST(Unit, FusionParamsYamlAbsentKeysKeepDefaults)
{
  const FusionParams p = config::loadFusionParams(YAML::Load("fusion: {decision: {human_threshold: 0.7}}"), "f");
  const FusionParams defaults;
  EXPECT_NEAR(p.decision.human_threshold, 0.7, EXACT);
  EXPECT_NEAR(p.decision.free_threshold, defaults.decision.free_threshold, EXACT);
  EXPECT_EQ(p.zones.size(), defaults.zones.size());
  EXPECT_EQ(p.temporal.mode, defaults.temporal.mode);
  // No fusion section at all: all defaults.
  EXPECT_TRUE(config::loadFusionParams(YAML::Load("robot: {}"), "f").validate().empty());
}

TEST(Unit, FusionParamsYamlReportsEveryErrorWithSourceAndKey)
{
  const YAML::Node root = YAML::Load(R"(
fusion:
  rule: majority
  sonar: {reliability: 1.5, colour: red}
  temporal: {mode: forever, memory_time_constant_s: fast}
  motion: {arc_samples: 6}
  zones:
    - {bearing_min_rad: 0.0, bearing_max_rad: 1.0, range_min_m: 0.2}
)");
  try
  {
    config::loadFusionParams(root, "bad.yaml");
    FAIL() << "expected ConfigError";
  }
  catch (const config::ConfigError& e)
  {
    const std::vector<std::string>& errors = e.errors();
    EXPECT_TRUE(mentions(errors, "bad.yaml: fusion.rule: must be 'dempster' or 'yager'"));
    EXPECT_TRUE(mentions(errors, "fusion.sonar.colour: unknown key"));
    EXPECT_TRUE(mentions(errors, "fusion.temporal.mode"));
    EXPECT_TRUE(mentions(errors, "fusion.temporal.memory_time_constant_s: expected a number"));
    EXPECT_TRUE(mentions(errors, "fusion.zones[0].range_max_m: is required"));
    EXPECT_TRUE(mentions(errors, "sonar.reliability must be in [0, 1]"));
    EXPECT_TRUE(mentions(errors, "motion.arc_samples must be odd"));
    for (const std::string& s : errors) EXPECT_EQ(s.rfind("bad.yaml", 0), 0u) << s;
  }
}

}  // namespace
}  // namespace hfr::evidence
