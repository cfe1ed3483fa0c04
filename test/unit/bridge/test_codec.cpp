// The LCM codec: toLcm/fromLcm and encode/decode of every wire type, and the
// decoder's refusal of malformed payloads (it must never throw or crash).
#include "human_friendly_robot/bridge/codec.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using hfr::Heartbeat;
using hfr::McuFrame;
using hfr::MotorCommand;
using hfr::MotorState;
using hfr::SonarStatus;
namespace bridge = hfr::bridge;

/// Values go through the codec bit for bit.
constexpr double EXACT = 0.0;
constexpr uint32_t GARBAGE_SEED = 20240605u;
constexpr int GARBAGE_INPUTS = 4000;
constexpr int MUTATED_INPUTS = 4000;

// Byte offsets in an encoded payload: 8 bytes fingerprint, then the fields.
constexpr size_t NUM_SONARS_OFFSET = 8 + 8 + 4;  // after hash, utime, seq
constexpr size_t NAME_LENGTH_OFFSET = 8 + 8 + 4; // heartbeat: after hash, utime, seq

McuFrame sampleFrame()
{
  McuFrame f;
  f.utime = 1'717'000'123'456'789;
  f.seq = 123'456;
  f.sonar_range_m = {0.25f, 1.5f, 2.75f, 0.0f, 3.0f, 0.05f, 1.25f, 2.0f};
  f.sonar_status = {SonarStatus::OK,    SonarStatus::NO_ECHO, SonarStatus::FAULT, SonarStatus::OK,
                    SonarStatus::OK,    SonarStatus::OK,      SonarStatus::NO_ECHO, SonarStatus::OK};
  f.pir_triggered = {true, false, false, true};
  f.mcu_status = hfr::mcu::PIR_WARMUP | hfr::mcu::OVERRUN;
  return f;
}

MotorCommand sampleCommand()
{
  MotorCommand c;
  c.utime = 9'876'543'210;
  c.seq = 4242;
  c.sensor_seq = 4240;
  c.left_rad_s = -3.25;
  c.right_rad_s = 7.125;
  c.enable = true;
  c.timeout_ms = 300;
  return c;
}

MotorState sampleState()
{
  MotorState s;
  s.utime = 5'555'555'555;
  s.seq = 77;
  s.last_command_seq = 4242;
  s.left_ticks = std::numeric_limits<int32_t>::min() + 3;
  s.right_ticks = std::numeric_limits<int32_t>::max() - 9;
  s.left_rad_s = 1.0 / 3.0;
  s.right_rad_s = -2.5;
  s.fault_flags = hfr::motor_fault::OVERTEMP | hfr::motor_fault::ESTOP;
  return s;
}

Heartbeat sampleHeartbeat()
{
  Heartbeat h;
  h.utime = 1'234'567;
  h.seq = 31;
  h.name = "sensor_mcu";
  h.state = Heartbeat::State::WARN;
  h.uptime_ms = 86'400'000;
  return h;
}

void expectSameFrame(const McuFrame& a, const McuFrame& b)
{
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  ASSERT_EQ(a.sonar_range_m.size(), b.sonar_range_m.size());
  for (size_t i = 0; i < a.sonar_range_m.size(); ++i) EXPECT_NEAR(a.sonar_range_m[i], b.sonar_range_m[i], EXACT);
  EXPECT_EQ(a.sonar_status, b.sonar_status);
  EXPECT_EQ(a.pir_triggered, b.pir_triggered);
  EXPECT_EQ(a.mcu_status, b.mcu_status);
}

void expectSameCommand(const MotorCommand& a, const MotorCommand& b)
{
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.sensor_seq, b.sensor_seq);
  EXPECT_NEAR(a.left_rad_s, b.left_rad_s, EXACT);
  EXPECT_NEAR(a.right_rad_s, b.right_rad_s, EXACT);
  EXPECT_EQ(a.enable, b.enable);
  EXPECT_EQ(a.timeout_ms, b.timeout_ms);
}

void expectSameState(const MotorState& a, const MotorState& b)
{
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.last_command_seq, b.last_command_seq);
  EXPECT_EQ(a.left_ticks, b.left_ticks);
  EXPECT_EQ(a.right_ticks, b.right_ticks);
  EXPECT_NEAR(a.left_rad_s, b.left_rad_s, EXACT);
  EXPECT_NEAR(a.right_rad_s, b.right_rad_s, EXACT);
  EXPECT_EQ(a.fault_flags, b.fault_flags);
}

