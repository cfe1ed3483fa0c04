#include "human_friendly_robot/bridge/motor_commander.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace hfr::bridge {

std::string describeStopReasons(uint32_t r)
{
  std::string s;
  auto add = [&](uint32_t bit, const char* text) {
    if (r & bit) s += (s.empty() ? "" : ", ") + std::string(text);
  };
  add(NO_CMD_VEL, "no cmd_vel");
  add(SENSOR_TIMEOUT, "sensor frames stopped");
  add(MOTOR_FAULT, "motor driver fault");
  add(INVALID_CMD_VEL, "invalid cmd_vel");
  return s;
}

bool lcmUrlStaysOnHost(const std::string& url, std::string& why)
{
  if (url.rfind("udpm://", 0) != 0) return true;
  const size_t q = url.find('?');
  bool has_ttl = false;
  std::string query = q == std::string::npos ? "" : url.substr(q + 1);
  size_t start = 0;
  while (start <= query.size() && !query.empty())
  {
    const size_t end = std::min(query.find('&', start), query.size());
    const std::string item = query.substr(start, end - start);
    if (item.rfind("ttl=", 0) == 0)
    {
      has_ttl = true;
      const std::string value = item.substr(4);
      char* stop = nullptr;
      const long ttl = std::strtol(value.c_str(), &stop, 0);
      if (value.empty() || *stop != '\0' || ttl != 0)
      {
        why = "a udpm URL must carry ttl=0 so that nothing leaves this host, got ttl '" + value + "' in '" + url + "'";
        return false;
      }
    }
    start = end + 1;
  }
  if (!has_ttl) why = "a udpm URL must carry ttl=0 so that nothing leaves this host (got '" + url + "')";
  return has_ttl;
}

std::vector<std::string> BridgeParams::validate() const
{
  std::vector<std::string> e;
  auto positive = [&](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0)) e.push_back(std::string(name) + " must be > 0");
  };
  if (lcm_url.empty()) e.push_back("lcm_url must not be empty");
  std::string why;
  if (!lcmUrlStaysOnHost(lcm_url, why)) e.push_back("lcm_url: " + why);
  positive(frame_period_s, "frame_period_s");
  positive(cmd_vel_timeout_s, "cmd_vel_timeout_s");
  positive(motor_state_timeout_s, "motor_state_timeout_s");
  positive(heartbeat_period_s, "heartbeat_period_s");
  positive(mcu_heartbeat_timeout_s, "mcu_heartbeat_timeout_s");
  positive(sonar_field_of_view_margin, "sonar_field_of_view_margin");
  if (sensor_timeout_frames < 1) e.push_back("sensor_timeout_frames must be >= 1");
  if (driver_timeout_ms < 1) e.push_back("driver_timeout_ms must be >= 1");
  for (const auto& p : validator.validate()) e.push_back("validator." + p);
  return e;
}

MotorCommander::MotorCommander(const RobotConfig& robot, const BridgeParams& params)
  : drive_(robot.drive), params_(params), cmd_watchdog_(params.cmd_vel_timeout_s),
    sensor_watchdog_(params.sensorTimeout())
{
  std::vector<std::string> problems = params.validate();
  for (const std::string& p : robot.validate()) problems.push_back(p);
  if (!problems.empty()) throw std::invalid_argument("MotorCommander: " + problems.front());
}

bool MotorCommander::setTwist(const BodyTwist& twist, double now_s)
{
  if (!std::isfinite(twist.v_m_s) || !std::isfinite(twist.omega_rad_s))
  {
    twist_valid_ = false;
    ++invalid_cmd_vels_;
    return false;
  }
  twist_ = twist;
  twist_valid_ = true;
  cmd_watchdog_.kick(now_s);
  return true;
}

void MotorCommander::sensorFrame(int32_t seq, double now_s, std::optional<double> frame_time_s)
{
  last_sensor_seq_ = seq;
  frame_time_s_ = frame_time_s.value_or(now_s);
  sensor_watchdog_.kick(now_s);
}

void MotorCommander::motorState(const MotorState& state, double)
{
  // A command timeout reported by the driver is our own silence, not a fault.
  const int32_t faults = state.fault_flags & ~motor_fault::COMMAND_TIMEOUT;
  if (faults && !motor_faults_) ++fault_stops_;
  motor_faults_ = faults;
}

uint32_t MotorCommander::stopReasons(double now_s)
{
  uint32_t r = 0;
  if (cmd_watchdog_.poll(now_s)) r |= NO_CMD_VEL;
  if (sensor_watchdog_.poll(now_s)) r |= SENSOR_TIMEOUT;
  if (motor_faults_) r |= MOTOR_FAULT;
  if (!twist_valid_ && cmd_watchdog_.everKicked()) r |= INVALID_CMD_VEL;
  return r;
}

MotorCommand MotorCommander::next(double now_s, int64_t utime, bool answers_frame)
{
  MotorCommand c;
  c.utime = utime;
  c.seq = ++seq_;
  c.sensor_seq = answers_frame ? last_sensor_seq_ : -1;
  c.timeout_ms = params_.driver_timeout_ms;
  WheelSpeeds target;  // zero unless driving is allowed
  const bool stop = stopReasons(now_s) != 0;
  if (!stop) target = drive_.toWheels(twist_);
  // Stopping is not rate limited: a watchdog stop must be immediate, and
  // the driver's own deceleration handles the wheels.
  // The acceleration reference is the last command, on the MCU's frame clock;
  // after a long gap the wheels are assumed to have followed it for at most
  // two frame periods. An MCU clock that went backwards (reboot) counts as
  // one period.
  const double raw_dt_s = frame_time_s_ - last_command_frame_s_;
  const double dt_s = !has_last_command_ || raw_dt_s < 0.0 ? params_.frame_period_s
                                                           : std::min(raw_dt_s, 2.0 * params_.frame_period_s);
  // dt = 0 (a second command for the same frame) must not bypass the limit.
  const WheelSpeeds w = stop ? WheelSpeeds{} : (dt_s > 0.0 ? drive_.limit(target, last_wheels_, dt_s) : last_wheels_);
  last_wheels_ = w;
  last_command_frame_s_ = frame_time_s_;
  has_last_command_ = true;
  c.left_rad_s = w.left_rad_s;
  c.right_rad_s = w.right_rad_s;
  c.enable = !stop;
  return c;
}

}  // namespace hfr::bridge
