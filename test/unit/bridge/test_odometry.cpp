// Odometry from synthetic encoder ticks against the analytic pose, tick
// wrap-around, refused jumps and bad driver time.
#include "human_friendly_robot/bridge/odometry.h"
#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace {

namespace bridge = hfr::bridge;
using bridge::OdomUpdate;

/// Straight motion is integrated exactly (up to rounding).
constexpr double STRAIGHT_TOL_M = 1e-9;
/// Midpoint integration shortens each arc step by ~ s * dtheta^2 / 24: about
/// 1e-6 m over a whole circle of the test; 1e-5 m leaves margin.
constexpr double ARC_TOL_M = 1e-5;
constexpr double HEADING_TOL_RAD = 1e-9;
constexpr double TWIST_TOL = 1e-9;
constexpr int64_t STEP_US = 20'000;  // the driver's 50 Hz
constexpr double STEP_S = 0.02;
constexpr int64_t START_US = 1'000'000;

hfr::DriveConfig drive() { return hfr::RobotConfig::reference().drive; }

/// Wheel travel of @p ticks [m].
double metres(int ticks)
{
  const hfr::DriveConfig d = drive();
  return ticks * 2.0 * hfr::PI / d.ticks_per_rev * d.wheel_radius_m;
}

/// a + d on a wrapping int32 counter.
int32_t addTicks(int32_t a, int32_t d)
{
  return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(d));
}

/// Feeds @p steps samples advancing by the given ticks per step from @p left0/right0.
void feed(bridge::Odometry& odom, int steps, int32_t dl, int32_t dr, int32_t left0 = 0, int32_t right0 = 0)
{
  int32_t l = left0, r = right0;
  int64_t t = START_US;
  ASSERT_EQ(odom.update(l, r, t), OdomUpdate::FIRST_SAMPLE);
  for (int i = 0; i < steps; ++i)
  {
    l = addTicks(l, dl);
    r = addTicks(r, dr);
    t += STEP_US;
    ASSERT_EQ(odom.update(l, r, t), OdomUpdate::OK) << "step " << i;
  }
}

}  // namespace

TEST(Odometry, FirstSampleIsOnlyTheReference)
{
  bridge::Odometry odom(drive());
  EXPECT_EQ(odom.update(123'456, -98'765, START_US), OdomUpdate::FIRST_SAMPLE);
  EXPECT_NEAR(odom.pose().x_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().yaw_rad, 0.0, HEADING_TOL_RAD);
  EXPECT_NEAR(odom.twist().v_m_s, 0.0, TWIST_TOL);
}

TEST(Odometry, StraightLineMatchesTheTicks)
{
  bridge::Odometry odom(drive());
  const int steps = 500, per_step = 20;
  feed(odom, steps, per_step, per_step, 1000, -7000);
  EXPECT_NEAR(odom.pose().x_m, metres(steps * per_step), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().yaw_rad, 0.0, HEADING_TOL_RAD);
  EXPECT_NEAR(odom.twist().v_m_s, metres(per_step) / STEP_S, TWIST_TOL);
  EXPECT_NEAR(odom.twist().omega_rad_s, 0.0, TWIST_TOL);
}

TEST(Odometry, ReversingDrivesBackwards)
{
  bridge::Odometry odom(drive());
  feed(odom, 100, -15, -15);
  EXPECT_NEAR(odom.pose().x_m, -metres(1500), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.twist().v_m_s, -metres(15) / STEP_S, TWIST_TOL);
}

TEST(Odometry, CircleMatchesTheAnalyticArc)
{
  const hfr::DriveConfig d = drive();
  const int dl = 10, dr = 20;  // ticks per 20 ms: a left turn
  const double sl = metres(dl), sr = metres(dr);
  const double ds = 0.5 * (sl + sr);                      // path per step [m]
  const double dtheta = (sr - sl) / d.wheel_separation_m; // heading per step [rad]
  const double radius = ds / dtheta;
  for (int steps : {100, 614, 1228, 2457})  // up to about one full turn
  {
    bridge::Odometry odom(drive());
    feed(odom, steps, dl, dr);
    const double theta = steps * dtheta;
    EXPECT_NEAR(odom.pose().x_m, radius * std::sin(theta), ARC_TOL_M) << steps << " steps";
    EXPECT_NEAR(odom.pose().y_m, radius * (1.0 - std::cos(theta)), ARC_TOL_M) << steps << " steps";
    EXPECT_NEAR(hfr::angleDiff(odom.pose().yaw_rad, theta), 0.0, HEADING_TOL_RAD) << steps << " steps";
    EXPECT_GT(odom.pose().yaw_rad, -hfr::PI);
    EXPECT_LE(odom.pose().yaw_rad, hfr::PI);
    EXPECT_NEAR(odom.twist().v_m_s, ds / STEP_S, TWIST_TOL);
    EXPECT_NEAR(odom.twist().omega_rad_s, dtheta / STEP_S, TWIST_TOL);
  }
}

TEST(Odometry, TurningOnTheSpotKeepsThePosition)
{
  bridge::Odometry odom(drive());
  feed(odom, 50, -12, 12);
  const double dtheta = 2.0 * metres(12) / drive().wheel_separation_m;
  EXPECT_NEAR(odom.pose().x_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().yaw_rad, hfr::wrapAngle(50 * dtheta), HEADING_TOL_RAD);
  EXPECT_NEAR(odom.twist().v_m_s, 0.0, TWIST_TOL);
}

TEST(Odometry, TicksWrapAroundGoingForward)
{
  bridge::Odometry odom(drive());
  const int32_t near_max = std::numeric_limits<int32_t>::max() - 25;
  feed(odom, 10, 10, 10, near_max, near_max);  // passes INT32_MAX after 3 steps
  EXPECT_NEAR(odom.pose().x_m, metres(100), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.twist().v_m_s, metres(10) / STEP_S, TWIST_TOL);
}