void expectSameHeartbeat(const Heartbeat& a, const Heartbeat& b)
{
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.seq, b.seq);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.state, b.state);
  EXPECT_EQ(a.uptime_ms, b.uptime_ms);
}

/// The encoded payload of every type, in one list for the refusal tests.
struct Payloads
{
  std::vector<uint8_t> frame = bridge::encode(sampleFrame());
  std::vector<uint8_t> command = bridge::encode(sampleCommand());
  std::vector<uint8_t> state = bridge::encode(sampleState());
  std::vector<uint8_t> heartbeat = bridge::encode(sampleHeartbeat());
};

/// Decodes @p bytes as each of the four types; returns how many accepted it.
int decodeAsEveryType(const std::vector<uint8_t>& bytes)
{
  std::string error;
  McuFrame f;
  MotorCommand c;
  MotorState s;
  Heartbeat h;
  const uint8_t* p = bytes.empty() ? nullptr : bytes.data();
  return int(bridge::decode(p, bytes.size(), f, error)) + int(bridge::decode(p, bytes.size(), c, error)) +
         int(bridge::decode(p, bytes.size(), s, error)) + int(bridge::decode(p, bytes.size(), h, error));
}

void putInt16(std::vector<uint8_t>& b, size_t at, int16_t v)
{
  const uint16_t u = static_cast<uint16_t>(v);
  b[at] = static_cast<uint8_t>(u >> 8);
  b[at + 1] = static_cast<uint8_t>(u & 0xff);
}

void putInt32(std::vector<uint8_t>& b, size_t at, int32_t v)
{
  const uint32_t u = static_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(u >> (24 - 8 * i));
}

}  // namespace

// --- round trips ---------------------------------------------------------------

TEST(Codec, SensorFrameRoundTripsThroughEncodeDecode)
{
  const McuFrame in = sampleFrame();
  const std::vector<uint8_t> bytes = bridge::encode(in);
  McuFrame out;
  std::string error;
  ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  EXPECT_TRUE(error.empty());
  expectSameFrame(in, out);
}

TEST(Codec, SensorFrameRoundTripsThroughToLcmFromLcm)
{
  const McuFrame in = sampleFrame();
  hfr_lcm::sensor_frame_t msg;
  bridge::toLcm(in, msg);
  EXPECT_EQ(msg.utime, in.utime);
  EXPECT_EQ(msg.seq, in.seq);
  EXPECT_EQ(msg.num_sonars, 8);
  ASSERT_EQ(msg.sonar_status.size(), 8u);
  EXPECT_EQ(msg.sonar_status[0], hfr_lcm::sensor_frame_t::STATUS_OK);
  EXPECT_EQ(msg.sonar_status[1], hfr_lcm::sensor_frame_t::STATUS_NO_ECHO);
  EXPECT_EQ(msg.sonar_status[2], hfr_lcm::sensor_frame_t::STATUS_FAULT);
  EXPECT_EQ(msg.num_pirs, 4);
  ASSERT_EQ(msg.pir_triggered.size(), 4u);
  EXPECT_EQ(msg.pir_triggered[0], 1);
  EXPECT_EQ(msg.pir_triggered[1], 0);
  EXPECT_EQ(msg.mcu_status, hfr_lcm::sensor_frame_t::MCU_PIR_WARMUP | hfr_lcm::sensor_frame_t::MCU_OVERRUN);
  McuFrame out;
  bridge::fromLcm(msg, out);
  expectSameFrame(in, out);
}

TEST(Codec, SensorFrameWithoutSensorsRoundTrips)
{
  McuFrame in;
  in.seq = 3;
  const std::vector<uint8_t> bytes = bridge::encode(in);
  McuFrame out = sampleFrame();
  std::string error;
  ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  expectSameFrame(in, out);
}

TEST(Codec, ArraysLongerThanTheirInt16CountAreRefused)
{
  McuFrame in;
  in.sonar_range_m.assign(32767, 1.0f);  // the most the count can say: encodes and decodes
  const std::vector<uint8_t> bytes = bridge::encode(in);
  McuFrame out;
  std::string error;
  ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  EXPECT_EQ(out.sonar_range_m.size(), 32767u);
  in.sonar_range_m.push_back(1.0f);
  EXPECT_THROW(bridge::encode(in), std::length_error);
  McuFrame pirs;
  pirs.pir_triggered.assign(40000, 0);
  hfr_lcm::sensor_frame_t msg;
  EXPECT_THROW(bridge::toLcm(pirs, msg), std::length_error);
}

