// Watchdog and MotorCommander: cmd_vel -> motor command, and every reason to
// stop (cmd_vel loss, sensor loss, driver faults, invalid cmd_vel), all on an
// explicit time axis.
#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/bridge/motor_commander.h"
#include "human_friendly_robot/bridge/watchdog.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

namespace bridge = hfr::bridge;
using bridge::BodyTwist;

constexpr double SPEED_TOL = 1e-9;
constexpr double TIME_TOL_S = 1e-12;
constexpr double PERIOD_S = 0.05;  // BridgeParams::frame_period_s
constexpr double NAN_D = std::numeric_limits<double>::quiet_NaN();
constexpr double INF_D = std::numeric_limits<double>::infinity();
/// 0.5 m/s straight: 10 rad/s on both wheels (r = 0.05 m).
constexpr BodyTwist CRUISE{0.5, 0.0};
constexpr double CRUISE_WHEEL_RAD_S = 10.0;
/// Wheel speed change allowed per frame period: 20 rad/s^2 * 0.05 s.
constexpr double STEP_PER_PERIOD_RAD_S = 1.0;

const hfr::RobotConfig& robot()
{
  static const hfr::RobotConfig r = hfr::RobotConfig::reference();
  return r;
}

/// One frame period of a healthy bridge: a sensor frame and a cmd_vel at @p now_s,
/// then the command.
hfr::MotorCommand tick(bridge::MotorCommander& m, double now_s, int32_t frame_seq, const BodyTwist& twist)
{
  m.sensorFrame(frame_seq, now_s);
  m.setTwist(twist, now_s);
  return m.next(now_s, static_cast<int64_t>(now_s * 1e6));
}

void expectStopped(const hfr::MotorCommand& c)
{
  EXPECT_FALSE(c.enable);
  EXPECT_NEAR(c.left_rad_s, 0.0, SPEED_TOL);
  EXPECT_NEAR(c.right_rad_s, 0.0, SPEED_TOL);
}

}  // namespace

// --- Watchdog ----------------------------------------------------------------------

TEST(Watchdog, NeverKickedIsExpiredWithoutATrip)
{
  bridge::Watchdog w(0.25);
  EXPECT_TRUE(w.expired(0.0));
  EXPECT_TRUE(w.poll(0.0));
  EXPECT_TRUE(w.poll(10.0));
  EXPECT_EQ(w.trips(), 0u);
  EXPECT_FALSE(w.everKicked());
  EXPECT_GT(w.age(0.0), 1e6);
  EXPECT_NEAR(w.timeout(), 0.25, TIME_TOL_S);
}

TEST(Watchdog, ExpiresOnlyAfterTheTimeout)
{
  bridge::Watchdog w(0.25);
  w.kick(1.0);
  EXPECT_FALSE(w.expired(1.0));
  EXPECT_FALSE(w.expired(1.24));
  EXPECT_FALSE(w.expired(1.25));  // silence must be longer than the timeout
  EXPECT_TRUE(w.expired(1.26));
  EXPECT_NEAR(w.age(1.2), 0.2, TIME_TOL_S);
  EXPECT_TRUE(w.everKicked());
}

TEST(Watchdog, CountsOneTripPerAliveToExpiredTransition)
{
  bridge::Watchdog w(0.25);
  w.kick(0.0);
  EXPECT_FALSE(w.poll(0.1));
  EXPECT_TRUE(w.poll(0.3));
  EXPECT_TRUE(w.poll(0.4));
  EXPECT_TRUE(w.poll(5.0));
  EXPECT_EQ(w.trips(), 1u);
  w.kick(5.0);
  EXPECT_FALSE(w.poll(5.1));
  EXPECT_TRUE(w.poll(5.5));
  EXPECT_EQ(w.trips(), 2u);
  // Expiry that nobody polled while alive is no trip.
  w.kick(6.0);
  EXPECT_TRUE(w.poll(7.0));
  EXPECT_EQ(w.trips(), 2u);
}

// --- MotorCommander ------------------------------------------------------------------

