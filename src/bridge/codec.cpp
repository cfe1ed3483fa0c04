#include "human_friendly_robot/bridge/codec.h"

#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>

namespace hfr::bridge {

void toLcm(const McuFrame& in, hfr_lcm::sensor_frame_t& out)
{
  // The counts are int16 on the wire: more readings could not be decoded.
  constexpr size_t MAX_READINGS = INT16_MAX;
  if (in.sonar_range_m.size() > MAX_READINGS || in.pir_triggered.size() > MAX_READINGS)
    throw std::length_error("sensor_frame_t holds at most " + std::to_string(MAX_READINGS) +
                            " sonar and PIR readings, got " + std::to_string(in.sonar_range_m.size()) + " and " +
                            std::to_string(in.pir_triggered.size()));
  out.utime = in.utime;
  out.seq = in.seq;
  out.num_sonars = static_cast<int16_t>(in.sonar_range_m.size());
  out.sonar_range_m = in.sonar_range_m;
  out.sonar_status.resize(in.sonar_range_m.size());
  for (size_t i = 0; i < out.sonar_status.size(); ++i)
    out.sonar_status[i] = static_cast<int8_t>(i < in.sonar_status.size() ? in.sonar_status[i] : SonarStatus::FAULT);
  out.num_pirs = static_cast<int16_t>(in.pir_triggered.size());
  out.pir_triggered.assign(in.pir_triggered.begin(), in.pir_triggered.end());
  out.mcu_status = in.mcu_status;
}

void toLcm(const MotorCommand& in, hfr_lcm::motor_command_t& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  out.sensor_seq = in.sensor_seq;
  out.left_rad_s = in.left_rad_s;
  out.right_rad_s = in.right_rad_s;
  out.enable = in.enable;
  out.timeout_ms = in.timeout_ms;
}

void toLcm(const MotorState& in, hfr_lcm::motor_state_t& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  out.last_command_seq = in.last_command_seq;
  out.left_ticks = in.left_ticks;
  out.right_ticks = in.right_ticks;
  out.left_rad_s = in.left_rad_s;
  out.right_rad_s = in.right_rad_s;
  out.fault_flags = in.fault_flags;
}

void toLcm(const Heartbeat& in, hfr_lcm::heartbeat_t& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  // An LCM string ends at its first NUL: keep the name decodable.
  out.name = in.name.substr(0, in.name.find('\0'));
  out.state = static_cast<int8_t>(in.state);
  out.uptime_ms = in.uptime_ms;
}

void fromLcm(const hfr_lcm::sensor_frame_t& in, McuFrame& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  out.sonar_range_m = in.sonar_range_m;
  out.sonar_status.resize(in.sonar_status.size());
  for (size_t i = 0; i < in.sonar_status.size(); ++i)
  {
    const int8_t s = in.sonar_status[i];
    out.sonar_status[i] = (s == hfr_lcm::sensor_frame_t::STATUS_OK)        ? SonarStatus::OK
                          : (s == hfr_lcm::sensor_frame_t::STATUS_NO_ECHO) ? SonarStatus::NO_ECHO
                                                                           : SonarStatus::FAULT;
  }
  out.pir_triggered.assign(in.pir_triggered.begin(), in.pir_triggered.end());
  out.mcu_status = in.mcu_status;
}

void fromLcm(const hfr_lcm::motor_command_t& in, MotorCommand& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  out.sensor_seq = in.sensor_seq;
  out.left_rad_s = in.left_rad_s;
  out.right_rad_s = in.right_rad_s;
  out.enable = in.enable;
  out.timeout_ms = in.timeout_ms;
}

void fromLcm(const hfr_lcm::motor_state_t& in, MotorState& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  out.last_command_seq = in.last_command_seq;
  out.left_ticks = in.left_ticks;
  out.right_ticks = in.right_ticks;
  out.left_rad_s = in.left_rad_s;
  out.right_rad_s = in.right_rad_s;
  out.fault_flags = in.fault_flags;
}

void fromLcm(const hfr_lcm::heartbeat_t& in, Heartbeat& out)
{
  out.utime = in.utime;
  out.seq = in.seq;
  out.name = in.name;
  out.state = (in.state == 0)   ? Heartbeat::State::OK
              : (in.state == 1) ? Heartbeat::State::WARN
                                : Heartbeat::State::ERROR;
  out.uptime_ms = in.uptime_ms;
}

namespace {

// lcm-gen's decoders resize vectors from the count fields before checking the
// buffer: a negative count becomes a huge size_t and throws length_error,
// which is caught here like any other malformed payload.
template <class Lcm, class Plain>
bool decodeAs(const void* data, size_t size, Plain& out, std::string& error, const char* type)
{
  if (!data && size > 0)
  {
    error = std::string(type) + ": null buffer";
    return false;
  }
  if (size > static_cast<size_t>(INT32_MAX))
  {
    error = std::string(type) + ": payload too large";
    return false;
  }
  Lcm msg;
  int used = -1;
  try
  {
    used = msg.decode(data, 0, static_cast<int>(size));
  }
  catch (const std::exception& e)
  {
    error = std::string(type) + ": corrupt payload (" + e.what() + ")";
    return false;
  }
  if (used < 0)
  {
    error = std::string(type) + ": truncated payload or wrong fingerprint (" + std::to_string(size) + " bytes)";
    return false;
  }
  if (static_cast<size_t>(used) != size)
  {
    error = std::string(type) + ": " + std::to_string(size - static_cast<size_t>(used)) + " trailing bytes";
    return false;
  }
  fromLcm(msg, out);
  return true;
}

template <class Lcm, class Plain>
std::vector<uint8_t> encodeAs(const Plain& in)
{
  Lcm msg;
  toLcm(in, msg);
  std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

}  // namespace

bool decode(const void* data, size_t size, McuFrame& out, std::string& error)
{
  return decodeAs<hfr_lcm::sensor_frame_t>(data, size, out, error, "sensor_frame_t");
}

bool decode(const void* data, size_t size, MotorCommand& out, std::string& error)
{
  return decodeAs<hfr_lcm::motor_command_t>(data, size, out, error, "motor_command_t");
}

bool decode(const void* data, size_t size, MotorState& out, std::string& error)
{
  return decodeAs<hfr_lcm::motor_state_t>(data, size, out, error, "motor_state_t");
}

bool decode(const void* data, size_t size, Heartbeat& out, std::string& error)
{
  // lcm-gen's string decoder trusts a negative length (INT32_MIN overflows
  // len - 1 and reads 2 GiB): refuse it first. Layout: hash(8) utime(8)
  // seq(4) name length(4, big-endian, counting the terminating NUL).
  constexpr size_t NAME_LENGTH_OFFSET = 8 + 8 + 4;
  if (data && size >= NAME_LENGTH_OFFSET + 4)
  {
    const auto* b = static_cast<const uint8_t*>(data) + NAME_LENGTH_OFFSET;
    const int32_t n =
        static_cast<int32_t>((uint32_t{b[0]} << 24) | (uint32_t{b[1]} << 16) | (uint32_t{b[2]} << 8) | b[3]);
    if (n < 1)
    {
      error = "heartbeat_t: bad name length " + std::to_string(n);
      return false;
    }
  }
  return decodeAs<hfr_lcm::heartbeat_t>(data, size, out, error, "heartbeat_t");
}

std::vector<uint8_t> encode(const McuFrame& in) { return encodeAs<hfr_lcm::sensor_frame_t>(in); }
std::vector<uint8_t> encode(const MotorCommand& in) { return encodeAs<hfr_lcm::motor_command_t>(in); }
std::vector<uint8_t> encode(const MotorState& in) { return encodeAs<hfr_lcm::motor_state_t>(in); }
std::vector<uint8_t> encode(const Heartbeat& in) { return encodeAs<hfr_lcm::heartbeat_t>(in); }

}  // namespace hfr::bridge
