/// @file motor_commander.h
/// Turns cmd_vel into motor commands and decides when the motors must stop:
/// the watchdogs of the bridge (issue: cmd_vel loss, sensor loss, driver
/// faults) on a steady time axis that the caller passes in [s].
#pragma once

#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/bridge/diff_drive.h"
#include "human_friendly_robot/bridge/watchdog.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"

#include <cstdint>
#include <optional>
#include <string>

namespace hfr::bridge {

/// Why the motors are held at zero (bit flags).
enum StopReason : uint32_t
{
  NO_CMD_VEL = 1u << 0,       ///< no cmd_vel yet, or none for cmd_vel_timeout_s
  SENSOR_TIMEOUT = 1u << 1,   ///< no usable sensor frame for sensor_timeout_frames periods
  MOTOR_FAULT = 1u << 2,      ///< the driver reports a fault flag
  INVALID_CMD_VEL = 1u << 3,  ///< the last cmd_vel had NaN/inf
};

/// "no cmd_vel, sensor timeout" etc.
std::string describeStopReasons(uint32_t reasons);

class MotorCommander
{
public:
  /// @throws std::invalid_argument on invalid @p robot or @p params.
  MotorCommander(const RobotConfig& robot, const BridgeParams& params);

  /// A cmd_vel arrived at @p now_s. Non-finite values are refused (false):
  /// the motors stop until a valid one arrives.
  bool setTwist(const BodyTwist& twist, double now_s);
  /// A usable sensor frame @p seq arrived at @p now_s. @p frame_time_s is
  /// the MCU's time of the frame [s] (utime); it is the time axis of the
  /// acceleration limit, so that the limit means the same whether the host
  /// is fast, slow, or a lockstep simulation. Defaults to @p now_s.
  void sensorFrame(int32_t seq, double now_s, std::optional<double> frame_time_s = std::nullopt);
  /// A motor state arrived at @p now_s (fault flags are latched until a
  /// state without faults arrives).
  void motorState(const MotorState& state, double now_s);

  /// The command to send at @p now_s: wheel speeds for the last cmd_vel with
  /// speed and acceleration limits, or enable=false and zero speeds when any
  /// StopReason holds. The acceleration allowed is max_wheel_accel times the
  /// MCU time between the frame this command answers and the frame the
  /// previous command answered (at most two frame periods): a second command
  /// for the same frame repeats the previous wheel speeds. Advances seq.
  /// @p answers_frame: true for a command made from a cmd_vel (it answers the
  /// last sensor frame: sensor_seq = its seq); false for a watchdog's own
  /// stop, which answers no frame (sensor_seq = -1).
  MotorCommand next(double now_s, int64_t utime, bool answers_frame = true);

  /// StopReason bits at @p now_s (also counts watchdog trips).
  uint32_t stopReasons(double now_s);

  uint64_t cmdVelTrips() const { return cmd_watchdog_.trips(); }
  uint64_t sensorTrips() const { return sensor_watchdog_.trips(); }
  uint64_t faultStops() const { return fault_stops_; }
  uint64_t invalidCmdVels() const { return invalid_cmd_vels_; }
  int32_t lastMotorFaults() const { return motor_faults_; }
  int32_t lastSensorSeq() const { return last_sensor_seq_; }
  double cmdVelAge(double now_s) const { return cmd_watchdog_.age(now_s); }
  double sensorAge(double now_s) const { return sensor_watchdog_.age(now_s); }

private:
  DiffDrive drive_;
  BridgeParams params_;
  Watchdog cmd_watchdog_;
  Watchdog sensor_watchdog_;
  BodyTwist twist_;
  bool twist_valid_ = false;
  int32_t motor_faults_ = 0;
  int32_t last_sensor_seq_ = -1;
  int32_t seq_ = 0;
  WheelSpeeds last_wheels_;
  double frame_time_s_ = 0.0;          // MCU time of the last usable frame
  double last_command_frame_s_ = 0.0;  // ... when the previous command was made
  bool has_last_command_ = false;
  uint64_t fault_stops_ = 0;
  uint64_t invalid_cmd_vels_ = 0;
};

}  // namespace hfr::bridge
