// The controller step: eq. (11) case table, human priority, limits, goal
// tolerance, refusals, governor, stuck escape and GNRON.
#include "human_friendly_robot/control/vpf_controller.h"

#include "control_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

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

namespace {

// Same inputs for n steps; returns the last output.
VpfOutput repeat(VpfController& c, const RobotState& s0, const Vec2& goal, hfr::Perception p, int n,
                 double& t)
{
  VpfOutput out;
  for (int i = 0; i < n; ++i, t += DT_S)
  {
    RobotState s = s0;
    s.stamp_s = t;
    p.stamp_s = t;
    out = c.step(s, goal, p, t);
  }
  return out;
}

// Wall x = wall_x_m in odom, seen by the eight zones of a robot at pose.
hfr::Perception seeWall(const hfr::Pose2& pose, double wall_x_m, double stamp_s)
{
  hfr::Perception p = eightZones(stamp_s);
  const double d = wall_x_m - pose.x_m;           // perpendicular distance
  const double normal = hfr::wrapAngle(-pose.yaw_rad);  // wall normal direction in base_link
  for (hfr::ZoneReport& z : p.zones)
  {
    const double c = z.bearing_rad;
    const double delta = hfr::angleDiff(normal, c);
    double range = INF, bearing = c;
    if (std::fabs(delta) <= PI / 8.0)
    {
      range = d;
      bearing = normal;
    }
    else
    {
      const double edge = c + (delta > 0.0 ? PI / 8.0 : -PI / 8.0);
      const double a = hfr::angleDiff(normal, edge);
      if (std::fabs(a) < PI / 2.0)
      {
        range = d / std::cos(a);
        bearing = hfr::wrapAngle(edge);
      }
    }
    if (range <= 3.0)
    {
      z.decision = hfr::ZoneClass::OBJECT;
      z.range_m = range;
      z.bearing_rad = bearing;
    }
  }
  return p;
}

// A unicycle's pose after one step of DT_S at (v, omega).
void advance(hfr::Pose2& pose, double v_m_s, double omega_rad_s)
{
  pose.x_m += v_m_s * std::cos(pose.yaw_rad) * DT_S;
  pose.y_m += v_m_s * std::sin(pose.yaw_rad) * DT_S;
  pose.yaw_rad = hfr::wrapAngle(pose.yaw_rad + omega_rad_s * DT_S);
}

// Drives a unicycle toward goal next to the wall; returns the final output.
VpfOutput driveToGoalNearWall(const VpfParams& params, const Vec2& goal, double wall_x_m, double duration_s)
{
  VpfController c(params, robot());
  hfr::Pose2 pose;
  double v = 0.0, omega = 0.0;
  VpfOutput out;
  for (double t = 0.0; t < duration_s; t += DT_S)
  {
    RobotState s;
    s.stamp_s = t;
    s.pose = pose;
    s.v_m_s = v;
    s.omega_rad_s = omega;
    out = c.step(s, goal, seeWall(pose, wall_x_m, t), t);
    if (out.status == NavStatus::GOAL_REACHED) return out;
    v = out.v_m_s;
    omega = out.omega_rad_s;
    advance(pose, v, omega);
  }
  return out;
}

// One step at the origin toward @p goal, the walker prediction given @p walkers.
VpfOutput stepWithWalkers(const VpfParams& params, const std::vector<WalkerTrack>& walkers, const Vec2& goal,
                          const hfr::Perception& p, double v_m_s = 0.0)
{
  VpfController c(params, robot());
  c.overrideWalkers(walkers);
  return c.step(at(0.0, 0.0, 0.0, 0.0, v_m_s, 0.0), goal, p, 0.0);
}

}  // namespace

TEST(VpfController, Eq11CaseTable)
{
  using hfr::ZoneClass;
  struct Row
  {
    std::string name;
    ZoneClass a_class;
    double a_range_m, a_bearing_rad;
    ZoneClass b_class;
    double b_range_m, b_bearing_rad;
    VpfCase expected;
    double rep_m_s, rep_human_m_s;  // expected |V_rep|, |V_rephuman|
  };
  // clearances are range - 0.2 m; values are eq. 8 / 9 by hand:
  //   human at 0.2 m: 0.7 / 0.2 e^-0.5 = 2.122857308994217
  //   obstacle at 0.5 m: 0.5 / 0.5 e^-1.25 = 0.286504796860190
  //   human at 0.6 m treated as obstacle: 0.5 / 0.6 e^-1.5 = 0.185941800123692
  const std::vector<Row> rows = {
      {"nothing around: V_a only", ZoneClass::FREE, INF, 0.0, ZoneClass::FREE, INF, 0.0,
       VpfCase::ATTRACTION_ONLY, 0.0, 0.0},
      {"human in A0", ZoneClass::HUMAN, 0.4, 0.5, ZoneClass::FREE, INF, 0.0, VpfCase::HUMAN, 0.0,
       2.1228573089942167},
      {"human in A0 and obstacle in A1: obstacle suppressed", ZoneClass::HUMAN, 0.4, 0.5, ZoneClass::OBJECT, 0.5,
       -1.0, VpfCase::HUMAN, 0.0, 2.1228573089942167},
      {"obstacle in A1", ZoneClass::OBJECT, 0.7, -0.8, ZoneClass::FREE, INF, 0.0, VpfCase::OBSTACLE,
       0.2865047968601901, 0.0},
      {"human in A1 but not A0: an obstacle", ZoneClass::HUMAN, 0.8, 0.5, ZoneClass::FREE, INF, 0.0,
       VpfCase::OBSTACLE, 0.18594180012369152, 0.0},
      {"unknown zone with an echo in A1: an obstacle", ZoneClass::UNKNOWN, 0.7, -0.8, ZoneClass::FREE, INF, 0.0,
       VpfCase::OBSTACLE, 0.2865047968601901, 0.0},
      {"obstacle beyond A1", ZoneClass::OBJECT, 1.5, -0.8, ZoneClass::FREE, INF, 0.0, VpfCase::ATTRACTION_ONLY,
       0.0, 0.0},
  };
  for (const Row& row : rows)
  {
    VpfController c(VpfParams(), robot());
    hfr::Perception p = eightZones(0.0);
    if (row.a_class != ZoneClass::FREE) put(p, row.a_class, row.a_range_m, row.a_bearing_rad);
    if (row.b_class != ZoneClass::FREE) put(p, row.b_class, row.b_range_m, row.b_bearing_rad);
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), p, 0.0);
    SCOPED_TRACE(row.name);
    EXPECT_EQ(out.status, NavStatus::MOVING);
    EXPECT_EQ(out.vpf_case, row.expected);
    EXPECT_NEAR(out.terms.v_a.norm(), 0.999996273346828, EQ_TOL);  // eq. 7 at 5 m: 1 - e^-12.5
    EXPECT_NEAR(out.terms.v_rep.norm(), row.rep_m_s, EQ_TOL);
    EXPECT_NEAR(out.terms.v_rot.norm(), row.rep_m_s, EQ_TOL);  // eq. 10 has eq. 8's gain and form
    EXPECT_NEAR(out.terms.v_rep_human.norm(), row.rep_human_m_s, EQ_TOL);
    const Vec2 sum = out.terms.v_a + out.terms.v_rep + out.terms.v_rot + out.terms.v_rep_human +
                     out.terms.v_rot_human;
    EXPECT_NEAR((sum - out.terms.v_sum).norm(), 0.0, EQ_TOL);
  }
}

TEST(VpfController, HumanTermsUseTheHumanGainAndRotation)
{
  VpfController c(VpfParams(), robot());
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, 0.4, 0.0);  // straight ahead, clearance 0.2
  const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 1.0), p, 0.0);
  ASSERT_EQ(out.vpf_case, VpfCase::HUMAN);
  EXPECT_NEAR(out.terms.v_rep_human.x(), -2.1228573089942167, EQ_TOL);  // eq. 9, pushed back
  EXPECT_NEAR(out.terms.v_rep_human.y(), 0.0, EQ_TOL);
  // V_roth: 0.5 / 0.2 e^-0.5 = 1.516326649281583, toward the goal's side (left)
  EXPECT_NEAR(out.terms.v_rot_human.x(), 0.0, EQ_TOL);
  EXPECT_NEAR(out.terms.v_rot_human.y(), 1.5163266492815834, EQ_TOL);
  EXPECT_NEAR(out.human_clearance_m, 0.2, EQ_TOL);
}

TEST(VpfController, HumanAheadLeftWallRightTurnsTowardTheWall)
{
  // The paper's experiment (Fig. 4/5): humans ahead-left, a wall on the right.
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, 0.35, PI / 6.0);    // ahead-left, clearance 0.15 (in A0)
  put(p, hfr::ZoneClass::OBJECT, 0.35, -PI / 2.0);  // wall on the right, clearance 0.15 (in A1)
  VpfController c(VpfParams(), robot());
  double t = 0.0;
  for (int i = 0; i < 40; ++i, t += DT_S)
  {
    p.stamp_s = t;
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, t), Vec2(3.0, 0.0), p, t);
    ASSERT_EQ(out.vpf_case, VpfCase::HUMAN);
    EXPECT_NEAR(out.terms.v_rep.norm(), 0.0, EQ_TOL);  // the wall's push to the left is suppressed
    EXPECT_LT(out.terms.v_sum.y(), 0.0);               // toward the wall side
    EXPECT_LT(out.omega_rad_s, 0.0) << "step " << i;   // turning right, toward the wall
    if (i == 39)
    {
      EXPECT_NEAR(out.omega_rad_s, -VpfParams().limits.max_angular_speed_rad_s, CMD_TOL);
    }
  }
  // Without the human, the same wall turns the robot away from it (left).
  hfr::Perception wall_only = eightZones(t);
  put(wall_only, hfr::ZoneClass::OBJECT, 0.35, -PI / 2.0);
  VpfController c2(VpfParams(), robot());
  const VpfOutput out = c2.step(at(0.0, 0.0, 0.0, t), Vec2(3.0, 0.0), wall_only, t);
  EXPECT_EQ(out.vpf_case, VpfCase::OBSTACLE);
  EXPECT_GT(out.omega_rad_s, 0.0);
}

