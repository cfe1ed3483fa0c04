// The firmware compiles the same .lcm files with lcm-gen -c: prove that output
// builds with gcc -std=c99 -Wall -Werror and round-trips a frame in C.
#include "process.h"

#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>

namespace {

std::vector<std::string> lcmFiles()
{
  std::vector<std::string> files;
  const std::string dir = std::string(HFR_SOURCE_DIR) + "/lcm_types";
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".lcm") files.push_back(dir + "/" + n);
    }
    closedir(d);
  }
  return files;
}

const char* ROUND_TRIP_C = R"(
#include "hfr_lcm_sensor_frame_t.h"
#include "hfr_lcm_motor_command_t.h"
#include "hfr_lcm_motor_state_t.h"
#include "hfr_lcm_heartbeat_t.h"
#include <string.h>
int main(void)
{
  float ranges[2] = {1.25f, 0.0f};
  int8_t status[2] = {HFR_LCM_SENSOR_FRAME_T_STATUS_OK, HFR_LCM_SENSOR_FRAME_T_STATUS_NO_ECHO};
  int8_t pirs[1] = {1};
  hfr_lcm_sensor_frame_t f;
  hfr_lcm_sensor_frame_t back;
  uint8_t buf[256];
  int n;
  memset(&f, 0, sizeof f);
  f.utime = 42; f.seq = 3; f.num_sonars = 2; f.sonar_range_m = ranges; f.sonar_status = status;
  f.num_pirs = 1; f.pir_triggered = pirs;
  n = hfr_lcm_sensor_frame_t_encode(buf, 0, sizeof buf, &f);
  if (n != hfr_lcm_sensor_frame_t_encoded_size(&f)) return 1;
  if (hfr_lcm_sensor_frame_t_decode(buf, 0, n, &back) != n) return 2;
  if (back.seq != 3 || back.num_sonars != 2 || back.sonar_range_m[0] != 1.25f || !back.pir_triggered[0]) return 3;
  hfr_lcm_sensor_frame_t_decode_cleanup(&back);
  return 0;
}
)";

}  // namespace

TEST(LcmC99, GeneratedCCompilesWithC99WallWerrorAndRoundTrips)
{
  const std::vector<std::string> files = lcmFiles();
  ASSERT_GE(files.size(), 4u) << "sensor frame, motor command, motor state, heartbeat";
  const std::string dir = hfr::test::makeTempDir();
  ASSERT_FALSE(dir.empty());

  std::vector<std::string> gen = {HFR_LCM_GEN, "-c", "--c-cpath", dir, "--c-hpath", dir};
  gen.insert(gen.end(), files.begin(), files.end());
  ASSERT_EQ(hfr::test::run(gen, dir + "/gen.log"), 0) << hfr::test::readFile(dir + "/gen.log");

  std::ofstream(dir + "/round_trip.c") << ROUND_TRIP_C;
  std::vector<std::string> cc = {"gcc", "-std=c99", "-Wall", "-Werror", "-I" + dir, "-o", dir + "/round_trip",
                                 dir + "/round_trip.c"};
  for (const char* t : {"sensor_frame_t", "motor_command_t", "motor_state_t", "heartbeat_t"})
    cc.push_back(dir + "/hfr_lcm_" + t + ".c");
  cc.push_back("-llcm");
  EXPECT_EQ(hfr::test::run(cc, dir + "/cc.log"), 0) << hfr::test::readFile(dir + "/cc.log");
  EXPECT_EQ(hfr::test::run({dir + "/round_trip"}), 0);
  hfr::test::run({"rm", "-rf", dir});
}
