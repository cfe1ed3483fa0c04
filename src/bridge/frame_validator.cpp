#include "human_friendly_robot/bridge/frame_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace hfr::bridge {

std::string describeProblems(uint32_t p)
{
  static const char* const NAMES[] = {"wrong sonar count", "wrong PIR count", "range not finite", "negative range",
                                      "range out of bounds", "sonar fault", "duplicate seq", "seq gap",
                                      "seq reset", "MCU clock went backwards", "MCU clock jumped",
                                      "MCU fault", "PIR warm-up"};
  std::string s;
  for (size_t b = 0; b < sizeof(NAMES) / sizeof(NAMES[0]); ++b)
  {
    if (p & (1u << b)) s += (s.empty() ? "" : ", ") + std::string(NAMES[b]);
  }
  return s;
}

std::vector<std::string> ValidatorParams::validate() const
{
  std::vector<std::string> e;
  if (!(std::isfinite(range_tolerance_m) && range_tolerance_m >= 0.0)) e.push_back("range_tolerance_m must be >= 0");
  if (!(std::isfinite(max_utime_jump_s) && max_utime_jump_s > 0.0)) e.push_back("max_utime_jump_s must be > 0");
  if (reset_threshold < 1) e.push_back("reset_threshold must be >= 1");
  return e;
}

FrameValidator::FrameValidator(const RobotConfig& robot, ValidatorParams params)
  : num_pirs_(robot.pirs.size()), params_(params)
{
  std::vector<std::string> problems = robot.validate();
  for (const auto& p : params.validate()) problems.push_back(p);
  if (!problems.empty()) throw std::invalid_argument("FrameValidator: " + problems.front());
  for (const SonarConfig& s : robot.sonars) max_range_m_.push_back(s.max_range_m);
}

void FrameValidator::reset()
{
  has_last_ = false;
}

FrameCheck FrameValidator::check(const McuFrame& f)
{
  FrameCheck c;
  ++counters_.frames;
  const size_t n = max_range_m_.size();

  // Structure first: nothing else can be trusted if the layout is wrong.
  if (f.sonar_range_m.size() != n || f.sonar_status.size() != n)
  {
    c.problems |= WRONG_SONAR_COUNT;
    c.reason = "frame has " + std::to_string(f.sonar_range_m.size()) + " sonar readings, the robot has " +
               std::to_string(n);
  }
  if (f.pir_triggered.size() != num_pirs_)
  {
    c.problems |= WRONG_PIR_COUNT;
    if (c.reason.empty())
      c.reason = "frame has " + std::to_string(f.pir_triggered.size()) + " PIR readings, the robot has " +
                 std::to_string(num_pirs_);
  }
  if (f.mcu_status & (mcu::BROWNOUT | mcu::SONAR_BUS_FAULT))
  {
    c.problems |= MCU_FAULT;
    if (c.reason.empty())
      c.reason = "MCU reports " + std::string(f.mcu_status & mcu::BROWNOUT ? "brownout" : "sonar bus fault");
  }
  if (!c.reason.empty())
  {
    ++counters_.rejected;
    return c;
  }

  // Stream history.
  if (has_last_)
  {
    const int64_t d = static_cast<int64_t>(f.seq) - last_seq_;
    if (d == 0)
    {
      c.problems |= SEQ_DUPLICATE;
      c.drop = true;
      ++counters_.duplicates;
      return c;
    }
    // A reboot restarts seq and clock; when its first frames were lost, seq
    // alone looks like reordering (a reboot 2 s after the last one came back
    // at seq 1-40 and was dropped until it passed the old seq), the clock does not.
    const double back_s = 1e-6 * (static_cast<double>(last_utime_) - static_cast<double>(f.utime));
    if (d < 0 && (f.seq == 0 || -d >= params_.reset_threshold || back_s > params_.max_utime_jump_s))
    {
      c.problems |= SEQ_RESET;
      ++counters_.resets;
    }
    else if (d < 0)
    {
      // A late, reordered frame: older than what fusion already saw.
      c.problems |= SEQ_DUPLICATE;
      c.drop = true;
      ++counters_.duplicates;
      return c;
    }
    else if (d > 1)
    {
      c.problems |= SEQ_GAP;
      c.lost_frames = static_cast<int32_t>(std::min<int64_t>(d - 1, INT32_MAX));
      counters_.lost_frames += static_cast<uint64_t>(d - 1);
    }
    // In double: the difference of two wire values may overflow int64.
    const double dt_s = 1e-6 * (static_cast<double>(f.utime) - static_cast<double>(last_utime_));
    if (!(c.problems & SEQ_RESET))
    {
      if (dt_s < 0.0)
        c.problems |= UTIME_BACKWARDS;
      else if (dt_s > params_.max_utime_jump_s)
        c.problems |= UTIME_JUMP;
      if (c.problems & (UTIME_BACKWARDS | UTIME_JUMP)) ++counters_.clock_problems;
    }
  }
  has_last_ = true;
  last_seq_ = f.seq;
  last_utime_ = f.utime;

  // Per-sensor checks: a bad reading disables that sensor for this frame.
  c.sonar_ok.assign(n, 1);
  for (size_t i = 0; i < n; ++i)
  {
    const float r = f.sonar_range_m[i];
    switch (f.sonar_status[i])
    {
      case SonarStatus::NO_ECHO: break;  // the range field is not meaningful
      case SonarStatus::FAULT:
      default:  // a status value this build does not know
        c.sonar_ok[i] = 0;
        c.problems |= SONAR_FAULT;
        ++counters_.sonar_faults;
        break;
      case SonarStatus::OK:
        if (!std::isfinite(r))
          c.problems |= RANGE_NOT_FINITE;
        else if (r < 0.0f)
          c.problems |= RANGE_NEGATIVE;
        else if (r > max_range_m_[i] + params_.range_tolerance_m)
          c.problems |= RANGE_OUT_OF_BOUNDS;
        else
          break;
        c.sonar_ok[i] = 0;
        ++counters_.bad_ranges;
        break;
    }
  }
  c.pir_ok.assign(num_pirs_, (f.mcu_status & mcu::PIR_WARMUP) ? 0 : 1);
  if (f.mcu_status & mcu::PIR_WARMUP) c.problems |= PIR_WARMUP;
  c.usable = true;
  return c;
}

}  // namespace hfr::bridge