TEST(VpfController, RotationSideDoesNotChatter)
{
  // Obstacle dead ahead of a goal dead ahead, bearing jittering by +-0.02 rad:
  // the turning side must stay the one chosen first.
  VpfController c(VpfParams(), robot());
  double first_side = 0.0;
  for (int i = 0; i < 60; ++i)
  {
    const double t = i * DT_S;
    hfr::Perception p = eightZones(t);
    put(p, hfr::ZoneClass::OBJECT, 0.7, (i % 2 == 0) ? 0.02 : -0.02);
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, t), Vec2(5.0, 0.0), p, t);
    ASSERT_EQ(out.vpf_case, VpfCase::OBSTACLE);
    const double side = out.terms.v_rot.y() > 0.0 ? 1.0 : -1.0;
    if (i == 0) first_side = side;
    EXPECT_EQ(side, first_side) << "step " << i;
  }
}

TEST(VpfController, ObstacleSideFromTheGivenPeople)
{
  // A small thing dead ahead (its echo on the front sonar's axis) of a goal
  // dead ahead: V_rot goes round it on the left (+1 for a tie). Told that a
  // person stands 0.25 rad left of the axis there (overrideObstacleSide,
  // hfr_run --side-truth), it goes round on the right; one on the right, or
  // nobody near the echo, changes nothing.
  auto sideWith = [](const std::vector<Vec2>& people, bool override) {
    VpfController c(VpfParams(), robot());
    if (override) c.overrideObstacleSide(people);
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::OBJECT, 1.0, 0.0);
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), p, 0.0);
    EXPECT_EQ(out.vpf_case, VpfCase::OBSTACLE);
    return out.terms.v_rot.y() > 0.0 ? 1 : -1;
  };
  const Vec2 left = 1.25 * Vec2(std::cos(0.25), std::sin(0.25));
  const Vec2 right(left.x(), -left.y());
  EXPECT_EQ(sideWith({}, false), 1);
  EXPECT_EQ(sideWith({left}, true), -1);
  EXPECT_EQ(sideWith({right}, true), 1);
  EXPECT_EQ(sideWith({Vec2(-2.0, 3.0)}, true), 1);  // nobody within 0.8 m of the echo
  EXPECT_EQ(sideWith({Vec2(-2.0, 3.0), left}, true), -1);  // the one near the echo
}

TEST(VpfController, VelocityLimits)
{
  VpfParams params;
  params.governor.enabled = false;
  VpfController c(params, robot());
  double t = 0.0;
  const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(10.0, 0.0), eightZones(0.0), 100, t);
  // eq. 7 asks for ~1.0 m/s (2 V_mr); the command is capped at V_mr
  EXPECT_NEAR(out.v_m_s, params.limits.max_speed_m_s, CMD_TOL);
  EXPECT_NEAR(out.omega_rad_s, 0.0, CMD_TOL);
  // a goal far to the left: |omega| capped, wheel speeds within the drive's limit
  VpfController turn(params, robot());
  t = 0.0;
  for (int i = 0; i < 100; ++i, t += DT_S)
  {
    hfr::Perception p = eightZones(t);
    const VpfOutput o = turn.step(at(0.0, 0.0, 0.0, t), Vec2(1.0, 5.0), p, t);
    EXPECT_LE(std::fabs(o.omega_rad_s), params.limits.max_angular_speed_rad_s + CMD_TOL);
    const double half = 0.5 * robot().drive.wheel_separation_m;
    const double wheel = (o.v_m_s + std::fabs(o.omega_rad_s) * half) / robot().drive.wheel_radius_m;
    EXPECT_LE(wheel, robot().drive.max_wheel_speed_rad_s + CMD_TOL);
    EXPECT_GE(o.v_m_s, 0.0);
  }
}

TEST(VpfController, AccelerationLimits)
{
  VpfParams params;
  params.governor.enabled = false;
  VpfController c(params, robot());
  const double a = params.limits.max_accel_m_s2;
  // first call: ramps from the measured velocity over nominal_period_s
  VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0, 0.3), Vec2(10.0, 0.0), eightZones(0.0), 0.0);
  EXPECT_NEAR(out.v_m_s, 0.3 + a * params.limits.nominal_period_s, CMD_TOL);
  // then from the previous command over the real dt
  out = c.step(at(0.0, 0.0, 0.0, 0.02, 0.0), Vec2(10.0, 0.0), eightZones(0.02), 0.02);
  EXPECT_NEAR(out.v_m_s, 0.35 + a * 0.02, CMD_TOL);
  // the same time again: no change allowed
  out = c.step(at(0.0, 0.0, 0.0, 0.02, 0.0), Vec2(10.0, 0.0), eightZones(0.02), 0.02);
  EXPECT_NEAR(out.v_m_s, 0.37, CMD_TOL);
  // time going backwards: ramp from the measured velocity again
  out = c.step(at(0.0, 0.0, 0.0, 0.01, 0.1), Vec2(10.0, 0.0), eightZones(0.01), 0.01);
  EXPECT_NEAR(out.v_m_s, 0.1 + a * params.limits.nominal_period_s, CMD_TOL);
  // a long gap: likewise
  out = c.step(at(0.0, 0.0, 0.0, 5.0, 0.2), Vec2(10.0, 0.0), eightZones(5.0), 5.0);
  EXPECT_NEAR(out.v_m_s, 0.2 + a * params.limits.nominal_period_s, CMD_TOL);
  // angular acceleration: a goal to the left from standstill
  VpfController turn(params, robot());
  out = turn.step(at(0.0, 0.0, 0.0, 0.0), Vec2(0.0, 5.0), eightZones(0.0), 0.0);
  EXPECT_NEAR(out.omega_rad_s, params.limits.max_angular_accel_rad_s2 * params.limits.nominal_period_s, CMD_TOL);
  // deceleration: a goal behind makes v drop by at most max_decel * dt per step
  VpfController brake(params, robot());
  double t = 0.0;
  out = repeat(brake, at(0.0, 0.0, 0.0, 0.0), Vec2(10.0, 0.0), eightZones(0.0), 40, t);
  ASSERT_NEAR(out.v_m_s, 0.5, CMD_TOL);
  out = brake.step(at(0.0, 0.0, PI, t, 0.5), Vec2(10.0, 0.0), eightZones(t), t);
  EXPECT_NEAR(out.v_m_s, 0.5 - params.limits.max_decel_m_s2 * DT_S, CMD_TOL);
}

TEST(VpfController, GoalTolerance)
{
  VpfController c(VpfParams(), robot());
  const Vec2 goal(2.0, 1.0);
  VpfOutput out = c.step(at(2.0, 0.85, 0.0, 0.0), goal, eightZones(0.0), 0.0);  // 0.15 m away
  EXPECT_EQ(out.status, NavStatus::MOVING);
  out = c.step(at(2.0, 0.92, 0.0, 0.05), goal, eightZones(0.05), 0.05);  // 0.08 m: inside 0.10
  EXPECT_EQ(out.status, NavStatus::GOAL_REACHED);
  EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
  EXPECT_NEAR(out.omega_rad_s, 0.0, CMD_TOL);
  EXPECT_NEAR(out.d_goal_m, 0.08, EQ_TOL);
  // drifting out to 0.15 m stays reached (tolerance + reacquire = 0.20 m)
  out = c.step(at(2.0, 0.85, 0.0, 0.10), goal, eightZones(0.10), 0.10);
  EXPECT_EQ(out.status, NavStatus::GOAL_REACHED);
  // pushed away beyond that: moves again
  out = c.step(at(2.0, 0.75, 0.0, 0.15), goal, eightZones(0.15), 0.15);
  EXPECT_EQ(out.status, NavStatus::MOVING);
  // no goal: idle
  out = c.step(at(2.0, 0.75, 0.0, 0.20), std::nullopt, eightZones(0.20), 0.20);
  EXPECT_EQ(out.status, NavStatus::IDLE);
  EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
}

TEST(VpfController, InvalidGoalOrStateIsRefused)
{
  VpfController c(VpfParams(), robot());
  const double nan = std::nan("");
  for (const Vec2& bad : {Vec2(nan, 1.0), Vec2(1.0, INF), Vec2(-INF, nan)})
  {
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), bad, eightZones(0.0), 0.0);
    EXPECT_EQ(out.status, NavStatus::STOPPED);
    EXPECT_EQ(out.reason, StopReason::INVALID_GOAL);
    EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
    EXPECT_NEAR(out.omega_rad_s, 0.0, CMD_TOL);
  }
  VpfOutput out = c.step(at(nan, 0.0, 0.0, 0.0), Vec2(1.0, 0.0), eightZones(0.0), 0.0);
  EXPECT_EQ(out.reason, StopReason::INVALID_STATE);
  out = c.step(at(0.0, 0.0, INF, 0.0), Vec2(1.0, 0.0), eightZones(0.0), 0.0);
  EXPECT_EQ(out.reason, StopReason::INVALID_STATE);
  out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(1.0, 0.0), eightZones(0.0), nan);
  EXPECT_EQ(out.reason, StopReason::INVALID_STATE);
  EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
  // a valid goal afterwards is accepted
  out = c.step(at(0.0, 0.0, 0.0, 0.05), Vec2(1.0, 0.0), eightZones(0.05), 0.05);
  EXPECT_EQ(out.status, NavStatus::MOVING);
  EXPECT_GT(out.v_m_s, 0.0);
}

