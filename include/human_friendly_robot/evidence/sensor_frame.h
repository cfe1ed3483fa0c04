/// @file sensor_frame.h
/// The fusion core's per-frame input: one complete reading of every sonar and
/// PIR, as the MCU sends it every 0.05 s. The LCM bridge and the simulator
/// convert into this; nothing here knows about LCM or ROS.
#pragma once

#include "human_friendly_robot/common/geometry.h"

#include <cstdint>
#include <vector>

namespace hfr::evidence {

/// One sensor frame. Vectors are indexed like RobotConfig::sonars / ::pirs.
/// Nothing is assumed valid: FusionCycle::fuse checks every field and reports
/// what it could not use (FrameDiagnostics).
struct SensorFrame
{
  /// Time the MCU sampled the sensors [s] (any epoch, must be finite and
  /// non-decreasing; a step back resets the temporal memory).
  double stamp_s = 0.0;
  /// MCU frame counter, copied to Perception::sensor_seq.
  uint32_t seq = 0;
  /// Per sonar: distance from the sonar along its axis [m] (REP 117):
  /// +inf = no echo within max_range_m, NaN (or negative) = fault.
  /// Must have exactly one entry per configured sonar.
  std::vector<double> sonar_range_m;
  /// Per sonar: 0 = the MCU flags the reading invalid (fault), else valid.
  /// Empty = all valid; otherwise exactly one entry per sonar.
  std::vector<uint8_t> sonar_valid;
  /// Per PIR: true = motion of a warm body detected. One entry per configured PIR.
  std::vector<bool> pir_triggered;
  /// Per PIR: 0 = fault, else valid. Empty = all valid; otherwise one entry per PIR.
  std::vector<uint8_t> pir_valid;
  /// True when odom_pose is known (the bridge has odometry); false turns the
  /// motion cue (MotionCue) off for this frame.
  bool odom_valid = false;
  /// Pose of base_link in odom when the frame was sampled (REP 105).
  Pose2 odom_pose;
};

}  // namespace hfr::evidence
