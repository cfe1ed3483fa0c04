// Contacts, no pass-through, and humans walking their paths.
#include "human_friendly_robot/sim/simulator.h"
#include "human_friendly_robot/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr double DT_S = 0.005;
constexpr double PATH_M = 0.01;       // a scripted walker loses at most one step at a waypoint
constexpr double PENETRATION_M = 1e-6;

Scenario base()
{
  Scenario s;
  s.name = "world_test";
  s.duration_s = 60.0;
  s.world_size_m = Vec2(8.0, 6.0);
  s.robot_start = Pose2{1.0, 3.0, 0.0};
  s.goal_m = Vec2(7.5, 5.5);
  s.goal_tolerance_m = 0.1;
  return s;
}

// base() with one scripted person walking from @p from_m to @p to_m (standing at speed 0).
Scenario withPerson(const Vec2& from_m, double speed_m_s, const Vec2& to_m)
{
  Scenario s = base();
  HumanSpec h;
  h.start_m = from_m;
  h.speed_m_s = speed_m_s;
  if (speed_m_s > 0.0) h.waypoints_m = {to_m};
  s.humans.push_back(h);
  return s;
}

ObstacleSpec box(const Vec2& c, const Vec2& size)
{
  ObstacleSpec o;
  o.type = ObstacleType::BOX;
  o.box = Box{c, size, 0.0};
  return o;
}

MotorCommand drive(double left, double right, int seq)
{
  MotorCommand c;
  c.seq = seq;
  c.left_rad_s = left;
  c.right_rad_s = right;
  c.enable = true;
  c.timeout_ms = 200;
  return c;
}

// Runs @p seconds, re-sending the same wheel speeds at every sensor frame.
void driveFor(Simulator& sim, double seconds, double left, double right, double* max_x = nullptr)
{
  static int seq = 0;
  const int64_t end = sim.timeUs() + std::llround(seconds * 1e6);
  while (sim.timeUs() < end)
  {
    sim.applyCommand(drive(left, right, ++seq));
    sim.runToNextSensorFrame();
    if (max_x) *max_x = std::max(*max_x, sim.robotPose().x_m);
  }
}

}  // namespace

TEST(Contact, DrivingIntoABoxStopsAtItsSurfaceAndCountsOneEvent)
{
  Scenario s = base();
  s.obstacles.push_back(box(Vec2(3.0, 3.0), Vec2(0.2, 2.0)));
  Simulator sim(s, RobotConfig::reference());
  double max_x = 0.0;
  driveFor(sim, 8.0, 12.0, 12.0, &max_x);  // full speed, pushing for seconds
  const double surface = 3.0 - 0.1 - sim.robotConfig().radius_m;
  EXPECT_LE(max_x, surface + PENETRATION_M);
  EXPECT_NEAR(sim.robotPose().x_m, surface, 1e-3);
  EXPECT_EQ(sim.metrics().obstacle_contacts, 1) << "one long push is one event";
  EXPECT_NEAR(sim.metrics().min_obstacle_clearance_m, 0.0, 1e-3);
  EXPECT_GT(sim.metrics().max_stall_s, 4.0);
}

TEST(Contact, ThinSegmentIsNeverCrossedAndRepeatedBumpsCount)
{
  Scenario s = base();
  ObstacleSpec seg;
  seg.type = ObstacleType::SEGMENT;
  seg.segment = Segment{Vec2(3.0, 1.0), Vec2(3.0, 5.0)};
  s.obstacles.push_back(seg);
  Simulator sim(s, RobotConfig::reference());
  double max_x = 0.0;
  driveFor(sim, 6.0, 12.0, 12.0, &max_x);
  driveFor(sim, 1.0, -6.0, -6.0);  // back off well beyond the release gap
  driveFor(sim, 4.0, 12.0, 12.0, &max_x);
  EXPECT_LE(max_x, 3.0 - sim.robotConfig().radius_m + PENETRATION_M);
  EXPECT_EQ(sim.metrics().obstacle_contacts, 2);
}

TEST(Contact, WallsHoldTheRobotInsideTheWorld)
{
  Scenario s = base();
  s.robot_start = Pose2{7.0, 3.0, 0.3};
  Simulator sim(s, RobotConfig::reference());
  double max_x = 0.0;
  driveFor(sim, 6.0, 12.0, 11.0, &max_x);
  EXPECT_LE(max_x, 8.0 - sim.robotConfig().radius_m + PENETRATION_M);
  EXPECT_GE(sim.metrics().obstacle_contacts, 1);
}

TEST(Contact, HumanWalkingIntoTheRobotIsOneContactAndNoOverlap)
{
  Scenario s = base();
  HumanSpec h;
  h.start_m = Vec2(4.0, 3.0);
  h.speed_m_s = 0.8;
  h.waypoints_m = {Vec2(1.0, 3.0)};  // pushes the robot 0.45 m, not into the wall
  s.humans.push_back(h);
  Simulator sim(s, RobotConfig::reference());
  double worst_overlap = 0.0;
  for (int k = 0; k < 200; ++k)  // 10 s, robot commanded to stand
  {
    sim.runToNextSensorFrame();
    const double gap = (sim.robotPose().position() - sim.world().humans()[0].position_m).norm() -
                       sim.robotConfig().radius_m - h.radius_m;
    worst_overlap = std::min(worst_overlap, gap);
  }
  EXPECT_EQ(sim.metrics().human_contacts, 1);
  EXPECT_EQ(sim.metrics().human_contacts_by_robot, 0) << "the person walked into a robot that stood";
  EXPECT_NEAR(sim.metrics().min_human_clearance_m, 0.0, 1e-9);
  EXPECT_GE(worst_overlap, -PENETRATION_M) << "the robot is pushed, never inside the person";
  EXPECT_GT(sim.metrics().time_within_0_45m_of_human_s, 0.0);
}

