// The APF baseline (Khatib 1986): field values, limits and refusals, and the
// new VPF switches used by the benchmark (human_priority, governor options).
#include "human_friendly_robot/control/apf_controller.h"
#include "human_friendly_robot/control/vpf_controller.h"

#include "control_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using hfr::PI;
using hfr::Vec2;
using namespace hfr::control;
using hfr::control::test::at;
using hfr::control::test::CMD_TOL;
using hfr::control::test::DT_S;
using hfr::control::test::EQ_TOL;
using hfr::control::test::INF;
using hfr::control::test::robot;
using hfr::control::test::eightZones;
using hfr::control::test::put;

TEST(Unit, ApfRepulsionIsKhatibsFormula)
{
  const ApfParams p;
  // 0.05 (1/0.5 - 1/1.0) / 0.25 = 0.2
  EXPECT_NEAR(apfRepulsiveSpeed(p, 0.5), 0.2, EQ_TOL);
  EXPECT_NEAR(apfRepulsiveSpeed(p, 1.0), 0.0, EQ_TOL);  // at rho_0
  EXPECT_NEAR(apfRepulsiveSpeed(p, 2.0), 0.0, EQ_TOL);  // beyond
  EXPECT_NEAR(apfRepulsiveSpeed(p, INF), 0.0, EQ_TOL);
  // clamped at min_distance_m: 0.05 (1/0.02 - 1) / 0.0004 = 6125
  EXPECT_NEAR(apfRepulsiveSpeed(p, 0.0), 6125.0, 1e-6);
}

TEST(Unit, ApfAttractsCappedAndRepelsFromEveryEcho)
{
  ApfController c(ApfParams(), robot());
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::OBJECT, 0.7, PI / 2.0);   // left, clearance 0.5
  put(p, hfr::ZoneClass::HUMAN, 0.7, -PI / 2.0);   // right: a human is just an obstacle
  const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), p, 0.0);
  EXPECT_EQ(out.status, NavStatus::MOVING);
  EXPECT_NEAR(out.terms.v_a.x(), ApfParams().max_attraction_m_s, EQ_TOL);  // k_att * 5 m capped
  EXPECT_NEAR(out.terms.v_rep.norm(), 0.0, EQ_TOL);                          // equal and opposite
  put(p, hfr::ZoneClass::FREE, INF, -PI / 2.0);
  ApfController c2(ApfParams(), robot());
  const VpfOutput one = c2.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), p, 0.0);
  EXPECT_NEAR(one.terms.v_rep.y(), -0.2, EQ_TOL);  // pushed to the right, away from the left echo
  EXPECT_NEAR(one.obstacle_clearance_m, 0.5, EQ_TOL);
}

TEST(Unit, ApfRespectsLimitsGoalToleranceAndRefusals)
{
  ApfController c(ApfParams(), robot());
  double t = 0.0;
  VpfOutput out;
  for (int i = 0; i < 60; ++i, t += DT_S) out = c.step(at(0.0, 0.0, 0.0, t), Vec2(5.0, 0.0), eightZones(t), t);
  EXPECT_NEAR(out.v_m_s, ApfParams().limits.max_speed_m_s, CMD_TOL);
  EXPECT_GE(out.v_m_s, 0.0);
  out = c.step(at(4.95, 0.0, 0.0, t), Vec2(5.0, 0.0), eightZones(t), t);
  EXPECT_EQ(out.status, NavStatus::GOAL_REACHED);
  EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
  hfr::Perception untrusted = eightZones(t);
  untrusted.trusted = false;
  out = c.step(at(0.0, 0.0, 0.0, t), Vec2(5.0, 0.0), untrusted, t);
  EXPECT_EQ(out.reason, StopReason::UNTRUSTED_PERCEPTION);
  out = c.step(at(0.0, 0.0, 0.0, t - 1.0), Vec2(5.0, 0.0), eightZones(t), t);
  EXPECT_EQ(out.reason, StopReason::STALE_INPUT);
  EXPECT_EQ(c.step(at(0.0, 0.0, 0.0, t), std::nullopt, eightZones(t), t).status, NavStatus::IDLE);
}

TEST(Unit, ApfParamsValidateEveryProblem)
{
  ApfParams p;
  EXPECT_TRUE(p.validate().empty());
  p.attraction_gain_1_s = 0.0;
  p.influence_m = -1.0;
  p.repulsion_gain_m3_s = std::nan("");
  p.goal_tolerance_m = 0.0;
  p.limits.max_speed_m_s = 0.0;
  EXPECT_EQ(p.validate().size(), 5u);
  EXPECT_THROW(ApfController(p, robot()), std::invalid_argument);
}

TEST(Unit, VpfWithoutHumanPriorityTreatsHumansAsObstacles)
{
  VpfParams params;
  params.human_priority = false;
  VpfController c(params, robot());
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, 0.4, 0.5);  // in A0 with priority
  const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), p, 0.0);
  EXPECT_EQ(out.vpf_case, VpfCase::OBSTACLE);
  EXPECT_NEAR(out.terms.v_rep_human.norm(), 0.0, EQ_TOL);
  // eq. 8 with the obstacle gain: 0.5 / 0.2 e^-0.5
  EXPECT_NEAR(out.terms.v_rep.norm(), 0.5 / 0.2 * std::exp(-0.5), EQ_TOL);
  EXPECT_NE(out.speed_cap.cause, SpeedLimitCause::HUMAN_SEPARATION);
}

TEST(Unit, GovernorShapedAttractionNeverPullsTowardAHumanFasterThanTheCap)
{
  VpfParams params;
  params.governor.shape_attraction = true;
  for (double clearance = 0.1; clearance <= 2.5; clearance += 0.1)
  {
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + clearance, 0.3);
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 0.0);
    const double toward = out.terms.v_a.dot(bearingUnit(0.3));
    EXPECT_LE(toward, maxApproachSpeed(params.governor, clearance) + EQ_TOL) << "clearance " << clearance;
  }
}

TEST(Unit, GovernorObstacleStopLetsTheRobotStopShortOfAnObstacle)
{
  const GovernorParams g;
  for (double clearance = 0.0; clearance <= 2.0; clearance += 0.05)
  {
    const double u = maxObstacleApproachSpeed(g, clearance);
    // reaction travel plus braking distance fit in the gap minus the margin
    EXPECT_LE(u * g.reaction_time_s + u * u / (2.0 * g.braking_decel_m_s2),
              std::max(0.0, clearance - g.obstacle_margin_m) + EQ_TOL);
  }
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::OBJECT, robot().radius_m + 0.1, 0.0);
  const SpeedCap cap = computeSpeedCap(g, p, robot().radius_m);
  EXPECT_EQ(cap.cause, SpeedLimitCause::OBSTACLE_STOP);
  EXPECT_NEAR(cap.max_forward_m_s, maxObstacleApproachSpeed(g, 0.1), EQ_TOL);
}

TEST(Unit, SeveralHumansArePassedOnTheSideAwayFromTheOthers)
{
  // Nearest person straight ahead, another ahead-left: V_roth turns right.
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, 0.6, 0.0);
  put(p, hfr::ZoneClass::HUMAN, 0.9, PI / 2.0);
  VpfParams params;
  params.human_zone.zone.radius_m = 1.0;  // both people inside A0
  VpfController c(params, robot());
  const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), p, 0.0);
  ASSERT_EQ(out.vpf_case, VpfCase::HUMAN);
  EXPECT_LT(out.terms.v_rot_human.y(), 0.0);
  // both repel: the sum has a component away from the left person
  EXPECT_LT(out.terms.v_rep_human.y(), 0.0);
}
