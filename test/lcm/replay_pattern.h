/// @file replay_pattern.h
/// The known content of the log that lcm_test_peer write-log makes and the
/// bridge replay rostest checks: frame k and motor state k as functions of k.
#pragma once

#include <hfr_lcm/motor_state_t.hpp>
#include <hfr_lcm/sensor_frame_t.hpp>

namespace hfr::test {

constexpr int REPLAY_SONARS = 8;  // config/robot.yaml
constexpr int REPLAY_PIRS = 4;
constexpr int32_t REPLAY_TICKS_PER_STATE = 20;  // both wheels, per 20 ms motor state

/// Range of sonar @p i in frame @p k [m] (sonar 7 never echoes).
inline float replayRange(int32_t k, int i)
{
  return 0.5f + 0.25f * static_cast<float>(i) + 0.001f * static_cast<float>(k % 100);
}

inline void replayFrame(int32_t k, hfr_lcm::sensor_frame_t& f)
{
  f.utime = 50000LL * k;
  f.seq = k;
  f.num_sonars = REPLAY_SONARS;
  f.sonar_range_m.resize(REPLAY_SONARS);
  f.sonar_status.resize(REPLAY_SONARS);
  for (int i = 0; i < REPLAY_SONARS; ++i)
  {
    f.sonar_range_m[i] = replayRange(k, i);
    f.sonar_status[i] = i == 7 ? hfr_lcm::sensor_frame_t::STATUS_NO_ECHO : hfr_lcm::sensor_frame_t::STATUS_OK;
  }
  f.num_pirs = REPLAY_PIRS;
  f.pir_triggered.assign(REPLAY_PIRS, 0);
  f.pir_triggered[0] = (k % 2) == 0;
  f.mcu_status = 0;
}

/// Both wheels advance REPLAY_TICKS_PER_STATE ticks per state: straight ahead.
inline void replayState(int32_t k, hfr_lcm::motor_state_t& s)
{
  s.utime = 20000LL * k;
  s.seq = k;
  s.last_command_seq = -1;
  s.left_ticks = REPLAY_TICKS_PER_STATE * k;
  s.right_ticks = REPLAY_TICKS_PER_STATE * k;
  s.fault_flags = 0;
}

}  // namespace hfr::test
