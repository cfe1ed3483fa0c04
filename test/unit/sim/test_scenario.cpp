// The scenario loader: every error names the file, the key and the reason;
// every shipped scenario loads and builds a simulator.
#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/sim/scenario.h"
#include "human_friendly_robot/sim/simulator.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <dirent.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr double EXACT = 1e-12;

const char* VALID = R"(
name: unit
description: a valid scenario
duration_s: 30
seed: 4
world: {size: [8.0, 6.0]}
obstacles:
  - {type: box, center: [4.0, 1.2], size: [6.0, 0.2], yaw: 0.0}
  - {type: circle, center: [5.5, 4.5], radius: 0.3}
  - {type: segment, from: [2.0, 5.0], to: [3.0, 5.0]}
heat_sources:
  - {center: [6.5, 3.0], radius: 0.2}
humans:
  - start: [6.0, 3.0]
    radius: 0.25
    speed: 0.8
    waypoints: [[2.0, 3.0], [2.0, 4.0]]
    loop: true
    pause_s: 1.5
    reactive: true
robot:
  start: [1.0, 3.0, 0.5]
goal: [7.0, 3.0]
goal_tolerance_m: 0.3
expect:
  reach_goal: true
  max_time_s: 25
  human_contacts: 0
  min_human_clearance_m: 0.30
  max_obstacle_contacts: 1
  min_obstacle_clearance_m: 0.05
  max_time_near_human_s: 2.0
  max_stall_s: 3.0
sensors:
  sonar: {rays_per_beam: 5, noise_sigma_m: 0.02, dropout_probability: 0.05, dropout_status: fault, specular_miss: true, specular_max_incidence_rad: 1.0, period_s: 0.1}
  pir: {detection_probability: 0.85, motion_threshold_m_s: 0.2, relative_motion: true, heat_trigger_probability: 0.4, spurious_probability: 0.01, hold_s: 0.5, line_of_sight: false, warmup_s: 1.0}
  encoders: {noise_ticks: 1.0, wheel_slip_sigma: 0.01, speed_noise_rad_s: 0.05}
driver: {lag_time_constant_s: 0.05, default_timeout_ms: 300}
)";

// Replaces the first line starting with @p key_prefix (after indentation) by @p line.
std::string edit(const std::string& key_prefix, const std::string& line)
{
  std::string y = VALID;
  const std::regex re("(^|\\n)[ ]*" + key_prefix + "[^\\n]*");
  const std::string out = std::regex_replace(y, re, "$1" + line, std::regex_constants::format_first_only);
  EXPECT_NE(out, y) << "no line starts with " << key_prefix;
  return out;
}

std::string errorsOf(const std::string& yaml)
{
  try
  {
    parseScenario(YAML::Load(yaml), "bad.yaml");
  }
  catch (const config::ConfigError& e)
  {
    return e.what();
  }
  return "";
}

std::vector<std::string> scenarioFiles()
{
  std::vector<std::string> out;
  const std::string dir = std::string(HFR_SOURCE_DIR) + "/scenarios";
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(ScenarioLoader, ReadsEveryKey)
{
  const Scenario s = parseScenario(YAML::Load(VALID), "valid.yaml");
  EXPECT_EQ(s.name, "unit");
  EXPECT_EQ(s.source, "valid.yaml");
  EXPECT_EQ(s.seed, 4);
  EXPECT_NEAR(s.duration_s, 30.0, EXACT);
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[1].type, ObstacleType::CIRCLE);
  EXPECT_NEAR(s.obstacles[2].segment.to_m.x(), 3.0, EXACT);
  ASSERT_EQ(s.humans.size(), 1u);
  ASSERT_EQ(s.humans[0].waypoints_m.size(), 2u);
  EXPECT_NEAR(s.humans[0].waypoints_m[1].y(), 4.0, EXACT);
  EXPECT_TRUE(s.humans[0].loop);
  EXPECT_TRUE(s.humans[0].reactive);
  EXPECT_NEAR(s.humans[0].pause_s, 1.5, EXACT);
  EXPECT_NEAR(s.robot_start.yaw_rad, 0.5, EXACT);
  EXPECT_NEAR(s.goal_tolerance_m, 0.3, EXACT);
  EXPECT_TRUE(s.expect.reach_goal);
  EXPECT_EQ(*s.expect.max_obstacle_contacts, 1);
  EXPECT_NEAR(*s.expect.max_stall_s, 3.0, EXACT);
  EXPECT_EQ(s.sonar.rays_per_beam, 5);
  EXPECT_EQ(s.sonar.dropout_status, SonarStatus::FAULT);
  EXPECT_TRUE(s.sonar.specular_miss);
  EXPECT_NEAR(s.pir.detection_probability, 0.85, EXACT);
  EXPECT_FALSE(s.pir.line_of_sight);
  EXPECT_NEAR(s.encoders.wheel_slip_sigma, 0.01, EXACT);
  EXPECT_EQ(s.driver.default_timeout_ms, 300);
  EXPECT_NO_THROW(Simulator(s, RobotConfig::reference()));
}

