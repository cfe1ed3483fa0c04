#include "human_friendly_robot/sim/robot_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hfr::sim {

int32_t wrapTicks(int64_t ticks)
{
  // Modulo 2^32, then two's complement: what a 32-bit hardware counter shows.
  const uint32_t low = static_cast<uint32_t>(static_cast<uint64_t>(ticks) & 0xffffffffULL);
  return low <= static_cast<uint32_t>(INT32_MAX) ? static_cast<int32_t>(low)
                                                 : static_cast<int32_t>(static_cast<int64_t>(low) - (int64_t{1} << 32));
}

RobotModel::RobotModel(const RobotConfig& config, const DriverParams& driver, const EncoderParams& encoders,
                       const Pose2& start, uint32_t seed)
  : drive_(config.drive), driver_(driver), encoders_(encoders), pose_(start), rng_(seed)
{
  if (!(drive_.wheel_radius_m > 0.0 && drive_.wheel_separation_m > 0.0 && drive_.ticks_per_rev > 0 &&
        drive_.max_wheel_speed_rad_s > 0.0 && drive_.max_wheel_accel_rad_s2 > 0.0))
    throw std::invalid_argument("RobotModel: invalid drive configuration");
  if (!driver_.validate().empty() || !encoders_.validate().empty())
    throw std::invalid_argument("RobotModel: invalid driver or encoder parameters");
}

void RobotModel::applyCommand(const MotorCommand& command, int64_t now_us)
{
  auto clampSpeed = [this](double w) {
    if (!std::isfinite(w)) return 0.0;
    return std::clamp(w, -drive_.max_wheel_speed_rad_s, drive_.max_wheel_speed_rad_s);
  };
  target_[0] = command.enable ? clampSpeed(command.left_rad_s) : 0.0;
  target_[1] = command.enable ? clampSpeed(command.right_rad_s) : 0.0;
  have_command_ = true;
  command_time_us_ = now_us;
  const int64_t timeout_ms = command.timeout_ms > 0 ? command.timeout_ms : driver_.default_timeout_ms;
  command_timeout_us_ = timeout_ms * 1000;
  last_command_seq_ = command.seq;
  fault_flags_ &= ~motor_fault::COMMAND_TIMEOUT;
}

void RobotModel::step(double dt_s, int64_t now_us)
{
  if (dt_s <= 0.0) return;
  if (have_command_ && now_us - command_time_us_ >= command_timeout_us_)
  {
    target_[0] = target_[1] = 0.0;
    have_command_ = false;
    fault_flags_ |= motor_fault::COMMAND_TIMEOUT;
  }
  const double max_dw = drive_.max_wheel_accel_rad_s2 * dt_s;
  const double lag = driver_.lag_time_constant_s > 0.0 ? 1.0 - std::exp(-dt_s / driver_.lag_time_constant_s) : 1.0;
  double ground[2];
  for (int k = 0; k < 2; ++k)
  {
    const double before = omega_[k];
    const double wanted = before + (target_[k] - before) * lag;
    omega_[k] = before + std::clamp(wanted - before, -max_dw, max_dw);
    const double mean = 0.5 * (before + omega_[k]);  // exact for a linear ramp
    angle_[k] += mean * dt_s;
    const double slip = encoders_.wheel_slip_sigma > 0.0 ? 1.0 + encoders_.wheel_slip_sigma * normal_(rng_) : 1.0;
    ground[k] = mean * slip;
  }
  // Unicycle over the step, integrated along the arc.
  const double r = drive_.wheel_radius_m;
  const double v = 0.5 * r * (ground[0] + ground[1]);
  const double w = r * (ground[1] - ground[0]) / drive_.wheel_separation_m;
  const double th = pose_.yaw_rad;
  if (std::abs(w * dt_s) < 1e-9)
  {
    pose_.x_m += v * dt_s * std::cos(th + 0.5 * w * dt_s);
    pose_.y_m += v * dt_s * std::sin(th + 0.5 * w * dt_s);
  }
  else
  {
    pose_.x_m += v / w * (std::sin(th + w * dt_s) - std::sin(th));
    pose_.y_m -= v / w * (std::cos(th + w * dt_s) - std::cos(th));
  }
  pose_.yaw_rad = wrapAngle(th + w * dt_s);
}

double RobotModel::linearSpeed() const { return 0.5 * drive_.wheel_radius_m * (omega_[0] + omega_[1]); }

double RobotModel::yawRate() const
{
  return drive_.wheel_radius_m * (omega_[1] - omega_[0]) / drive_.wheel_separation_m;
}

void RobotModel::resetEncoders(int32_t left_ticks, int32_t right_ticks)
{
  angle_[0] = angle_[1] = 0.0;
  tick_offset_[0] = left_ticks;
  tick_offset_[1] = right_ticks;
}

int32_t RobotModel::ticks(Wheel wheel) const
{
  const int k = static_cast<int>(wheel);
  const double counts = std::floor(angle_[k] * drive_.ticks_per_rev / (2.0 * PI));
  return wrapTicks(tick_offset_[k] + static_cast<int64_t>(counts));
}

MotorState RobotModel::motorState(int64_t now_us)
{
  MotorState s;
  s.utime = now_us;
  s.seq = state_seq_++;
  s.last_command_seq = last_command_seq_;
  s.left_ticks = ticks(Wheel::LEFT);
  s.right_ticks = ticks(Wheel::RIGHT);
  if (encoders_.noise_ticks > 0.0)
  {
    s.left_ticks = wrapTicks(int64_t{s.left_ticks} + std::llround(encoders_.noise_ticks * normal_(rng_)));
    s.right_ticks = wrapTicks(int64_t{s.right_ticks} + std::llround(encoders_.noise_ticks * normal_(rng_)));
  }
  s.left_rad_s = omega_[0];
  s.right_rad_s = omega_[1];
  if (encoders_.speed_noise_rad_s > 0.0)
  {
    s.left_rad_s += encoders_.speed_noise_rad_s * normal_(rng_);
    s.right_rad_s += encoders_.speed_noise_rad_s * normal_(rng_);
  }
  s.fault_flags = fault_flags_;
  return s;
}

}  // namespace hfr::sim
