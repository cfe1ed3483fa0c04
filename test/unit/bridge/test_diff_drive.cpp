// DiffDrive: kinematics both ways and the driver's speed and acceleration limits.
#include "human_friendly_robot/bridge/diff_drive.h"
#include "human_friendly_robot/common/robot_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace {

namespace bridge = hfr::bridge;

constexpr double KINEMATICS_TOL = 1e-12;
constexpr double LIMIT_TOL = 1e-12;
constexpr uint32_t TWIST_SEED = 1234u;
constexpr double NAN_D = std::numeric_limits<double>::quiet_NaN();
constexpr double INF_D = std::numeric_limits<double>::infinity();

/// Reference drive: r = 0.05 m, b = 0.30 m, 12 rad/s, 20 rad/s^2.
hfr::DriveConfig drive() { return hfr::RobotConfig::reference().drive; }

}  // namespace

TEST(DiffDrive, InverseThenForwardGivesTheTwistBack)
{
  const bridge::DiffDrive dd(drive());
  std::mt19937 rng(TWIST_SEED);
  std::uniform_real_distribution<double> v(-2.0, 2.0), w(-6.0, 6.0);
  for (int i = 0; i < 1000; ++i)
  {
    const bridge::BodyTwist t{v(rng), w(rng)};
    const bridge::BodyTwist back = dd.toBody(dd.toWheels(t));
    EXPECT_NEAR(back.v_m_s, t.v_m_s, KINEMATICS_TOL);
    EXPECT_NEAR(back.omega_rad_s, t.omega_rad_s, KINEMATICS_TOL);
  }
}

TEST(DiffDrive, StraightDrivingTurnsBothWheelsAlike)
{
  const bridge::DiffDrive dd(drive());
  const bridge::WheelSpeeds w = dd.toWheels({0.5, 0.0});
  EXPECT_NEAR(w.left_rad_s, 0.5 / 0.05, KINEMATICS_TOL);
  EXPECT_NEAR(w.right_rad_s, 0.5 / 0.05, KINEMATICS_TOL);
  const bridge::WheelSpeeds back = dd.toWheels({-0.5, 0.0});
  EXPECT_NEAR(back.left_rad_s, -10.0, KINEMATICS_TOL);
  EXPECT_NEAR(back.right_rad_s, -10.0, KINEMATICS_TOL);
}

TEST(DiffDrive, PureRotationTurnsTheWheelsOppositeWays)
{
  const bridge::DiffDrive dd(drive());
  // omega * b/2 / r = 1.0 * 0.15 / 0.05 = 3 rad/s; counter-clockwise: right forward.
  const bridge::WheelSpeeds w = dd.toWheels({0.0, 1.0});
  EXPECT_NEAR(w.left_rad_s, -3.0, KINEMATICS_TOL);
  EXPECT_NEAR(w.right_rad_s, 3.0, KINEMATICS_TOL);
  const bridge::BodyTwist t = dd.toBody(w);
  EXPECT_NEAR(t.v_m_s, 0.0, KINEMATICS_TOL);
  EXPECT_NEAR(t.omega_rad_s, 1.0, KINEMATICS_TOL);
}

TEST(DiffDrive, SpeedLimitKeepsTheCurvature)
{
  const bridge::DiffDrive dd(drive());
  const bridge::BodyTwist wanted{1.0, 2.0};  // wheels 14 and 26 rad/s: over the 12 rad/s limit
  const bridge::WheelSpeeds w = dd.limit(dd.toWheels(wanted), {}, 0.0);
  EXPECT_NEAR(std::max(std::abs(w.left_rad_s), std::abs(w.right_rad_s)), drive().max_wheel_speed_rad_s, LIMIT_TOL);
  EXPECT_NEAR(w.right_rad_s, 12.0, LIMIT_TOL);
  EXPECT_NEAR(w.left_rad_s, 14.0 * 12.0 / 26.0, LIMIT_TOL);
  const bridge::BodyTwist got = dd.toBody(w);
  EXPECT_NEAR(got.omega_rad_s / got.v_m_s, wanted.omega_rad_s / wanted.v_m_s, KINEMATICS_TOL);  // 1 / radius
  EXPECT_LT(got.v_m_s, wanted.v_m_s);
}

TEST(DiffDrive, SpeedsWithinTheLimitPassUnchanged)
{
  const bridge::DiffDrive dd(drive());
  const bridge::WheelSpeeds target{-4.0, 11.5};
  const bridge::WheelSpeeds w = dd.limit(target, target, 0.05);
  EXPECT_NEAR(w.left_rad_s, target.left_rad_s, LIMIT_TOL);
  EXPECT_NEAR(w.right_rad_s, target.right_rad_s, LIMIT_TOL);
}

