// BoundaryFollower: which boundary the stuck escape follows, frame by frame.
#include "human_friendly_robot/control/boundary_follower.h"

#include "control_fixtures.h"

#include <gtest/gtest.h>

namespace hfr::control {
namespace {

using test::eightZones;
using test::put;

constexpr double R = 0.2;  // the reference robot's radius [m]

StuckParams followParams()
{
  StuckParams p;
  p.escape_speed_m_s = 0.5;
  p.follow_clearance_m = 0.3;
  p.follow_jump_m = 0.5;
  return p;
}

TEST(BoundaryFollower, GoesAlongAWallAtTheFollowingClearance)
{
  BoundaryFollower f(followParams(), R);
  Perception p = eightZones(0.0);
  // A wall on the right at exactly the following distance: straight along it.
  put(p, ZoneClass::OBJECT, R + 0.3, -PI / 2.0);
  Vec2 v = f.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  EXPECT_NEAR(v.x(), 0.5, 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
  EXPECT_TRUE(f.following());
  EXPECT_NEAR(f.pointOdom().y(), -(R + 0.3), 1e-9);

  // Farther from it: along and toward it; nearer: along and away.
  BoundaryFollower far(followParams(), R);
  put(p, ZoneClass::OBJECT, R + 0.45, -PI / 2.0);
  v = far.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  EXPECT_GT(v.x(), 0.0);
  EXPECT_LT(v.y(), 0.0);
  BoundaryFollower near(followParams(), R);
  put(p, ZoneClass::OBJECT, R + 0.1, -PI / 2.0);
  v = near.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  EXPECT_GT(v.x(), 0.0);
  EXPECT_GT(v.y(), 0.0);
  EXPECT_NEAR(v.norm(), 0.5, 1e-9);

  // The other side: the same wall on the left is followed the other way round.
  BoundaryFollower left(followParams(), R);
  Perception q = eightZones(0.0);
  put(q, ZoneClass::OBJECT, R + 0.3, PI / 2.0);
  v = left.velocity(Pose2{0.0, 0.0, 0.0}, q, -1, Vec2::UnitX());
  EXPECT_NEAR(v.x(), 0.5, 1e-9);
}

TEST(BoundaryFollower, KeepsTurningRoundAPointItNoLongerSees)
{
  BoundaryFollower f(followParams(), R);
  Perception p = eightZones(0.0);
  put(p, ZoneClass::OBJECT, R + 0.3, -PI / 2.0);  // a wall's end on the right, at (0, -0.5)
  f.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  // The robot has moved on and turned; the end falls between beams: nothing seen.
  const Pose2 later{0.5, -0.5, -PI / 2.0};
  const Vec2 v = f.velocity(later, eightZones(0.05), +1, Vec2::UnitX());
  EXPECT_NEAR(f.pointOdom().x(), 0.0, 1e-9);
  EXPECT_NEAR(f.pointOdom().y(), -0.5, 1e-9);
  // The end is still held, now on the right in base_link: the robot goes on round it.
  const Vec2 to_point = later.toLocal(f.pointOdom());
  EXPECT_NEAR(to_point.x(), 0.0, 1e-9);
  EXPECT_NEAR(to_point.y(), -0.5, 1e-9);
  EXPECT_NEAR(v.x(), 0.5, 1e-9);  // tangent: forward, at the following distance
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
}

TEST(BoundaryFollower, AFartherWallDoesNotTakeOverButOneTooNearDoes)
{
  BoundaryFollower f(followParams(), R);
  Perception p = eightZones(0.0);
  put(p, ZoneClass::OBJECT, 0.9, -PI / 2.0);  // the followed arm, on the right
  f.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  ASSERT_NEAR(f.pointOdom().y(), -0.9, 1e-9);

  // The room's wall on the left, a little nearer but 1.75 m from the arm: still the arm.
  Perception q = eightZones(0.05);
  put(q, ZoneClass::OBJECT, 0.85, PI / 2.0);
  f.velocity(Pose2{0.0, 0.0, 0.0}, q, +1, Vec2::UnitX());
  EXPECT_NEAR(f.pointOdom().y(), -0.9, 1e-9);

  // The arm seen nearer (the robot slid toward it): the point follows.
  put(q, ZoneClass::OBJECT, 0.8, -PI / 2.0);
  f.velocity(Pose2{0.0, 0.0, 0.0}, q, +1, Vec2::UnitX());
  EXPECT_NEAR(f.pointOdom().y(), -0.8, 1e-9);
  // The same arm seen farther (another beam's echo): the nearer point stays.
  Perception r = eightZones(0.075);
  put(r, ZoneClass::OBJECT, 0.95, -PI / 2.0);
  f.velocity(Pose2{0.0, 0.0, 0.0}, r, +1, Vec2::UnitX());
  EXPECT_NEAR(f.pointOdom().y(), -0.8, 1e-9);

  // Something ahead nearer than the following distance takes over (an inner corner).
  Perception c = eightZones(0.1);
  put(c, ZoneClass::UNKNOWN, R + 0.2, 0.0);
  f.velocity(Pose2{0.0, 0.0, 0.0}, c, +1, Vec2::UnitX());
  EXPECT_NEAR(f.pointOdom().x(), R + 0.2, 1e-9);
  EXPECT_NEAR(f.pointOdom().y(), 0.0, 1e-9);
}

TEST(BoundaryFollower, PeopleAndFreeZonesAreNotFollowedAndResetForgets)
{
  BoundaryFollower f(followParams(), R);
  Perception p = eightZones(0.0);
  put(p, ZoneClass::HUMAN, 0.5, 0.0);
  put(p, ZoneClass::FREE, 0.4, PI / 2.0);
  // Nothing to follow: the fallback direction is "toward the boundary".
  const Vec2 v = f.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  EXPECT_FALSE(f.following());
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
  EXPECT_NEAR(v.y(), 0.5, 1e-9);  // tangent to the left of it

  put(p, ZoneClass::OBJECT, 0.6, -PI / 2.0);
  f.velocity(Pose2{0.0, 0.0, 0.0}, p, +1, Vec2::UnitX());
  EXPECT_TRUE(f.following());
  f.reset();
  EXPECT_FALSE(f.following());
}

}  // namespace
}  // namespace hfr::control
