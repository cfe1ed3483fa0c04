// Eq. (6)-(10) against values computed by hand, and the turning-side memory.
#include "human_friendly_robot/control/vpf_terms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using hfr::PI;
using hfr::Vec2;
using namespace hfr::control;

namespace {

constexpr double EQ_TOL = 1e-9;  // closed-form values, double arithmetic only

}  // namespace

TEST(VpfTerms, GoalDistanceIsEq6)
{
  // sqrt(3^2 + 4^2) = 5
  EXPECT_NEAR(goalDistance(Vec2(1.0, -1.0), Vec2(4.0, 3.0)), 5.0, EQ_TOL);
  EXPECT_NEAR(goalDistance(Vec2(2.0, 2.0), Vec2(2.0, 2.0)), 0.0, EQ_TOL);
}

TEST(VpfTerms, AttractiveSpeedIsEq7)
{
  // 2 * 0.5 * (1 - e^-1) = 0.632120558828558 at d_goal = g_rad = 0.4
  EXPECT_NEAR(attractiveSpeed(0.4, 0.5, 0.4), 0.632120558828558, EQ_TOL);
  // 2 * 0.5 * (1 - e^-2) = 0.864664716763387
  EXPECT_NEAR(attractiveSpeed(0.8, 0.5, 0.4), 0.864664716763387, EQ_TOL);
  // far away it tends to 2 V_mr; at the goal it is zero
  EXPECT_NEAR(attractiveSpeed(100.0, 0.5, 0.4), 1.0, EQ_TOL);
  EXPECT_NEAR(attractiveSpeed(0.0, 0.5, 0.4), 0.0, EQ_TOL);
  EXPECT_NEAR(attractiveSpeed(-1.0, 0.5, 0.4), 0.0, EQ_TOL);
}

TEST(VpfTerms, AttractiveVelocityPointsAtTheGoal)
{
  const Vec2 v = attractiveVelocity(Vec2(0.0, 0.8), 0.5, 0.4);
  EXPECT_NEAR(v.x(), 0.0, EQ_TOL);
  EXPECT_NEAR(v.y(), 0.864664716763387, EQ_TOL);
  EXPECT_NEAR(attractiveVelocity(Vec2::Zero(), 0.5, 0.4).norm(), 0.0, EQ_TOL);
}

TEST(VpfTerms, RepulsiveSpeedIsEq8Eq9Eq10)
{
  // eq. 8: 0.5 / 0.3 * e^(-0.3 / 0.4) = 0.787277587901691
  EXPECT_NEAR(repulsiveSpeed(0.5, 0.3, 0.4, 0.02), 0.787277587901691, EQ_TOL);
  // eq. 9: 0.7 / 0.3 * e^(-0.75) = 1.102188623062368
  EXPECT_NEAR(repulsiveSpeed(0.7, 0.3, 0.4, 0.02), 1.102188623062368, EQ_TOL);
  // closer is stronger: the paper's "sustained increase"
  EXPECT_GT(repulsiveSpeed(0.5, 0.2, 0.4, 0.02), repulsiveSpeed(0.5, 0.3, 0.4, 0.02));
  // clamped at min_distance: 0.5 / 0.02 * e^(-0.05) = 23.780735612517850
  EXPECT_NEAR(repulsiveSpeed(0.5, 0.0, 0.4, 0.02), 23.78073561251785, EQ_TOL);
  EXPECT_NEAR(repulsiveSpeed(0.5, -0.1, 0.4, 0.02), 23.78073561251785, EQ_TOL);
  EXPECT_NEAR(repulsiveSpeed(0.5, std::numeric_limits<double>::infinity(), 0.4, 0.02), 0.0, EQ_TOL);
  EXPECT_TRUE(std::isnan(repulsiveSpeed(0.5, std::nan(""), 0.4, 0.02)));
}

