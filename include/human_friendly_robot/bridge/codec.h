/// @file codec.h
/// The one conversion between the generated LCM types (lcm_types/*.lcm) and
/// their plain mirrors in common/wire.h, plus decoding of raw channel payloads
/// that never throws and never crashes (the path the fuzz targets exercise).
#pragma once

#include "human_friendly_robot/common/wire.h"

#include <hfr_lcm/heartbeat_t.hpp>
#include <hfr_lcm/motor_command_t.hpp>
#include <hfr_lcm/motor_state_t.hpp>
#include <hfr_lcm/sensor_frame_t.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace hfr::bridge {

/// Plain -> LCM. @throws std::length_error (McuFrame) when an array is longer
/// than its int16 count field can say.
void toLcm(const McuFrame& in, hfr_lcm::sensor_frame_t& out);
void toLcm(const MotorCommand& in, hfr_lcm::motor_command_t& out);
void toLcm(const MotorState& in, hfr_lcm::motor_state_t& out);
void toLcm(const Heartbeat& in, hfr_lcm::heartbeat_t& out);

/// LCM -> plain. Sonar status values outside the enum become FAULT (the
/// validator then counts them); arrays are taken as they are (the LCM
/// decoder guarantees they match their count fields).
void fromLcm(const hfr_lcm::sensor_frame_t& in, McuFrame& out);
void fromLcm(const hfr_lcm::motor_command_t& in, MotorCommand& out);
void fromLcm(const hfr_lcm::motor_state_t& in, MotorState& out);
void fromLcm(const hfr_lcm::heartbeat_t& in, Heartbeat& out);

/// Decodes a channel payload into @p out. Returns false with a one-line
/// reason in @p error when the bytes are truncated, carry another type's
/// fingerprint, have trailing bytes, or have negative counts; @p out is
/// then unspecified. Never throws.
bool decode(const void* data, size_t size, McuFrame& out, std::string& error);
bool decode(const void* data, size_t size, MotorCommand& out, std::string& error);
bool decode(const void* data, size_t size, MotorState& out, std::string& error);
bool decode(const void* data, size_t size, Heartbeat& out, std::string& error);

/// Encodes to a channel payload (for the simulator, tests and tools); throws
/// like toLcm().
std::vector<uint8_t> encode(const McuFrame& in);
std::vector<uint8_t> encode(const MotorCommand& in);
std::vector<uint8_t> encode(const MotorState& in);
std::vector<uint8_t> encode(const Heartbeat& in);

}  // namespace hfr::bridge
