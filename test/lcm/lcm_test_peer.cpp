// A second process for the LCM tests, speaking the generated C++ types.
//   lcm_test_peer echo COUNT      answer each SENSOR_FRAME with a MOTOR_COMMAND
//                                 (sensor_seq = frame seq, left = range[0],
//                                 right = number of sonars); announce readiness
//                                 with HEARTBEAT_MCU until the first frame.
//   lcm_test_peer publish-all     publish every channel of the wire contract,
//                                 plus undecodable bytes on JUNK, for 3 s.
//   lcm_test_peer write-log FILE SECONDS
//                                 write an LCM log (as lcm-logger would) of a
//                                 sensor MCU at 20 Hz and a driver at 50 Hz with
//                                 a known pattern (replayFrame / replayState), for
//                                 the bridge replay rostest. Sends nothing.
// The LCM URL is HFR_LCM_URL; the sending modes refuse to run outside scripts/netns.
#include "netns_guard.h"
#include "replay_pattern.h"

#include <hfr_lcm/heartbeat_t.hpp>
#include <hfr_lcm/motor_command_t.hpp>
#include <hfr_lcm/motor_state_t.hpp>
#include <hfr_lcm/sensor_frame_t.hpp>
#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

namespace {

int64_t nowUs()
{
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Echo
{
public:
  Echo(lcm::LCM& lcm, int count) : lcm_(lcm), remaining_(count) {}

  void onFrame(const lcm::ReceiveBuffer*, const std::string&, const hfr_lcm::sensor_frame_t* f)
  {
    hfr_lcm::motor_command_t c{};
    c.utime = nowUs();
    c.seq = ++seq_;
    c.sensor_seq = f->seq;
    c.left_rad_s = f->num_sonars > 0 ? f->sonar_range_m[0] : -1.0;
    c.right_rad_s = f->num_sonars;
    c.enable = true;
    c.timeout_ms = 250;
    lcm_.publish("MOTOR_COMMAND", &c);
    started_ = true;
    --remaining_;
  }

  bool started() const { return started_; }
  bool done() const { return remaining_ <= 0; }

private:
  lcm::LCM& lcm_;
  int remaining_;
  int32_t seq_ = 0;
  bool started_ = false;
};

int runEcho(lcm::LCM& lcm, int count)
{
  Echo echo(lcm, count);
  lcm.subscribe("SENSOR_FRAME", &Echo::onFrame, &echo);
  const int64_t deadline = nowUs() + 20 * 1000000LL;
  int32_t hb_seq = 0;
  while (!echo.done() && nowUs() < deadline)
  {
    if (!echo.started())
    {
      hfr_lcm::heartbeat_t hb{};
      hb.utime = nowUs();
      hb.seq = ++hb_seq;
      hb.name = "lcm_test_peer";
      hb.state = hfr_lcm::heartbeat_t::STATE_OK;
      lcm.publish("HEARTBEAT_MCU", &hb);
    }
    lcm.handleTimeout(20);
  }
  return echo.done() ? 0 : 3;
}

int runPublishAll(lcm::LCM& lcm)
{
  const int64_t deadline = nowUs() + 3 * 1000000LL;
  for (int32_t k = 0; nowUs() < deadline; ++k)
  {
    hfr_lcm::sensor_frame_t f{};
    f.utime = nowUs();
    f.seq = k;
    f.num_sonars = 2;
    f.sonar_range_m = {1.5f, 0.0f};
    f.sonar_status = {hfr_lcm::sensor_frame_t::STATUS_OK, hfr_lcm::sensor_frame_t::STATUS_NO_ECHO};
    f.num_pirs = 1;
    f.pir_triggered = {true};
    lcm.publish("SENSOR_FRAME", &f);

    hfr_lcm::motor_command_t c{};
    c.utime = nowUs();
    c.seq = k;
    c.sensor_seq = k;
    c.enable = true;
    c.timeout_ms = 250;
    lcm.publish("MOTOR_COMMAND", &c);

    hfr_lcm::motor_state_t s{};
    s.utime = nowUs();
    s.seq = k;
    s.last_command_seq = k;
    lcm.publish("MOTOR_STATE", &s);

    hfr_lcm::heartbeat_t hb{};
    hb.utime = nowUs();
    hb.seq = k;
    hb.name = "lcm_test_peer";
    lcm.publish("HEARTBEAT_HOST", &hb);
    lcm.publish("HEARTBEAT_MCU", &hb);

    // Bytes no type of ours decodes: the negative control of the lcm-spy test.
    const char junk[] = "not an lcm type";
    lcm.publish("JUNK", junk, sizeof(junk));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return 0;
}

template <class T>
bool writeEvent(lcm_eventlog_t* log, int64_t& eventnum, int64_t utime, const char* channel, const T& msg)
{
  std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  lcm_eventlog_event_t e{};
  e.eventnum = eventnum++;
  e.timestamp = utime;
  e.channellen = static_cast<int32_t>(std::strlen(channel));
  e.channel = const_cast<char*>(channel);
  e.datalen = static_cast<int32_t>(buf.size());
  e.data = buf.data();
  return lcm_eventlog_write_event(log, &e) == 0;
}

int writeLog(const char* file, double seconds)
{
  lcm_eventlog_t* log = lcm_eventlog_create(file, "w");
  if (!log) return 2;
  int64_t eventnum = 0;
  const int64_t t0 = 1700000000000000LL;  // log timestamps: any epoch, 1 us resolution
  bool ok = true;
  for (int64_t us = 0; us <= static_cast<int64_t>(seconds * 1e6); us += 10000)
  {
    if (us % 20000 == 0)
    {
      hfr_lcm::motor_state_t s{};
      hfr::test::replayState(static_cast<int32_t>(us / 20000), s);
      ok = ok && writeEvent(log, eventnum, t0 + us, "MOTOR_STATE", s);
    }
    if (us % 50000 == 0)
    {
      hfr_lcm::sensor_frame_t f{};
      hfr::test::replayFrame(static_cast<int32_t>(us / 50000), f);
      ok = ok && writeEvent(log, eventnum, t0 + us, "SENSOR_FRAME", f);
    }
  }
  lcm_eventlog_destroy(log);
  return ok ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc == 4 && std::strcmp(argv[1], "write-log") == 0) return writeLog(argv[2], std::atof(argv[3]));
  std::string why;
  if (!hfr::test::insidePrivateNetns(why))
  {
    std::fprintf(stderr, "lcm_test_peer: refusing to send LCM: %s\n", why.c_str());
    return 2;
  }
  lcm::LCM lcm(hfr::test::lcmUrl());
  if (!lcm.good())
  {
    std::fprintf(stderr, "lcm_test_peer: cannot open %s\n", hfr::test::lcmUrl().c_str());
    return 2;
  }
  if (argc == 3 && std::strcmp(argv[1], "echo") == 0) return runEcho(lcm, std::atoi(argv[2]));
  if (argc == 2 && std::strcmp(argv[1], "publish-all") == 0) return runPublishAll(lcm);
  std::fprintf(stderr, "usage: lcm_test_peer echo COUNT | publish-all\n");
  return 2;
}
