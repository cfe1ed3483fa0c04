// BridgeParams::validate() and the YAML loader of the bridge parameters.
#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/config/bridge_params_yaml.h"
#include "human_friendly_robot/config/yaml_reader.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <limits>
#include <string>
#include <vector>

namespace {

namespace bridge = hfr::bridge;
namespace config = hfr::config;

constexpr double EXACT = 1e-12;

bool mentions(const std::vector<std::string>& lines, const std::string& text)
{
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& lines)
{
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

/// Reads @p yaml (the mapping under `bridge:`) as bridge.yaml would be read.
std::vector<std::string> load(const std::string& yaml, bridge::BridgeParams& p)
{
  config::ReadErrors errors{"bridge.yaml", {}};
  config::YamlReader r(YAML::Load(yaml)["bridge"], "bridge", errors);
  config::read(r, p);
  return errors.items;
}

}  // namespace

TEST(BridgeParams, DefaultsAreValid)
{
  const bridge::BridgeParams p;
  EXPECT_TRUE(p.validate().empty()) << joined(p.validate());
  EXPECT_NEAR(p.cmd_vel_timeout_s, 0.25, EXACT);
  EXPECT_EQ(p.sensor_timeout_frames, 3);
  EXPECT_NEAR(p.sensorTimeout(), 0.15, EXACT);
}

TEST(BridgeParams, UdpmUrlWithoutTtlZeroIsRefused)
{
  for (const char* url : {"udpm://239.255.76.67:7667?ttl=1", "udpm://239.255.76.67:7667", "udpm://"})
  {
    bridge::BridgeParams p;
    p.lcm_url = url;
    const std::vector<std::string> e = p.validate();
    ASSERT_EQ(e.size(), 1u) << url << "\n" << joined(e);
    EXPECT_NE(e[0].find("lcm_url"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("ttl=0"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find(url), std::string::npos) << e[0];
  }
}

TEST(BridgeParams, OtherProvidersNeedNoTtl)
{
  for (const char* url : {"memq://", "file:///tmp/log.lcm?speed=0", "udpm://239.255.76.67:7667?ttl=0",
                          "udpm://239.255.76.67:7667?recv_buf_size=2097152&ttl=0"})
  {
    bridge::BridgeParams p;
    p.lcm_url = url;
    EXPECT_TRUE(p.validate().empty()) << url << "\n" << joined(p.validate());
  }
  bridge::BridgeParams p;
  p.lcm_url = "";
  EXPECT_TRUE(mentions(p.validate(), "lcm_url must not be empty"));
}

// Regression (fixed; found by the fuzz targets and review)
// (motor_commander.cpp, BridgeParams::validate, the ttl check): it looked for
// the substring "ttl=0", but LCM reads the value with strtol(value, &end, 0),
// so "ttl=01" (octal 1), "ttl=0x1" and "ttl=05" pass validation and give a
// TTL > 0: multicast may leave the host.
TEST(BridgeParams, UdpmUrlWithANonZeroTtlSpelledWithZeroIsRefused)
{
  for (const char* url : {"udpm://239.255.76.67:7667?ttl=01", "udpm://239.255.76.67:7667?ttl=0x1",
                          "udpm://239.255.76.67:7667?ttl=05"})
  {
    bridge::BridgeParams p;
    p.lcm_url = url;
    EXPECT_TRUE(mentions(p.validate(), "lcm_url")) << url;
  }
}

TEST(BridgeParams, EveryFieldIsCheckedByName)
{
  bridge::BridgeParams p;
  p.frame_period_s = 0.0;
  p.cmd_vel_timeout_s = -0.25;
  p.motor_state_timeout_s = std::numeric_limits<double>::quiet_NaN();
  p.heartbeat_period_s = std::numeric_limits<double>::infinity();
  p.mcu_heartbeat_timeout_s = 0.0;
  p.sonar_field_of_view_margin = -1.0;
  p.sensor_timeout_frames = 0;
  p.driver_timeout_ms = 0;
  p.validator.range_tolerance_m = -1.0;
  const std::vector<std::string> e = p.validate();
  EXPECT_EQ(e.size(), 9u) << joined(e);
  for (const char* field : {"frame_period_s", "cmd_vel_timeout_s", "motor_state_timeout_s", "heartbeat_period_s",
                            "mcu_heartbeat_timeout_s", "sonar_field_of_view_margin", "sensor_timeout_frames",
                            "driver_timeout_ms", "validator.range_tolerance_m"})
    EXPECT_TRUE(mentions(e, field)) << field << "\n" << joined(e);
}

TEST(BridgeParamsYaml, ReadsEveryKey)
{
  bridge::BridgeParams p;
  const std::vector<std::string> e = load(R"(
bridge:
  lcm_url: "memq://"
  frame_period_s: 0.1
  cmd_vel_timeout_s: 0.5
  sensor_timeout_frames: 4
  motor_state_timeout_s: 0.2
  heartbeat_period_s: 2.0
  mcu_heartbeat_timeout_s: 6.0
  driver_timeout_ms: 250
  sonar_field_of_view_margin: 1.2
  stamp_from_peer_clock: true
  watchdogs_on_peer_clock: true
  validator: {range_tolerance_m: 0.1, max_utime_jump_s: 2.0, reset_threshold: 50}
)",
                                          p);
  EXPECT_TRUE(e.empty()) << joined(e);
  EXPECT_EQ(p.lcm_url, "memq://");
  EXPECT_NEAR(p.frame_period_s, 0.1, EXACT);
  EXPECT_NEAR(p.cmd_vel_timeout_s, 0.5, EXACT);
  EXPECT_EQ(p.sensor_timeout_frames, 4);
  EXPECT_NEAR(p.motor_state_timeout_s, 0.2, EXACT);
  EXPECT_NEAR(p.heartbeat_period_s, 2.0, EXACT);
  EXPECT_NEAR(p.mcu_heartbeat_timeout_s, 6.0, EXACT);
  EXPECT_EQ(p.driver_timeout_ms, 250);
  EXPECT_NEAR(p.sonar_field_of_view_margin, 1.2, EXACT);
  EXPECT_TRUE(p.stamp_from_peer_clock);
  EXPECT_TRUE(p.watchdogs_on_peer_clock);
  EXPECT_NEAR(p.validator.range_tolerance_m, 0.1, EXACT);
  EXPECT_NEAR(p.validator.max_utime_jump_s, 2.0, EXACT);
  EXPECT_EQ(p.validator.reset_threshold, 50);
  EXPECT_NEAR(p.sensorTimeout(), 0.4, EXACT);
}

TEST(BridgeParamsYaml, AbsentKeysKeepTheDefaults)
{
  bridge::BridgeParams p;
  const std::vector<std::string> e = load("bridge: {cmd_vel_timeout_s: 0.3}", p);
  EXPECT_TRUE(e.empty()) << joined(e);
  EXPECT_NEAR(p.cmd_vel_timeout_s, 0.3, EXACT);
  EXPECT_EQ(p.lcm_url, bridge::BridgeParams{}.lcm_url);
  EXPECT_EQ(p.sensor_timeout_frames, 3);
  bridge::BridgeParams q;
  EXPECT_TRUE(load("{}", q).empty());
}

TEST(BridgeParamsYaml, UnknownKeysAreErrors)
{
  bridge::BridgeParams p;
  const std::vector<std::string> e = load("bridge: {cmd_vel_timout_s: 0.3, validator: {reset_treshold: 5}}", p);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.cmd_vel_timout_s: unknown key")) << joined(e);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.validator.reset_treshold: unknown key")) << joined(e);
  EXPECT_EQ(e.size(), 2u) << joined(e);
}

