// Speed-and-separation governor: stopping-distance property and unknown zones.
#include "human_friendly_robot/control/safety_governor.h"

#include "human_friendly_robot/common/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using hfr::PI;
using namespace hfr::control;

namespace {

constexpr double EQ_TOL = 1e-9;     // closed-form values
constexpr double SIM_TOL = 2e-3;    // [m] integration error of the 1 ms stopping simulation
constexpr double TIGHT_STEP = 1e-3; // [m/s] the cap is the largest safe speed to this resolution

hfr::Perception eightZones()
{
  hfr::Perception p;
  p.trusted = true;
  for (int i = 0; i < 8; ++i)
  {
    hfr::ZoneReport z;
    const double c = hfr::wrapAngle(i * PI / 4.0);
    z.bearing_min_rad = c - PI / 8.0;
    z.bearing_max_rad = c + PI / 8.0;
    z.bearing_rad = c;
    z.decision = hfr::ZoneClass::FREE;
    p.zones.push_back(z);
  }
  return p;
}

// Robot approaches at u, keeps u for T_r, then brakes at b; the human walks
// toward it at v_h all along. Returns the smallest gap [m].
double simulatedMinimumGap(const GovernorParams& p, double gap_m, double u)
{
  const double dt = 1e-3;
  double speed = u, min_gap = gap_m;
  for (double t = 0.0; t < 30.0; t += dt)
  {
    if (t >= p.reaction_time_s) speed = std::max(0.0, speed - p.braking_decel_m_s2 * dt);
    gap_m -= (speed + p.human_speed_m_s) * dt;
    min_gap = std::min(min_gap, gap_m);
    if (speed == 0.0) break;  // from here on only the human moves: contact is not the robot's motion
  }
  return min_gap;
}

}  // namespace

TEST(SafetyGovernor, MaxApproachSpeedHandComputed)
{
  const GovernorParams p;
  // B = 0.15 + 1.6 / 1.0 = 1.75, D = 1.0 - 0.05 - 1.6 * 0.15 = 0.71,
  // u = -1.75 + sqrt(1.75^2 + 2 * 0.71) = 0.367191535974013
  EXPECT_NEAR(maxApproachSpeed(p, 1.0), 0.367191535974013, EQ_TOL);
  // D <= 0: cannot keep the margin even standing still
  EXPECT_NEAR(maxApproachSpeed(p, 0.29), 0.0, EQ_TOL);
  EXPECT_NEAR(maxApproachSpeed(p, std::nan("")), 0.0, EQ_TOL);
  EXPECT_EQ(maxApproachSpeed(p, std::numeric_limits<double>::infinity()), std::numeric_limits<double>::infinity());
  // closingDistance is the model's left side: at the cap it equals s - C
  EXPECT_NEAR(closingDistance(p, 0.367191535974013), 1.0 - 0.05, EQ_TOL);
}

TEST(SafetyGovernor, StoppingDistancePropertyOverHumanDistances)
{
  GovernorParams p;
  for (double s = 0.0; s <= 4.0; s += 0.02)
  {
    const double u = maxApproachSpeed(p, s);
    ASSERT_GE(u, 0.0);
    if (u <= 0.0) continue;
    // the model holds at the cap...
    EXPECT_LE(closingDistance(p, u), s - p.margin_m + EQ_TOL) << "clearance " << s;
    // ...the cap is the largest such speed...
    EXPECT_GT(closingDistance(p, u + TIGHT_STEP), s - p.margin_m) << "clearance " << s;
    // ...and a time simulation of reaction and braking keeps the margin.
    EXPECT_GE(simulatedMinimumGap(p, s, u), p.margin_m - SIM_TOL) << "clearance " << s;
  }
}