TEST(Codec, MissingSonarStatusesAreEncodedAsFault)
{
  McuFrame in = sampleFrame();
  in.sonar_status.resize(5);
  hfr_lcm::sensor_frame_t msg;
  bridge::toLcm(in, msg);
  ASSERT_EQ(msg.sonar_status.size(), 8u);
  for (size_t i = 5; i < 8; ++i) EXPECT_EQ(msg.sonar_status[i], hfr_lcm::sensor_frame_t::STATUS_FAULT);
}

TEST(Codec, UnknownSonarStatusBecomesFault)
{
  hfr_lcm::sensor_frame_t msg;
  bridge::toLcm(sampleFrame(), msg);
  msg.sonar_status[0] = 7;
  msg.sonar_status[3] = -1;
  McuFrame out;
  bridge::fromLcm(msg, out);
  EXPECT_EQ(out.sonar_status[0], SonarStatus::FAULT);
  EXPECT_EQ(out.sonar_status[3], SonarStatus::FAULT);
  EXPECT_EQ(out.sonar_status[1], SonarStatus::NO_ECHO);
}

TEST(Codec, NonFiniteRangesSurviveTheWire)
{
  McuFrame in = sampleFrame();
  in.sonar_range_m[0] = std::numeric_limits<float>::quiet_NaN();
  in.sonar_range_m[1] = std::numeric_limits<float>::infinity();
  in.sonar_range_m[2] = -1.0f;
  const std::vector<uint8_t> bytes = bridge::encode(in);
  McuFrame out;
  std::string error;
  ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  EXPECT_TRUE(std::isnan(out.sonar_range_m[0]));
  EXPECT_TRUE(std::isinf(out.sonar_range_m[1]));
  EXPECT_NEAR(out.sonar_range_m[2], -1.0f, EXACT);
}

TEST(Codec, MotorCommandRoundTripsBothWays)
{
  const MotorCommand in = sampleCommand();
  const std::vector<uint8_t> bytes = bridge::encode(in);
  MotorCommand out;
  std::string error;
  ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  expectSameCommand(in, out);

  hfr_lcm::motor_command_t msg;
  bridge::toLcm(in, msg);
  EXPECT_EQ(msg.utime, in.utime);
  EXPECT_EQ(msg.seq, in.seq);
  EXPECT_EQ(msg.sensor_seq, in.sensor_seq);
  EXPECT_NEAR(msg.left_rad_s, in.left_rad_s, EXACT);
  EXPECT_NEAR(msg.right_rad_s, in.right_rad_s, EXACT);
  EXPECT_EQ(msg.enable, 1);
  EXPECT_EQ(msg.timeout_ms, in.timeout_ms);
  MotorCommand back;
  bridge::fromLcm(msg, back);
  expectSameCommand(in, back);

  MotorCommand stop;  // defaults: disabled, no sensor frame answered
  const std::vector<uint8_t> stop_bytes = bridge::encode(stop);
  MotorCommand stop_out = in;
  ASSERT_TRUE(bridge::decode(stop_bytes.data(), stop_bytes.size(), stop_out, error)) << error;
  expectSameCommand(stop, stop_out);
  EXPECT_FALSE(stop_out.enable);
  EXPECT_EQ(stop_out.sensor_seq, -1);
}

TEST(Codec, MotorStateRoundTripsBothWays)
{
  const MotorState in = sampleState();
  const std::vector<uint8_t> bytes = bridge::encode(in);
  MotorState out;
  std::string error;
  ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  expectSameState(in, out);

  hfr_lcm::motor_state_t msg;
  bridge::toLcm(in, msg);
  EXPECT_EQ(msg.utime, in.utime);
  EXPECT_EQ(msg.seq, in.seq);
  EXPECT_EQ(msg.last_command_seq, in.last_command_seq);
  EXPECT_EQ(msg.left_ticks, in.left_ticks);
  EXPECT_EQ(msg.right_ticks, in.right_ticks);
  EXPECT_NEAR(msg.left_rad_s, in.left_rad_s, EXACT);
  EXPECT_NEAR(msg.right_rad_s, in.right_rad_s, EXACT);
  EXPECT_EQ(msg.fault_flags, hfr_lcm::motor_state_t::FAULT_OVERTEMP | hfr_lcm::motor_state_t::FAULT_ESTOP);
  MotorState back;
  bridge::fromLcm(msg, back);
  expectSameState(in, back);
}

