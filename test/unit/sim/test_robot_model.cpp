// Motor driver, kinematics and encoders of the simulated robot.
#include "human_friendly_robot/sim/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr double DT_S = 0.005;
constexpr int64_t DT_US = 5000;
constexpr double EXACT_M = 1e-9;
constexpr double EXACT_RAD_S = 1e-9;

MotorCommand command(double left, double right, int timeout_ms = 1000, int seq = 1)
{
  MotorCommand c;
  c.seq = seq;
  c.left_rad_s = left;
  c.right_rad_s = right;
  c.enable = true;
  c.timeout_ms = timeout_ms;
  return c;
}

// Steps @p model for @p steps ticks from time @p t_us, re-sending @p cmd every 50 ms if given.
int64_t run(RobotModel& model, int steps, int64_t t_us, const MotorCommand* cmd = nullptr)
{
  for (int i = 0; i < steps; ++i, t_us += DT_US)
  {
    if (cmd && t_us % 50000 == 0) model.applyCommand(*cmd, t_us);
    model.step(DT_S, t_us);
  }
  return t_us;
}

}  // namespace

TEST(RobotModel, StraightLineIncludesTheAccelerationRamp)
{
  const RobotConfig rc = RobotConfig::reference();
  RobotModel m(rc, DriverParams(), EncoderParams(), Pose2{1.0, 2.0, 0.0}, 1);
  const MotorCommand c = command(10.0, 10.0);
  run(m, 600, 0, &c);  // 3 s
  // Ramp 10 rad/s at 20 rad/s^2 takes 0.5 s: wheel angle 10 * 2.5 + 0.5 * 10 * 0.5.
  const double expect = rc.drive.wheel_radius_m * (10.0 * 2.5 + 0.5 * 10.0 * 0.5);
  EXPECT_NEAR(m.pose().x_m - 1.0, expect, EXACT_M);
  EXPECT_NEAR(m.pose().y_m, 2.0, EXACT_M);
  EXPECT_NEAR(m.pose().yaw_rad, 0.0, EXACT_M);
  EXPECT_NEAR(m.linearSpeed(), 0.5, EXACT_M);
}

TEST(RobotModel, UnequalWheelsDriveAnExactCircle)
{
  RobotConfig rc = RobotConfig::reference();
  rc.drive.max_wheel_accel_rad_s2 = 1e6;  // no ramp
  RobotModel m(rc, DriverParams(), EncoderParams(), Pose2{2.0, 2.0, 0.3}, 1);
  const MotorCommand c = command(4.0, 8.0);
  int64_t t = run(m, 1, 0, &c);
  const double v = rc.drive.wheel_radius_m * 6.0;                               // 0.3 m/s
  const double w = rc.drive.wheel_radius_m * 4.0 / rc.drive.wheel_separation_m;  // 2/3 rad/s
  const double radius = v / w;                                                    // 0.45 m
  const Pose2 p0 = m.pose();
  const Vec2 centre = p0.position() + radius * Vec2(-std::sin(p0.yaw_rad), std::cos(p0.yaw_rad));
  for (int k = 0; k < 2000; ++k)
  {
    t = run(m, 1, t, &c);
    ASSERT_NEAR((m.pose().position() - centre).norm(), radius, EXACT_M) << "step " << k;
  }
  EXPECT_NEAR(angleDiff(m.pose().yaw_rad, p0.yaw_rad), wrapAngle(w * 2000 * DT_S), 1e-9);
  EXPECT_NEAR(m.yawRate(), w, EXACT_RAD_S);
}

TEST(RobotModel, AccelerationAndSpeedLimits)
{
  const RobotConfig rc = RobotConfig::reference();
  RobotModel m(rc, DriverParams(), EncoderParams(), Pose2(), 1);
  m.applyCommand(command(100.0, -100.0, 10000), 0);
  EXPECT_NEAR(m.targetSpeed(Wheel::LEFT), rc.drive.max_wheel_speed_rad_s, EXACT_RAD_S) << "clamped";
  EXPECT_NEAR(m.targetSpeed(Wheel::RIGHT), -rc.drive.max_wheel_speed_rad_s, EXACT_RAD_S);
  m.step(DT_S, 0);
  EXPECT_NEAR(m.wheelSpeed(Wheel::LEFT), rc.drive.max_wheel_accel_rad_s2 * DT_S, EXACT_RAD_S);
  EXPECT_NEAR(m.wheelSpeed(Wheel::RIGHT), -rc.drive.max_wheel_accel_rad_s2 * DT_S, EXACT_RAD_S);
  run(m, 400, DT_US);
  EXPECT_NEAR(m.wheelSpeed(Wheel::LEFT), rc.drive.max_wheel_speed_rad_s, EXACT_RAD_S);
  MotorCommand nan_cmd = command(NAN, 1.0, 1000, 2);
  m.applyCommand(nan_cmd, 2000000);
  EXPECT_NEAR(m.targetSpeed(Wheel::LEFT), 0.0, EXACT_RAD_S) << "NaN commands stop the wheel";
}

