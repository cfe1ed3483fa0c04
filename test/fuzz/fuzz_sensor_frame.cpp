// libFuzzer target: a SENSOR_FRAME payload through hfr::bridge::decode and,
// when it decodes, through the FrameValidator (first frame, after a clean
// history, and again as a duplicate). Built and run by scripts/fuzz.
//
// HFR_FUZZ_WRITE_SEEDS=<dir> makes the binary write its seed corpus (encode()
// of valid and edge-case messages) into <dir> and exit.
#include "fuzz_support.h"
#include "human_friendly_robot/bridge/codec.h"
#include "human_friendly_robot/bridge/frame_validator.h"
#include "human_friendly_robot/common/robot_config.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

using hfr::McuFrame;
using hfr::SonarStatus;
namespace bridge = hfr::bridge;

const hfr::RobotConfig& robot()
{
  static const hfr::RobotConfig r = hfr::RobotConfig::reference();
  return r;
}

McuFrame cleanFrame(int32_t seq, int64_t utime)
{
  McuFrame f;
  f.utime = utime;
  f.seq = seq;
  f.sonar_range_m.assign(robot().sonars.size(), 1.0f);
  f.sonar_status.assign(robot().sonars.size(), SonarStatus::OK);
  f.pir_triggered.assign(robot().pirs.size(), false);
  return f;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<McuFrame> makeSeeds()
{
  std::vector<McuFrame> seeds;
  seeds.push_back(cleanFrame(101, 5'050'000));
  McuFrame f = cleanFrame(102, 5'100'000);
  f.sonar_status[1] = SonarStatus::NO_ECHO;
  f.sonar_status[2] = SonarStatus::FAULT;
  f.sonar_range_m[3] = std::numeric_limits<float>::quiet_NaN();
  f.sonar_range_m[4] = -0.5f;
  f.sonar_range_m[5] = 9.0f;
  f.pir_triggered[0] = true;
  seeds.push_back(f);
  f = cleanFrame(0, 0);
  f.mcu_status = hfr::mcu::PIR_WARMUP | hfr::mcu::OVERRUN;
  seeds.push_back(f);
  f = cleanFrame(105, 5'250'000);
  f.mcu_status = hfr::mcu::BROWNOUT;
  seeds.push_back(f);
  f = cleanFrame(std::numeric_limits<int32_t>::max(), std::numeric_limits<int64_t>::max());
  seeds.push_back(f);
  f = cleanFrame(103, 5'150'000);
  f.sonar_range_m.resize(3);
  f.sonar_status.resize(3);
  f.pir_triggered.clear();
  seeds.push_back(f);
  McuFrame empty;
  seeds.push_back(empty);
  return seeds;
}

void checkVerdict(const McuFrame& f, const bridge::FrameCheck& c, const bridge::ValidatorParams& params)
{
  FUZZ_CHECK(!(c.usable && c.drop));
  FUZZ_CHECK(c.lost_frames >= 0);
  FUZZ_CHECK(((c.problems & bridge::SEQ_GAP) != 0) == (c.lost_frames > 0));
  FUZZ_CHECK(bridge::describeProblems(c.problems).empty() == (c.problems == 0));
  if (c.drop) FUZZ_CHECK(c.problems & bridge::SEQ_DUPLICATE);
  if (!c.usable && !c.drop) FUZZ_CHECK(!c.reason.empty());
  if (!c.usable) return;
  FUZZ_CHECK(c.reason.empty());
  FUZZ_CHECK(c.sonar_ok.size() == robot().sonars.size());
  FUZZ_CHECK(c.pir_ok.size() == robot().pirs.size());
  FUZZ_CHECK(!(c.problems & (bridge::WRONG_SONAR_COUNT | bridge::WRONG_PIR_COUNT | bridge::MCU_FAULT)));
  for (size_t i = 0; i < c.sonar_ok.size(); ++i)
  {
    if (!c.sonar_ok[i]) continue;
    FUZZ_CHECK(f.sonar_status[i] != SonarStatus::FAULT);
    if (f.sonar_status[i] == SonarStatus::OK)
    {
      const float r = f.sonar_range_m[i];
      FUZZ_CHECK(std::isfinite(r) && r >= 0.0f);
      FUZZ_CHECK(r <= robot().sonars[i].max_range_m + params.range_tolerance_m);
    }
  }
  for (uint8_t ok : c.pir_ok) FUZZ_CHECK(ok == ((f.mcu_status & hfr::mcu::PIR_WARMUP) ? 0 : 1));
}

}  // namespace

HFR_FUZZ_SEEDS(makeSeeds)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  McuFrame f;
  std::string error;
  if (!bridge::decode(data, size, f, error))
  {
    FUZZ_CHECK(!error.empty());
    return 0;
  }
  FUZZ_CHECK(f.sonar_range_m.size() == f.sonar_status.size());

  // Whatever decodes must survive encode -> decode unchanged.
  const std::vector<uint8_t> again = bridge::encode(f);
  McuFrame g;
  FUZZ_CHECK(bridge::decode(again.data(), again.size(), g, error));
  FUZZ_CHECK(g.utime == f.utime && g.seq == f.seq && g.mcu_status == f.mcu_status);
  FUZZ_CHECK(g.sonar_status == f.sonar_status && g.pir_triggered == f.pir_triggered);
  FUZZ_CHECK(g.sonar_range_m.size() == f.sonar_range_m.size());
  for (size_t i = 0; i < f.sonar_range_m.size(); ++i) FUZZ_CHECK(sameBits(g.sonar_range_m[i], f.sonar_range_m[i]));

  const bridge::ValidatorParams params;
  // As a first frame (no history).
  bridge::FrameValidator first(robot(), params);
  checkVerdict(f, first.check(f), params);

  // After a clean frame, so that the seq and utime checks run.
  bridge::FrameValidator v(robot(), params);
  const bridge::FrameCheck clean = v.check(cleanFrame(100, 5'000'000));
  FUZZ_CHECK(clean.usable && clean.problems == 0);
  const bridge::FrameCheck c = v.check(f);
  checkVerdict(f, c, params);
  FUZZ_CHECK(v.counters().frames == 2);
  if (c.usable)
  {
    // It became the history: the same frame again is a duplicate.
    const bridge::FrameCheck dup = v.check(f);
    FUZZ_CHECK(dup.drop && !dup.usable && (dup.problems & bridge::SEQ_DUPLICATE));
  }
  return 0;
}
