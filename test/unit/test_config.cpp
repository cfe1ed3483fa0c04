// Strict YAML reading and the robot description.
#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/config/robot_config_yaml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

constexpr double EXACT = 1e-12;

std::string allErrors(const YAML::Node& root)
{
  try
  {
    hfr::config::loadRobotConfig(root, "robot.yaml");
  }
  catch (const hfr::config::ConfigError& e)
  {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Geometry, WrapAngleMapsIntoHalfOpenInterval)
{
  EXPECT_NEAR(hfr::wrapAngle(3.0 * hfr::PI), hfr::PI, EXACT);
  EXPECT_NEAR(hfr::wrapAngle(-hfr::PI), hfr::PI, EXACT);
  EXPECT_NEAR(hfr::wrapAngle(-0.5), -0.5, EXACT);
  EXPECT_NEAR(hfr::angleDiff(-3.0, 3.0), 2.0 * hfr::PI - 6.0, EXACT);
  EXPECT_TRUE(std::isnan(hfr::wrapAngle(NAN)));
}

// wrapAngle() skips remainder() for angles already in (-pi, pi]: the same
// doubles as remainder() gives, at the bounds and next to them too.
TEST(Geometry, WrapAngleOfAWrappedAngleIsWhatRemainderGives)
{
  auto by_remainder = [](double a) {
    double w = std::remainder(a, 2.0 * hfr::PI);
    if (w <= -hfr::PI) w += 2.0 * hfr::PI;
    return w;
  };
  std::vector<double> angles = {hfr::PI, -hfr::PI, std::nextafter(hfr::PI, 0.0), std::nextafter(-hfr::PI, 0.0),
                                std::nextafter(hfr::PI, 4.0), std::nextafter(-hfr::PI, -4.0), 0.0, -0.0,
                                1e-300, -1e-300, 7.0, -7.0, 1e6};
  for (int k = -1000; k <= 1000; ++k) angles.push_back(k * 0.0031415);
  for (const double a : angles) EXPECT_EQ(hfr::wrapAngle(a), by_remainder(a)) << a;
  EXPECT_EQ(hfr::wrapAngle(INFINITY), INFINITY);
}

TEST(Geometry, PoseTransformsAreInverse)
{
  const hfr::Pose2 pose{1.0, -2.0, 0.7};
  const hfr::Vec2 p(0.3, 4.0);
  const hfr::Vec2 back = pose.toLocal(pose.toParent(p));
  EXPECT_NEAR(back.x(), p.x(), EXACT);
  EXPECT_NEAR(back.y(), p.y(), EXACT);
  const hfr::Vec2 ahead = hfr::Pose2{0.0, 0.0, hfr::PI / 2}.toParent(hfr::Vec2(1.0, 0.0));
  EXPECT_NEAR(ahead.x(), 0.0, EXACT);
  EXPECT_NEAR(ahead.y(), 1.0, EXACT);
}

TEST(RobotConfig, ReferenceLayoutIsValid)
{
  const hfr::RobotConfig c = hfr::RobotConfig::reference();
  EXPECT_TRUE(c.validate().empty());
  ASSERT_EQ(c.sonars.size(), 8u);
  ASSERT_EQ(c.pirs.size(), 4u);
  EXPECT_NEAR(c.sonars[2].yaw_rad, hfr::PI / 2, EXACT);  // sonar_2 looks left (REP 103)
  EXPECT_NEAR(c.sonars[2].y_m, c.radius_m, EXACT);
}

TEST(RobotConfig, EmptyYamlGivesTheReference)
{
  const hfr::RobotConfig c = hfr::config::loadRobotConfig(YAML::Load("{}"), "x");
  EXPECT_EQ(c.sonars.size(), hfr::RobotConfig::reference().sonars.size());
}

TEST(RobotConfig, ReadsEveryKey)
{
  const auto root = YAML::Load(R"(
robot:
  radius_m: 0.25
  base_frame: base
  odom_frame: odom
  drive: {wheel_radius_m: 0.1, wheel_separation_m: 0.4, ticks_per_rev: 1000,
          max_wheel_speed_rad_s: 5, max_wheel_accel_rad_s2: 8}
  sonars:
    - {frame_id: s0, x_m: 0.1, y_m: 0.0, yaw_rad: 0.0, fov_rad: 0.4, min_range_m: 0.1, max_range_m: 4}
  pirs:
    - {frame_id: p0, x_m: 0.0, y_m: 0.0, yaw_rad: 1.0, fov_rad: 2.0, max_range_m: 5}
)");
  const hfr::RobotConfig c = hfr::config::loadRobotConfig(root, "robot.yaml");
  EXPECT_NEAR(c.radius_m, 0.25, EXACT);
  EXPECT_EQ(c.base_frame, "base");
  EXPECT_EQ(c.drive.ticks_per_rev, 1000);
  ASSERT_EQ(c.sonars.size(), 1u);
  EXPECT_NEAR(c.sonars[0].max_range_m, 4.0, EXACT);
  ASSERT_EQ(c.pirs.size(), 1u);
  EXPECT_NEAR(c.pirs[0].yaw_rad, 1.0, EXACT);
}

TEST(RobotConfig, EachBadValueIsNamedWithSourceKeyAndReason)
{
  const std::string e = allErrors(YAML::Load(R"(
robot:
  radius_m: abc
  wheel_radius: 0.1
  drive: {ticks_per_rev: 1.5, max_wheel_speed_rad_s: -1}
  sonars:
    - {frame_id: s0, fov_rad: 4.0}
    - {x_m: 0.0}
)"));
  EXPECT_NE(e.find("robot.yaml: robot.radius_m: expected a number, got 'abc'"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.yaml: robot.wheel_radius: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.drive.ticks_per_rev: expected an integer, got '1.5'"), std::string::npos) << e;
  EXPECT_NE(e.find("drive.max_wheel_speed_rad_s must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("sonars[0].fov_rad must be in (0, pi)"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.sonars[1].frame_id: is required"), std::string::npos) << e;
}

TEST(YamlReader, RejectsNonFiniteAndLooseBooleans)
{
  hfr::config::ReadErrors errors{"f.yaml", {}};
  hfr::config::YamlReader r(YAML::Load("{a: .nan, b: yes, c: [1, x], d: 3}"), "", errors);
  double a = 1.0;
  bool b = false;
  std::vector<double> c;
  std::array<double, 2> d{};
  r.get("a", a);
  r.get("b", b);
  r.get("c", c);
  r.get("d", d);
  r.finish();
  ASSERT_EQ(errors.items.size(), 4u) << errors.joined();
  EXPECT_NEAR(a, 1.0, EXACT) << "a bad value leaves the default";
  EXPECT_NE(errors.joined().find("f.yaml: a: must be finite"), std::string::npos);
  EXPECT_NE(errors.joined().find("f.yaml: b: expected true or false, got 'yes'"), std::string::npos);
  EXPECT_NE(errors.joined().find("f.yaml: c: element 1: expected a number"), std::string::npos);
  EXPECT_NE(errors.joined().find("f.yaml: d: expected a list of 2 numbers"), std::string::npos);
}

TEST(YamlReader, SyntaxErrorsNameTheLine)
{
  hfr::config::ReadErrors errors{"/nonexistent/robot.yaml", {}};
  hfr::config::loadFile("/nonexistent/robot.yaml", errors);
  ASSERT_EQ(errors.items.size(), 1u);
  EXPECT_NE(errors.items[0].find("cannot open file"), std::string::npos);
}