TEST(Codec, HeartbeatRoundTripsBothWaysInEveryState)
{
  for (Heartbeat::State state : {Heartbeat::State::OK, Heartbeat::State::WARN, Heartbeat::State::ERROR})
  {
    Heartbeat in = sampleHeartbeat();
    in.state = state;
    const std::vector<uint8_t> bytes = bridge::encode(in);
    Heartbeat out;
    std::string error;
    ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
    expectSameHeartbeat(in, out);

    hfr_lcm::heartbeat_t msg;
    bridge::toLcm(in, msg);
    EXPECT_EQ(msg.utime, in.utime);
    EXPECT_EQ(msg.seq, in.seq);
    EXPECT_EQ(msg.name, in.name);
    EXPECT_EQ(msg.state, static_cast<int8_t>(state));
    EXPECT_EQ(msg.uptime_ms, in.uptime_ms);
    Heartbeat back;
    bridge::fromLcm(msg, back);
    expectSameHeartbeat(in, back);
  }
}

TEST(Codec, HeartbeatStateValuesMatchTheLcmConstants)
{
  EXPECT_EQ(static_cast<int8_t>(Heartbeat::State::OK), hfr_lcm::heartbeat_t::STATE_OK);
  EXPECT_EQ(static_cast<int8_t>(Heartbeat::State::WARN), hfr_lcm::heartbeat_t::STATE_WARN);
  EXPECT_EQ(static_cast<int8_t>(Heartbeat::State::ERROR), hfr_lcm::heartbeat_t::STATE_ERROR);
  hfr_lcm::heartbeat_t msg;
  bridge::toLcm(sampleHeartbeat(), msg);
  msg.state = 42;  // unknown: treated as the worst
  Heartbeat out;
  bridge::fromLcm(msg, out);
  EXPECT_EQ(out.state, Heartbeat::State::ERROR);
}

TEST(Codec, HeartbeatWithEmptyAndLongNamesRoundTrips)
{
  for (const std::string& name : {std::string(), std::string(1000, 'n')})
  {
    Heartbeat in = sampleHeartbeat();
    in.name = name;
    const std::vector<uint8_t> bytes = bridge::encode(in);
    Heartbeat out;
    std::string error;
    ASSERT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
    expectSameHeartbeat(in, out);
  }
}

// Regression (fixed; found by the fuzz targets and review) (codec.cpp,
// toLcm(const Heartbeat&) / encodeAs): a name with an embedded NUL is sized by
// name.size() but written by LCM as strlen + 1, so encode() returns a payload
// with stray trailing zero bytes that decode() refuses.
TEST(Codec, HeartbeatNameWithNulReencodesDecodably)
{
  Heartbeat in = sampleHeartbeat();
  in.name = std::string("mcu\0junk", 8);
  const std::vector<uint8_t> bytes = bridge::encode(in);
  Heartbeat out;
  std::string error;
  EXPECT_TRUE(bridge::decode(bytes.data(), bytes.size(), out, error)) << error;
  EXPECT_EQ(out.name, "mcu");
}

TEST(Codec, EncodedSizesMatchTheWireLayout)
{
  const Payloads p;
  // 8 fingerprint + 8 utime + 4 seq + 2 + 8 * (4 + 1) + 2 + 4 * 1 + 4 status
  EXPECT_EQ(p.frame.size(), 8u + 8 + 4 + 2 + 8 * 5 + 2 + 4 + 4);
  EXPECT_EQ(p.command.size(), 8u + 8 + 4 + 4 + 8 + 8 + 1 + 4);
  EXPECT_EQ(p.state.size(), 8u + 8 + 4 + 4 + 4 + 4 + 8 + 8 + 4);
  EXPECT_EQ(p.heartbeat.size(), 8u + 8 + 4 + 4 + sampleHeartbeat().name.size() + 1 + 1 + 8);
}

// --- refusals --------------------------------------------------------------------