TEST(SafetyGovernor, CapsSpeedTowardADetectedHuman)
{
  const GovernorParams p;
  hfr::Perception perception = eightZones();
  perception.zones[0].decision = hfr::ZoneClass::HUMAN;
  perception.zones[0].range_m = 1.2;  // clearance 1.0 from a 0.2 m robot
  perception.zones[0].bearing_rad = 0.0;
  SpeedCap cap = computeSpeedCap(p, perception, 0.2);
  EXPECT_EQ(cap.cause, SpeedLimitCause::HUMAN_SEPARATION);
  EXPECT_NEAR(cap.max_forward_m_s, 0.367191535974013, EQ_TOL);
  // at 60 deg only half of the forward speed closes the gap
  perception.zones[0].bearing_rad = PI / 3.0;
  EXPECT_NEAR(computeSpeedCap(p, perception, 0.2).max_forward_m_s, 0.367191535974013 / 0.5, 1e-6);
  // beside or behind: driving forward does not close the gap
  perception.zones[0].bearing_rad = PI / 2.0 + 0.1;
  EXPECT_EQ(computeSpeedCap(p, perception, 0.2).cause, SpeedLimitCause::NONE);
  // disabled: no cap at all
  GovernorParams off;
  off.enabled = false;
  perception.zones[0].bearing_rad = 0.0;
  EXPECT_EQ(computeSpeedCap(off, perception, 0.2).cause, SpeedLimitCause::NONE);
}

TEST(SafetyGovernor, HumanHalfAngleLeavesPeopleBesideAheadUncapped)
{
  GovernorParams p;
  p.human_half_angle_rad = 0.4;
  p.obstacle_stop_for_people = false;  // the human cap alone (see the next test)
  hfr::Perception perception = eightZones();
  perception.zones[1].decision = hfr::ZoneClass::HUMAN;  // 45 deg, 0.1 m from the rim: passed, not capped
  perception.zones[1].range_m = 0.3;
  EXPECT_EQ(computeSpeedCap(p, perception, 0.2).cause, SpeedLimitCause::NONE);
  EXPECT_EQ(computeSpeedCap(GovernorParams(), perception, 0.2).cause, SpeedLimitCause::HUMAN_SEPARATION);
  perception.zones[0].decision = hfr::ZoneClass::HUMAN;  // straight ahead at 1.0 m clearance: capped as before
  perception.zones[0].range_m = 1.2;
  const SpeedCap cap = computeSpeedCap(p, perception, 0.2);
  EXPECT_EQ(cap.cause, SpeedLimitCause::HUMAN_SEPARATION);
  EXPECT_NEAR(cap.max_forward_m_s, 0.367191535974013, EQ_TOL);
  // Without zones the nearest human is held to the same angle.
  hfr::Perception bare;
  bare.trusted = true;
  bare.nearest_human = hfr::Nearest{true, 0.3, PI / 4.0};
  EXPECT_EQ(computeSpeedCap(p, bare, 0.2).cause, SpeedLimitCause::NONE);
  // A human we cannot place still stops the robot.
  bare.nearest_human.bearing_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(computeSpeedCap(p, bare, 0.2).max_forward_m_s, 0.0);
}

