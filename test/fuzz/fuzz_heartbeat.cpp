// libFuzzer target: a HEARTBEAT_MCU / HEARTBEAT_HOST payload through
// hfr::bridge::decode, and whatever decodes through encode -> decode again.
// Built and run by scripts/fuzz.
//
// HFR_FUZZ_WRITE_SEEDS=<dir> makes the binary write its seed corpus (encode()
// of valid and edge-case messages) into <dir> and exit.
#include "fuzz_support.h"
#include "human_friendly_robot/bridge/codec.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace {

using hfr::Heartbeat;
namespace bridge = hfr::bridge;

std::vector<Heartbeat> makeSeeds()
{
  std::vector<Heartbeat> seeds;
  Heartbeat h;
  h.utime = 12'000'000;
  h.seq = 12;
  h.name = "sensor_mcu";
  h.state = Heartbeat::State::OK;
  h.uptime_ms = 12'000;
  seeds.push_back(h);
  h.name = "lcm_bridge";
  h.state = Heartbeat::State::WARN;
  seeds.push_back(h);
  h.name = "";
  h.state = Heartbeat::State::ERROR;
  h.utime = std::numeric_limits<int64_t>::min();
  h.uptime_ms = std::numeric_limits<int64_t>::max();
  seeds.push_back(h);
  h.name = std::string(300, 'x');
  seeds.push_back(h);
  return seeds;
}

}  // namespace

HFR_FUZZ_SEEDS(makeSeeds)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  Heartbeat h;
  std::string error;
  if (!bridge::decode(data, size, h, error))
  {
    FUZZ_CHECK(!error.empty());
    return 0;
  }
  FUZZ_CHECK(h.state == Heartbeat::State::OK || h.state == Heartbeat::State::WARN ||
             h.state == Heartbeat::State::ERROR);
  // 8 hash + 8 utime + 4 seq + 4 length + name + NUL + 1 state + 8 uptime.
  FUZZ_CHECK(h.name.size() + 34 == size);
  // A name with an embedded NUL cannot be re-encoded by LCM's string encoding
  // (it writes strlen + 1); see the unit test Codec.HeartbeatNameWithNulReencodesDecodably.
  if (h.name.find('\0') != std::string::npos) return 0;
  const std::vector<uint8_t> again = bridge::encode(h);
  Heartbeat g;
  FUZZ_CHECK(bridge::decode(again.data(), again.size(), g, error));
  FUZZ_CHECK(g.utime == h.utime && g.seq == h.seq && g.name == h.name && g.uptime_ms == h.uptime_ms);
  FUZZ_CHECK(g.state == h.state);
  return 0;
}
