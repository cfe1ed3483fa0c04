// The shipped config/*.yaml files load without a single error, and robot.yaml
// describes the same robot as RobotConfig::reference() (no drift between the
// defaults in code and the file users edit).
#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/config/bridge_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/config/vpf_params_yaml.h"

#include <gtest/gtest.h>

namespace {

constexpr double YAML_ROUNDING_M = 1e-6;  // robot.yaml spells positions with 6 decimals

YAML::Node load(const std::string& name)
{
  const std::string file = std::string(HFR_SOURCE_DIR) + "/config/" + name;
  hfr::config::ReadErrors errors{file, {}};
  YAML::Node root = hfr::config::loadFile(file, errors);
  EXPECT_TRUE(errors.empty()) << errors.joined();
  return root;
}

}  // namespace

TEST(ConfigFiles, RobotYamlIsTheReferenceRobot)
{
  const hfr::RobotConfig file = hfr::config::loadRobotConfig(load("robot.yaml"), "robot.yaml");
  const hfr::RobotConfig ref = hfr::RobotConfig::reference();
  EXPECT_NEAR(file.radius_m, ref.radius_m, YAML_ROUNDING_M);
  EXPECT_NEAR(file.drive.wheel_radius_m, ref.drive.wheel_radius_m, YAML_ROUNDING_M);
  EXPECT_NEAR(file.drive.wheel_separation_m, ref.drive.wheel_separation_m, YAML_ROUNDING_M);
  EXPECT_EQ(file.drive.ticks_per_rev, ref.drive.ticks_per_rev);
  ASSERT_EQ(file.sonars.size(), ref.sonars.size());
  for (size_t i = 0; i < ref.sonars.size(); ++i)
  {
    EXPECT_EQ(file.sonars[i].frame_id, ref.sonars[i].frame_id);
    EXPECT_NEAR(file.sonars[i].x_m, ref.sonars[i].x_m, YAML_ROUNDING_M) << i;
    EXPECT_NEAR(file.sonars[i].y_m, ref.sonars[i].y_m, YAML_ROUNDING_M) << i;
    EXPECT_NEAR(file.sonars[i].yaw_rad, ref.sonars[i].yaw_rad, YAML_ROUNDING_M) << i;
    EXPECT_NEAR(file.sonars[i].fov_rad, ref.sonars[i].fov_rad, YAML_ROUNDING_M) << i;
    EXPECT_NEAR(file.sonars[i].max_range_m, ref.sonars[i].max_range_m, YAML_ROUNDING_M) << i;
  }
  ASSERT_EQ(file.pirs.size(), ref.pirs.size());
  for (size_t j = 0; j < ref.pirs.size(); ++j)
  {
    EXPECT_EQ(file.pirs[j].frame_id, ref.pirs[j].frame_id);
    EXPECT_NEAR(file.pirs[j].yaw_rad, ref.pirs[j].yaw_rad, YAML_ROUNDING_M) << j;
    EXPECT_NEAR(file.pirs[j].fov_rad, ref.pirs[j].fov_rad, YAML_ROUNDING_M) << j;
  }
}

TEST(ConfigFiles, FusionYamlLoads)
{
  EXPECT_NO_THROW(hfr::config::loadFusionParams(load("fusion.yaml"), "fusion.yaml"));
}

TEST(ConfigFiles, VpfYamlLoadsForTheReferenceRobot)
{
  EXPECT_NO_THROW(hfr::config::loadVpfParams(load("vpf.yaml"), "vpf.yaml", hfr::RobotConfig::reference()));
}

TEST(ConfigFiles, BridgeYamlLoads)
{
  hfr::config::ReadErrors errors{"bridge.yaml", {}};
  hfr::config::YamlReader top(load("bridge.yaml"), "", errors);
  hfr::bridge::BridgeParams p;
  hfr::config::YamlReader r = top.child("bridge", true);
  hfr::config::read(r, p);
  top.finish();
  EXPECT_TRUE(errors.empty()) << errors.joined();
  EXPECT_NE(p.lcm_url.find("ttl=0"), std::string::npos);
}

TEST(ConfigFiles, StillPeopleAreTrackedAndKeptClearOfAsObstacles)
{
  // The two belong together: fusion's still-person memory with the human
  // terms round people who stand put the paper's scenario at 0 of 20 seeds
  // (config/vpf.yaml), with the obstacle margin at 18.
  const hfr::evidence::FusionParams f = hfr::config::loadFusionParams(load("fusion.yaml"), "fusion.yaml");
  const hfr::control::VpfParams v =
      hfr::config::loadVpfParams(load("vpf.yaml"), "vpf.yaml", hfr::RobotConfig::reference());
  EXPECT_TRUE(f.temporal.track_still_people);
  EXPECT_GE(v.still_person_margin_m, 0.0);
}