TEST(SafetyGovernor, PeopleBesideAheadAreStoppedForAsObstaclesAre)
{
  GovernorParams p;
  p.human_half_angle_rad = 0.4;  // no human cap at 45 deg
  const double cos45 = std::cos(PI / 4.0);
  hfr::Perception perception = eightZones();
  perception.zones[1].decision = hfr::ZoneClass::HUMAN;  // 45 deg, 0.1 m from the rim
  perception.zones[1].range_m = 0.3;
  SpeedCap cap = computeSpeedCap(p, perception, 0.2);
  EXPECT_EQ(cap.cause, SpeedLimitCause::HUMAN_STOP);
  EXPECT_NEAR(cap.max_forward_m_s, maxObstacleApproachSpeed(p, 0.1) / cos45, EQ_TOL);
  EXPECT_LT(cap.max_forward_m_s, 0.5);
  // Within the margin: no closer at all.
  perception.zones[1].range_m = 0.2 + 0.5 * p.obstacle_margin_m;
  EXPECT_EQ(computeSpeedCap(p, perception, 0.2).max_forward_m_s, 0.0);
  // 1 m away the robot passes them at full speed (the human terms steer it).
  perception.zones[1].range_m = 1.2;
  EXPECT_GT(computeSpeedCap(p, perception, 0.2).max_forward_m_s, 1.0);
  // Beside: driving on does not close the gap.
  perception.zones[1] = eightZones().zones[1];
  perception.zones[2].decision = hfr::ZoneClass::HUMAN;
  perception.zones[2].range_m = 0.25;
  EXPECT_EQ(computeSpeedCap(p, perception, 0.2).cause, SpeedLimitCause::NONE);
  // Off with obstacle_stop too.
  perception.zones[2] = eightZones().zones[2];
  perception.zones[1].decision = hfr::ZoneClass::HUMAN;
  perception.zones[1].range_m = 0.3;
  p.obstacle_stop = false;
  EXPECT_EQ(computeSpeedCap(p, perception, 0.2).cause, SpeedLimitCause::NONE);
  // Without zones, the nearest human the same way.
  p.obstacle_stop = true;
  hfr::Perception bare;
  bare.trusted = true;
  bare.nearest_human = hfr::Nearest{true, 0.3, PI / 4.0};
  cap = computeSpeedCap(p, bare, 0.2);
  EXPECT_EQ(cap.cause, SpeedLimitCause::HUMAN_STOP);
  EXPECT_NEAR(cap.max_forward_m_s, maxObstacleApproachSpeed(p, 0.1) / cos45, EQ_TOL);
}

TEST(SafetyGovernor, UsesNearestHumanWithoutZones)
{
  hfr::Perception perception;
  perception.trusted = true;
  perception.nearest_human.valid = true;
  perception.nearest_human.range_m = 1.2;
  EXPECT_NEAR(computeSpeedCap(GovernorParams(), perception, 0.2).max_forward_m_s, 0.367191535974013, EQ_TOL);
}

TEST(SafetyGovernor, SlowsWhereZonesAreUnknown)
{
  const GovernorParams p;
  hfr::Perception perception = eightZones();
  perception.zones[4].decision = hfr::ZoneClass::UNKNOWN;  // behind: no effect
  EXPECT_EQ(computeSpeedCap(p, perception, 0.2).cause, SpeedLimitCause::NONE);
  perception.zones[1].decision = hfr::ZoneClass::UNKNOWN;  // 45 deg: overlaps +-60 deg
  SpeedCap cap = computeSpeedCap(p, perception, 0.2);
  EXPECT_EQ(cap.cause, SpeedLimitCause::UNKNOWN_ZONE);
  EXPECT_NEAR(cap.max_forward_m_s, p.unknown_speed_m_s, EQ_TOL);
  // a human closer than the unknown cap allows wins
  perception.zones[0].decision = hfr::ZoneClass::HUMAN;
  perception.zones[0].range_m = 0.6;
  cap = computeSpeedCap(p, perception, 0.2);
  EXPECT_EQ(cap.cause, SpeedLimitCause::HUMAN_SEPARATION);
  EXPECT_LT(cap.max_forward_m_s, p.unknown_speed_m_s);
  GovernorParams no_unknown;
  no_unknown.slow_in_unknown = false;
  perception.zones[0].decision = hfr::ZoneClass::FREE;
  EXPECT_EQ(computeSpeedCap(no_unknown, perception, 0.2).cause, SpeedLimitCause::NONE);
}

TEST(SafetyGovernor, ParamsValidateEveryProblem)
{
  EXPECT_TRUE(GovernorParams().validate().empty());
  GovernorParams p;
  p.braking_decel_m_s2 = 0.0;
  p.margin_m = -1.0;
  p.unknown_half_angle_rad = 0.0;
  p.slide_band_m = std::numeric_limits<double>::quiet_NaN();
  p.human_half_angle_rad = 2.0;  // beyond pi/2: behind the robot's side-to-side line
  EXPECT_EQ(p.validate().size(), 5u);
  p = GovernorParams();
  p.slide_band_m = -1.0;  // off
  EXPECT_TRUE(p.validate().empty());
}