TEST(BridgeParamsYaml, WrongTypesAreErrors)
{
  bridge::BridgeParams p;
  const std::vector<std::string> e = load(
      "bridge: {frame_period_s: fast, sensor_timeout_frames: 2.5, lcm_url: [a, b], stamp_from_peer_clock: yes, "
      "validator: 3}",
      p);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.frame_period_s: expected a number, got 'fast'")) << joined(e);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.sensor_timeout_frames: expected an integer, got '2.5'")) << joined(e);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.lcm_url: expected a string, got a list")) << joined(e);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.validator: expected a mapping, got '3'")) << joined(e);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge.stamp_from_peer_clock: expected true or false, got 'yes'")) << joined(e);
  // The values stay at their defaults.
  EXPECT_NEAR(p.frame_period_s, 0.05, EXACT);
  EXPECT_EQ(p.sensor_timeout_frames, 3);
}

TEST(BridgeParamsYaml, NonFiniteNumbersAreErrors)
{
  bridge::BridgeParams p;
  const std::vector<std::string> e = load("bridge: {cmd_vel_timeout_s: .nan}", p);
  EXPECT_TRUE(mentions(e, "bridge.cmd_vel_timeout_s: must be finite")) << joined(e);
}

TEST(BridgeParamsYaml, ValidationProblemsAreReported)
{
  bridge::BridgeParams p;
  const std::vector<std::string> e =
      load("bridge: {lcm_url: 'udpm://239.255.76.67:7667?ttl=1', driver_timeout_ms: 0}", p);
  EXPECT_TRUE(mentions(e, "bridge.yaml: bridge: lcm_url: a udpm URL must carry ttl=0")) << joined(e);
  EXPECT_TRUE(mentions(e, "driver_timeout_ms must be >= 1")) << joined(e);
  EXPECT_EQ(e.size(), 2u) << joined(e);
}