TEST(VpfController, StaleOrUntrustedInputStops)
{
  VpfController c(VpfParams(), robot());
  const Vec2 goal(3.0, 0.0);
  VpfOutput out = c.step(at(0.0, 0.0, 0.0, 10.0), goal, eightZones(9.5), 10.0);  // perception 0.5 s old
  EXPECT_EQ(out.reason, StopReason::STALE_INPUT);
  out = c.step(at(0.0, 0.0, 0.0, 9.5), goal, eightZones(10.0), 10.0);  // odometry 0.5 s old
  EXPECT_EQ(out.reason, StopReason::STALE_INPUT);
  EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
  hfr::Perception untrusted = eightZones(10.0);
  untrusted.trusted = false;
  out = c.step(at(0.0, 0.0, 0.0, 10.0), goal, untrusted, 10.0);
  EXPECT_EQ(out.reason, StopReason::UNTRUSTED_PERCEPTION);
  hfr::Perception nan_zone = eightZones(10.0);
  nan_zone.zones[3].range_m = std::nan("");
  out = c.step(at(0.0, 0.0, 0.0, 10.0), goal, nan_zone, 10.0);
  EXPECT_EQ(out.reason, StopReason::UNTRUSTED_PERCEPTION);
  EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
  out = c.step(at(0.0, 0.0, 0.0, 10.05), goal, eightZones(10.0), 10.05);
  EXPECT_EQ(out.status, NavStatus::MOVING);
}

TEST(VpfController, GovernorLetsTheRobotStopBeforeAnApproachingHuman)
{
  // For a range of human distances straight ahead, after the command settles,
  // the commanded speed toward the human satisfies the stopping model.
  const VpfParams params;
  for (double clearance = 0.05; clearance <= 3.0; clearance += 0.05)
  {
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + clearance, 0.0);
    double t = 0.0;
    const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 60, t);
    SCOPED_TRACE("clearance " + std::to_string(clearance));
    EXPECT_LE(out.v_m_s, maxApproachSpeed(params.governor, clearance) + CMD_TOL);
    if (out.v_m_s > 0.0)
    {
      // reaction and braking of the robot plus the human's approach fit in the gap
      EXPECT_LE(closingDistance(params.governor, out.v_m_s), clearance - params.governor.margin_m + CMD_TOL);
    }
    if (clearance > 0.5)
    {
      EXPECT_EQ(out.speed_cap.cause, SpeedLimitCause::HUMAN_SEPARATION);
    }
  }
}

TEST(VpfController, UnknownZoneAheadSlowsTheRobot)
{
  VpfController c(VpfParams(), robot());
  hfr::Perception p = eightZones(0.0);
  p.zones[0].decision = hfr::ZoneClass::UNKNOWN;  // no echo: not an obstacle, but unknown
  double t = 0.0;
  const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 60, t);
  EXPECT_EQ(out.vpf_case, VpfCase::ATTRACTION_ONLY);
  EXPECT_EQ(out.speed_cap.cause, SpeedLimitCause::UNKNOWN_ZONE);
  EXPECT_NEAR(out.v_m_s, VpfParams().governor.unknown_speed_m_s, CMD_TOL);
}

TEST(VpfController, UnknownZoneCapCanBeLiftedWhileAPersonIsInA0)
{
  // A person behind-left in A0, an undecided zone ahead: the robot drives on
  // at the unknown-zone cap, or without it when slow_in_unknown_near_human is off.
  hfr::Perception p = eightZones(0.0);
  p.zones[0].decision = hfr::ZoneClass::UNKNOWN;  // no echo
  put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.2, 3.0 * PI / 4.0);  // inside the default A0
  for (const bool near_human : {true, false})
  {
    VpfParams params;
    params.governor.slow_in_unknown_near_human = near_human;
    VpfController c(params, robot());
    double t = 0.0;
    const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 60, t);
    SCOPED_TRACE(near_human ? "capped near a human" : "not capped near a human");
    ASSERT_EQ(out.vpf_case, VpfCase::HUMAN);
    if (near_human)
    {
      EXPECT_EQ(out.speed_cap.cause, SpeedLimitCause::UNKNOWN_ZONE);
      EXPECT_LE(out.v_m_s, params.governor.unknown_speed_m_s + CMD_TOL);
    }
    else
    {
      EXPECT_NE(out.speed_cap.cause, SpeedLimitCause::UNKNOWN_ZONE);
      EXPECT_GT(out.v_m_s, params.governor.unknown_speed_m_s + 0.1);
    }
  }
  // Without a person the cap stays whatever the setting.
  VpfParams params;
  params.governor.slow_in_unknown_near_human = false;
  VpfController c(params, robot());
  hfr::Perception alone = eightZones(0.0);
  alone.zones[0].decision = hfr::ZoneClass::UNKNOWN;
  double t = 0.0;
  EXPECT_EQ(repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), alone, 60, t).speed_cap.cause,
            SpeedLimitCause::UNKNOWN_ZONE);
}

TEST(VpfController, StuckTriggersEscapesThenStops)
{
  // The robot does not move (odometry stays put): no progress toward the goal.
  const VpfParams params;
  VpfController c(params, robot());
  const Vec2 goal(5.0, 0.0);
  double t = 0.0;
  VpfOutput out;
  int escapes = 0;
  bool was_escaping = false;
  for (; t < 60.0; t += DT_S)
  {
    out = c.step(at(0.0, 0.0, 0.0, t), goal, eightZones(t), t);
    if (out.status == NavStatus::STOPPED) break;
    if (out.escaping && !was_escaping)
    {
      ++escapes;
      EXPECT_NEAR(out.terms.v_a.norm(), 0.0, EQ_TOL);  // attraction replaced...
      EXPECT_NEAR(out.terms.v_escape.norm(), params.stuck.escape_speed_m_s, EQ_TOL);  // ...by the escape
      // first escape: all free, so counter-clockwise (left); the second alternates
      EXPECT_NEAR(out.terms.v_escape.y(), escapes == 1 ? 0.25 : -0.25, EQ_TOL);
    }
    was_escaping = out.escaping;
  }
  EXPECT_EQ(escapes, params.stuck.max_escapes);
  EXPECT_EQ(out.status, NavStatus::STOPPED);
  EXPECT_EQ(out.reason, StopReason::STUCK);
  EXPECT_EQ(out.stuck, StuckKind::NO_PROGRESS);
  // windows: 8 s, escape 3 s, 8 s, escape 3 s, 8 s
  EXPECT_NEAR(t, 3 * params.stuck.progress_window_s + 2 * params.stuck.escape_time_s, 0.2);
  // latched until the goal changes
  out = c.step(at(0.0, 0.0, 0.0, t + DT_S), goal, eightZones(t + DT_S), t + DT_S);
  EXPECT_EQ(out.reason, StopReason::STUCK);
  out = c.step(at(0.0, 0.0, 0.0, t + 2 * DT_S), Vec2(0.0, 5.0), eightZones(t + 2 * DT_S), t + 2 * DT_S);
  EXPECT_EQ(out.status, NavStatus::MOVING);
}

TEST(VpfController, StuckWithoutEscapeStopsAtOnce)
{
  VpfParams params;
  params.stuck.escape_enabled = false;
  VpfController c(params, robot());
  double t = 0.0;
  VpfOutput out;
  for (; t < 20.0 && out.status != NavStatus::STOPPED; t += DT_S)
    out = c.step(at(0.0, 0.0, 0.0, t), Vec2(5.0, 0.0), eightZones(t), t);
  EXPECT_EQ(out.reason, StopReason::STUCK);
  EXPECT_NEAR(t, params.stuck.progress_window_s, 0.2);
  // disabled detection never stops
  params.stuck.enabled = false;
  VpfController off(params, robot());
  t = 0.0;
  out = repeat(off, at(0.0, 0.0, 0.0, 0.0), Vec2(5.0, 0.0), eightZones(0.0), 600, t);
  EXPECT_EQ(out.status, NavStatus::MOVING);
}

TEST(VpfController, GnronScalesObstacleTermsNearTheGoalOnly)
{
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::OBJECT, 0.6, PI / 2.0);  // on the left, clearance 0.4
  VpfController c(VpfParams(), robot());
  // d_goal 0.5 m: scale (0.5 / 1.0)^2 = 0.25; eq. 8: 0.5 / 0.4 e^-1 = 0.459849301464303
  VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(0.5, 0.0), p, 0.0);
  EXPECT_NEAR(out.gnron_scale, 0.25, EQ_TOL);
  EXPECT_NEAR(out.terms.v_rep.norm(), 0.11496232536607573, EQ_TOL);
  VpfParams off;
  off.gnron.enabled = false;
  VpfController paper(off, robot());
  out = paper.step(at(0.0, 0.0, 0.0, 0.0), Vec2(0.5, 0.0), p, 0.0);
  EXPECT_NEAR(out.gnron_scale, 1.0, EQ_TOL);
  EXPECT_NEAR(out.terms.v_rep.norm(), 0.4598493014643029, EQ_TOL);
  // human terms are never scaled: 0.7 / 0.1 e^-0.25 = 5.451605481499834
  hfr::Perception h = eightZones(0.0);
  put(h, hfr::ZoneClass::HUMAN, 0.3, PI / 2.0);
  VpfController c2(VpfParams(), robot());
  out = c2.step(at(0.0, 0.0, 0.0, 0.0), Vec2(0.5, 0.0), h, 0.0);
  EXPECT_NEAR(out.terms.v_rep_human.norm(), 5.451605481499834, EQ_TOL);
}

TEST(VpfController, GnronKeepsAGoalNextToAWallReachable)
{
  // Goal 0.40 m in front of a wall (0.20 m clearance for the robot body there).
  const double wall_x = 2.0;
  const Vec2 goal(wall_x - 0.40, 0.0);
  const VpfOutput with = driveToGoalNearWall(VpfParams(), goal, wall_x, 30.0);
  EXPECT_EQ(with.status, NavStatus::GOAL_REACHED);
  VpfParams paper;
  paper.gnron.enabled = false;
  paper.stuck.enabled = false;
  const VpfOutput without = driveToGoalNearWall(paper, goal, wall_x, 30.0);
  // the paper's field alone circles short of it (V_rep and V_rot outweigh V_a there)
  EXPECT_NE(without.status, NavStatus::GOAL_REACHED);
  EXPECT_GT(without.d_goal_m, VpfParams().goal_tolerance_m);
}