TEST(ScenarioLoader, OptionalBlocksTakeDefaults)
{
  const Scenario s = parseScenario(
      YAML::Load("{name: m, duration_s: 5, world: {size: [4, 4]}, robot: {start: [1, 1, 0]}, goal: [3, 3]}"),
      "min.yaml");
  EXPECT_TRUE(s.humans.empty());
  EXPECT_FALSE(s.expect.reach_goal);
  EXPECT_FALSE(s.expect.max_time_s.has_value());
  EXPECT_NEAR(s.goal_tolerance_m, 0.4, EXACT) << "paper g_rad";
  EXPECT_NEAR(s.pir.detection_probability, PirModelParams().detection_probability, EXACT);
}

TEST(ScenarioLoader, UnknownKeysAreNamed)
{
  std::string e = errorsOf(std::string(VALID) + "colour: red\n");
  EXPECT_NE(e.find("bad.yaml: colour: unknown key"), std::string::npos) << e;
  e = errorsOf(edit("speed:", "    sped: 0.8"));
  EXPECT_NE(e.find("bad.yaml: humans[0].sped: unknown key"), std::string::npos) << e;
  e = errorsOf(edit("- \\{type: circle", "  - {type: circle, center: [5.5, 4.5], radius: 0.3, size: [1, 1]}"));
  EXPECT_NE(e.find("bad.yaml: obstacles[1].size: unknown key"), std::string::npos) << e;
  e = errorsOf(edit("pir:", "  pir: {hold: 1.0}"));
  EXPECT_NE(e.find("bad.yaml: sensors.pir.hold: unknown key"), std::string::npos) << e;
  e = errorsOf(edit("- \\{type: box", "  - {type: triangle, center: [4.0, 1.2]}"));
  EXPECT_NE(e.find("bad.yaml: obstacles[0].type: unknown obstacle type 'triangle'"), std::string::npos) << e;
}

TEST(ScenarioLoader, WrongTypesAreNamed)
{
  std::string e = errorsOf(edit("duration_s:", "duration_s: long"));
  EXPECT_NE(e.find("bad.yaml: duration_s: expected a number, got 'long'"), std::string::npos) << e;
  e = errorsOf(edit("waypoints:", "    waypoints: [[2.0, 3.0], [2.0, x]]"));
  EXPECT_NE(e.find("bad.yaml: humans[0].waypoints[1]: element 1: expected a finite number"), std::string::npos) << e;
  e = errorsOf(edit("waypoints:", "    waypoints: [2.0, 3.0]"));
  EXPECT_NE(e.find("bad.yaml: humans[0].waypoints[0]: expected a list of 2 numbers"), std::string::npos) << e;
  e = errorsOf(edit("loop:", "    loop: yes"));
  EXPECT_NE(e.find("bad.yaml: humans[0].loop: expected true or false, got 'yes'"), std::string::npos) << e;
  e = errorsOf(edit("start: \\[1.0", "  start: [1.0, 3.0]"));
  EXPECT_NE(e.find("bad.yaml: robot.start: expected a list of 3 numbers, got 2"), std::string::npos) << e;
  e = errorsOf(edit("seed:", "seed: 1.5"));
  EXPECT_NE(e.find("bad.yaml: seed: expected an integer, got '1.5'"), std::string::npos) << e;
  e = errorsOf("{name: m, duration_s: 5, world: {size: [4, 4]}, robot: {start: [1, 1, 0]}, goal: [3, 3], humans: 3}");
  EXPECT_NE(e.find("bad.yaml: humans: expected a list"), std::string::npos) << e;
}

TEST(ScenarioLoader, MissingRequiredKeysAreNamed)
{
  std::string e = errorsOf(edit("goal:", "# no goal"));
  EXPECT_NE(e.find("bad.yaml: goal: is required"), std::string::npos) << e;
  e = errorsOf(edit("  - start: \\[6.0", "  - radius_m_typo: 1"));
  EXPECT_NE(e.find("bad.yaml: humans[0].start: is required"), std::string::npos) << e;
}