TEST(Codec, DecodeRefusesEveryTruncation)
{
  const Payloads p;
  std::string error;
  for (size_t n = 0; n < p.frame.size(); ++n)
  {
    McuFrame f;
    error.clear();
    EXPECT_FALSE(bridge::decode(p.frame.data(), n, f, error)) << n << " bytes";
    EXPECT_NE(error.find("sensor_frame_t"), std::string::npos) << error;
  }
  for (size_t n = 0; n < p.command.size(); ++n)
  {
    MotorCommand c;
    error.clear();
    EXPECT_FALSE(bridge::decode(p.command.data(), n, c, error)) << n << " bytes";
    EXPECT_NE(error.find("motor_command_t"), std::string::npos) << error;
  }
  for (size_t n = 0; n < p.state.size(); ++n)
  {
    MotorState s;
    error.clear();
    EXPECT_FALSE(bridge::decode(p.state.data(), n, s, error)) << n << " bytes";
    EXPECT_NE(error.find("motor_state_t"), std::string::npos) << error;
  }
  for (size_t n = 0; n < p.heartbeat.size(); ++n)
  {
    Heartbeat h;
    error.clear();
    EXPECT_FALSE(bridge::decode(p.heartbeat.data(), n, h, error)) << n << " bytes";
    EXPECT_NE(error.find("heartbeat_t"), std::string::npos) << error;
  }
}

TEST(Codec, DecodeRefusesAnotherTypesFingerprint)
{
  const Payloads p;
  // Each payload decodes as its own type only.
  for (const std::vector<uint8_t>* bytes : {&p.frame, &p.command, &p.state, &p.heartbeat})
    EXPECT_EQ(decodeAsEveryType(*bytes), 1);

  std::string error;
  MotorState s;
  EXPECT_FALSE(bridge::decode(p.command.data(), p.command.size(), s, error));
  EXPECT_NE(error.find("fingerprint"), std::string::npos) << error;
  McuFrame f;
  EXPECT_FALSE(bridge::decode(p.heartbeat.data(), p.heartbeat.size(), f, error));
  // Any flipped fingerprint bit is refused.
  for (int bit = 0; bit < 64; ++bit)
  {
    std::vector<uint8_t> b = p.state;
    b[static_cast<size_t>(bit / 8)] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_FALSE(bridge::decode(b.data(), b.size(), s, error)) << "bit " << bit;
  }
}

TEST(Codec, DecodeRefusesTrailingBytes)
{
  Payloads p;
  std::string error;
  p.frame.push_back(0);
  McuFrame f;
  EXPECT_FALSE(bridge::decode(p.frame.data(), p.frame.size(), f, error));
  EXPECT_NE(error.find("1 trailing bytes"), std::string::npos) << error;
  p.command.insert(p.command.end(), 3, 0xff);
  MotorCommand c;
  EXPECT_FALSE(bridge::decode(p.command.data(), p.command.size(), c, error));
  EXPECT_NE(error.find("3 trailing bytes"), std::string::npos) << error;
  p.state.push_back(1);
  MotorState s;
  EXPECT_FALSE(bridge::decode(p.state.data(), p.state.size(), s, error));
  EXPECT_NE(error.find("trailing"), std::string::npos) << error;
  p.heartbeat.push_back(0);
  Heartbeat h;
  EXPECT_FALSE(bridge::decode(p.heartbeat.data(), p.heartbeat.size(), h, error));
  EXPECT_NE(error.find("trailing"), std::string::npos) << error;
}

TEST(Codec, DecodeRefusesNegativeSensorCounts)
{
  const Payloads p;
  std::string error;
  for (int16_t count : {int16_t(-1), int16_t(-8), std::numeric_limits<int16_t>::min()})
  {
    std::vector<uint8_t> b = p.frame;
    putInt16(b, NUM_SONARS_OFFSET, count);
    McuFrame f;
    EXPECT_NO_THROW(EXPECT_FALSE(bridge::decode(b.data(), b.size(), f, error)) << "num_sonars " << count);
    EXPECT_FALSE(error.empty());

    b = p.frame;
    const size_t num_pirs_offset = NUM_SONARS_OFFSET + 2 + 8 * 5;
    putInt16(b, num_pirs_offset, count);
    EXPECT_NO_THROW(EXPECT_FALSE(bridge::decode(b.data(), b.size(), f, error)) << "num_pirs " << count);
    EXPECT_FALSE(error.empty());
  }
}

TEST(Codec, DecodeRefusesCountsLargerThanThePayload)
{
  const Payloads p;
  std::string error;
  std::vector<uint8_t> b = p.frame;
  putInt16(b, NUM_SONARS_OFFSET, std::numeric_limits<int16_t>::max());
  McuFrame f;
  EXPECT_FALSE(bridge::decode(b.data(), b.size(), f, error));
  b = p.frame;
  putInt16(b, NUM_SONARS_OFFSET, 7);  // one fewer: the rest no longer lines up
  EXPECT_FALSE(bridge::decode(b.data(), b.size(), f, error));
}

