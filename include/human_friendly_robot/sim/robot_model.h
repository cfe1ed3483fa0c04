/// @file robot_model.h
/// The simulated differential-drive robot: a motor driver (wheel speed and
/// acceleration limits from RobotConfig::drive, optional first-order lag, its
/// own command timeout), the body's kinematics and the wheel encoders. It
/// knows nothing of obstacles: Simulator resolves contacts and calls setPose().
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/sim/sim_params.h"

#include <cstdint>
#include <random>

namespace hfr::sim {

/// Index of a wheel.
enum class Wheel
{
  LEFT = 0,
  RIGHT = 1,
};

/// Motor driver + differential-drive body + encoders.
class RobotModel
{
public:
  /// @param config   drive geometry and limits (must be valid)
  /// @param seed     seeds this model's generator (slip and encoder noise)
  RobotModel(const RobotConfig& config, const DriverParams& driver, const EncoderParams& encoders,
             const Pose2& start, uint32_t seed);

  /// Takes a motor command received at @p now_us [us]; it acts from the next
  /// step on. Speeds are clamped to +-max_wheel_speed_rad_s (NaN -> 0);
  /// enable = false commands a stop. timeout_ms <= 0 uses
  /// DriverParams::default_timeout_ms. A new command clears COMMAND_TIMEOUT.
  void applyCommand(const MotorCommand& command, int64_t now_us);

  /// Advances driver and body by @p dt_s [s] from time @p now_us [us] (the start
  /// of the step). A command older than its timeout is dropped: the wheels
  /// brake to 0 within the acceleration limit and COMMAND_TIMEOUT is set.
  void step(double dt_s, int64_t now_us);

  /// The driver's report at @p now_us; increments the state sequence number.
  MotorState motorState(int64_t now_us);

  /// True pose in the world frame [m, m, rad].
  const Pose2& pose() const { return pose_; }
  /// Overrides the true pose (collision resolution); the wheels keep turning.
  void setPose(const Pose2& pose) { pose_ = pose; }

  /// Current true wheel speed [rad/s] (positive drives forward).
  double wheelSpeed(Wheel w) const { return omega_[static_cast<int>(w)]; }
  /// Wheel speed the driver is steering towards [rad/s] (0 when stopped or timed out).
  double targetSpeed(Wheel w) const { return target_[static_cast<int>(w)]; }
  /// Forward speed of the body from the wheels [m/s].
  double linearSpeed() const;
  /// Yaw rate of the body from the wheels [rad/s], counter-clockwise positive.
  double yawRate() const;
  /// motor_fault:: bits currently set.
  int32_t faultFlags() const { return fault_flags_; }

  /// Sets the encoder counters (a driver reset, or a test of the int32 wrap).
  void resetEncoders(int32_t left_ticks, int32_t right_ticks);
  /// True encoder count (wrapped to int32, no noise) of wheel @p w.
  int32_t ticks(Wheel w) const;

private:
  DriveConfig drive_;
  DriverParams driver_;
  EncoderParams encoders_;
  Pose2 pose_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double omega_[2] = {0.0, 0.0};       // true wheel speeds [rad/s]
  double target_[2] = {0.0, 0.0};      // commanded (clamped) [rad/s]
  double angle_[2] = {0.0, 0.0};       // wheel rotation since the last reset [rad]
  int64_t tick_offset_[2] = {0, 0};
  bool have_command_ = false;
  int64_t command_time_us_ = 0;
  int64_t command_timeout_us_ = 0;
  int32_t last_command_seq_ = -1;
  int32_t state_seq_ = 0;
  int32_t fault_flags_ = 0;
};

/// Wraps a 64-bit tick count into int32 the way a 32-bit counter overflows.
int32_t wrapTicks(int64_t ticks);

}  // namespace hfr::sim