TEST(VpfController, ConstructorRejectsInvalidParams)
{
  VpfParams p;
  p.human_zone.zone.radius_m = 0.1;
  p.limits.max_speed_m_s = -1.0;
  EXPECT_THROW(VpfController(p, robot()), std::invalid_argument);
  EXPECT_NO_THROW(VpfController(VpfParams(), robot()));
  EXPECT_STREQ(toString(StopReason::UNTRUSTED_PERCEPTION), "UNTRUSTED_PERCEPTION");
  EXPECT_STREQ(toString(NavStatus::GOAL_REACHED), "GOAL_REACHED");
  EXPECT_STREQ(toString(VpfCase::HUMAN), "HUMAN");
}

// A person 0.15 m ahead (inside the default A0 of 0.30 m), the goal behind
// them: V_sum points back.
TEST(VpfController, BacksAwayFromAPersonAheadOnlyWhenReversingIsAllowed)
{
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.15, 0.05);
  const Vec2 goal(6.0, 0.0);

  VpfParams forward_only;  // the paper's conversion: turn on the spot, never back up
  VpfController a(forward_only, robot());
  double t = 0.0;
  for (int i = 0; i < 40; ++i, t += DT_S)
  {
    hfr::Perception q = p;
    q.stamp_s = t;
    const VpfOutput out = a.step(at(0.0, 0.0, 0.0, t), goal, q, t);
    EXPECT_GE(out.v_m_s, 0.0);
  }

  VpfParams reverse;
  reverse.limits.max_reverse_speed_m_s = 0.3;
  VpfController b(reverse, robot());
  t = 0.0;
  const VpfOutput out = repeat(b, at(0.0, 0.0, 0.0, 0.0), goal, p, 40, t);
  EXPECT_EQ(out.vpf_case, VpfCase::HUMAN);
  EXPECT_LT(out.v_m_s, -0.1);
  EXPECT_GE(out.v_m_s, -0.3 - CMD_TOL);
  // The rear turns toward V_sum (the heading error is taken from the rear).
  const double heading = std::atan2(out.terms.v_sum.y(), out.terms.v_sum.x());
  EXPECT_LT(std::cos(heading), -0.5);
  EXPECT_GT(out.omega_rad_s * hfr::wrapAngle(heading - PI), 0.0);
}

TEST(VpfController, TurnsTheLongWayRoundRatherThanAcrossAPerson)
{
  // A person ahead-left in A0 and a goal behind-left: V_sum points behind on
  // the person's side, so the shorter (counter-clockwise) turn sweeps the
  // front through them.
  const Vec2 goal(-4.0, 3.0);
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.8, PI / 4.0);
  const RobotState s = at(0.0, 0.0, 0.0, 0.0);

  VpfParams shortest;
  shortest.human_zone.zone.radius_m = 1.6;  // A0 as config/vpf.yaml sets it
  VpfController a(shortest, robot());
  const VpfOutput plain = a.step(s, goal, p, 0.0);
  ASSERT_EQ(plain.vpf_case, VpfCase::HUMAN);
  const double heading = std::atan2(plain.terms.v_sum.y(), plain.terms.v_sum.x());
  ASSERT_GT(heading, PI / 2.0);  // behind-left, beyond the person's bearing
  EXPECT_NEAR(plain.v_m_s, 0.0, CMD_TOL);
  EXPECT_GT(plain.omega_rad_s, 0.0);

  VpfParams away = shortest;
  away.limits.turn_away_from_human = true;
  VpfController b(away, robot());
  EXPECT_LT(b.step(s, goal, p, 0.0).omega_rad_s, 0.0);
  // The direction is kept while V_sum stays behind, even once the echo that
  // chose it reads as a wall...
  hfr::Perception wall = p;
  wall.stamp_s = DT_S;
  for (hfr::ZoneReport& z : wall.zones) z.planar = z.decision == hfr::ZoneClass::HUMAN;
  RobotState s1 = s;
  s1.stamp_s = DT_S;
  EXPECT_LT(b.step(s1, goal, wall, DT_S).omega_rad_s, 0.0);
  // ...while a HUMAN echo on a wall line alone does not choose the long way.
  VpfController c(away, robot());
  EXPECT_GT(c.step(s, goal, wall, 0.0).omega_rad_s, 0.0);
  // With the person on the other side the short turn is kept.
  hfr::Perception right = eightZones(0.0);
  put(right, hfr::ZoneClass::HUMAN, robot().radius_m + 0.8, -PI / 4.0);
  VpfController d(away, robot());
  VpfController e(shortest, robot());
  const double omega_away = d.step(s, goal, right, 0.0).omega_rad_s;
  EXPECT_NEAR(omega_away, e.step(s, goal, right, 0.0).omega_rad_s, CMD_TOL);
}

TEST(VpfController, BackingUpIsCappedByWhatIsBehind)
{
  VpfParams reverse;
  reverse.limits.max_reverse_speed_m_s = 0.5;
  const Vec2 goal(6.0, 0.0);
  for (const double behind_m : {0.02, 0.3, 1.0})
  {
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.15, 0.0);
    put(p, hfr::ZoneClass::OBJECT, robot().radius_m + behind_m, PI);
    VpfController c(reverse, robot());
    double t = 0.0;
    const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), goal, p, 40, t);
    SCOPED_TRACE("obstacle behind at clearance " + std::to_string(behind_m));
    EXPECT_LE(out.v_m_s, 0.0);
    // The mirrored governor: no faster backwards than lets the robot stop short of it.
    EXPECT_GE(out.v_m_s, -maxObstacleApproachSpeed(reverse.governor, behind_m) - CMD_TOL);
    if (behind_m < 0.05)
    {
      EXPECT_NEAR(out.v_m_s, 0.0, CMD_TOL);
    }
    else
    {
      EXPECT_LT(out.v_m_s, 0.0);
      EXPECT_EQ(out.reverse_cap.cause, SpeedLimitCause::OBSTACLE_STOP);
    }
  }
  VpfParams bad;
  bad.limits.max_reverse_speed_m_s = -0.1;
  EXPECT_THROW(VpfController(bad, robot()), std::invalid_argument);
}

TEST(VpfController, BackingAwayFromAPersonIgnoresTheUnknownCapWhenForwardDoes)
{
  // A person close ahead pushes the robot backwards; the zone behind is
  // undecided. With slow_in_unknown_near_human off, the unknown-zone cap
  // holds back neither driving forward nor backing away from the person.
  for (const bool near_human : {true, false})
  {
    VpfParams params;
    params.limits.max_reverse_speed_m_s = 0.5;
    params.governor.slow_in_unknown_near_human = near_human;
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.15, 0.0);
    p.zones[4].decision = hfr::ZoneClass::UNKNOWN;  // behind, no echo
    VpfController c(params, robot());
    double t = 0.0;
    const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 40, t);
    SCOPED_TRACE(near_human ? "capped near a human" : "not capped near a human");
    ASSERT_LT(out.v_m_s, 0.0);
    if (near_human)
    {
      EXPECT_EQ(out.reverse_cap.cause, SpeedLimitCause::UNKNOWN_ZONE);
      EXPECT_GE(out.v_m_s, -params.governor.unknown_speed_m_s - CMD_TOL);
    }
    else
    {
      EXPECT_NE(out.reverse_cap.cause, SpeedLimitCause::UNKNOWN_ZONE);
      EXPECT_LT(out.v_m_s, -params.governor.unknown_speed_m_s - 0.05);
    }
  }
}

TEST(VpfController, GivingWayToAPersonIsNotBeingStuck)
{
  // A person stands in A0 right in front; the robot makes no progress for 30 s.
  hfr::Perception p = eightZones(0.0);
  put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.2, 0.0);
  const Vec2 goal(5.0, 0.0);
  for (const bool pause : {true, false})
  {
    VpfParams params;
    params.stuck.pause_while_yielding = pause;
    VpfController c(params, robot());
    bool escaped = false;
    for (double t = 0.0; t < 30.0; t += DT_S)
    {
      hfr::Perception q = p;
      q.stamp_s = t;
      const VpfOutput out = c.step(at(0.0, 0.0, 0.0, t), goal, q, t);
      ASSERT_EQ(out.vpf_case, VpfCase::HUMAN);
      escaped = escaped || out.escaping || out.stuck != StuckKind::NONE || out.status == NavStatus::STOPPED;
    }
    EXPECT_EQ(escaped, !pause) << (pause ? "pausing while yielding" : "people count as no progress");
  }
}

TEST(VpfController, RotationAroundAPersonOnlyForPeopleAheadWhenAsked)
{
  const Vec2 goal(5.0, 0.0);
  for (const double bearing : {0.0, PI / 4.0, PI / 2.0, 3.0 * PI / 4.0, PI})
  {
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.2, bearing);
    VpfParams paper, ahead;
    ahead.field.human_rotation_ahead_only = true;
    VpfController a(paper, robot()), b(ahead, robot());
    const VpfOutput oa = a.step(at(0.0, 0.0, 0.0, 0.0), goal, p, 0.0);
    const VpfOutput ob = b.step(at(0.0, 0.0, 0.0, 0.0), goal, p, 0.0);
    SCOPED_TRACE("bearing " + std::to_string(bearing));
    ASSERT_EQ(oa.vpf_case, VpfCase::HUMAN);
    EXPECT_GT(oa.terms.v_rot_human.norm(), 0.1);  // the paper's V_roth at every bearing
    EXPECT_NEAR(ob.terms.v_rot_human.norm(), std::max(0.0, std::cos(bearing)) * oa.terms.v_rot_human.norm(), 1e-9);
    EXPECT_NEAR((ob.terms.v_rep_human - oa.terms.v_rep_human).norm(), 0.0, EQ_TOL);  // repulsion unchanged
  }
}