TEST(MotorCommander, NoCmdVelGivesADisabledZeroCommand)
{
  bridge::MotorCommander m(robot(), {});
  m.sensorFrame(41, 0.0);
  const hfr::MotorCommand c = m.next(0.0, 123);
  expectStopped(c);
  EXPECT_EQ(c.seq, 1);
  EXPECT_EQ(c.sensor_seq, 41);
  EXPECT_EQ(c.utime, 123);
  EXPECT_EQ(c.timeout_ms, bridge::BridgeParams{}.driver_timeout_ms);
  EXPECT_EQ(m.stopReasons(0.0), uint32_t(bridge::NO_CMD_VEL));
  EXPECT_EQ(m.cmdVelTrips(), 0u);  // never alive, so never tripped
}

TEST(MotorCommander, NothingAtAllStopsForBothReasons)
{
  bridge::MotorCommander m(robot(), {});
  const hfr::MotorCommand c = m.next(0.0, 0);
  expectStopped(c);
  EXPECT_EQ(c.sensor_seq, -1);
  EXPECT_EQ(m.stopReasons(0.0), uint32_t(bridge::NO_CMD_VEL | bridge::SENSOR_TIMEOUT));
}

TEST(MotorCommander, FreshCmdVelDrivesTheWheelsAndAnswersTheLastFrame)
{
  bridge::MotorCommander m(robot(), {});
  m.sensorFrame(7, 0.0);
  m.sensorFrame(8, 0.05);
  m.sensorFrame(9, 0.10);
  // v = 0.02 m/s, omega = 0.1 rad/s: (v -+ omega * b/2) / r = 0.1 and 0.7 rad/s,
  // small enough to pass the acceleration limit at once.
  ASSERT_TRUE(m.setTwist({0.02, 0.1}, 0.10));
  const hfr::MotorCommand c = m.next(0.10, 100'000);
  EXPECT_TRUE(c.enable);
  EXPECT_NEAR(c.left_rad_s, 0.1, SPEED_TOL);
  EXPECT_NEAR(c.right_rad_s, 0.7, SPEED_TOL);
  EXPECT_EQ(c.sensor_seq, 9);
  EXPECT_EQ(c.seq, 1);
  EXPECT_EQ(c.timeout_ms, 300);
  EXPECT_EQ(m.stopReasons(0.10), 0u);
  EXPECT_EQ(m.lastSensorSeq(), 9);
  // The command seq goes up by one per command.
  EXPECT_EQ(tick(m, 0.15, 10, {0.02, 0.1}).seq, 2);
  EXPECT_EQ(tick(m, 0.20, 11, {0.02, 0.1}).sensor_seq, 11);
}

TEST(MotorCommander, CmdVelOlderThanItsTimeoutStops)
{
  bridge::MotorCommander m(robot(), {});
  ASSERT_NEAR(bridge::BridgeParams{}.cmd_vel_timeout_s, 0.25, TIME_TOL_S);
  m.setTwist({0.02, 0.0}, 0.0);
  int32_t seq = 0;
  for (double t = 0.0; t < 0.22; t += PERIOD_S) m.sensorFrame(++seq, t);
  m.sensorFrame(++seq, 0.24);
  EXPECT_TRUE(m.next(0.24, 0).enable);
  m.sensorFrame(++seq, 0.26);
  const hfr::MotorCommand c = m.next(0.26, 0);
  expectStopped(c);
  EXPECT_EQ(m.stopReasons(0.26), uint32_t(bridge::NO_CMD_VEL));
  EXPECT_EQ(m.cmdVelTrips(), 1u);
  EXPECT_NEAR(m.cmdVelAge(0.26), 0.26, TIME_TOL_S);
  // Still silent: still stopped, still one trip.
  m.sensorFrame(++seq, 0.30);
  expectStopped(m.next(0.30, 0));
  EXPECT_EQ(m.cmdVelTrips(), 1u);
  // A new cmd_vel resumes.
  EXPECT_TRUE(tick(m, 0.35, ++seq, {0.02, 0.0}).enable);
}

TEST(MotorCommander, SensorSilenceForThreePeriodsStopsUntilFramesReturn)
{
  bridge::MotorCommander m(robot(), {});
  ASSERT_NEAR(bridge::BridgeParams{}.sensorTimeout(), 3 * PERIOD_S, TIME_TOL_S);
  const BodyTwist slow{0.02, 0.0};
  EXPECT_TRUE(tick(m, 0.00, 1, slow).enable);
  EXPECT_TRUE(tick(m, 0.05, 2, slow).enable);
  EXPECT_TRUE(tick(m, 0.10, 3, slow).enable);
  // Frames stop; cmd_vel goes on.
  m.setTwist(slow, 0.24);
  EXPECT_TRUE(m.next(0.24, 0).enable);  // 0.14 s of silence
  m.setTwist(slow, 0.26);
  const hfr::MotorCommand c = m.next(0.26, 0);  // 0.16 s: over 3 periods
  expectStopped(c);
  EXPECT_EQ(c.sensor_seq, 3);
  EXPECT_EQ(m.stopReasons(0.26), uint32_t(bridge::SENSOR_TIMEOUT));
  EXPECT_EQ(m.sensorTrips(), 1u);
  EXPECT_NEAR(m.sensorAge(0.26), 0.16, TIME_TOL_S);
  // Frames return: driving resumes.
  const hfr::MotorCommand back = tick(m, 0.30, 4, slow);
  EXPECT_TRUE(back.enable);
  EXPECT_EQ(back.sensor_seq, 4);
  EXPECT_EQ(m.sensorTrips(), 1u);
}

TEST(MotorCommander, MotorFaultStopsUntilCleared)
{
  bridge::MotorCommander m(robot(), {});
  const BodyTwist slow{0.02, 0.0};
  EXPECT_TRUE(tick(m, 0.00, 1, slow).enable);
  hfr::MotorState s;
  s.fault_flags = hfr::motor_fault::OVERCURRENT;
  m.motorState(s, 0.01);
  expectStopped(tick(m, 0.05, 2, slow));
  EXPECT_EQ(m.stopReasons(0.05), uint32_t(bridge::MOTOR_FAULT));
  EXPECT_EQ(m.lastMotorFaults(), hfr::motor_fault::OVERCURRENT);
  EXPECT_EQ(m.faultStops(), 1u);
  // Still faulted (another flag joins): still stopped, still one fault stop.
  s.fault_flags = hfr::motor_fault::OVERCURRENT | hfr::motor_fault::OVERTEMP;
  m.motorState(s, 0.06);
  expectStopped(tick(m, 0.10, 3, slow));
  EXPECT_EQ(m.faultStops(), 1u);
  // Cleared.
  s.fault_flags = 0;
  m.motorState(s, 0.11);
  EXPECT_TRUE(tick(m, 0.15, 4, slow).enable);
  EXPECT_EQ(m.lastMotorFaults(), 0);
  // A new fault is a new stop.
  s.fault_flags = hfr::motor_fault::ESTOP;
  m.motorState(s, 0.16);
  expectStopped(tick(m, 0.20, 5, slow));
  EXPECT_EQ(m.faultStops(), 2u);
}

TEST(MotorCommander, CommandTimeoutFlagAloneIsNotAFault)
{
  bridge::MotorCommander m(robot(), {});
  const BodyTwist slow{0.02, 0.0};
  hfr::MotorState s;
  s.fault_flags = hfr::motor_fault::COMMAND_TIMEOUT;
  m.motorState(s, 0.0);
  EXPECT_TRUE(tick(m, 0.0, 1, slow).enable);
  EXPECT_EQ(m.lastMotorFaults(), 0);
  EXPECT_EQ(m.faultStops(), 0u);
  // Together with a real fault, only the real one counts.
  s.fault_flags = hfr::motor_fault::COMMAND_TIMEOUT | hfr::motor_fault::ENCODER;
  m.motorState(s, 0.01);
  expectStopped(tick(m, 0.05, 2, slow));
  EXPECT_EQ(m.lastMotorFaults(), hfr::motor_fault::ENCODER);
  EXPECT_EQ(m.faultStops(), 1u);
}

TEST(MotorCommander, NonFiniteCmdVelStopsAndIsCounted)
{
  bridge::MotorCommander m(robot(), {});
  const BodyTwist slow{0.02, 0.0};
  EXPECT_TRUE(tick(m, 0.00, 1, slow).enable);
  m.sensorFrame(2, 0.05);
  EXPECT_FALSE(m.setTwist({NAN_D, 0.0}, 0.05));
  expectStopped(m.next(0.05, 0));
  EXPECT_EQ(m.stopReasons(0.05), uint32_t(bridge::INVALID_CMD_VEL));
  EXPECT_EQ(m.invalidCmdVels(), 1u);
  m.sensorFrame(3, 0.10);
  EXPECT_FALSE(m.setTwist({0.1, INF_D}, 0.10));
  expectStopped(m.next(0.10, 0));
  EXPECT_EQ(m.invalidCmdVels(), 2u);
  // A valid one resumes.
  EXPECT_TRUE(tick(m, 0.15, 4, slow).enable);
  EXPECT_EQ(m.stopReasons(0.15), 0u);
}

TEST(MotorCommander, NonFiniteFirstCmdVelStops)
{
  bridge::MotorCommander m(robot(), {});
  m.sensorFrame(1, 0.0);
  EXPECT_FALSE(m.setTwist({0.1, NAN_D}, 0.0));
  expectStopped(m.next(0.0, 0));
  EXPECT_NE(m.stopReasons(0.0), 0u);
  EXPECT_EQ(m.invalidCmdVels(), 1u);
}

TEST(MotorCommander, AccelerationIsLimitedAcrossSuccessiveCommands)
{
  bridge::MotorCommander m(robot(), {});
  for (int i = 0; i < 14; ++i)
  {
    const hfr::MotorCommand c = tick(m, i * PERIOD_S, i, CRUISE);
    const double expected = std::min(CRUISE_WHEEL_RAD_S, (i + 1) * STEP_PER_PERIOD_RAD_S);
    EXPECT_TRUE(c.enable);
    EXPECT_NEAR(c.left_rad_s, expected, SPEED_TOL) << "command " << i;
    EXPECT_NEAR(c.right_rad_s, expected, SPEED_TOL) << "command " << i;
  }
}

TEST(MotorCommander, SpeedLimitHoldsThroughTheCommander)
{
  bridge::MotorCommander m(robot(), {});
  hfr::MotorCommand c;
  for (int i = 0; i < 40; ++i) c = tick(m, i * PERIOD_S, i, {2.0, 0.0});  // 40 rad/s wanted
  EXPECT_NEAR(c.left_rad_s, robot().drive.max_wheel_speed_rad_s, SPEED_TOL);
  EXPECT_NEAR(c.right_rad_s, robot().drive.max_wheel_speed_rad_s, SPEED_TOL);
}

TEST(MotorCommander, AccelerationStepIsCappedAfterALongGap)
{
  bridge::MotorCommander m(robot(), {});
  EXPECT_NEAR(tick(m, 0.0, 1, CRUISE).left_rad_s, STEP_PER_PERIOD_RAD_S, SPEED_TOL);
  // 0.2 s later: the step counts as at most two periods.
  EXPECT_NEAR(tick(m, 0.2, 2, CRUISE).left_rad_s, 3.0 * STEP_PER_PERIOD_RAD_S, SPEED_TOL);
}

TEST(MotorCommander, StopIsImmediateAndDrivingRampsUpAgain)
{
  bridge::MotorCommander m(robot(), {});
  tick(m, 0.00, 1, CRUISE);
  tick(m, 0.05, 2, CRUISE);
  EXPECT_NEAR(tick(m, 0.10, 3, CRUISE).left_rad_s, 3.0, SPEED_TOL);
  hfr::MotorState s;
  s.fault_flags = hfr::motor_fault::ESTOP;
  m.motorState(s, 0.12);
  expectStopped(tick(m, 0.15, 4, CRUISE));  // from 3 rad/s to 0 at once
  s.fault_flags = 0;
  m.motorState(s, 0.17);
  EXPECT_NEAR(tick(m, 0.20, 5, CRUISE).left_rad_s, STEP_PER_PERIOD_RAD_S, SPEED_TOL);  // from zero
}

TEST(MotorCommander, SecondCommandForTheSameFrameRepeatsTheWheels)
{
  bridge::MotorCommander m(robot(), {});
  EXPECT_NEAR(tick(m, 0.10, 1, CRUISE).left_rad_s, STEP_PER_PERIOD_RAD_S, SPEED_TOL);
  // No new frame: no MCU time has passed, so no change is allowed, whatever the host clock says.
  const hfr::MotorCommand again = m.next(0.10, 0);
  EXPECT_TRUE(again.enable);
  EXPECT_NEAR(again.left_rad_s, STEP_PER_PERIOD_RAD_S, SPEED_TOL);
  const hfr::MotorCommand later = m.next(0.14, 0);
  EXPECT_NEAR(later.left_rad_s, STEP_PER_PERIOD_RAD_S, SPEED_TOL);
  const hfr::MotorCommand earlier = m.next(0.09, 0);
  EXPECT_NEAR(earlier.right_rad_s, STEP_PER_PERIOD_RAD_S, SPEED_TOL);
}

TEST(MotorCommander, AccelerationFollowsTheMcuFrameClock)
{
  bridge::MotorCommander m(robot(), {});
  // The host runs at an irregular pace; the MCU stamps its frames 0.025 s apart.
  const double host_s[] = {0.0, 0.01, 0.13, 0.14, 0.30, 0.31};
  const double frame_step_s = 0.025;
  const double accel = robot().drive.max_wheel_accel_rad_s2;
  double expected = STEP_PER_PERIOD_RAD_S;  // the first command counts one frame period
  for (int i = 0; i < 6; ++i)
  {
    m.sensorFrame(i, host_s[i], 100.0 + i * frame_step_s);
    m.setTwist(CRUISE, host_s[i]);
    const hfr::MotorCommand c = m.next(host_s[i], 0);
    EXPECT_NEAR(c.left_rad_s, expected, SPEED_TOL) << "command " << i;
    EXPECT_NEAR(c.right_rad_s, expected, SPEED_TOL) << "command " << i;
    expected += accel * frame_step_s;
  }
}

TEST(MotorCommander, McuClockGoingBackCountsAsOnePeriod)
{
  bridge::MotorCommander m(robot(), {});
  m.sensorFrame(1, 0.00, 50.00);
  m.setTwist(CRUISE, 0.00);
  EXPECT_NEAR(m.next(0.00, 0).left_rad_s, 1.0, SPEED_TOL);
  m.sensorFrame(2, 0.05, 50.05);
  EXPECT_NEAR(m.next(0.05, 0).left_rad_s, 2.0, SPEED_TOL);
  // The MCU rebooted: its clock restarts near zero.
  m.sensorFrame(0, 0.10, 0.0);
  m.setTwist(CRUISE, 0.10);
  EXPECT_NEAR(m.next(0.10, 0).left_rad_s, 2.0 + STEP_PER_PERIOD_RAD_S, SPEED_TOL);
  m.sensorFrame(1, 0.15, 0.05);
  EXPECT_NEAR(m.next(0.15, 0).left_rad_s, 3.0 + STEP_PER_PERIOD_RAD_S, SPEED_TOL);
}

TEST(MotorCommander, DescribesStopReasons)
{
  EXPECT_EQ(bridge::describeStopReasons(0), "");
  EXPECT_EQ(bridge::describeStopReasons(bridge::NO_CMD_VEL | bridge::SENSOR_TIMEOUT),
            "no cmd_vel, sensor frames stopped");
  EXPECT_EQ(bridge::describeStopReasons(bridge::MOTOR_FAULT | bridge::INVALID_CMD_VEL),
            "motor driver fault, invalid cmd_vel");
}

TEST(MotorCommander, InvalidParamsOrDriveAreRefused)
{
  bridge::BridgeParams p;
  p.lcm_url = "udpm://239.255.76.67:7667?ttl=1";
  EXPECT_THROW(bridge::MotorCommander(robot(), p).stopReasons(0.0), std::invalid_argument);
  p = {};
  p.cmd_vel_timeout_s = 0.0;
  EXPECT_THROW(bridge::MotorCommander(robot(), p).stopReasons(0.0), std::invalid_argument);
  hfr::RobotConfig r = robot();
  r.drive.wheel_radius_m = 0.0;
  EXPECT_THROW(bridge::MotorCommander(r, {}).stopReasons(0.0), std::invalid_argument);
}

TEST(MotorCommander, CustomTimeoutsAreUsed)
{
  bridge::BridgeParams p;
  p.cmd_vel_timeout_s = 1.0;
  p.sensor_timeout_frames = 10;  // 0.5 s
  p.driver_timeout_ms = 150;
  bridge::MotorCommander m(robot(), p);
  m.setTwist({0.02, 0.0}, 0.0);
  m.sensorFrame(1, 0.0);
  const hfr::MotorCommand c = m.next(0.45, 0);
  EXPECT_TRUE(c.enable);
  EXPECT_EQ(c.timeout_ms, 150);
  EXPECT_EQ(m.stopReasons(0.55), uint32_t(bridge::SENSOR_TIMEOUT));
  EXPECT_EQ(m.stopReasons(1.05), uint32_t(bridge::SENSOR_TIMEOUT | bridge::NO_CMD_VEL));
}