TEST(ScenarioLoader, OutOfRangeValuesAreNamed)
{
  std::string e = errorsOf(edit("speed:", "    speed: 5.0"));
  EXPECT_NE(e.find("bad.yaml: humans[0].speed: must be in [0, 3] m/s"), std::string::npos) << e;
  e = errorsOf(edit("world:", "world: {size: [-1.0, 6.0]}"));
  EXPECT_NE(e.find("bad.yaml: world.size: both sides must be in (0, 1000] m"), std::string::npos) << e;
  e = errorsOf(edit("pir:", "  pir: {detection_probability: 1.5}"));
  EXPECT_NE(e.find("bad.yaml: sensors.pir.detection_probability: must be in [0, 1]"), std::string::npos) << e;
  e = errorsOf(edit("sonar:", "  sonar: {dropout_status: maybe}"));
  EXPECT_NE(e.find("bad.yaml: sensors.sonar.dropout_status: must be no_echo or fault, got 'maybe'"), std::string::npos)
      << e;
  e = errorsOf(edit("max_time_s:", "  max_time_s: 99"));
  EXPECT_NE(e.find("bad.yaml: expect.max_time_s: must not exceed duration_s (30 s)"), std::string::npos) << e;
  e = errorsOf(edit("goal:", "goal: [4.0, 1.2]"));
  EXPECT_NE(e.find("bad.yaml: goal: lies inside obstacles[0] (box)"), std::string::npos) << e;
  e = errorsOf(edit("- \\{type: segment", "  - {type: segment, from: [2.0, 5.0], to: [2.0, 5.0]}"));
  EXPECT_NE(e.find("bad.yaml: obstacles[2].to: must differ from from"), std::string::npos) << e;
}

TEST(ScenarioLoader, OverlappingStartsAreNamed)
{
  std::string e = errorsOf(edit("start: \\[1.0", "  start: [2.0, 1.4, 0.0]"));
  EXPECT_NE(e.find("bad.yaml: robot.start: the robot body (radius 0.2 m) overlaps obstacles[0] (box)"),
            std::string::npos)
      << e;
  e = errorsOf(edit("start: \\[1.0", "  start: [5.7, 3.0, 0.0]"));
  EXPECT_NE(e.find("bad.yaml: robot.start: the robot body (radius 0.2 m) overlaps humans[0]"), std::string::npos) << e;
  e = errorsOf(edit("start: \\[1.0", "  start: [0.1, 3.0, 0.0]"));
  EXPECT_NE(e.find("bad.yaml: robot.start: the robot body (radius 0.2 m) must lie inside the world"), std::string::npos)
      << e;
  e = errorsOf(edit("  - start: \\[6.0", "  - start: [5.5, 4.3]"));
  EXPECT_NE(e.find("bad.yaml: humans[0].start: the body overlaps obstacles[1] (circle)"), std::string::npos) << e;
}

TEST(ScenarioLoader, FileProblemsNameTheFile)
{
  const std::string missing = "/nonexistent/nowhere.yaml";
  try
  {
    loadScenario(missing);
    ADD_FAILURE() << "no error";
  }
  catch (const config::ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot open file"), std::string::npos) << e.what();
  }
  const std::string file = testing::TempDir() + "hfr_sim_bad_scenario.yaml";
  {
    std::ofstream out(file);
    out << edit("speed:", "    speed: -1") << "\n";
  }
  try
  {
    loadScenario(file);
    ADD_FAILURE() << "no error";
  }
  catch (const config::ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find(file + ": humans[0].speed: must be in [0, 3] m/s"), std::string::npos)
        << e.what();
  }
  {
    std::ofstream out(file);
    out << "name: [unclosed\n";
  }
  try
  {
    loadScenario(file);
    ADD_FAILURE() << "no error";
  }
  catch (const config::ConfigError& e)
  {
    EXPECT_NE(std::string(e.what()).find(file + ": YAML syntax error at line"), std::string::npos) << e.what();
  }
  std::remove(file.c_str());
}

TEST(ScenarioFiles, EveryShippedScenarioLoadsAndRuns)
{
  const std::vector<std::string> files = scenarioFiles();
  ASSERT_GE(files.size(), 7u) << "scenarios/ under " << HFR_SOURCE_DIR;
  bool paper = false;
  for (const std::string& f : files)
  {
    SCOPED_TRACE(f);
    Scenario s;
    ASSERT_NO_THROW(s = loadScenario(f));
    const std::string stem = f.substr(f.rfind('/') + 1, f.size() - f.rfind('/') - 6);
    EXPECT_EQ(s.name, stem) << "name matches the file name";
    EXPECT_TRUE(s.expect.reach_goal);
    EXPECT_TRUE(s.expect.max_time_s.has_value());
    Simulator sim(s, RobotConfig::reference());
    sim.step(1.0);
    EXPECT_NEAR(sim.timeS(), 1.0, 1e-9);
    paper = paper || s.name == "two_humans_one_wall";
  }
  EXPECT_TRUE(paper) << "the paper's scenario is shipped";
}
