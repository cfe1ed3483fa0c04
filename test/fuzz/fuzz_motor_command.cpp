// libFuzzer target: a MOTOR_COMMAND payload (what the driver, or the
// simulator standing in for it, receives) through hfr::bridge::decode and,
// when it decodes, encode -> decode again and the drive's wheel limits.
// Built and run by scripts/fuzz.
//
// HFR_FUZZ_WRITE_SEEDS=<dir> makes the binary write its seed corpus (encode()
// of valid and edge-case messages) into <dir> and exit.
#include "fuzz_support.h"
#include "human_friendly_robot/bridge/codec.h"
#include "human_friendly_robot/bridge/diff_drive.h"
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

using hfr::MotorCommand;
namespace bridge = hfr::bridge;

constexpr double SLACK = 1e-9;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<MotorCommand> makeSeeds()
{
  std::vector<MotorCommand> seeds;
  MotorCommand c;
  c.utime = 3'000'000;
  c.seq = 60;
  c.sensor_seq = 59;
  c.left_rad_s = 4.0;
  c.right_rad_s = 5.0;
  c.enable = true;
  c.timeout_ms = 300;
  seeds.push_back(c);
  c.enable = false;
  c.left_rad_s = 0.0;
  c.right_rad_s = 0.0;
  seeds.push_back(c);
  c = MotorCommand{};
  c.left_rad_s = std::numeric_limits<double>::infinity();
  c.right_rad_s = std::numeric_limits<double>::quiet_NaN();
  c.timeout_ms = -1;
  seeds.push_back(c);
  c.left_rad_s = -40.0;
  c.right_rad_s = 40.0;
  c.enable = true;
  c.timeout_ms = std::numeric_limits<int32_t>::max();
  seeds.push_back(c);
  return seeds;
}

}  // namespace

HFR_FUZZ_SEEDS(makeSeeds)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  MotorCommand c;
  std::string error;
  if (!bridge::decode(data, size, c, error))
  {
    FUZZ_CHECK(!error.empty());
    return 0;
  }
  const std::vector<uint8_t> again = bridge::encode(c);
  FUZZ_CHECK(again.size() == size);
  MotorCommand g;
  FUZZ_CHECK(bridge::decode(again.data(), again.size(), g, error));
  FUZZ_CHECK(g.utime == c.utime && g.seq == c.seq && g.sensor_seq == c.sensor_seq);
  FUZZ_CHECK(g.enable == c.enable && g.timeout_ms == c.timeout_ms);
  FUZZ_CHECK(sameBits(g.left_rad_s, c.left_rad_s) && sameBits(g.right_rad_s, c.right_rad_s));

  // The driver side: the commanded speeds through the drive's limits, with the
  // command's own timeout as the step.
  static const hfr::RobotConfig robot = hfr::RobotConfig::reference();
  const bridge::DiffDrive drive(robot.drive);
  const bridge::WheelSpeeds target{c.left_rad_s, c.right_rad_s};
  const bridge::WheelSpeeds previous{1.0, -1.0};
  const double dt_s = 1e-3 * static_cast<double>(c.timeout_ms);
  const bridge::WheelSpeeds w = drive.limit(target, previous, dt_s);
  FUZZ_CHECK(std::isfinite(w.left_rad_s) && std::isfinite(w.right_rad_s));
  const double max_w = robot.drive.max_wheel_speed_rad_s;
  if (!std::isfinite(target.left_rad_s) || !std::isfinite(target.right_rad_s))
    FUZZ_CHECK(w.left_rad_s == 0.0 && w.right_rad_s == 0.0);
  else
    FUZZ_CHECK(std::abs(w.left_rad_s) <= max_w * (1.0 + SLACK) && std::abs(w.right_rad_s) <= max_w * (1.0 + SLACK));
  if (dt_s > 0.0 && std::isfinite(target.left_rad_s) && std::isfinite(target.right_rad_s))
  {
    const double allowed = robot.drive.max_wheel_accel_rad_s2 * dt_s;
    FUZZ_CHECK(std::abs(w.left_rad_s - previous.left_rad_s) <= allowed * (1.0 + SLACK) + SLACK);
    FUZZ_CHECK(std::abs(w.right_rad_s - previous.right_rad_s) <= allowed * (1.0 + SLACK) + SLACK);
  }
  const bridge::BodyTwist t = drive.toBody(w);
  FUZZ_CHECK(std::isfinite(t.v_m_s) && std::isfinite(t.omega_rad_s));
  return 0;
}