TEST(VpfController, StartsPassingAPersonAheadBeforeTheHumanCase)
{
  // A person 2 m ahead, beyond A0 (the default r_0 = 0.30 m): with
  // human_pass_range_m, V_roth (eq. 10 form, human_pass_gain) turns the robot
  // aside, toward the goal's side, while eq. 11 stays in its attraction case;
  // nothing for someone beside, for an object, beyond the range, or without
  // the option.
  const double clearance = 2.0;
  auto step = [&](double pass_range_m, hfr::ZoneClass decision, double clearance_m, double bearing_rad,
                  const Vec2& goal) {
    VpfParams params;
    params.field.human_pass_range_m = pass_range_m;
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, decision, robot().radius_m + clearance_m, bearing_rad);
    return c.step(at(0.0, 0.0, 0.0, 0.0), goal, p, 0.0);
  };
  const VpfParams defaults;
  const FieldParams& f = defaults.field;
  for (const double goal_y : {4.0, -4.0})  // clearly on one side (rotation_hysteresis)
  {
    const double bearing = 0.1;
    const VpfOutput out = step(2.8, hfr::ZoneClass::HUMAN, clearance, bearing, Vec2(6.0, goal_y));
    SCOPED_TRACE("goal y " + std::to_string(goal_y));
    EXPECT_EQ(out.vpf_case, VpfCase::ATTRACTION_ONLY);
    EXPECT_EQ(out.human_clearance_m, INF);
    EXPECT_NEAR(out.terms.v_rot_human.norm(),
                repulsiveSpeed(f.human_pass_gain, clearance, f.human_decay_m, f.min_distance_m), EQ_TOL);
    EXPECT_NEAR(out.terms.v_rot_human.dot(bearingUnit(bearing)), 0.0, EQ_TOL);  // tangential
    EXPECT_GT(out.terms.v_rot_human.y() * goal_y, 0.0);                        // toward the goal's side
    EXPECT_EQ(out.terms.v_rep_human, Vec2::Zero());
  }
  const Vec2 goal(6.0, 0.5);
  EXPECT_EQ(step(0.0, hfr::ZoneClass::HUMAN, clearance, 0.0, goal).terms.v_rot_human, Vec2::Zero());
  EXPECT_EQ(step(2.8, hfr::ZoneClass::HUMAN, clearance, PI / 2.0, goal).terms.v_rot_human, Vec2::Zero());
  EXPECT_EQ(step(2.8, hfr::ZoneClass::OBJECT, clearance, 0.0, goal).terms.v_rot_human, Vec2::Zero());
  EXPECT_EQ(step(2.8, hfr::ZoneClass::HUMAN, 2.9, 0.0, goal).terms.v_rot_human, Vec2::Zero());
}

TEST(VpfController, PassParamsAreValidated)
{
  for (const auto& bad : {std::make_pair(-0.1, 0.6), std::make_pair(2.8, 0.0), std::make_pair(2.8, 2.0)})
  {
    VpfParams params;
    params.field.human_pass_range_m = bad.first;
    params.field.human_pass_half_angle_rad = bad.second;
    EXPECT_FALSE(params.validate().empty()) << bad.first << " " << bad.second;
  }
  VpfParams params;
  params.field.human_pass_gain = -1.0;
  EXPECT_FALSE(params.validate().empty());
  for (const double bad : {-0.1, std::numeric_limits<double>::quiet_NaN()})
  {
    VpfParams q;
    q.field.human_side_behind_min_m_s = bad;
    const std::vector<std::string> e = q.validate();
    ASSERT_EQ(e.size(), 1u) << bad;
    EXPECT_NE(e[0].find("human_side_behind_min_m_s"), std::string::npos) << e[0];
  }
}

TEST(VpfController, PassesBehindAWalkerCrossingItsWay)
{
  // A person ahead-left, 2 m out (the pass term) or 0.4 m (in A0, the human
  // case; config/vpf.yaml's 1.6 m), the goal to the right: V_roth takes the
  // goal's side (clockwise round them, to the right) unless the walker track
  // at their body walks across the heading, to the right: then behind them,
  // counter-clockwise, to the left.
  const double bearing = 0.3;
  auto vRothY = [&](double clearance_m, const Vec2& walker_velocity, double min_m_s, double track_offset_m = 0.0) {
    VpfParams params;
    params.prediction.enabled = true;
    params.field.human_pass_range_m = 2.2;
    params.field.human_side_behind_min_m_s = min_m_s;
    params.human_zone.zone.radius_m = 1.6;
    const double centre_m = robot().radius_m + clearance_m + params.prediction.body_radius_m + track_offset_m;
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + clearance_m, bearing);
    const std::vector<WalkerTrack> walkers{WalkerTrack{centre_m * bearingUnit(bearing), walker_velocity, -INF, INF}};
    const VpfOutput out = stepWithWalkers(params, walkers, Vec2(5.0, -1.5), p);
    EXPECT_EQ(out.vpf_case, clearance_m < 1.0 ? VpfCase::HUMAN : VpfCase::ATTRACTION_ONLY);
    EXPECT_GT(out.terms.v_rot_human.norm(), 0.0);
    return out.terms.v_rot_human.y();
  };
  const Vec2 crossing(0.1, -0.5);
  for (const double clearance : {2.0, 0.4})
  {
    SCOPED_TRACE("clearance " + std::to_string(clearance));
    EXPECT_LT(vRothY(clearance, crossing, 0.0), 0.0);          // off: the goal's side
    EXPECT_GT(vRothY(clearance, crossing, 0.2), 0.0);          // behind the walker
    EXPECT_LT(vRothY(clearance, crossing, 0.6), 0.0);          // slower than the threshold
    EXPECT_LT(vRothY(clearance, Vec2(-0.6, -0.4), 0.2), 0.0);  // more at the robot than across
    EXPECT_LT(vRothY(clearance, crossing, 0.2, 1.0), 0.0);     // the track is someone else
    EXPECT_LT(vRothY(clearance, Vec2(0.1, 0.5), 0.2), 0.0);    // crossing to the left: behind is right
  }
}

TEST(VpfController, AStillPersonIsAnObstacleWithAWiderBerth)
{
  // A zone fusion decided HUMAN only from its still-person memory, ahead-left:
  // an obstacle still_person_margin_m nearer (eq. 11's obstacle case and the
  // governor's obstacle cap), or with a negative margin a HUMAN like any
  // other. A HUMAN zone from evidence is a HUMAN whatever the margin.
  const double clearance = 0.2, bearing = 0.3;  // inside the default A0
  for (const bool still : {true, false})
    for (const double margin : {0.1, -1.0})
    {
      VpfParams params;
      params.still_person_margin_m = margin;
      VpfController c(params, robot());
      hfr::Perception p = eightZones(0.0);
      put(p, hfr::ZoneClass::HUMAN, robot().radius_m + clearance, bearing);
      for (hfr::ZoneReport& z : p.zones) z.still_person = still && z.decision == hfr::ZoneClass::HUMAN;
      double t = 0.0;
      const VpfOutput out = repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 40, t);
      SCOPED_TRACE(std::string(still ? "still person" : "person") + ", margin " + std::to_string(margin));
      if (still && margin >= 0.0)
      {
        EXPECT_EQ(out.vpf_case, VpfCase::OBSTACLE);
        EXPECT_NEAR(out.obstacle_clearance_m, clearance - margin, EQ_TOL);
        EXPECT_EQ(out.human_clearance_m, INF);
        EXPECT_NE(out.speed_cap.cause, SpeedLimitCause::HUMAN_SEPARATION);
      }
      else
      {
        EXPECT_EQ(out.vpf_case, VpfCase::HUMAN);
        EXPECT_NEAR(out.human_clearance_m, clearance, EQ_TOL);
      }
    }
}

TEST(VpfController, ASmallThingAheadGetsAWiderBerthWhileNoPersonIsSeen)
{
  // compact_object: an echo ahead in a run of at most max_zones echo zones is
  // margin_m nearer while no zone is HUMAN (a person who never moved looks
  // like this); a wall (three neighbouring echoes), something beside, a
  // second thing far behind the first, or any HUMAN zone leave it alone.
  const double range = 0.9, margin = 0.25;
  const double clearance = range - robot().radius_m;
  auto clearanceWith = [&](double margin_m, const std::function<void(hfr::Perception&)>& scene) {
    VpfParams params;
    params.compact_object.margin_m = margin_m;
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    scene(p);
    double t = 0.0;
    return repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 3, t).obstacle_clearance_m;
  };
  auto post = [&](hfr::Perception& p) { put(p, hfr::ZoneClass::OBJECT, range, 0.1); };
  EXPECT_NEAR(clearanceWith(margin, post), clearance - margin, EQ_TOL);
  EXPECT_NEAR(clearanceWith(0.0, post), clearance, EQ_TOL);  // off
  EXPECT_NEAR(clearanceWith(margin, [&](hfr::Perception& p) {  // two zones: still small
                post(p);
                put(p, hfr::ZoneClass::UNKNOWN, range + 0.3, PI / 4.0);
              }),
              clearance - margin, EQ_TOL);
  EXPECT_NEAR(clearanceWith(margin, [&](hfr::Perception& p) {  // a wall across the path
                post(p);
                put(p, hfr::ZoneClass::OBJECT, range + 0.3, PI / 4.0);
                put(p, hfr::ZoneClass::OBJECT, range + 0.3, -PI / 4.0);
              }),
              clearance, EQ_TOL);
  EXPECT_NEAR(clearanceWith(margin, [&](hfr::Perception& p) {  // its neighbours are far behind it: separate things
                post(p);
                put(p, hfr::ZoneClass::OBJECT, range + 1.0, PI / 4.0);
                put(p, hfr::ZoneClass::OBJECT, range + 1.0, -PI / 4.0);
              }),
              clearance - margin, EQ_TOL);
  EXPECT_NEAR(clearanceWith(margin, [&](hfr::Perception& p) {  // a person seen anywhere
                post(p);
                put(p, hfr::ZoneClass::HUMAN, 2.8, PI);
              }),
              clearance, EQ_TOL);
  EXPECT_NEAR(clearanceWith(margin, [&](hfr::Perception& p) { put(p, hfr::ZoneClass::OBJECT, range, PI / 2.0); }),
              clearance, EQ_TOL);  // beside, not ahead
}