TEST(DiffDrive, AccelerationLimitScalesWithDt)
{
  const bridge::DiffDrive dd(drive());
  const double a = drive().max_wheel_accel_rad_s2;
  for (double dt_s : {0.01, 0.05, 0.1, 0.2})
  {
    const bridge::WheelSpeeds w = dd.limit({10.0, 10.0}, {}, dt_s);
    EXPECT_NEAR(w.left_rad_s, a * dt_s, LIMIT_TOL) << "dt " << dt_s;
    EXPECT_NEAR(w.right_rad_s, a * dt_s, LIMIT_TOL) << "dt " << dt_s;
  }
  // A step that fits in dt is taken whole.
  const bridge::WheelSpeeds w = dd.limit({10.0, 10.0}, {9.5, 9.5}, 0.05);
  EXPECT_NEAR(w.left_rad_s, 10.0, LIMIT_TOL);
}

TEST(DiffDrive, AccelerationLimitScalesBothWheelsTogether)
{
  const bridge::DiffDrive dd(drive());
  // Largest change 10 rad/s, allowed 1 rad/s in 0.05 s: both changes scaled by 0.1.
  const bridge::WheelSpeeds w = dd.limit({10.0, 5.0}, {}, 0.05);
  EXPECT_NEAR(w.left_rad_s, 1.0, LIMIT_TOL);
  EXPECT_NEAR(w.right_rad_s, 0.5, LIMIT_TOL);
}

TEST(DiffDrive, DecelerationIsLimitedToo)
{
  const bridge::DiffDrive dd(drive());
  const bridge::WheelSpeeds w = dd.limit({0.0, 0.0}, {10.0, -10.0}, 0.05);
  EXPECT_NEAR(w.left_rad_s, 9.0, LIMIT_TOL);
  EXPECT_NEAR(w.right_rad_s, -9.0, LIMIT_TOL);
}

TEST(DiffDrive, SpeedLimitComesBeforeTheAccelerationLimit)
{
  const bridge::DiffDrive dd(drive());
  // 30 -> 12 rad/s by the speed limit, then 1 rad/s of change allowed from 11.5.
  const bridge::WheelSpeeds w = dd.limit({30.0, 30.0}, {11.5, 11.5}, 0.05);
  EXPECT_NEAR(w.left_rad_s, 12.0, LIMIT_TOL);
  EXPECT_NEAR(w.right_rad_s, 12.0, LIMIT_TOL);
}

TEST(DiffDrive, NonFiniteTargetGivesZero)
{
  const bridge::DiffDrive dd(drive());
  for (const bridge::WheelSpeeds& t : {bridge::WheelSpeeds{NAN_D, 1.0}, bridge::WheelSpeeds{1.0, NAN_D},
                                       bridge::WheelSpeeds{INF_D, 0.0}, bridge::WheelSpeeds{0.0, -INF_D}})
  {
    const bridge::WheelSpeeds w = dd.limit(t, {5.0, 5.0}, 0.05);
    EXPECT_NEAR(w.left_rad_s, 0.0, LIMIT_TOL);
    EXPECT_NEAR(w.right_rad_s, 0.0, LIMIT_TOL);
  }
}

TEST(DiffDrive, BadDtOrPreviousAppliesTheSpeedLimitOnly)
{
  const bridge::DiffDrive dd(drive());
  for (double dt_s : {0.0, -0.05, NAN_D})
  {
    const bridge::WheelSpeeds w = dd.limit({20.0, 6.0}, {}, dt_s);
    EXPECT_NEAR(w.left_rad_s, 12.0, LIMIT_TOL) << "dt " << dt_s;
    EXPECT_NEAR(w.right_rad_s, 6.0 * 12.0 / 20.0, LIMIT_TOL) << "dt " << dt_s;
  }
  const bridge::WheelSpeeds w = dd.limit({5.0, 5.0}, {NAN_D, 0.0}, 0.05);
  EXPECT_NEAR(w.left_rad_s, 5.0, LIMIT_TOL);
}

TEST(DiffDrive, NonPositiveGeometryOrLimitsAreRefused)
{
  hfr::DriveConfig d = drive();
  d.wheel_radius_m = 0.0;
  EXPECT_THROW(bridge::DiffDrive{d}, std::invalid_argument);
  d = drive();
  d.wheel_separation_m = -0.3;
  EXPECT_THROW(bridge::DiffDrive{d}, std::invalid_argument);
  d = drive();
  d.max_wheel_speed_rad_s = NAN_D;
  EXPECT_THROW(bridge::DiffDrive{d}, std::invalid_argument);
  d = drive();
  d.max_wheel_accel_rad_s2 = 0.0;
  EXPECT_THROW(bridge::DiffDrive{d}, std::invalid_argument);
  EXPECT_NO_THROW(bridge::DiffDrive{drive()});
}
