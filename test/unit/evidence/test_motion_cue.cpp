// The motion cue: static things never look moving whatever the robot does; a
// person closing in does; and what it changes in the fusion cycle.
#include "human_friendly_robot/evidence/fusion_cycle.h"
#include "human_friendly_robot/evidence/motion_cue.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace hfr::evidence {
namespace {

constexpr double PERIOD_S = 0.05;
constexpr double INF = std::numeric_limits<double>::infinity();

MotionCueParams enabled()
{
  MotionCueParams p;
  p.enabled = true;
  return p;
}

/// Nearest hit of sonar @p s (at base_link pose @p pose in the world) on the
/// line y = @p wall_y_m, over 61 rays across the cone, like a real sonar; +inf
/// beyond max range.
double rangeToWall(const SonarConfig& s, const Pose2& pose, double wall_y_m)
{
  const Vec2 o = pose.toParent(Vec2(s.x_m, s.y_m));
  double best = INF;
  for (int k = 0; k <= 60; ++k)
  {
    const double a = pose.yaw_rad + s.yaw_rad - 0.5 * s.fov_rad + s.fov_rad * k / 60.0;
    const double dy = std::sin(a);
    if (std::fabs(dy) < 1e-9) continue;
    const double t = (wall_y_m - o.y()) / dy;
    if (t > 0.0) best = std::min(best, t);
  }
  return best < s.max_range_m ? best : INF;
}

/// Nearest hit of sonar @p s on a disc (a person) of radius @p r_m at @p c_m.
double rangeToDisc(const SonarConfig& s, const Pose2& pose, const Vec2& c_m, double r_m)
{
  const Vec2 o = pose.toParent(Vec2(s.x_m, s.y_m));
  double best = INF;
  for (int k = 0; k <= 60; ++k)
  {
    const double a = pose.yaw_rad + s.yaw_rad - 0.5 * s.fov_rad + s.fov_rad * k / 60.0;
    const Vec2 d(std::cos(a), std::sin(a));
    const Vec2 oc = c_m - o;
    const double along = oc.dot(d);
    const double h2 = oc.squaredNorm() - along * along;
    if (along <= 0.0 || h2 > r_m * r_m) continue;
    best = std::min(best, along - std::sqrt(r_m * r_m - h2));
  }
  return best < s.max_range_m ? best : INF;
}

std::vector<SonarReading> read(const RobotConfig& robot, const std::vector<double>& ranges)
{
  std::vector<SonarReading> r;
  for (std::size_t i = 0; i < ranges.size(); ++i) r.push_back(classifySonar(ranges[i], true, robot.sonars[i]));
  return r;
}

TEST(MotionCue, WallsNeverMoveWhateverTheRobotDoes)
{
  const RobotConfig robot = RobotConfig::reference();
  // Drive along a wall, then curve towards it and turn on the spot: every
  // echo comes from the wall, so none may be MOVING. Range noise as in the
  // simulator (1 cm) and 1 % dropouts (no echo) are included.
  // Also with the approach test alone (the arc test made unpassable).
  for (const bool approach_only : {false, true})
  for (unsigned seed = 1; seed <= 10; ++seed)
  {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::bernoulli_distribution dropout(0.01);
  MotionCueParams params = enabled();
  params.approach = approach_only;
  if (approach_only) params.min_free_cones = 1000;
  MotionCue cue(params, robot.sonars);
  Pose2 pose{0.0, 0.0, 0.1 * seed - 0.5};  // different approach angles
  int echoes = 0;
  for (int k = 0; k < 200; ++k)
  {
    const double t = k * PERIOD_S;
    const double v = k < 150 ? 0.5 : 0.0;
    const double w = k < 60 ? 0.0 : (k < 150 ? -0.4 : 1.5);
    pose.x_m += v * PERIOD_S * std::cos(pose.yaw_rad);
    pose.y_m += v * PERIOD_S * std::sin(pose.yaw_rad);
    pose.yaw_rad += w * PERIOD_S;
    std::vector<double> ranges;
    for (const SonarConfig& s : robot.sonars)
    {
      double r = rangeToWall(s, pose, -1.0);
      if (std::isfinite(r)) r += noise(rng);
      ranges.push_back(dropout(rng) ? INF : r);
    }
    cue.update(t, true, pose, read(robot, ranges));
    if (pose.y_m < -0.7) break;  // about to touch the wall
    for (std::size_t i = 0; i < robot.sonars.size(); ++i)
    {
      if (!std::isfinite(ranges[i])) continue;
      ++echoes;
      EXPECT_FALSE(cue.moving(i)) << "seed " << seed << ", sonar " << i << " at t = " << t << " s"
                                  << (approach_only ? ", approach test" : "");
    }
  }
  EXPECT_GT(echoes, 100) << "seed " << seed;  // the wall was seen throughout
  }
}

TEST(MotionCue, APersonWalkingTowardsTheRobotMoves)
{
  const RobotConfig robot = RobotConfig::reference();
  MotionCue cue(enabled(), robot.sonars);
  const Pose2 pose;  // robot standing still
  bool moving_seen = false;
  int first_moving = -1;
  for (int k = 0; k < 30; ++k)
  {
    const Vec2 person(2.5 - 0.6 * k * PERIOD_S, 0.05);  // 0.6 m/s head-on
    std::vector<double> ranges;
    for (const SonarConfig& s : robot.sonars) ranges.push_back(rangeToDisc(s, pose, person, 0.25));
    ASSERT_TRUE(std::isfinite(ranges[0]));
    cue.update(k * PERIOD_S, true, pose, read(robot, ranges));
    if (cue.moving(0) && first_moving < 0) first_moving = k;
    moving_seen = moving_seen || cue.moving(0);
  }
  EXPECT_TRUE(moving_seen);
  // 0.06 m of free margin at 0.6 m/s, and two earlier frames: a few frames.
  EXPECT_GE(first_moving, 2);
  EXPECT_LE(first_moving, 6);
}

TEST(MotionCue, AnEchoClosingFasterThanTheRobotDrivesMoves)
{
  // The robot drives at 0.4 m/s at a person walking at it at 0.5 m/s, with
  // 1 cm range noise; only the approach test can pass (the arc test is made
  // unpassable). A wall the robot drives at the same way is not moving.
  const RobotConfig robot = RobotConfig::reference();
  for (const bool approach : {true, false})
    for (const bool person : {true, false})
    {
      std::mt19937 rng(3);
      std::normal_distribution<double> noise(0.0, 0.01);
      MotionCueParams params = enabled();
      params.approach = approach;
      params.min_free_cones = 1000;
      MotionCue cue(params, robot.sonars);
      Pose2 pose;
      int first_moving = -1;
      for (int k = 0; k < 30; ++k)
      {
        pose.x_m = 0.4 * k * PERIOD_S;
        const Vec2 body(3.0 - 0.5 * k * PERIOD_S, 0.05);
        std::vector<double> ranges;
        for (const SonarConfig& s : robot.sonars)
          ranges.push_back(person ? rangeToDisc(s, pose, body, 0.25)
                                  : rangeToWall(s, Pose2{-pose.y_m, pose.x_m, PI / 2.0}, 3.0));
        ASSERT_TRUE(std::isfinite(ranges[0]));
        ranges[0] += noise(rng);
        cue.update(k * PERIOD_S, true, pose, read(robot, ranges));
        if (cue.moving(0) && first_moving < 0) first_moving = k;
      }
      SCOPED_TRACE(std::string(approach ? "approach test" : "no approach test") + (person ? ", person" : ", wall"));
      if (approach && person)
      {
        EXPECT_GE(first_moving, 3);  // three steps of history at least
        EXPECT_LE(first_moving, 6);  // 0.08 m beyond the robot's own 0.02 m per frame
      }
      else
      {
        EXPECT_EQ(first_moving, -1);
      }
    }
}

TEST(MotionCue, NothingMovesWithoutOdometryOrWhenDisabled)
{
  const RobotConfig robot = RobotConfig::reference();
  MotionCue with(enabled(), robot.sonars);
  MotionCue off(MotionCueParams{}, robot.sonars);
  const Pose2 pose;
  for (int k = 0; k < 20; ++k)
  {
    const Vec2 person(2.5 - 0.6 * k * PERIOD_S, 0.0);
    std::vector<double> ranges;
    for (const SonarConfig& s : robot.sonars) ranges.push_back(rangeToDisc(s, pose, person, 0.25));
    const bool odom = k != 12;  // one frame without odometry clears the history
    with.update(k * PERIOD_S, odom, pose, read(robot, ranges));
    off.update(k * PERIOD_S, true, pose, read(robot, ranges));
    EXPECT_FALSE(off.moving(0));
    if (k >= 12 && k <= 13)
    {
      EXPECT_FALSE(with.moving(0)) << "k = " << k;  // no history yet
    }
  }
  EXPECT_TRUE(with.moving(0));  // the history rebuilt after the gap
}

TEST(MotionCue, ParamsNameEveryBadField)
{
  MotionCueParams p;
  p.history_s = 0.0;
  p.max_history_frames = 0;
  p.free_margin_m = -0.1;
  p.arc_samples = 4;
  p.min_free_cones = 0;
  p.hold_s = std::nan("");
  p.hold_range_tolerance_m = 0.0;
  const std::vector<std::string> e = p.validate("motion.");
  ASSERT_EQ(e.size(), 7u);
  EXPECT_NE(e[0].find("motion.history_s"), std::string::npos);
  EXPECT_NE(e[3].find("motion.arc_samples must be odd"), std::string::npos);
  EXPECT_TRUE(MotionCueParams{}.validate("").empty());
}

// A person walks towards the front sonar while a wall stands 0.9 m to the
// front-left (sonar 1): PIR 0 sees both zones. With the cue only the
// person's zone is HUMAN; without it the wall's becomes HUMAN too.
TEST(MotionCue, FusionGivesTheTriggeredPirsEvidenceToTheMovingEcho)
{
  const RobotConfig robot = RobotConfig::reference();
  FusionParams with;
  with.motion.enabled = true;
  FusionCycle cue(with, robot);
  FusionCycle plain(FusionParams{}, robot);
  FusionOutput a, b;
  // 2.5 s: the wall's human evidence from the first frames, before the
  // person's echo could be seen to move, fades with the memory (tau 1 s).
  for (int k = 0; k < 50; ++k)
  {
    SensorFrame f;
    f.stamp_s = k * PERIOD_S;
    f.sonar_range_m.assign(8, INF);
    f.sonar_range_m[0] = 2.4 - 0.6 * k * PERIOD_S;
    f.sonar_range_m[1] = 0.9;
    f.pir_triggered = {true, false, false, false};
    f.odom_valid = true;  // robot standing at the odom origin
    cue.fuse(f, a);
    plain.fuse(f, b);
  }
  EXPECT_TRUE(a.zones[0].moving_echo);
  EXPECT_FALSE(a.zones[1].moving_echo);
  EXPECT_EQ(a.perception.zones[0].decision, ZoneClass::HUMAN);
  EXPECT_NE(a.perception.zones[1].decision, ZoneClass::HUMAN);
  EXPECT_EQ(b.perception.zones[0].decision, ZoneClass::HUMAN);
  EXPECT_EQ(b.perception.zones[1].decision, ZoneClass::HUMAN);
}

}  // namespace
}  // namespace hfr::evidence
