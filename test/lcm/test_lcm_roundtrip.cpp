// Two processes exchange the generated C++ types over udpm inside the private
// network namespace: frames out, commands back, every field checked.
#include "netns_guard.h"
#include "process.h"

#include <hfr_lcm/heartbeat_t.hpp>
#include <hfr_lcm/motor_command_t.hpp>
#include <hfr_lcm/sensor_frame_t.hpp>
#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <map>

namespace {

constexpr int FRAMES = 200;
constexpr double RANGE_TOLERANCE_M = 1e-6;  // float on the wire, double in the reply

struct Collector
{
  int heartbeats = 0;
  std::map<int32_t, hfr_lcm::motor_command_t> replies;
  void onHeartbeat(const lcm::ReceiveBuffer*, const std::string&, const hfr_lcm::heartbeat_t* hb)
  {
    if (hb->name == "lcm_test_peer") ++heartbeats;
  }
  void onCommand(const lcm::ReceiveBuffer*, const std::string&, const hfr_lcm::motor_command_t* c)
  {
    replies[c->sensor_seq] = *c;
  }
};

double secondsSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(LcmRoundTrip, FramesOutCommandsBackBetweenProcesses)
{
  std::string why;
  ASSERT_TRUE(hfr::test::insidePrivateNetns(why)) << why;
  lcm::LCM lcm(hfr::test::lcmUrl());
  ASSERT_TRUE(lcm.good());
  Collector col;
  lcm.subscribe("HEARTBEAT_MCU", &Collector::onHeartbeat, &col);
  lcm.subscribe("MOTOR_COMMAND", &Collector::onCommand, &col);

  hfr::test::Child peer({HFR_LCM_TEST_PEER, "echo", std::to_string(FRAMES)});
  ASSERT_TRUE(peer.started());

  auto t0 = std::chrono::steady_clock::now();
  while (col.heartbeats == 0 && secondsSince(t0) < 10.0) lcm.handleTimeout(50);
  ASSERT_GT(col.heartbeats, 0) << "the peer never announced itself";

  for (int32_t k = 0; k < FRAMES; ++k)
  {
    hfr_lcm::sensor_frame_t f{};
    f.utime = 1000 * k;
    f.seq = k;
    f.num_sonars = static_cast<int16_t>(1 + k % 8);
    for (int i = 0; i < f.num_sonars; ++i)
    {
      f.sonar_range_m.push_back(0.25f * (i + 1) + 0.001f * k);
      f.sonar_status.push_back(hfr_lcm::sensor_frame_t::STATUS_OK);
    }
    f.num_pirs = 4;
    f.pir_triggered = {k % 2 == 0, false, true, false};
    lcm.publish("SENSOR_FRAME", &f);
    lcm.handleTimeout(2);  // udpm on loopback drops bursts; pace the sender
  }
  t0 = std::chrono::steady_clock::now();
  while (static_cast<int>(col.replies.size()) < FRAMES && secondsSince(t0) < 5.0) lcm.handleTimeout(50);

  EXPECT_EQ(peer.wait(5.0), 0) << "the peer did not see all frames";
  ASSERT_EQ(static_cast<int>(col.replies.size()), FRAMES);
  for (int32_t k = 0; k < FRAMES; ++k)
  {
    const hfr_lcm::motor_command_t& c = col.replies.at(k);
    EXPECT_NEAR(c.left_rad_s, 0.25f + 0.001f * k, RANGE_TOLERANCE_M) << "frame " << k;
    EXPECT_EQ(static_cast<int>(c.right_rad_s), 1 + k % 8) << "frame " << k;
    EXPECT_TRUE(c.enable);
    EXPECT_EQ(c.timeout_ms, 250);
  }
}

TEST(LcmRoundTrip, DecodeRejectsTruncatedAndForeignBytes)
{
  hfr_lcm::sensor_frame_t f{};
  f.seq = 7;
  f.num_sonars = 2;
  f.sonar_range_m = {1.0f, 2.0f};
  f.sonar_status = {0, 1};
  f.num_pirs = 1;
  f.pir_triggered = {true};
  std::vector<uint8_t> buf(f.getEncodedSize());
  ASSERT_EQ(f.encode(buf.data(), 0, buf.size()), static_cast<int>(buf.size()));

  hfr_lcm::sensor_frame_t back{};
  ASSERT_EQ(back.decode(buf.data(), 0, buf.size()), static_cast<int>(buf.size()));
  EXPECT_EQ(back.seq, 7);
  EXPECT_EQ(back.sonar_range_m, f.sonar_range_m);

  EXPECT_LT(back.decode(buf.data(), 0, buf.size() - 1), 0) << "a truncated frame must not decode";
  hfr_lcm::motor_command_t other{};
  EXPECT_LT(other.decode(buf.data(), 0, buf.size()), 0) << "the fingerprint must reject another type";
}