TEST(VpfController, ASmallThingBesideGetsTheSideMarginAndAStillPersonOnlyItsOwn)
{
  // compact_object.side_margin_m: a small echo on a side sonar's axis (within
  // side_half_angle_rad) is that much nearer, one behind it is not. A still
  // person is an obstacle still_person_margin_m nearer, not the compact
  // margin on top as well.
  const double range = 0.9, margin = 0.25, side = 0.15, still_margin = 0.1;
  const double clearance = range - robot().radius_m;
  auto clearanceWith = [&](double side_m, double bearing, bool still) {
    VpfParams params;
    params.compact_object.margin_m = margin;
    params.compact_object.side_margin_m = side_m;
    params.still_person_margin_m = still_margin;
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, still ? hfr::ZoneClass::HUMAN : hfr::ZoneClass::OBJECT, range, bearing);
    for (hfr::ZoneReport& z : p.zones) z.still_person = still && z.decision == hfr::ZoneClass::HUMAN;
    double t = 0.0;
    return repeat(c, at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 3, t).obstacle_clearance_m;
  };
  EXPECT_NEAR(clearanceWith(side, PI / 2.0, false), clearance - side, EQ_TOL);
  EXPECT_NEAR(clearanceWith(side, -PI / 2.0, false), clearance - side, EQ_TOL);
  EXPECT_NEAR(clearanceWith(0.0, PI / 2.0, false), clearance, EQ_TOL);  // off
  EXPECT_NEAR(clearanceWith(side, 3.0 * PI / 4.0, false), clearance, EQ_TOL);  // behind the side
  EXPECT_NEAR(clearanceWith(side, 0.0, false), clearance - margin, EQ_TOL);  // ahead: margin_m
  EXPECT_NEAR(clearanceWith(side, 0.0, true), clearance - still_margin, EQ_TOL);
  EXPECT_NEAR(clearanceWith(side, PI / 2.0, true), clearance - still_margin, EQ_TOL);
}

TEST(VpfController, CompactObjectParamsAreValidated)
{
  VpfParams params;
  EXPECT_TRUE(params.validate().empty());
  params.compact_object.margin_m = -0.1;
  params.compact_object.max_zones = 0;
  params.compact_object.half_angle_rad = 4.0;
  params.compact_object.range_step_m = 0.0;
  params.compact_object.side_margin_m = -0.1;
  params.compact_object.side_half_angle_rad = 0.0;
  const std::vector<std::string> e = params.validate();
  ASSERT_EQ(e.size(), 6u);
  for (const std::string& s : e) EXPECT_EQ(s.rfind("compact_object.", 0), 0u) << s;
  // "Beside" narrower than "ahead": an error only while the side margin is on.
  VpfParams narrow;
  narrow.compact_object.half_angle_rad = 2.0;
  EXPECT_TRUE(narrow.validate().empty());
  narrow.compact_object.side_margin_m = 0.15;
  EXPECT_EQ(narrow.validate().size(), 1u);
}

TEST(VpfController, StillPersonMarginMustBeFinite)
{
  VpfParams params;
  params.still_person_margin_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(params.validate().empty());
  params.still_person_margin_m = -1.0;  // negative is the documented "treat as HUMAN"
  EXPECT_TRUE(params.validate().empty());
}

TEST(VpfController, SomethingSmallAheadKeepsItsObstacleTermsWhileThePeopleAreBehind)
{
  // A person 0.2 m behind (in the default A0: the human case) and something 0.4 m ahead.
  const Vec2 goal(6.0, 0.0);
  auto v_rep = [&](double half_rad, double person_bearing_rad, bool wall) {
    VpfParams params;
    params.field.obstacle_ahead_near_human_rad = half_rad;
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.2, person_bearing_rad);
    put(p, hfr::ZoneClass::OBJECT, robot().radius_m + 0.4, 0.0);
    if (wall)  // three neighbouring echoes: not small
    {
      put(p, hfr::ZoneClass::OBJECT, robot().radius_m + 0.45, PI / 4.0);
      put(p, hfr::ZoneClass::OBJECT, robot().radius_m + 0.45, -PI / 4.0);
    }
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), goal, p, 0.0);
    EXPECT_EQ(out.vpf_case, VpfCase::HUMAN);
    return out.terms.v_rep;
  };
  EXPECT_LT(v_rep(0.8, PI, false).x(), -0.1);                         // away from it
  EXPECT_TRUE(v_rep(0.0, PI, false).isZero());                         // the paper's rule
  EXPECT_TRUE(v_rep(0.8, 0.6, false).isZero());                        // a person ahead-left
  EXPECT_TRUE(v_rep(0.8, PI, true).isZero());                          // a wall
  EXPECT_LT(v_rep(0.8, -3.0 * PI / 4.0, false).x(), -0.1);           // behind-right
  EXPECT_TRUE(v_rep(0.8, -PI / 2.0, false).isZero());                  // beside is not behind
  VpfParams bad;
  bad.field.obstacle_ahead_near_human_rad = -0.1;
  ASSERT_EQ(bad.validate().size(), 1u);
  EXPECT_EQ(bad.validate()[0].rfind("field.obstacle_ahead_near_human_rad", 0), 0u) << bad.validate()[0];
}

TEST(VpfController, OppositeObstacleRepelsFromBothSidesOfAGap)
{
  // Things on the robot's left and right (OBSTACLE case), the goal ahead.
  auto v_rep = [&](double min_rad, double left_m, double right_m, double right_bearing_rad) {
    VpfParams params;
    params.field.opposite_obstacle_min_rad = min_rad;
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::OBJECT, robot().radius_m + left_m, PI / 2.0);
    put(p, hfr::ZoneClass::OBJECT, robot().radius_m + right_m, right_bearing_rad);
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), Vec2(6.0, 0.0), p, 0.0);
    EXPECT_EQ(out.vpf_case, VpfCase::OBSTACLE);
    return out.terms.v_rep;
  };
  const double gain = FieldParams().obstacle_gain, decay = FieldParams().obstacle_decay_m,
               min_m = FieldParams().min_distance_m;
  // The paper's rule: away from the nearest (left) alone.
  EXPECT_NEAR(v_rep(0.0, 0.3, 0.4, -PI / 2.0).y(), -hfr::control::repulsiveSpeed(gain, 0.3, decay, min_m), EQ_TOL);
  // Both sides: the nearer still wins, by the difference.
  EXPECT_NEAR(v_rep(PI / 2.0, 0.3, 0.4, -PI / 2.0).y(),
              -hfr::control::repulsiveSpeed(gain, 0.3, decay, min_m) +
                  hfr::control::repulsiveSpeed(gain, 0.4, decay, min_m),
              EQ_TOL);
  EXPECT_NEAR(v_rep(PI / 2.0, 0.3, 0.3, -PI / 2.0).norm(), 0.0, EQ_TOL);  // midway: no push
  // A neighbouring zone's echo is the same side (a wall), not the other one.
  EXPECT_TRUE(v_rep(PI / 2.0, 0.3, 0.4, PI / 4.0).isApprox(v_rep(0.0, 0.3, 0.4, PI / 4.0)));
  VpfParams bad;
  bad.field.opposite_obstacle_min_rad = 4.0;
  ASSERT_EQ(bad.validate().size(), 1u);
  EXPECT_EQ(bad.validate()[0].rfind("field.opposite_obstacle_min_rad", 0), 0u) << bad.validate()[0];
}

TEST(VpfController, SlideBandTurnsVsumAlongWhatTheGovernorWouldStopAt)
{
  // A person close behind pushes the robot forward (the human case: obstacle
  // terms suppressed); a thing ahead-left is 0.1 m away, inside 0.08 + 0.1 m.
  const Vec2 goal(6.0, 0.0);
  const Vec2 ahead_left = bearingUnit(PI / 4.0);
  auto vsum = [&](double band_m, hfr::ZoneClass thing, double thing_clearance_m) {
    VpfParams params;
    params.governor.obstacle_margin_m = 0.08;
    params.governor.slide_band_m = band_m;
    VpfController c(params, robot());
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, robot().radius_m + 0.3, PI);
    put(p, thing, robot().radius_m + thing_clearance_m, PI / 4.0);
    const VpfOutput out = c.step(at(0.0, 0.0, 0.0, 0.0), goal, p, 0.0);
    EXPECT_EQ(out.vpf_case, VpfCase::HUMAN);
    return out.terms.v_sum;
  };
  EXPECT_GT(vsum(-1.0, hfr::ZoneClass::OBJECT, 0.1).dot(ahead_left), 0.1);  // off: into it
  const Vec2 slid = vsum(0.1, hfr::ZoneClass::OBJECT, 0.1);
  EXPECT_NEAR(slid.dot(ahead_left), 0.0, EQ_TOL);  // along it...
  EXPECT_GT(slid.dot(bearingUnit(-PI / 4.0)), 0.1);  // ...ahead-right, away from the person
  EXPECT_NEAR(vsum(0.1, hfr::ZoneClass::UNKNOWN, 0.1).dot(ahead_left), 0.0, EQ_TOL);
  // Beyond the band V_sum is kept; a person there is the human terms' business.
  EXPECT_GT(vsum(0.1, hfr::ZoneClass::OBJECT, 0.3).dot(ahead_left), 0.1);
  EXPECT_TRUE(vsum(0.1, hfr::ZoneClass::HUMAN, 0.1).isApprox(vsum(-1.0, hfr::ZoneClass::HUMAN, 0.1)));
}

