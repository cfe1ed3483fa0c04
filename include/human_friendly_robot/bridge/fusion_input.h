/// @file fusion_input.h
/// What fusion may use of a validated MCU frame: the one place that decides
/// how the validator's verdict becomes sensor validity (the ROS path sends
/// the result through SensorFrame messages, the in-process pipeline uses it
/// directly).
#pragma once

#include "human_friendly_robot/bridge/frame_validator.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/evidence/sensor_frame.h"

namespace hfr::bridge {

/// @p frame as checked by @p check -> fusion input stamped @p stamp_s [s].
/// A reading is valid only when the frame is usable and the validator
/// accepted that sensor: status OK gives its range, NO_ECHO gives +inf
/// (REP 117); anything else is invalid with range NaN. An unusable frame
/// gives every sensor invalid, so fusion reports every zone UNKNOWN.
void toFusionInput(const McuFrame& frame, const FrameCheck& check, double stamp_s, evidence::SensorFrame& out);

}  // namespace hfr::bridge