TEST(Odometry, TicksWrapAroundGoingBackward)
{
  bridge::Odometry odom(drive());
  const int32_t near_min = std::numeric_limits<int32_t>::min() + 25;
  feed(odom, 10, -10, -10, near_min, near_min);  // passes INT32_MIN after 3 steps
  EXPECT_NEAR(odom.pose().x_m, -metres(100), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.twist().v_m_s, -metres(10) / STEP_S, TWIST_TOL);
}

TEST(Odometry, OneWheelWrappingWhileTheOtherDoesNot)
{
  bridge::Odometry odom(drive());
  ASSERT_EQ(odom.update(std::numeric_limits<int32_t>::max(), 0, START_US), OdomUpdate::FIRST_SAMPLE);
  ASSERT_EQ(odom.update(std::numeric_limits<int32_t>::min(), 1, START_US + STEP_US), OdomUpdate::OK);
  EXPECT_NEAR(odom.pose().x_m, metres(1), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().yaw_rad, 0.0, HEADING_TOL_RAD);
}

TEST(Odometry, ImplausibleJumpIsRefusedAndBecomesTheReference)
{
  bridge::Odometry odom(drive());
  feed(odom, 10, 20, 20);
  const hfr::Pose2 before = odom.pose();
  const double v_before = odom.twist().v_m_s;
  const int32_t l = 200 + 100'000;  // 100k ticks in 20 ms: ~7700 rad/s
  EXPECT_EQ(odom.update(l, 200, START_US + 11 * STEP_US), OdomUpdate::IMPLAUSIBLE);
  EXPECT_NEAR(odom.pose().x_m, before.x_m, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().y_m, before.y_m, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().yaw_rad, before.yaw_rad, HEADING_TOL_RAD);
  EXPECT_NEAR(odom.twist().v_m_s, v_before, TWIST_TOL);
  // The next sample counts from the refused one, not from before the jump.
  EXPECT_EQ(odom.update(l + 20, 220, START_US + 12 * STEP_US), OdomUpdate::OK);
  EXPECT_NEAR(odom.pose().x_m, before.x_m + metres(20), STRAIGHT_TOL_M);
}

TEST(Odometry, PlausibilityGateIsTwiceTheWheelSpeedLimit)
{
  const hfr::DriveConfig d = drive();
  const double max_angle_rad = 2.0 * d.max_wheel_speed_rad_s * STEP_S;
  const int limit_ticks = static_cast<int>(max_angle_rad / (2.0 * hfr::PI / d.ticks_per_rev));  // 312
  bridge::Odometry ok(drive());
  ok.update(0, 0, START_US);
  EXPECT_EQ(ok.update(limit_ticks, -limit_ticks, START_US + STEP_US), OdomUpdate::OK);
  bridge::Odometry refused(drive());
  refused.update(0, 0, START_US);
  EXPECT_EQ(refused.update(0, -(limit_ticks + 2), START_US + STEP_US), OdomUpdate::IMPLAUSIBLE);
}

TEST(Odometry, TimeThatDoesNotAdvanceMovesThePoseButKeepsTheTwist)
{
  bridge::Odometry odom(drive());
  feed(odom, 5, 20, 20);
  const double v = odom.twist().v_m_s;
  const int64_t t = START_US + 5 * STEP_US;
  EXPECT_EQ(odom.update(120, 120, t), OdomUpdate::BAD_TIME);  // same utime
  EXPECT_NEAR(odom.pose().x_m, metres(120), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.twist().v_m_s, v, TWIST_TOL);
  EXPECT_EQ(odom.update(140, 140, t - STEP_US), OdomUpdate::BAD_TIME);  // backwards
  EXPECT_NEAR(odom.pose().x_m, metres(140), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.twist().v_m_s, v, TWIST_TOL);
  EXPECT_EQ(odom.update(160, 160, t + 2'000'000), OdomUpdate::BAD_TIME);  // > 1 s gap
  EXPECT_NEAR(odom.pose().x_m, metres(160), STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.twist().v_m_s, v, TWIST_TOL);
  // Time moving normally again gives a twist again.
  EXPECT_EQ(odom.update(170, 170, t + 2'000'000 + STEP_US), OdomUpdate::OK);
  EXPECT_NEAR(odom.twist().v_m_s, metres(10) / STEP_S, TWIST_TOL);
}

// Regression (fixed; found by the fuzz targets and review) (odometry.cpp:41):
// `utime - last_utime_` is int64 subtraction on wire values and overflows (UB,
// found by fuzz_motor_state); in practice it wraps, so a driver clock going
// from INT64_MAX to INT64_MIN + 1 reads as +2 us and the sample is taken as OK.
TEST(Odometry, ClockWrappingAtTheInt64LimitsIsBadTime)
{
  bridge::Odometry odom(drive());
  odom.update(0, 0, std::numeric_limits<int64_t>::max());
  EXPECT_EQ(odom.update(0, 0, std::numeric_limits<int64_t>::min() + 1), OdomUpdate::BAD_TIME);
}

TEST(Odometry, ResetGoesBackToTheOrigin)
{
  bridge::Odometry odom(drive());
  feed(odom, 20, 10, 30);
  odom.reset();
  EXPECT_NEAR(odom.pose().x_m, 0.0, STRAIGHT_TOL_M);
  EXPECT_NEAR(odom.pose().yaw_rad, 0.0, HEADING_TOL_RAD);
  EXPECT_NEAR(odom.twist().omega_rad_s, 0.0, TWIST_TOL);
  EXPECT_EQ(odom.update(5, 5, START_US), OdomUpdate::FIRST_SAMPLE);
}
