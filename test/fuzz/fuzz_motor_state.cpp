// libFuzzer target: a MOTOR_STATE payload through hfr::bridge::decode and,
// when it decodes, through the odometry (after a reference sample, then one
// more sample 20 ms later) and the motor commander's fault handling. Built
// and run by scripts/fuzz.
//
// HFR_FUZZ_WRITE_SEEDS=<dir> makes the binary write its seed corpus (encode()
// of valid and edge-case messages) into <dir> and exit.
#include "human_friendly_robot/bridge/bridge_params.h"
#include "fuzz_support.h"
#include "human_friendly_robot/bridge/codec.h"
#include "human_friendly_robot/bridge/motor_commander.h"
#include "human_friendly_robot/bridge/odometry.h"
#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using hfr::MotorState;
namespace bridge = hfr::bridge;

constexpr int64_t REFERENCE_UTIME_US = 1'000'000;
constexpr int64_t FOLLOW_UP_US = 20'000;
constexpr double SLACK = 1e-9;

const hfr::RobotConfig& robot()
{
  static const hfr::RobotConfig r = hfr::RobotConfig::reference();
  return r;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// a + d on a wrapping int32 counter, without signed overflow.
int32_t addTicks(int32_t a, int32_t d)
{
  return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(d));
}

std::vector<MotorState> makeSeeds()
{
  std::vector<MotorState> seeds;
  MotorState s;
  s.utime = REFERENCE_UTIME_US + FOLLOW_UP_US;
  s.seq = 7;
  s.last_command_seq = 6;
  s.left_ticks = 30;
  s.right_ticks = 40;
  s.left_rad_s = 2.3;
  s.right_rad_s = 3.1;
  seeds.push_back(s);
  s.fault_flags = hfr::motor_fault::COMMAND_TIMEOUT;
  seeds.push_back(s);
  s.fault_flags = hfr::motor_fault::OVERCURRENT | hfr::motor_fault::ESTOP;
  seeds.push_back(s);
  s = MotorState{};
  s.left_ticks = std::numeric_limits<int32_t>::max();
  s.right_ticks = std::numeric_limits<int32_t>::min();
  s.utime = REFERENCE_UTIME_US;
  seeds.push_back(s);
  s.left_ticks = 1'000'000;
  s.utime = REFERENCE_UTIME_US + 3'000'000;
  s.left_rad_s = std::numeric_limits<double>::quiet_NaN();
  seeds.push_back(s);
  return seeds;
}

void checkOdometry(const bridge::Odometry& odom, bridge::OdomUpdate u, const hfr::Pose2& before)
{
  const hfr::DriveConfig& d = robot().drive;
  FUZZ_CHECK(odom.pose().isFinite());
  FUZZ_CHECK(odom.pose().yaw_rad > -hfr::PI - SLACK && odom.pose().yaw_rad <= hfr::PI + SLACK);
  FUZZ_CHECK(std::isfinite(odom.twist().v_m_s) && std::isfinite(odom.twist().omega_rad_s));
  // The plausibility gate allows at most twice the wheel speed limit.
  const double max_v = 2.0 * d.max_wheel_speed_rad_s * d.wheel_radius_m;
  const double max_omega = 4.0 * d.max_wheel_speed_rad_s * d.wheel_radius_m / d.wheel_separation_m;
  FUZZ_CHECK(std::abs(odom.twist().v_m_s) <= max_v * (1.0 + SLACK));
  FUZZ_CHECK(std::abs(odom.twist().omega_rad_s) <= max_omega * (1.0 + SLACK));
  if (u == bridge::OdomUpdate::IMPLAUSIBLE || u == bridge::OdomUpdate::FIRST_SAMPLE)
  {
    FUZZ_CHECK(odom.pose().x_m == before.x_m && odom.pose().y_m == before.y_m);
    FUZZ_CHECK(odom.pose().yaw_rad == before.yaw_rad);
  }
}

}  // namespace

HFR_FUZZ_SEEDS(makeSeeds)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  MotorState s;
  std::string error;
  if (!bridge::decode(data, size, s, error))
  {
    FUZZ_CHECK(!error.empty());
    return 0;
  }
  const std::vector<uint8_t> again = bridge::encode(s);
  MotorState g;
  FUZZ_CHECK(bridge::decode(again.data(), again.size(), g, error));
  FUZZ_CHECK(g.utime == s.utime && g.seq == s.seq && g.last_command_seq == s.last_command_seq);
  FUZZ_CHECK(g.left_ticks == s.left_ticks && g.right_ticks == s.right_ticks && g.fault_flags == s.fault_flags);
  FUZZ_CHECK(sameBits(g.left_rad_s, s.left_rad_s) && sameBits(g.right_rad_s, s.right_rad_s));

  // Odometry: a reference sample at the origin, the fuzzed sample, then a small
  // step 20 ms after it.
  bridge::Odometry odom(robot().drive);
  FUZZ_CHECK(odom.update(0, 0, REFERENCE_UTIME_US) == bridge::OdomUpdate::FIRST_SAMPLE);
  hfr::Pose2 before = odom.pose();
  bridge::OdomUpdate u = odom.update(s.left_ticks, s.right_ticks, s.utime);
  checkOdometry(odom, u, before);
  const int64_t later =
      s.utime <= std::numeric_limits<int64_t>::max() - FOLLOW_UP_US ? s.utime + FOLLOW_UP_US : s.utime;
  before = odom.pose();
  u = odom.update(addTicks(s.left_ticks, 5), addTicks(s.right_ticks, -5), later);
  checkOdometry(odom, u, before);

  // Motor commander: a driver fault (other than its own command timeout) stops the motors.
  bridge::MotorCommander cmd(robot(), bridge::BridgeParams{});
  cmd.setTwist({0.2, 0.1}, 1.0);
  cmd.sensorFrame(5, 1.0);
  cmd.motorState(s, 1.0);
  const hfr::MotorCommand c = cmd.next(1.0, 1'000'000);
  const bool fault = (s.fault_flags & ~hfr::motor_fault::COMMAND_TIMEOUT) != 0;
  FUZZ_CHECK(c.enable == !fault);
  FUZZ_CHECK(std::isfinite(c.left_rad_s) && std::isfinite(c.right_rad_s));
  if (fault) FUZZ_CHECK(c.left_rad_s == 0.0 && c.right_rad_s == 0.0);
  FUZZ_CHECK(c.sensor_seq == 5);
  return 0;
}
