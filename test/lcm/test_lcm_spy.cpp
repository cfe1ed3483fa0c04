// scripts/lcm-spy under Xvfb in the private network namespace: the real Spy
// must decode every channel of the wire contract with our generated types,
// and (negative control) must flag bytes of no known type as undecodable.
#include "netns_guard.h"
#include "process.h"

#include <gtest/gtest.h>

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

namespace {

/// Starts Xvfb on a display it picks itself (-displayfd); "" on failure.
std::string startXvfb(std::unique_ptr<hfr::test::Child>& xvfb)
{
  int fds[2];
  if (pipe(fds) != 0) return "";
  xvfb = std::make_unique<hfr::test::Child>(
      std::vector<std::string>{"Xvfb", "-displayfd", std::to_string(fds[1]), "-nolisten", "tcp", "-screen", "0",
                               "1024x768x24"},
      "/dev/null", std::vector<std::string>{}, fds[1]);
  close(fds[1]);
  std::string display;
  pollfd p{fds[0], POLLIN, 0};
  char buf[32];
  while (poll(&p, 1, 10000) > 0)
  {
    const ssize_t n = read(fds[0], buf, sizeof(buf));
    if (n <= 0) break;
    display.append(buf, static_cast<size_t>(n));
    if (display.find('\n') != std::string::npos) break;
  }
  close(fds[0]);
  while (!display.empty() && (display.back() == '\n' || display.back() == ' ')) display.pop_back();
  return display.empty() ? "" : ":" + display;
}

bool waitForText(const std::string& file, const std::string& text, double timeout_s)
{
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline)
  {
    if (hfr::test::readFile(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

/// "SPY CHANNEL <name> <class> received=<n> errors=<e>" -> the rest after the name.
std::string channelLine(const std::string& log, const std::string& channel)
{
  std::istringstream in(log);
  std::string line;
  const std::string prefix = "SPY CHANNEL " + channel + " ";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
  return "";
}

}  // namespace

TEST(LcmSpy, DecodesEveryChannelWithTheGeneratedTypes)
{
  std::string why;
  ASSERT_TRUE(hfr::test::insidePrivateNetns(why)) << why;
  std::unique_ptr<hfr::test::Child> xvfb;
  const std::string display = startXvfb(xvfb);
  ASSERT_FALSE(display.empty()) << "Xvfb did not start";

  const std::string dir = hfr::test::makeTempDir();
  const std::string log = dir + "/spy.log";
  hfr::test::Child spy({std::string(HFR_SOURCE_DIR) + "/scripts/lcm-spy", "--probe-seconds=7"}, log,
                       {"DISPLAY=" + display, "HFR_LCM_TYPES_JAR=" HFR_LCM_JAR, "HFR_LCM_SPY_MAIN=lcm.spy.SpyProbe",
                        "HFR_LCM_SPY_CLASSPATH=" HFR_SPY_PROBE_JAR});
  ASSERT_TRUE(spy.started());
  ASSERT_TRUE(waitForText(log, "SPY started", 30.0)) << hfr::test::readFile(log);

  EXPECT_EQ(hfr::test::run({HFR_LCM_TEST_PEER, "publish-all"}), 0);
  EXPECT_EQ(spy.wait(30.0), 0);
  const std::string out = hfr::test::readFile(log);
  EXPECT_NE(out.find("SPY done"), std::string::npos) << out;
  EXPECT_EQ(out.find("Exception"), std::string::npos) << out;

  const std::vector<std::pair<std::string, std::string>> expected = {
      {"SENSOR_FRAME", "hfr_lcm.sensor_frame_t"}, {"MOTOR_COMMAND", "hfr_lcm.motor_command_t"},
      {"MOTOR_STATE", "hfr_lcm.motor_state_t"},   {"HEARTBEAT_HOST", "hfr_lcm.heartbeat_t"},
      {"HEARTBEAT_MCU", "hfr_lcm.heartbeat_t"}};
  for (const auto& [channel, type] : expected)
  {
    const std::string line = channelLine(out, channel);
    EXPECT_EQ(line.rfind(type + " ", 0), 0u) << channel << " decoded as '" << line << "'\n" << out;
    EXPECT_NE(line.find(" errors=0"), std::string::npos) << channel << ": " << line;
    EXPECT_EQ(line.find("received=0 "), std::string::npos) << channel << ": " << line;
  }
  EXPECT_EQ(channelLine(out, "JUNK").rfind("UNDECODABLE", 0), 0u) << "negative control\n" << out;
  hfr::test::run({"rm", "-rf", dir});
}