TEST(VpfTerms, RepulsivePointsAwayAndRotationalIsTangential)
{
  const double m = 0.787277587901691;  // eq. 8 at 0.3 m
  // obstacle straight ahead: pushed straight back
  const Vec2 rep = repulsiveVelocity(0.5, 0.3, 0.0, 0.4, 0.02);
  EXPECT_NEAR(rep.x(), -m, EQ_TOL);
  EXPECT_NEAR(rep.y(), 0.0, EQ_TOL);
  // eq. 10 with side +1: counter-clockwise of the obstacle direction (to the left)
  const Vec2 rot_left = rotationalVelocity(0.5, 0.3, 0.0, 0.4, 0.02, +1);
  EXPECT_NEAR(rot_left.x(), 0.0, EQ_TOL);
  EXPECT_NEAR(rot_left.y(), m, EQ_TOL);
  const Vec2 rot_right = rotationalVelocity(0.5, 0.3, 0.0, 0.4, 0.02, -1);
  EXPECT_NEAR(rot_right.y(), -m, EQ_TOL);
  EXPECT_NEAR(rotationalVelocity(0.5, 0.3, 0.0, 0.4, 0.02, 0).norm(), 0.0, EQ_TOL);
  // obstacle on the left (bearing +90 deg): pushed to the right
  const Vec2 rep_left = repulsiveVelocity(0.5, 0.3, PI / 2.0, 0.4, 0.02);
  EXPECT_NEAR(rep_left.x(), 0.0, EQ_TOL);
  EXPECT_NEAR(rep_left.y(), -m, EQ_TOL);
}

TEST(VpfTerms, GoalSideIsTheCrossProduct)
{
  // obstacle ahead, goal ahead-left: positive (goal counter-clockwise of obstacle)
  EXPECT_NEAR(goalSide(0.0, Vec2(1.0, 1.0)), std::sqrt(0.5), EQ_TOL);
  EXPECT_NEAR(goalSide(0.0, Vec2(1.0, -1.0)), -std::sqrt(0.5), EQ_TOL);
  // human ahead-left (30 deg), goal ahead: the goal lies clockwise of it
  EXPECT_NEAR(goalSide(PI / 6.0, Vec2(3.0, 0.0)), -0.5, EQ_TOL);
  EXPECT_NEAR(goalSide(0.0, Vec2::Zero()), 0.0, EQ_TOL);
}

TEST(VpfTerms, RotationSideHasHysteresis)
{
  RotationSide side;
  const double hysteresis = 0.26, memory_s = 1.0;
  // goal slightly left of an obstacle ahead: turn counter-clockwise (goal side)
  EXPECT_EQ(side.select(0.0, 0.0, Vec2(1.0, 0.1), hysteresis, memory_s), 1);
  // goal drifts slightly right: inside the hysteresis, keep the side (no chatter)
  EXPECT_EQ(side.select(0.05, 0.0, Vec2(1.0, -0.1), hysteresis, memory_s), 1);
  EXPECT_EQ(side.select(0.10, 0.0, Vec2(1.0, 0.05), hysteresis, memory_s), 1);
  EXPECT_EQ(side.select(0.15, 0.0, Vec2(1.0, -0.2), hysteresis, memory_s), 1);
  // goal clearly right (sin 45 deg > 0.26): switch
  EXPECT_EQ(side.select(0.20, 0.0, Vec2(1.0, -1.0), hysteresis, memory_s), -1);
  // unused for longer than the memory: chosen afresh toward the goal
  EXPECT_EQ(side.select(5.0, 0.0, Vec2(1.0, 0.1), hysteresis, memory_s), 1);
  // time going backwards forgets too
  EXPECT_EQ(side.select(5.05, 0.0, Vec2(1.0, -1.0), hysteresis, memory_s), -1);
  EXPECT_EQ(side.select(1.0, 0.0, Vec2(1.0, 0.1), hysteresis, memory_s), 1);
  // exact tie: counter-clockwise
  side.reset();
  EXPECT_EQ(side.select(0.0, 0.0, Vec2(2.0, 0.0), hysteresis, memory_s), 1);
}

TEST(VpfTerms, DefaultFieldParamsAreThePapersAndValid)
{
  const FieldParams f;
  EXPECT_NEAR(f.goal_radius_m, 0.4, EQ_TOL);   // g_rad
  EXPECT_NEAR(f.obstacle_gain, 0.5, EQ_TOL);   // eq. 8
  EXPECT_NEAR(f.human_gain, 0.7, EQ_TOL);      // eq. 9
  EXPECT_NEAR(f.rotation_gain, 0.5, EQ_TOL);   // eq. 10
  EXPECT_TRUE(f.validate().empty());
  FieldParams bad;
  bad.goal_radius_m = -1.0;
  bad.human_gain = 0.3;  // below the obstacle gain: humans would lose priority
  bad.obstacle_zone.half_angle_rad = 4.0;
  EXPECT_EQ(bad.validate().size(), 3u);
}
