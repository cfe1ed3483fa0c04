// control::EchoHistory: where in its cone a small thing lies, from the
// echoes of the last seconds (a zone's echo bearing is its sonar's axis).
#include "control_fixtures.h"
#include "human_friendly_robot/control/echo_history.h"
#include "human_friendly_robot/control/walker_prediction.h"

#include <gtest/gtest.h>

namespace {

using hfr::Perception;
using hfr::Pose2;
using hfr::Vec2;
using hfr::control::EchoHistory;
using hfr::control::test::eightZones;
using hfr::control::test::robot;

constexpr double BODY_M = EchoHistory::BODY_RADIUS_M;

/// What fusion reports of a standing body centred at @p body_m (odom) seen
/// from @p pose: in the zone of the first sonar whose cone any of it is in,
/// on that sonar's axis, at the range of its nearest point.
Perception seen(const Pose2& pose, const Vec2& body_m, double stamp_s)
{
  Perception p = eightZones(stamp_s);
  const Vec2 local = pose.toLocal(body_m);
  for (std::size_t i = 0; i < robot().sonars.size(); ++i)
  {
    const hfr::SonarConfig& so = robot().sonars[i];
    const Vec2 d = local - Vec2(so.x_m, so.y_m);
    const double off = std::fabs(hfr::angleDiff(std::atan2(d.y(), d.x()), so.yaw_rad));
    if (off > 0.5 * so.fov_rad + std::asin(BODY_M / d.norm())) continue;
    const double along = d.norm() - BODY_M;  // the sonar's range
    const Vec2 echo = Vec2(so.x_m, so.y_m) + along * Vec2(std::cos(so.yaw_rad), std::sin(so.yaw_rad));
    p.zones[i].decision = hfr::ZoneClass::OBJECT;
    p.zones[i].range_m = echo.norm();
    p.zones[i].bearing_rad = std::atan2(echo.y(), echo.x());
    break;
  }
  return p;
}

/// Records the body from a robot at the origin turning by @p turn_rad over
/// 1 s, then asks where the front zone's echo lies; @p truth is the body's
/// bearing in base_link at the end.
double afterTurn(const Vec2& body_m, double turn_rad, double* truth)
{
  EchoHistory h(robot().sonars);
  Pose2 pose;
  const int steps = 20;
  for (int k = 0; k <= steps; ++k)
  {
    pose.yaw_rad = turn_rad * k / steps;
    h.record(pose, seen(pose, body_m, 0.05 * k), 0.05 * k);
  }
  const Perception last = seen(pose, body_m, 0.05 * steps);
  EXPECT_LT(last.zones[0].range_m, hfr::control::test::INF) << "the body must stay in the front cone";
  const Vec2 local = pose.toLocal(body_m);
  *truth = std::atan2(local.y(), local.x());
  return h.bearing(pose, last.zones[0].range_m * Vec2(1.0, 0.0));
}

TEST(EchoHistory, ATurnThatKeepsTheThingInItsConeTellsItsSide)
{
  // A body 0.25 rad left of the line at 1.5 m; the robot turns left by 0.45
  // rad and the body stays in the front cone, now 0.2 rad right of its axis:
  // the estimate must find it there, not on the axis.
  double truth = 0.0;
  const Vec2 left = 1.5 * Vec2(std::cos(0.25), std::sin(0.25));
  const double b = afterTurn(left, 0.45, &truth);
  EXPECT_NEAR(truth, -0.2, 1e-6);
  EXPECT_NEAR(b, truth, 0.06);
  // Mirrored.
  const Vec2 right(left.x(), -left.y());
  const double b_right = afterTurn(right, -0.45, &truth);
  EXPECT_NEAR(truth, 0.2, 1e-6);
  EXPECT_NEAR(b_right, truth, 0.06);
}

TEST(EchoHistory, AStraightApproachCannotTellTheSide)
{
  // Driving straight at a body 0.2 rad off the line: both sides fit alike,
  // so the echo's own bearing (the axis) is kept.
  EchoHistory h(robot().sonars);
  const Vec2 body = 2.0 * Vec2(std::cos(0.2), std::sin(0.2));
  Pose2 pose;
  for (int k = 0; k <= 20; ++k)
  {
    pose.x_m = 0.02 * k;
    h.record(pose, seen(pose, body, 0.05 * k), 0.05 * k);
  }
  const Perception last = seen(pose, body, 1.0);
  ASSERT_LT(last.zones[0].range_m, hfr::control::test::INF);
  EXPECT_DOUBLE_EQ(h.bearing(pose, last.zones[0].range_m * Vec2(1.0, 0.0)), 0.0);
  // Nothing recorded: the axis too.
  EchoHistory empty(robot().sonars);
  EXPECT_DOUBLE_EQ(empty.bearing(pose, Vec2(1.0, 0.0)), 0.0);
}

TEST(EchoHistory, AWallDrivenAlongFitsNoStandingBodyAndAPersonDoes)
{
  // Driving along x at 0.5 m/s for 1 s past a wall 0.9 m to the right, seen
  // by the right and front-right sonars, each at the range of the wall's
  // nearest point in its cone: no one standing disc gives both ranges as
  // the robot moves.
  const double wall_y_m = -0.9;
  auto wall = [&](const Pose2& pose, double stamp_s) {
    Perception p = hfr::control::test::eightZones(stamp_s);
    hfr::control::test::putWallBelow(p, pose, wall_y_m, {6, 7});
    return p;
  };
  const Vec2 body(2.0, -0.3);
  EchoHistory walls(robot().sonars), bodies(robot().sonars);
  Pose2 pose;
  const int steps = 20;
  for (int k = 0; k <= steps; ++k)
  {
    pose.x_m = 0.025 * k;
    walls.record(pose, wall(pose, 0.05 * k), 0.05 * k);
    bodies.record(pose, seen(pose, body, 0.05 * k), 0.05 * k);
  }
  const double now_s = 0.05 * steps;
  const hfr::ZoneReport z = wall(pose, now_s).zones[6];
  const Vec2 wall_echo = z.range_m * Vec2(std::cos(z.bearing_rad), std::sin(z.bearing_rad));
  const EchoHistory::Fit wall_fit = walls.fit(pose, wall_echo);
  EXPECT_GT(wall_fit.echoes, static_cast<std::size_t>(steps + 1));  // the front-right's near it too
  EXPECT_GT(wall_fit.cost_per_echo, hfr::control::PredictionParams{}.standing_max_fit_cost);
  EXPECT_LE(wall_fit.cost_per_echo, EchoHistory::MISS_COST);
  const Perception b = seen(pose, body, now_s);
  ASSERT_LT(b.zones[0].range_m, hfr::control::test::INF);
  const EchoHistory::Fit body_fit = bodies.fit(pose, b.zones[0].range_m * Vec2(1.0, 0.0));
  EXPECT_EQ(body_fit.echoes, static_cast<std::size_t>(steps + 1));
  EXPECT_LT(body_fit.cost_per_echo, 0.5);
  // Of the last frame only: the right sonar's one echo, a disc's.
  const EchoHistory::Fit last = walls.fit(pose, wall_echo, now_s);
  EXPECT_EQ(last.echoes, 1u);
  EXPECT_LT(last.cost_per_echo, 0.5);
  // Nothing recorded: no cost.
  EXPECT_EQ(EchoHistory(robot().sonars).fit(pose, wall_echo).echoes, 0u);
}

TEST(EchoHistory, OldEchoesAndTimeGoingBackAreDropped)
{
  EchoHistory h(robot().sonars);
  Pose2 pose;
  const Vec2 body(1.5, 0.0);
  h.record(pose, seen(pose, body, 0.0), 0.0);
  EXPECT_EQ(h.size(), 1u);
  h.record(pose, seen(pose, body, EchoHistory::KEEP_S + 0.1), EchoHistory::KEEP_S + 0.1);
  EXPECT_EQ(h.size(), 1u);  // the first is too old
  h.record(pose, seen(pose, body, 1.0), 1.0);
  EXPECT_EQ(h.size(), 1u);  // time went back: the later one is dropped
  h.reset();
  EXPECT_EQ(h.size(), 0u);
}

}  // namespace
