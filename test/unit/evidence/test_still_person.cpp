// Fusion's still-person memory (TemporalParams::track_still_people) and the
// free-space grid behind it: a person who walked in and stopped stays HUMAN
// while the robot turns or drives round them; a wall a PIR's evidence
// reached does not; the memory lets go when the person leaves or the hold
// runs out.
#include "human_friendly_robot/evidence/free_space.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace hfr::evidence {
namespace {

constexpr double PERIOD_S = 0.05;
constexpr double INF = std::numeric_limits<double>::infinity();
constexpr double PERSON_RADIUS_M = 0.25;

/// What the sonars see: people (discs) and walls (lines x = wall_x_m), in odom.
struct World
{
  std::vector<Vec2> people;
  double wall_x_m = INF;  ///< a wall x = wall_x_m across the whole world, INF = none
};

/// Nearest hit across 7 rays of each sonar's cone, +inf beyond its range:
/// the same shape of reading as the simulator's.
SensorFrame see(const World& w, const Pose2& pose, double t_s, bool pir_front)
{
  const RobotConfig robot = RobotConfig::reference();
  SensorFrame f;
  f.stamp_s = t_s;
  f.odom_valid = true;
  f.odom_pose = pose;
  f.pir_triggered.assign(robot.pirs.size(), false);
  f.pir_triggered[0] = pir_front;
  for (const SonarConfig& s : robot.sonars)
  {
    const Vec2 o = pose.toParent(Vec2(s.x_m, s.y_m));
    double best = INF;
    for (int k = 0; k < 7; ++k)
    {
      const double a = pose.yaw_rad + s.yaw_rad + s.fov_rad * (k / 6.0 - 0.5);
      const Vec2 d(std::cos(a), std::sin(a));
      for (const Vec2& c : w.people)
      {
        const double along = (c - o).dot(d);
        const double off2 = (c - o).squaredNorm() - along * along;
        const double r2 = PERSON_RADIUS_M * PERSON_RADIUS_M;
        if (along > 0.0 && off2 <= r2) best = std::min(best, along - std::sqrt(r2 - off2));
      }
      if (std::isfinite(w.wall_x_m) && d.x() > 1e-6) best = std::min(best, (w.wall_x_m - o.x()) / d.x());
    }
    f.sonar_range_m.push_back(best <= s.max_range_m ? best : INF);
  }
  return f;
}

FusionParams tracking(bool on)
{
  FusionParams p;
  p.temporal.track_still_people = on;
  return p;
}

/// The zone holding the nearest echo within @p radius_m of @p where (odom).
const ZoneReport* zoneAt(const FusionOutput& out, const Pose2& pose, const Vec2& where, double radius_m)
{
  const ZoneReport* best = nullptr;
  double best_d = radius_m;
  for (const ZoneReport& z : out.perception.zones)
  {
    if (!std::isfinite(z.range_m)) continue;
    const Vec2 p = pose.toParent(z.range_m * Vec2(std::cos(z.bearing_rad), std::sin(z.bearing_rad)));
    const double d = (p - where).norm();
    if (d < best_d)
    {
      best = &z;
      best_d = d;
    }
  }
  return best;
}

/// The robot looks round (yaw -0.6 .. 0.6 rad) in an empty room for 2 s, so
/// that the sonars see the floor ahead free; a person walks in (PIR 0
/// triggered) and stops 1.4 m ahead; then, PIR silent, the robot turns
/// left by @p turn_rad over 2 s and waits @p wait_s.
struct Walk
{
  FusionOutput out;  ///< of the last frame
  Vec2 person;       ///< where the person stands, odom
  Pose2 pose;        ///< the robot's last pose
  double t = 0.0;    ///< the next frame's stamp
};

Walk walkInStopAndTurn(FusionCycle& cycle, double turn_rad, double wait_s)
{
  Walk walk;
  FusionOutput& out = walk.out;
  Vec2& person = walk.person;
  Pose2& pose = walk.pose;
  double& t = walk.t;
  World w;
  for (int k = 0; k < 40; ++k, t += PERIOD_S)
  {
    pose = Pose2{0.0, 0.0, 0.6 * std::sin(k * 0.16)};
    cycle.fuse(see(w, pose, t, false), out);
  }
  pose = Pose2{};
  for (int k = 0; k < 20; ++k, t += PERIOD_S)  // walks in from the left
  {
    person = Vec2(1.65, 0.6 * (1.0 - k / 19.0));
    w.people = {person};
    cycle.fuse(see(w, pose, t, true), out);
  }
  EXPECT_EQ(out.perception.zones[0].decision, ZoneClass::HUMAN);
  const int turn_frames = 40;
  for (int k = 1; k <= turn_frames; ++k, t += PERIOD_S)
  {
    pose = Pose2{0.0, 0.0, turn_rad * k / turn_frames};
    cycle.fuse(see(w, pose, t, false), out);
  }
  for (double waited = 0.0; waited < wait_s; waited += PERIOD_S, t += PERIOD_S)
    cycle.fuse(see(w, pose, t, false), out);
  return walk;
}

/// The zone seeing @p where in @p out is an object, not a still person.
void expectObjectAt(const FusionOutput& out, const Pose2& pose, const Vec2& where)
{
  const ZoneReport* z = zoneAt(out, pose, where, 0.6);
  ASSERT_NE(z, nullptr);
  EXPECT_FALSE(z->still_person);
  EXPECT_EQ(z->decision, ZoneClass::OBJECT);
}

TEST(StillPerson, APersonWhoStoppedStaysHumanWhileTheRobotTurns)
{
  // Turned by 0.8 rad the person lies in the front-right zone: the zone hold
  // (which follows one zone's range) has lost them, the odom anchor has not.
  for (const bool on : {true, false})
  {
    FusionCycle cycle(tracking(on), RobotConfig::reference());
    const Walk walk = walkInStopAndTurn(cycle, 0.8, 3.0);
    const FusionOutput& out = walk.out;
    const ZoneReport* z = zoneAt(out, walk.pose, walk.person, 0.6);
    ASSERT_NE(z, nullptr);
    SCOPED_TRACE(on ? "tracking" : "not tracking");
    if (on)
    {
      EXPECT_EQ(z->decision, ZoneClass::HUMAN);
      EXPECT_TRUE(z->still_person);
      ASSERT_TRUE(out.perception.nearest_human.valid);
    }
    else
    {
      EXPECT_NE(z->decision, ZoneClass::HUMAN);
      EXPECT_FALSE(z->still_person);
    }
  }
}

TEST(StillPerson, TheHoldRunsOutAfterStationaryHoldS)
{
  FusionParams params = tracking(true);
  params.temporal.stationary_hold_s = 3.0;
  FusionCycle cycle(params, RobotConfig::reference());
  const Walk walk = walkInStopAndTurn(cycle, 0.8, 3.0);  // 5 s after the last HUMAN
  expectObjectAt(walk.out, walk.pose, walk.person);
}

TEST(StillPerson, AWallThePirEvidenceReachedIsNotAPerson)
{
  // A wall 1.5 m ahead from the start (never seen free) while PIR 0 fires:
  // the front zone is decided HUMAN from evidence. Once the PIR is silent and
  // the robot has turned, the wall is an object, not a still person.
  FusionCycle cycle(tracking(true), RobotConfig::reference());
  World w;
  w.wall_x_m = 1.5;
  FusionOutput out;
  double t = 0.0;
  for (int k = 0; k < 20; ++k, t += PERIOD_S) cycle.fuse(see(w, Pose2{}, t, true), out);
  ASSERT_EQ(out.perception.zones[0].decision, ZoneClass::HUMAN);
  Pose2 pose;
  for (int k = 1; k <= 40; ++k, t += PERIOD_S)
  {
    pose = Pose2{0.0, 0.0, 0.6 * k / 40.0};
    cycle.fuse(see(w, pose, t, false), out);
  }
  for (int k = 0; k < 40; ++k, t += PERIOD_S) cycle.fuse(see(w, pose, t, false), out);
  for (const ZoneReport& z : out.perception.zones)
  {
    EXPECT_FALSE(z.still_person);
    EXPECT_NE(z.decision, ZoneClass::HUMAN);
  }
}

TEST(StillPerson, APersonWhoLeftIsForgotten)
{
  // Near the robot an anchor without an echo for still_person_release_frames
  // is dropped: something put down on the same spot later is an object.
  FusionCycle cycle(tracking(true), RobotConfig::reference());
  Walk walk = walkInStopAndTurn(cycle, 0.0, 1.0);
  World empty;
  for (int k = 0; k < 20; ++k, walk.t += PERIOD_S) cycle.fuse(see(empty, walk.pose, walk.t, false), walk.out);
  World box;
  box.people = {walk.person};  // same shape, PIR silent
  for (int k = 0; k < 20; ++k, walk.t += PERIOD_S) cycle.fuse(see(box, walk.pose, walk.t, false), walk.out);
  expectObjectAt(walk.out, walk.pose, walk.person);
}

TEST(StillPerson, NeedsOdometry)
{
  FusionCycle cycle(tracking(true), RobotConfig::reference());
  const Walk walk = walkInStopAndTurn(cycle, 0.0, 0.0);
  World w;
  w.people = {walk.person};
  FusionOutput out;
  SensorFrame f = see(w, walk.pose, walk.t, false);
  f.odom_valid = false;
  for (int k = 0; k < 3; ++k, f.stamp_s += PERIOD_S) cycle.fuse(f, out);
  for (const ZoneReport& z : out.perception.zones) EXPECT_FALSE(z.still_person);
}

TEST(StillPerson, AnOdometryJumpClearsTheMemory)
{
  // Anchors and free space are odom positions: after the odometry jumps they
  // stand for the wrong places, so they go, and diagnostics say so. Here an
  // echo lands on the old anchor (without the clearing it would be a still
  // person).
  FusionCycle cycle(tracking(true), RobotConfig::reference());
  Walk walk = walkInStopAndTurn(cycle, 0.8, 0.5);
  const Pose2 jumped{walk.pose.x_m + 0.6, walk.pose.y_m, walk.pose.yaw_rad};
  World w;
  w.people = {walk.person};
  SensorFrame f = see(w, jumped, walk.t, false);
  cycle.fuse(f, walk.out);
  EXPECT_TRUE(walk.out.diagnostics.odom_jump);
  EXPECT_FALSE(walk.out.diagnostics.describe().empty());
  for (const ZoneReport& z : walk.out.perception.zones) EXPECT_FALSE(z.still_person);
  f.stamp_s += PERIOD_S;
  cycle.fuse(f, walk.out);
  EXPECT_FALSE(walk.out.diagnostics.odom_jump);  // one report per jump
}

TEST(StillPerson, ParamsAreValidated)
{
  FusionParams p = tracking(true);
  EXPECT_TRUE(p.validate().empty());
  p.temporal.still_person_radius_m = 0.0;
  p.temporal.still_person_release_range_m = std::numeric_limits<double>::quiet_NaN();
  p.temporal.still_person_release_frames = 0;
  p.temporal.still_person_seen_free_s = -1.0;
  EXPECT_EQ(p.validate().size(), 4u);
}

// --- the free-space grid ---------------------------------------------------

std::vector<SonarReading> readings(double range0_m)
{
  std::vector<SonarReading> r(RobotConfig::reference().sonars.size());
  for (SonarReading& s : r) s = SonarReading{SonarReadingKind::FAULT, std::numeric_limits<double>::quiet_NaN()};
  r[0] = std::isfinite(range0_m) ? SonarReading{SonarReadingKind::ECHO, range0_m}
                                 : SonarReading{SonarReadingKind::NO_ECHO, INF};
  return r;
}

TEST(FreeSpaceMemory, FreeBeforeTheEchoNotBehindIt)
{
  const RobotConfig robot = RobotConfig::reference();
  FreeSpaceMemory m(0.2, 15.0, 0.3, 30.0, robot.sonars);
  // Sonar 0 (at x = 0.2, facing +x) every other frame: mark twice.
  m.mark(Pose2{}, readings(1.0), 0.0);
  m.mark(Pose2{}, readings(1.0), 0.05);
  EXPECT_GE(m.lastFree(Vec2(0.7, 0.0)), 0.0);
  EXPECT_EQ(m.lastFree(Vec2(1.3, 0.0)), -INF);  // the echo and what is behind it
  EXPECT_EQ(m.lastFree(Vec2(0.7, 1.0)), -INF);  // outside the cone
  EXPECT_EQ(m.lastFree(Vec2(40.0, 0.0)), -INF);  // outside the grid
}

TEST(FreeSpaceMemory, ALostEchoDoesNotSeeThroughAWall)
{
  const RobotConfig robot = RobotConfig::reference();
  FreeSpaceMemory m(0.2, 15.0, 0.3, 30.0, robot.sonars);
  for (int k = 0; k < 2; ++k) m.mark(Pose2{}, readings(1.0), 0.05 * k);
  for (int k = 2; k < 4; ++k) m.mark(Pose2{}, readings(INF), 0.05 * k);  // a dropout
  EXPECT_EQ(m.lastFree(Vec2(1.3, 0.0)), -INF);
  EXPECT_EQ(m.lastFree(Vec2(2.2, 0.0)), -INF);
  // Long after the last echo the beam is believed again.
  for (int k = 0; k < 2; ++k) m.mark(Pose2{}, readings(INF), 40.0 + 0.05 * k);
  EXPECT_GE(m.lastFree(Vec2(2.2, 0.0)), 40.0);
}

TEST(FreeSpaceMemory, StartsAfreshWhenTheRobotLeavesTheGrid)
{
  const RobotConfig robot = RobotConfig::reference();
  FreeSpaceMemory m(0.2, 4.0, 0.3, 30.0, robot.sonars);
  for (int k = 0; k < 2; ++k) m.mark(Pose2{}, readings(INF), 0.05 * k);
  ASSERT_GE(m.lastFree(Vec2(1.0, 0.0)), 0.0);
  for (int k = 0; k < 2; ++k) m.mark(Pose2{3.0, 0.0, 0.0}, readings(INF), 1.0 + 0.05 * k);
  EXPECT_EQ(m.lastFree(Vec2(1.0, 0.0)), -INF);  // forgotten with the old grid
  EXPECT_GE(m.lastFree(Vec2(4.0, 0.0)), 1.0);
}

TEST(FreeSpaceMemory, AGridSmallerThanTheSonarsReachMarksOnlyItsOwnCells)
{
  // Sonar 0's rays reach 3.2 m, beyond this grid's 1.6 m: mark() must test
  // each sample against the grid's bounds (the big grids skip that).
  const RobotConfig robot = RobotConfig::reference();
  FreeSpaceMemory m(0.2, 1.6, 0.3, 30.0, robot.sonars);
  for (int k = 0; k < 2; ++k) m.mark(Pose2{}, readings(INF), 0.05 * k);
  EXPECT_GE(m.lastFree(Vec2(1.0, 0.0)), 0.0);
  EXPECT_GE(m.lastFree(Vec2(1.5, 0.0)), 0.0);
  EXPECT_EQ(m.lastFree(Vec2(2.5, 0.0)), -INF);  // outside the grid
  EXPECT_EQ(m.lastFree(Vec2(-1.1, 0.3)), -INF);  // behind the sonar (where a row overflowing +x would land)
}

}  // namespace
}  // namespace hfr::evidence