TEST(Codec, DecodeRefusesBadHeartbeatNameLengths)
{
  const Payloads p;
  std::string error;
  for (int32_t length : {0, -1, -5, 1000, std::numeric_limits<int32_t>::max()})
  {
    std::vector<uint8_t> b = p.heartbeat;
    putInt32(b, NAME_LENGTH_OFFSET, length);
    Heartbeat h;
    EXPECT_NO_THROW(EXPECT_FALSE(bridge::decode(b.data(), b.size(), h, error)) << "name length " << length);
    EXPECT_FALSE(error.empty());
  }
}

// Regression (fixed; found by the fuzz targets and review) (codec.cpp,
// decode(Heartbeat) via lcm-gen's heartbeat_t::_decodeNoHash): a name length of
// INT32_MIN passes the generated `len > maxlen - pos` check, then `len - 1`
// overflows (UB) to INT32_MAX and name.assign() copies 2 GiB from the small
// buffer: a heap over-read / crash from one bad packet. Found by
// fuzz_heartbeat. Disabled because it crashes the test binary.
TEST(Codec, DecodeRefusesMostNegativeHeartbeatNameLength)
{
  std::vector<uint8_t> b = bridge::encode(sampleHeartbeat());
  putInt32(b, NAME_LENGTH_OFFSET, std::numeric_limits<int32_t>::min());
  Heartbeat h;
  std::string error;
  EXPECT_FALSE(bridge::decode(b.data(), b.size(), h, error));
  EXPECT_FALSE(error.empty());
}

TEST(Codec, DecodeRefusesNullBuffers)
{
  std::string error;
  McuFrame f;
  EXPECT_FALSE(bridge::decode(nullptr, 40, f, error));
  EXPECT_NE(error.find("null"), std::string::npos) << error;
  MotorCommand c;
  EXPECT_FALSE(bridge::decode(nullptr, 0, c, error));
  MotorState s;
  EXPECT_FALSE(bridge::decode(nullptr, 0, s, error));
  Heartbeat h;
  EXPECT_FALSE(bridge::decode(nullptr, 8, h, error));
}

TEST(Codec, RandomGarbageIsRefusedWithoutThrowing)
{
  std::mt19937 rng(GARBAGE_SEED);
  std::uniform_int_distribution<int> length(0, 256);
  std::uniform_int_distribution<int> byte(0, 255);
  int accepted = 0;
  for (int i = 0; i < GARBAGE_INPUTS; ++i)
  {
    std::vector<uint8_t> b(static_cast<size_t>(length(rng)));
    for (uint8_t& x : b) x = static_cast<uint8_t>(byte(rng));
    EXPECT_NO_THROW(accepted += decodeAsEveryType(b));
  }
  // Without a valid 64-bit fingerprint nothing can decode.
  EXPECT_EQ(accepted, 0);
}

TEST(Codec, MutatedPayloadsNeverThrow)
{
  const Payloads p;
  const std::vector<const std::vector<uint8_t>*> originals = {&p.frame, &p.command, &p.state, &p.heartbeat};
  std::mt19937 rng(GARBAGE_SEED + 1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> edits(1, 4);
  int accepted = 0;
  for (int i = 0; i < MUTATED_INPUTS; ++i)
  {
    std::vector<uint8_t> b = *originals[static_cast<size_t>(i) % originals.size()];
    const int n = edits(rng);
    for (int e = 0; e < n; ++e)
    {
      // Keep the fingerprint so that the field decoders run.
      std::uniform_int_distribution<size_t> where(8, b.size() - 1);
      switch (byte(rng) % 4)
      {
        case 0: b[where(rng)] = static_cast<uint8_t>(byte(rng)); break;
        case 1: b.resize(where(rng)); break;
        case 2: b.insert(b.begin() + static_cast<std::ptrdiff_t>(where(rng)), static_cast<uint8_t>(byte(rng))); break;
        default: b[where(rng)] ^= 0x80; break;
      }
      if (b.size() <= 8) break;
    }
    EXPECT_NO_THROW(accepted += decodeAsEveryType(b));
  }
  // Overwritten bytes keep the layout, so some mutants still decode; never as two types.
  EXPECT_GT(accepted, 0);
  EXPECT_LT(accepted, MUTATED_INPUTS);
}