TEST(RobotModel, FirstOrderLagReachesTwoThirdsInOneTimeConstant)
{
  RobotConfig rc = RobotConfig::reference();
  rc.drive.max_wheel_accel_rad_s2 = 1e6;
  DriverParams d;
  d.lag_time_constant_s = 0.2;
  RobotModel m(rc, d, EncoderParams(), Pose2(), 1);
  m.applyCommand(command(10.0, 10.0), 0);
  run(m, 40, 0);  // 0.2 s
  EXPECT_NEAR(m.wheelSpeed(Wheel::LEFT), 10.0 * (1.0 - std::exp(-1.0)), 1e-6);
}

TEST(RobotModel, DriverTimeoutStopsAndFlagsTheFault)
{
  const RobotConfig rc = RobotConfig::reference();
  RobotModel m(rc, DriverParams(), EncoderParams(), Pose2(), 1);
  m.applyCommand(command(6.0, 6.0, 100), 0);
  int64_t t = run(m, 20, 0);  // steps starting 0 .. 95 ms: still commanded
  EXPECT_GT(m.targetSpeed(Wheel::LEFT), 0.0);
  EXPECT_EQ(m.faultFlags() & motor_fault::COMMAND_TIMEOUT, 0);
  t = run(m, 1, t);  // the step starting at 100 ms sees the expired command
  EXPECT_NEAR(m.targetSpeed(Wheel::LEFT), 0.0, EXACT_RAD_S);
  EXPECT_NE(m.faultFlags() & motor_fault::COMMAND_TIMEOUT, 0);
  EXPECT_NE(m.motorState(t).fault_flags & motor_fault::COMMAND_TIMEOUT, 0);
  // It brakes within the acceleration limit, then stands.
  const double before = m.wheelSpeed(Wheel::LEFT);
  t = run(m, 1, t);
  EXPECT_NEAR(before - m.wheelSpeed(Wheel::LEFT), rc.drive.max_wheel_accel_rad_s2 * DT_S, EXACT_RAD_S);
  t = run(m, 200, t);
  EXPECT_NEAR(m.wheelSpeed(Wheel::LEFT), 0.0, EXACT_RAD_S);
  // A fresh command clears the fault.
  m.applyCommand(command(1.0, 1.0, 100, 7), t);
  EXPECT_EQ(m.faultFlags() & motor_fault::COMMAND_TIMEOUT, 0);
  EXPECT_EQ(m.motorState(t).last_command_seq, 7);
}

TEST(RobotModel, DisableStopsWithoutFault)
{
  RobotModel m(RobotConfig::reference(), DriverParams(), EncoderParams(), Pose2(), 1);
  m.applyCommand(command(6.0, 6.0), 0);
  int64_t t = run(m, 100, 0);
  MotorCommand stop = command(6.0, 6.0, 1000, 2);
  stop.enable = false;
  m.applyCommand(stop, t);
  run(m, 200, t);
  EXPECT_NEAR(m.wheelSpeed(Wheel::RIGHT), 0.0, EXACT_RAD_S);
  EXPECT_EQ(m.faultFlags(), 0);
}

TEST(RobotModel, EncodersCountTicksAndWrapAtInt32)
{
  EXPECT_EQ(wrapTicks(int64_t{INT32_MAX} + 1), INT32_MIN);
  EXPECT_EQ(wrapTicks(int64_t{INT32_MIN} - 1), INT32_MAX);
  EXPECT_EQ(wrapTicks(-5), -5);

  const RobotConfig rc = RobotConfig::reference();
  RobotModel m(rc, DriverParams(), EncoderParams(), Pose2(), 1);
  m.resetEncoders(INT32_MAX - 100, INT32_MIN + 100);
  const MotorCommand c = command(10.0, -10.0);
  run(m, 200, 0, &c);  // 1 s: well over 100 ticks each way
  const MotorState s = m.motorState(1000000);
  EXPECT_LT(s.left_ticks, 0) << "forward count wrapped past INT32_MAX";
  EXPECT_GT(s.right_ticks, 0) << "backward count wrapped past INT32_MIN";
  // Differences taken modulo 2^32 recover the true rotation.
  const int32_t dl = static_cast<int32_t>(static_cast<uint32_t>(s.left_ticks) - static_cast<uint32_t>(INT32_MAX - 100));
  const int32_t dr =
      static_cast<int32_t>(static_cast<uint32_t>(s.right_ticks) - static_cast<uint32_t>(INT32_MIN + 100));
  const double wheel_rad = 10.0 * 0.5 + 0.5 * 10.0 * 0.5;  // 1 s with the 0.5 s ramp
  const double ticks = wheel_rad * rc.drive.ticks_per_rev / (2.0 * PI);
  EXPECT_NEAR(dl, ticks, 1.0);
  EXPECT_NEAR(dr, -ticks, 1.0);
  EXPECT_EQ(s.seq, 0);
  EXPECT_EQ(m.motorState(1020000).seq, 1);
}
