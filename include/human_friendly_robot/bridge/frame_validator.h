/// @file frame_validator.h
/// Checks every field of an inbound sensor frame against the configured
/// sensors and the frame stream's history, so that a bad frame never reaches
/// fusion as good data. Time is the MCU's utime inside the frame.
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hfr::bridge {

/// Problems found in one frame (bit flags).
enum FrameProblem : uint32_t
{
  WRONG_SONAR_COUNT = 1u << 0,   ///< array length differs from the robot config: frame rejected
  WRONG_PIR_COUNT = 1u << 1,     ///< frame rejected
  RANGE_NOT_FINITE = 1u << 2,    ///< a sonar with status OK reported NaN/inf: that sonar -> FAULT
  RANGE_NEGATIVE = 1u << 3,      ///< that sonar -> FAULT
  RANGE_OUT_OF_BOUNDS = 1u << 4, ///< beyond max_range_m + tolerance: that sonar -> FAULT
  SONAR_FAULT = 1u << 5,         ///< the MCU itself flagged a sonar FAULT
  SEQ_DUPLICATE = 1u << 6,       ///< same seq as the previous frame: frame dropped
  SEQ_GAP = 1u << 7,             ///< frames were lost (counted by gap size)
  SEQ_RESET = 1u << 8,           ///< seq went back to 0 or far back: the MCU rebooted
  UTIME_BACKWARDS = 1u << 9,     ///< MCU clock stepped back
  UTIME_JUMP = 1u << 10,         ///< MCU clock jumped forward more than max_utime_jump_s
  MCU_FAULT = 1u << 11,          ///< MCU reported brownout or sonar bus fault: frame rejected
  PIR_WARMUP = 1u << 12,         ///< PIRs not settled: every PIR marked invalid
};

/// One line per set bit, e.g. "seq gap", for logs and diagnostics.
std::string describeProblems(uint32_t problems);

/// Settings of the validator.
struct ValidatorParams
{
  /// A range may exceed its sonar's max_range_m by this before it is refused [m], >= 0.
  double range_tolerance_m = 0.05;
  /// A forward step of the MCU clock larger than this is a jump [s], > 0.
  double max_utime_jump_s = 1.0;
  /// A seq this far behind the last one (or 0), or any seq behind it with a
  /// clock more than max_utime_jump_s behind, is a reset, not reordering.
  int32_t reset_threshold = 100;

  std::vector<std::string> validate() const;
};

/// The verdict on one frame.
struct FrameCheck
{
  bool usable = false;             ///< false: reject the frame (publish it as invalid, never as data)
  bool drop = false;               ///< true: a duplicate; do not publish at all
  uint32_t problems = 0;           ///< FrameProblem bits
  int32_t lost_frames = 0;         ///< frames missing before this one (SEQ_GAP)
  std::vector<uint8_t> sonar_ok;   ///< per sonar: reading usable (status OK or NO_ECHO and in range)
  std::vector<uint8_t> pir_ok;     ///< per PIR: reading usable
  std::string reason;              ///< first problem that made the frame unusable ("" if usable)
};

/// Running totals for diagnostics.
struct ValidatorCounters
{
  uint64_t frames = 0;
  uint64_t rejected = 0;
  uint64_t duplicates = 0;
  uint64_t lost_frames = 0;
  uint64_t resets = 0;
  uint64_t bad_ranges = 0;        ///< sonar readings turned into FAULT by the validator
  uint64_t sonar_faults = 0;      ///< sonar readings the MCU flagged FAULT
  uint64_t clock_problems = 0;    ///< utime backwards or jumps
};

/// Validates the stream of frames of one MCU. Not thread safe.
class FrameValidator
{
public:
  /// @throws std::invalid_argument when @p robot or @p params are invalid.
  FrameValidator(const RobotConfig& robot, ValidatorParams params = {});

  /// Checks @p frame; updates the history (last seq, utime) unless it is a
  /// duplicate or structurally unusable.
  FrameCheck check(const McuFrame& frame);

  const ValidatorCounters& counters() const { return counters_; }
  /// Forgets the history (the next frame is a first frame again).
  void reset();

private:
  std::vector<double> max_range_m_;
  size_t num_pirs_;
  ValidatorParams params_;
  ValidatorCounters counters_;
  bool has_last_ = false;
  int32_t last_seq_ = 0;
  int64_t last_utime_ = 0;
};

}  // namespace hfr::bridge