TEST(Contact, DrivingIntoAStandingPersonIsTheRobotsContact)
{
  const Vec2 ahead(1.6, 3.0);  // 0.15 m ahead of the robot's front
  Simulator sim(withPerson(ahead, 0.0, ahead), RobotConfig::reference());
  driveFor(sim, 2.0, 3.0, 3.0);  // 0.15 m/s
  driveFor(sim, 1.0, -6.0, -6.0);  // back off beyond the release gap
  driveFor(sim, 3.0, 6.0, 6.0);
  EXPECT_EQ(sim.metrics().human_contacts, 2);
  EXPECT_EQ(sim.metrics().human_contacts_by_robot, 2);
}

TEST(Contact, APersonWalkingIntoARobotThatBacksAwayIsNotTheRobots)
{
  Scenario s = withPerson(Vec2(5.0, 3.0), 0.8, Vec2(1.5, 3.0));
  s.robot_start = Pose2{3.0, 3.0, 0.0};
  Simulator sim(s, RobotConfig::reference());
  driveFor(sim, 4.0, -4.0, -4.0);  // backing off at 0.2 m/s, the person at 0.8
  EXPECT_EQ(sim.metrics().human_contacts, 1);
  EXPECT_EQ(sim.metrics().human_contacts_by_robot, 0);
}

TEST(Contact, HeadOnARobotThatDrivesMadeTheContactOneThatCreepsDidNot)
{
  for (const double wheel_rad_s : {6.0, 1.0})  // 0.3 / 0.05 m/s
  {
    Simulator sim(withPerson(Vec2(3.0, 3.0), 0.8, Vec2(0.5, 3.0)), RobotConfig::reference());
    driveFor(sim, 4.0, wheel_rad_s, wheel_rad_s);
    EXPECT_EQ(sim.metrics().human_contacts, 1) << wheel_rad_s;
    EXPECT_EQ(sim.metrics().human_contacts_by_robot, wheel_rad_s > 2.0 ? 1 : 0) << wheel_rad_s;
  }
}

TEST(Humans, ScriptedWalkerPausesAndLoops)
{
  Scenario s = base();
  HumanSpec h;
  h.start_m = Vec2(1.0, 1.0);
  h.speed_m_s = 1.0;
  h.waypoints_m = {Vec2(3.0, 1.0)};
  h.pause_s = 1.0;
  h.loop = true;
  s.humans.push_back(h);
  s.robot_start = Pose2{5.0, 4.0, 0.0};
  World w(s);
  auto walk = [&w](double seconds) {
    for (int k = 0; k < std::lround(seconds / DT_S); ++k) w.stepHumans(DT_S, Vec2(5.0, 4.0), 0.2);
  };
  walk(1.0);
  EXPECT_NEAR(w.humans()[0].position_m.x(), 2.0, PATH_M);
  EXPECT_NEAR(w.humans()[0].velocity_m_s.x(), 1.0, 1e-9);
  walk(1.5);  // t = 2.5: arrived at 2.0, standing
  EXPECT_NEAR(w.humans()[0].position_m.x(), 3.0, PATH_M);
  EXPECT_TRUE(w.humans()[0].standing);
  walk(1.0);  // t = 3.5: walking back since 3.0
  EXPECT_NEAR(w.humans()[0].position_m.x(), 2.5, PATH_M);
  EXPECT_NEAR(std::abs(w.humans()[0].heading_rad), PI, 1e-9);
  walk(3.0);  // t = 6.5: back at the start at 5.0, paused until 6.0, walking out again
  EXPECT_NEAR(w.humans()[0].position_m.x(), 1.5, 2 * PATH_M);
}

TEST(Humans, WalkerWithoutLoopStaysAtTheLastWaypoint)
{
  Scenario s = base();
  HumanSpec h;
  h.start_m = Vec2(1.0, 1.0);
  h.speed_m_s = 1.0;
  h.waypoints_m = {Vec2(2.0, 1.0), Vec2(2.0, 2.0)};
  s.humans.push_back(h);
  World w(s);
  for (int k = 0; k < 2000; ++k) w.stepHumans(DT_S, Vec2(6.0, 4.0), 0.2);
  EXPECT_NEAR((w.humans()[0].position_m - Vec2(2.0, 2.0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(w.humans()[0].standing);
}

TEST(Humans, ReactiveWalkerGivesWayToTheRobot)
{
  auto closest = [](bool reactive) {
    Scenario s = base();
    HumanSpec h;
    h.start_m = Vec2(6.0, 3.0);
    h.speed_m_s = 0.8;
    h.waypoints_m = {Vec2(0.5, 3.05)};
    h.reactive = reactive;
    s.humans.push_back(h);
    s.robot_start = Pose2{3.0, 3.0, 0.0};
    Simulator sim(s, RobotConfig::reference());
    for (int k = 0; k < 240; ++k) sim.runToNextSensorFrame();
    return std::make_pair(sim.metrics().min_human_clearance_m, sim.world().humans()[0].position_m.x());
  };
  const auto scripted = closest(false);
  const auto reactive = closest(true);
  EXPECT_NEAR(scripted.first, 0.0, 1e-9) << "a scripted walker bumps into the robot";
  EXPECT_GT(reactive.first, 0.05) << "a reactive one walks around it";
  EXPECT_LT(reactive.second, 2.0) << "and still gets past";
}
