/// @file wire.h
/// Plain C++ mirrors of the LCM wire contract (lcm_types/*.lcm), so that ROS-
/// and LCM-free cores (simulator, bridge logic) can produce and consume what
/// the sensor MCU and the motor driver exchange with the host. The only
/// conversion to and from the generated LCM types is bridge/codec.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hfr {

/// LCM channel names of the wire contract.
namespace channel {
constexpr const char* SENSOR_FRAME = "SENSOR_FRAME";    ///< MCU -> host, every 0.05 s
constexpr const char* MOTOR_COMMAND = "MOTOR_COMMAND";  ///< host -> driver, once per sensor frame
constexpr const char* MOTOR_STATE = "MOTOR_STATE";      ///< driver -> host, >= 50 Hz
constexpr const char* HEARTBEAT_HOST = "HEARTBEAT_HOST";///< host -> peers, 1 Hz
constexpr const char* HEARTBEAT_MCU = "HEARTBEAT_MCU";  ///< MCU -> host, 1 Hz
}  // namespace channel

/// Status of one sonar reading (sensor_frame_t.STATUS_*).
enum class SonarStatus : int8_t
{
  OK = 0,       ///< echo received, range valid
  NO_ECHO = 1,  ///< nothing within max range
  FAULT = 2,    ///< no information
};

/// MCU status bits (sensor_frame_t.MCU_*).
namespace mcu {
constexpr int32_t BROWNOUT = 1;
constexpr int32_t SONAR_BUS_FAULT = 2;
constexpr int32_t PIR_WARMUP = 4;
constexpr int32_t OVERRUN = 8;
}  // namespace mcu

/// Motor driver fault bits (motor_state_t.FAULT_*).
namespace motor_fault {
constexpr int32_t OVERCURRENT = 1;
constexpr int32_t OVERTEMP = 2;
constexpr int32_t ENCODER = 4;
constexpr int32_t COMMAND_TIMEOUT = 8;
constexpr int32_t ESTOP = 16;
constexpr int32_t UNDERVOLTAGE = 32;
}  // namespace motor_fault

/// sensor_frame_t: one frame of the sensor MCU.
struct McuFrame
{
  int64_t utime = 0;                       ///< MCU time [us]
  int32_t seq = 0;                         ///< +1 per frame
  std::vector<float> sonar_range_m;        ///< [m], meaningful when the status is OK
  std::vector<SonarStatus> sonar_status;
  std::vector<bool> pir_triggered;
  int32_t mcu_status = 0;                  ///< mcu:: bits
};

/// motor_command_t: host -> motor driver.
struct MotorCommand
{
  int64_t utime = 0;        ///< host time [us]
  int32_t seq = 0;
  int32_t sensor_seq = -1;  ///< sensor frame answered; -1 if none
  double left_rad_s = 0.0;  ///< [rad/s], positive drives forward
  double right_rad_s = 0.0; ///< [rad/s]
  bool enable = false;      ///< false = stop
  int32_t timeout_ms = 0;   ///< the driver stops by itself after this [ms]
};

/// motor_state_t: motor driver -> host.
struct MotorState
{
  int64_t utime = 0;             ///< driver time [us]
  int32_t seq = 0;
  int32_t last_command_seq = -1; ///< -1 if none yet
  int32_t left_ticks = 0;        ///< wraps at the int32 limits
  int32_t right_ticks = 0;
  double left_rad_s = 0.0;       ///< measured [rad/s]
  double right_rad_s = 0.0;
  int32_t fault_flags = 0;       ///< motor_fault:: bits
};

/// heartbeat_t: liveness of host and MCU.
struct Heartbeat
{
  enum class State : int8_t { OK = 0, WARN = 1, ERROR = 2 };
  int64_t utime = 0;     ///< [us]
  int32_t seq = 0;
  std::string name;      ///< sender
  State state = State::OK;
  int64_t uptime_ms = 0; ///< [ms]
};

/// A peer's utime [us] as the seconds the nodelets see when they stamp
/// messages with the peer's clock (BridgeParams::stamp_from_peer_clock):
/// exactly ros::Time(utime * 1000 ns).toSec(), whole seconds + 1e-9 * the
/// nanoseconds, which is not always the same double as 1e-6 * utime. The
/// in-process pipeline uses it where the nodelets read a message stamp, so
/// that both take the same decisions (test_ros checks it against ros::Time).
/// Negative utimes count as 0, as the bridge does.
inline double peerStampSeconds(int64_t utime)
{
  const uint64_t ns = static_cast<uint64_t>(utime > 0 ? utime : 0) * 1000u;
  return static_cast<double>(static_cast<uint32_t>(ns / 1000000000u)) +
         1e-9 * static_cast<double>(static_cast<uint32_t>(ns % 1000000000u));
}

}  // namespace hfr