TEST(VpfController, PredictionTurnsAwayFromAWalkerCrossingThePath)
{
  // Nothing in the zones: the VPF drives straight at 0.5 m/s. A walker 1.5 m
  // ahead and 1.5 m to the right walks left at 1 m/s, into that path.
  const Vec2 goal(6.0, 0.0);
  const std::vector<WalkerTrack> walker{WalkerTrack{Vec2(1.5, -1.5), Vec2(0.0, 1.0), -INF, INF}};
  auto command = [&](bool enabled) {
    VpfParams params;
    params.prediction.enabled = enabled;
    return stepWithWalkers(params, walker, goal, eightZones(0.0), 0.5);
  };
  const VpfOutput off = command(false), on = command(true);
  EXPECT_FALSE(off.dodging);
  EXPECT_TRUE(std::isinf(off.predicted_clearance_m));
  EXPECT_TRUE(on.dodging);
  EXPECT_GE(on.predicted_clearance_m, VpfParams{}.prediction.min_clearance_m);  // of the replacement
  EXPECT_TRUE(on.v_m_s != off.v_m_s || on.omega_rad_s != off.omega_rad_s);
  // Beyond dodge_range_m of the robot's rim the walker is the VPF's, within
  // it the dodge's.
  const double gap_m = walker[0].position_m.norm() - robot().radius_m - VpfParams{}.prediction.body_radius_m;
  auto within = [&](double range_m) {
    VpfParams params;
    params.prediction.enabled = true;
    params.prediction.dodge_range_m = range_m;
    return stepWithWalkers(params, walker, goal, eightZones(0.0), 0.5);
  };
  const VpfOutput beyond = within(gap_m - 0.05), inside = within(gap_m + 0.05);
  EXPECT_FALSE(beyond.dodging);
  EXPECT_EQ(beyond.v_m_s, off.v_m_s);
  EXPECT_EQ(beyond.omega_rad_s, off.omega_rad_s);
  EXPECT_TRUE(inside.dodging);
  EXPECT_EQ(inside.v_m_s, on.v_m_s);
  EXPECT_EQ(inside.omega_rad_s, on.omega_rad_s);
  // The baseline without human priority has no walker prediction either.
  VpfParams baseline;
  baseline.prediction.enabled = true;
  baseline.human_priority = false;
  const VpfOutput b = stepWithWalkers(baseline, walker, goal, eightZones(0.0), 0.5);
  EXPECT_FALSE(b.dodging);
  EXPECT_EQ(b.v_m_s, off.v_m_s);
  EXPECT_EQ(b.omega_rad_s, off.omega_rad_s);
}

TEST(VpfController, TheDodgeBacksAwayOnlyWithPredictionsReverseSpeed)
{
  // A walker 0.9 m ahead walking at the robot at 0.8 m/s between two walls
  // 0.25 m from its sides: forward it cannot get clear, backing away it can.
  const Vec2 goal(6.0, 0.0);
  const std::vector<WalkerTrack> walker{WalkerTrack{Vec2(0.9, 0.0), Vec2(-0.8, 0.0), -INF, INF}};
  auto command = [&](double reverse_m_s) {
    VpfParams params;
    params.prediction.enabled = true;
    params.prediction.max_reverse_speed_m_s = reverse_m_s;
    hfr::Perception p = eightZones(0.0);
    put(p, hfr::ZoneClass::HUMAN, 0.9 - VpfParams{}.prediction.body_radius_m, 0.0);
    put(p, hfr::ZoneClass::OBJECT, robot().radius_m + 0.25, PI / 2.0);
    put(p, hfr::ZoneClass::OBJECT, robot().radius_m + 0.25, -PI / 2.0);
    return stepWithWalkers(params, walker, goal, p);
  };
  EXPECT_GE(command(0.0).v_m_s, 0.0);
  const VpfOutput back = command(0.6);
  EXPECT_TRUE(back.dodging);
  EXPECT_LT(back.v_m_s, 0.0);  // the first step of the ramp (1 m/s^2)
}

TEST(VpfController, StandingBodiesGetTheDodgesBerthButNotOneAtTheGoal)
{
  // Something small 2 m ahead and 0.3 m left of the way to the goal (a
  // person who never moved, to sonar a pillar). Driven past in closed loop,
  // seen as one OBJECT echo; returns the least clearance from its rim [m].
  auto pass = [](double standing_range_m, const Vec2& goal, bool& reached) {
    VpfParams params;
    params.prediction.enabled = true;
    params.prediction.standing_range_m = standing_range_m;
    params.prediction.min_clearance_m = 0.5;  // config/vpf.yaml's
    VpfController c(params, robot());
    const Vec2 body(2.0, 0.3);
    const double body_radius_m = 0.25;
    hfr::Pose2 pose;
    double v = 0.0, omega = 0.0, least = INF;
    reached = false;
    for (double t = 0.0; t < 30.0 && !reached; t += DT_S)
    {
      const Vec2 local = pose.toLocal(body);
      least = std::min(least, local.norm() - body_radius_m - robot().radius_m);
      hfr::Perception p = eightZones(t);
      if (local.norm() - body_radius_m <= 3.0)
        put(p, hfr::ZoneClass::OBJECT, local.norm() - body_radius_m, std::atan2(local.y(), local.x()));
      const VpfOutput out = c.step(at(pose.x_m, pose.y_m, pose.yaw_rad, t, v, omega), goal, p, t);
      reached = out.status == NavStatus::GOAL_REACHED;
      v = out.v_m_s;
      omega = out.omega_rad_s;
      advance(pose, v, omega);
    }
    return least;
  };
  bool reached = false;
  const double without = pass(0.0, Vec2(4.0, 0.0), reached);
  EXPECT_TRUE(reached);
  const double with = pass(0.8, Vec2(4.0, 0.0), reached);
  EXPECT_TRUE(reached);
  EXPECT_LT(without, 0.4);
  EXPECT_GT(with, 0.45);
  // A goal 0.6 m beyond its centre lies within its berth: the robot still goes there.
  pass(0.8, Vec2(2.6, 0.3), reached);
  EXPECT_TRUE(reached);
}

TEST(VpfController, AWallSeenInTwoConesIsNoStandingBody)
{
  // Driving to a goal 4 m ahead along a wall 0.55 m right of the rim, seen
  // by the right and front-right sonars at the range of its nearest point
  // in each cone: two zones, small to compact_object. Returns in how many
  // frames after the first second, until the goal, the dodge kept a
  // standing body's berth.
  auto drive = [](double max_fit_cost) {
    VpfParams params;
    params.prediction.enabled = true;
    params.prediction.standing_range_m = 0.8;
    params.prediction.standing_max_fit_cost = max_fit_cost;
    params.prediction.min_clearance_m = 0.5;  // config/vpf.yaml's
    VpfController c(params, robot());
    const double wall_y_m = -0.75;
    hfr::Pose2 pose;
    double v = 0.0, omega = 0.0;
    int frames = 0;
    for (double t = 0.0; t < 12.0; t += DT_S)
    {
      hfr::Perception p = eightZones(t);
      hfr::control::test::putWallBelow(p, pose, wall_y_m, {6, 7});
      const VpfOutput out = c.step(at(pose.x_m, pose.y_m, pose.yaw_rad, t, v, omega), Vec2(4.0, 0.0), p, t);
      if (out.status == NavStatus::GOAL_REACHED) break;
      frames += t >= 1.0 && out.standing_bodies > 0 ? 1 : 0;
      v = out.v_m_s;
      omega = out.omega_rad_s;
      advance(pose, v, omega);
    }
    return frames;
  };
  // Asking no fit (9 sigma^2 an echo is the most), the wall is a body all
  // the way; with the fit, once the robot has driven along it, it is not.
  const int without = drive(EchoHistory::MISS_COST);
  const int with = drive(PredictionParams{}.standing_max_fit_cost);
  EXPECT_GT(without, 120);  // of about 160 frames
  EXPECT_LT(with, without / 4);
}

TEST(VpfController, TheWalkerTrackerTakesAFramesEchoesAfterItsCommand)
{
  // step() leaves the frame's HUMAN echoes to track(), so that the tracker's
  // fits are not between a sensor frame and its command; a step whose
  // caller did not call track() runs the last one first. (From t = 1 s: a
  // tracker that never ran is stamped 0.)
  VpfParams params;
  params.prediction.enabled = true;
  VpfController c(params, robot());
  const Vec2 goal(6.0, 0.0);
  auto frame = [&](double t_s) {
    hfr::Perception p = eightZones(t_s);
    put(p, hfr::ZoneClass::HUMAN, 1.5, 0.0);
    return c.step(at(0.0, 0.0, 0.0, t_s), goal, p, t_s);
  };
  EXPECT_EQ(frame(1.0).status, NavStatus::MOVING);
  EXPECT_TRUE(c.walkers().tracks().empty());
  EXPECT_TRUE(c.track());
  ASSERT_EQ(c.walkers().tracks().size(), 1u);
  EXPECT_EQ(c.walkers().stampS(), 1.0);
  EXPECT_FALSE(c.track());  // nothing left
  frame(1.05);
  EXPECT_EQ(c.walkers().stampS(), 1.0);
  frame(1.1);  // without track() after 1.05: this step ran it
  EXPECT_EQ(c.walkers().stampS(), 1.05);
  EXPECT_TRUE(c.track());
  EXPECT_EQ(c.walkers().stampS(), 1.1);
  ASSERT_EQ(c.walkers().tracks().size(), 1u);
  // reset() forgets a frame left for track() too.
  frame(1.15);
  c.reset();
  EXPECT_FALSE(c.track());
  EXPECT_TRUE(c.walkers().tracks().empty());
  // So does the clock going back: the tracks of before are not dodged.
  for (int k = 0; k < 30; ++k)
  {
    frame(2.0 + 0.05 * k);
    c.track();
  }
  ASSERT_FALSE(c.walkers().tracks().empty());
  frame(0.5);
  EXPECT_TRUE(c.walkers().tracks().empty());
}

TEST(VpfController, TheDodgeMovesTheTrackersWalkersOnToTheFramesTime)
{
  // Someone walking at the robot from 2.6 m at 0.6 m/s for 2 s, tracked with
  // the alpha-beta filter alone (believed once 1 s old); the robot drives
  // at them. A step 0.3 s after the tracker's last update dodges them when
  // they are within dodge_range_m only once moved on by those 0.3 s; 0.6 s
  // after it (beyond coast_s, 0.5 s) the track is gone.
  VpfParams params;
  params.prediction.enabled = true;
  params.prediction.fit_window_s = 0.0;
  params.prediction.fit_min_s = 0.0;
  const Vec2 goal(6.0, 0.0);
  constexpr int FRAMES = 40;
  auto walk = [&](VpfController& c) {
    for (int k = 0; k <= FRAMES; ++k)
    {
      const double t = 1.0 + 0.05 * k;
      hfr::Perception p = eightZones(t);
      put(p, hfr::ZoneClass::HUMAN, 2.6 - 0.6 * 0.05 * k, 0.0);
      c.step(at(0.0, 0.0, 0.0, t, 0.5), goal, p, t);
      c.track();
    }
  };
  VpfController probe(params, robot());
  walk(probe);
  ASSERT_EQ(probe.walkers().tracks().size(), 1u);
  const WalkerTrack& w = probe.walkers().tracks()[0];
  ASSERT_TRUE(probe.walkers().confident(w));
  ASSERT_LT(w.velocity_m_s.x(), -0.3);
  const double rim_m = robot().radius_m + params.prediction.body_radius_m;
  const double gap_m = w.position_m.norm() - rim_m, moved_gap_m = (w.position_m + 0.3 * w.velocity_m_s).norm() - rim_m;
  ASSERT_LT(moved_gap_m, gap_m - 0.05);
  params.prediction.dodge_range_m = 0.5 * (gap_m + moved_gap_m);
  const double last_s = 1.0 + 0.05 * FRAMES;
  auto later = [&](double after_s) {
    VpfController c(params, robot());
    walk(c);
    return c.step(at(0.0, 0.0, 0.0, last_s + after_s, 0.5), goal, eightZones(last_s + after_s), last_s + after_s);
  };
  EXPECT_TRUE(later(0.3).dodging);
  EXPECT_FALSE(later(0.6).dodging);
  // Not moved on (0.3 s earlier), the walker is beyond the range.
  params.prediction.dodge_range_m = gap_m - 0.02;
  EXPECT_FALSE(later(0.0).dodging);
}

TEST(VpfController, PredictionParamsAreValidated)
{
  VpfParams params;
  params.prediction.horizon_s = 0.0;
  const std::vector<std::string> e = params.validate();
  ASSERT_FALSE(e.empty());
  EXPECT_EQ(e[0].rfind("prediction.horizon_s", 0), 0u) << e[0];
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
  {
    VpfParams q;
    q.prediction.dodge_range_m = bad;
    const std::vector<std::string> eq = q.validate();
    ASSERT_EQ(eq.size(), 1u) << bad;
    EXPECT_EQ(eq[0].rfind("prediction.dodge_range_m", 0), 0u) << eq[0];
  }
}

namespace {

// A corridor 2.0 m wide (walls 0.7 m to the left, in A1, and 1.3 m to the
// right, OBJECT) with a person ahead of the robot, @p beyond_gap_m further
// from its rim than follow.gap_m (HUMAN, in A0), whom the walker tracker
// follows at @p velocity; the goal 5 m ahead unless given.
struct Corridor
{
  VpfParams params;
  std::vector<WalkerTrack> walkers;
  hfr::Perception perception = eightZones(0.0);
  Vec2 goal = Vec2(5.0, 0.0);

  explicit Corridor(const Vec2& velocity, double beyond_gap_m = 0.2)
  {
    params.prediction.enabled = true;
    params.follow.enabled = true;
    params.human_zone.zone.radius_m = 1.6;  // config/vpf.yaml's A0
    const double centre_m = robot().radius_m + params.follow.gap_m + beyond_gap_m + params.prediction.body_radius_m;
    walkers.push_back(WalkerTrack{Vec2(centre_m, 0.0), velocity, -INF, INF});
    put(perception, hfr::ZoneClass::HUMAN, centre_m - params.prediction.body_radius_m, 0.0);
    put(perception, hfr::ZoneClass::OBJECT, 0.7, PI / 2.0);
    put(perception, hfr::ZoneClass::OBJECT, 1.3, -PI / 2.0);
  }

  VpfOutput step(double v_m_s = 0.0) const { return stepWithWalkers(params, walkers, goal, perception, v_m_s); }

  /// The command after 2 s of the same inputs, the robot standing at the origin.
  VpfOutput settled() const
  {
    VpfController c(params, robot());
    c.overrideWalkers(walkers);
    double t = 0.0;
    return repeat(c, at(0.0, 0.0, 0.0, 0.0), goal, perception, 40, t);
  }
};

}  // namespace

TEST(VpfController, FollowsAWalkerAheadInACorridorInsteadOfGoingRound)
{
  const Corridor corridor(Vec2(0.2, 0.0));
  const VpfOutput out = corridor.step();
  ASSERT_EQ(out.vpf_case, VpfCase::HUMAN);
  EXPECT_TRUE(out.following);
  EXPECT_EQ(out.terms.v_rep_human, Vec2::Zero());
  EXPECT_EQ(out.terms.v_rot_human, Vec2::Zero());
  EXPECT_LT(out.terms.v_rep.y(), 0.0);  // the left wall's terms act instead
  // The walker's 0.2 m/s plus gain_1_s (1 / s) times the 0.2 m beyond gap_m.
  EXPECT_NEAR(out.follow_cap_m_s, 0.4, EQ_TOL);
  EXPECT_LE(out.v_m_s, out.follow_cap_m_s);
  // At gap_m the robot keeps their pace; nearer it waits for them.
  const VpfOutput paced = Corridor(Vec2(0.2, 0.0), 0.0).settled();
  EXPECT_TRUE(paced.following);
  EXPECT_NEAR(paced.v_m_s, std::min(0.2, paced.speed_cap.max_forward_m_s), CMD_TOL);
  EXPECT_EQ(Corridor(Vec2(0.2, 0.0), -0.3).settled().v_m_s, 0.0);
}

TEST(VpfController, GoesRoundWhoeverItShouldNotFollow)
{
  auto goesRound = [](const Corridor& corridor, const std::string& why) {
    SCOPED_TRACE(why);
    const VpfOutput out = corridor.step();
    EXPECT_EQ(out.vpf_case, VpfCase::HUMAN);
    EXPECT_FALSE(out.following);
    EXPECT_TRUE(std::isinf(out.follow_cap_m_s));
    EXPECT_GT(out.terms.v_rep_human.norm(), 0.0);
  };
  Corridor off(Vec2(0.2, 0.0));
  off.params.follow.enabled = false;
  goesRound(off, "follow disabled");
  Corridor open(Vec2(0.2, 0.0));
  open.perception.zones[6] = eightZones(0.0).zones[6];
  goesRound(open, "a wall on one side only");
  Corridor people(Vec2(0.2, 0.0));
  people.perception.zones[2].decision = people.perception.zones[6].decision = hfr::ZoneClass::HUMAN;
  goesRound(people, "people on both sides, not walls");
  goesRound(Corridor(Vec2(-0.2, 0.0)), "walking at the robot");
  goesRound(Corridor(Vec2(0.0, 0.3)), "walking across");
  goesRound(Corridor(Vec2(0.2, 0.3)), "walking away, but not the robot's way");
  Corridor before(Vec2(0.2, 0.0));
  before.goal = Vec2(1.0, 0.0);
  goesRound(before, "the goal before them");
  Corridor closing(Vec2(0.2, 0.0));
  closing.walkers.push_back(WalkerTrack{Vec2(-1.2, 0.0), Vec2(0.5, 0.0), -INF, INF});
  goesRound(closing, "someone else closing from behind");
  Corridor far(Vec2(0.2, 0.0));
  far.params.follow.max_range_m = 0.9;
  goesRound(far, "beyond max_range_m");
}

TEST(VpfController, FollowParamsAreValidated)
{
  EXPECT_TRUE(FollowParams{}.validate().empty());
  auto problems = [](const std::function<void(FollowParams&)>& set) {
    VpfParams p;
    set(p.follow);
    return p.validate();
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [set, key] : std::vector<std::pair<std::function<void(FollowParams&)>, std::string>>{
           {[](FollowParams& f) { f.max_width_m = 0.0; }, "follow.max_width_m"},
           {[](FollowParams& f) { f.half_angle_rad = 2.0; }, "follow.half_angle_rad"},
           {[&](FollowParams& f) { f.max_range_m = nan; }, "follow.max_range_m"},
           {[](FollowParams& f) { f.min_speed_m_s = -0.1; }, "follow.min_speed_m_s"},
           {[](FollowParams& f) { f.gap_m = -0.1; }, "follow.gap_m"},
           {[](FollowParams& f) { f.gain_1_s = 0.0; }, "follow.gain_1_s"}})
  {
    const std::vector<std::string> e = problems(set);
    ASSERT_EQ(e.size(), 1u) << key;
    EXPECT_EQ(e[0].rfind(key, 0), 0u) << e[0];
  }
}
