// The simulator clock and outputs, determinism, metrics, results JSON, ground truth.
#include "human_friendly_robot/sim/ground_truth.h"
#include "human_friendly_robot/sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr double EXACT = 1e-12;
constexpr double TICK_S = 0.005;

Scenario emptyRoom()
{
  Scenario s;
  s.name = "sim_test";
  s.duration_s = 20.0;
  s.seed = 1;
  s.world_size_m = Vec2(8.0, 6.0);
  s.robot_start = Pose2{1.0, 3.0, 0.0};
  s.goal_m = Vec2(3.0, 3.0);
  return s;
}

MotorCommand wheels(double left, double right, int32_t seq, int32_t sensor_seq)
{
  MotorCommand c;
  c.seq = seq;
  c.sensor_seq = sensor_seq;
  c.left_rad_s = left;
  c.right_rad_s = right;
  c.enable = true;
  c.timeout_ms = 200;
  return c;
}

// Runs a scenario to the end with a reflex that depends on the sonar readings
// (so that sensor noise shapes the path); returns the JSON and a digest of
// every frame and motor state.
std::pair<std::string, std::string> reflexRun(const Scenario& s)
{
  Simulator sim(s, RobotConfig::reference());
  std::string digest;
  int32_t seq = 0;
  sim.applyCommand(wheels(8.0, 8.0, seq++, -1));
  while (!sim.done())
  {
    const StepOutput& out = sim.runToNextSensorFrame();
    const McuFrame& f = out.sensor_frames.back();
    for (const MotorState& m : out.motor_states)
      digest += std::to_string(m.left_ticks) + "," + std::to_string(m.right_ticks) + ";";
    for (size_t i = 0; i < f.sonar_range_m.size(); ++i) digest += std::to_string(f.sonar_range_m[i]) + " ";
    for (bool b : f.pir_triggered) digest += b ? '1' : '0';
    const bool blocked = f.sonar_status[0] == SonarStatus::OK && f.sonar_range_m[0] < 0.8;
    sim.applyCommand(blocked ? wheels(-4.0, 4.0, seq++, f.seq) : wheels(9.0, 10.0, seq++, f.seq));
  }
  RunResult r = sim.result();
  r.wall_time_s = 0.0;
  return {toJson(r), digest};
}

}  // namespace

TEST(Simulator, FramesAndMotorStatesComeOnTheirPeriods)
{
  Simulator sim(emptyRoom(), RobotConfig::reference());
  const StepOutput& a = sim.runToNextSensorFrame();
  ASSERT_EQ(a.sensor_frames.size(), 1u);
  EXPECT_EQ(a.sensor_frames[0].utime, 50000);
  EXPECT_EQ(a.sensor_frames[0].seq, 0);
  EXPECT_EQ(a.sensor_frames[0].sonar_range_m.size(), 8u);
  EXPECT_EQ(a.sensor_frames[0].pir_triggered.size(), 4u);
  ASSERT_EQ(a.motor_states.size(), 3u);  // power-up at 0 ms, then 20 and 40 ms
  EXPECT_EQ(a.motor_states[0].utime, 0);
  EXPECT_EQ(a.motor_states[2].utime, 40000);
  const StepOutput& b = sim.step(0.1);
  ASSERT_EQ(b.sensor_frames.size(), 2u);
  EXPECT_EQ(b.sensor_frames[1].seq, 2);
  EXPECT_EQ(b.sensor_frames[1].utime, 150000);
  EXPECT_EQ(b.motor_states.size(), 5u);  // 60 .. 140 ms
  EXPECT_EQ(sim.nextSensorFrameUs(), 200000);
  // Many small steps lose no time.
  int frames = 0;
  for (int k = 0; k < 1000; ++k) frames += static_cast<int>(sim.step(0.001).sensor_frames.size());
  EXPECT_EQ(frames, 20);
  EXPECT_EQ(sim.timeUs(), 1150000);
  EXPECT_EQ(sim.step(-1.0).sensor_frames.size(), 0u);
}

TEST(Simulator, SonarPeriodRepeatsReadingsAndWarmupFlagsTheMcu)
{
  Scenario s = emptyRoom();
  s.sonar.period_s = 0.1;
  s.pir.warmup_s = 0.12;
  Simulator sim(s, RobotConfig::reference());
  sim.applyCommand(wheels(5.0, 5.0, 0, -1));
  const McuFrame f0 = sim.runToNextSensorFrame().sensor_frames[0];
  const McuFrame f1 = sim.runToNextSensorFrame().sensor_frames[0];
  const McuFrame f2 = sim.runToNextSensorFrame().sensor_frames[0];
  EXPECT_EQ(f0.sonar_range_m, f1.sonar_range_m) << "fires every other frame";
  EXPECT_NE(f1.sonar_range_m, f2.sonar_range_m);
  EXPECT_EQ(f0.mcu_status & mcu::PIR_WARMUP, mcu::PIR_WARMUP);
  EXPECT_EQ(f1.mcu_status & mcu::PIR_WARMUP, mcu::PIR_WARMUP);
  EXPECT_EQ(f2.mcu_status & mcu::PIR_WARMUP, 0);
  Scenario bad = emptyRoom();
  bad.sonar.period_s = 0.07;
  EXPECT_THROW(Simulator(bad, RobotConfig::reference()), std::invalid_argument);
}

TEST(Simulator, SameSeedGivesAnIdenticalRunAndResultsJson)
{
  Scenario s = loadScenario(std::string(HFR_SOURCE_DIR) + "/scenarios/two_humans_one_wall.yaml");
  s.duration_s = 15.0;
  s.expect.max_time_s.reset();
  const auto a = reflexRun(s);
  const auto b = reflexRun(s);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  s.seed += 1;
  const auto c = reflexRun(s);
  EXPECT_NE(a.second, c.second) << "another seed draws other noise";
}

TEST(Simulator, ReachingTheGoalIsTimedAndMeasured)
{
  Simulator sim(emptyRoom(), RobotConfig::reference());
  int32_t seq = 0;
  while (!sim.done())
  {
    sim.applyCommand(wheels(12.0, 12.0, seq++, -1));
    sim.runToNextSensorFrame();
  }
  const RunMetrics& m = sim.metrics();
  ASSERT_TRUE(m.reached_goal);
  // Ramp to 0.6 m/s in 0.6 s (0.18 m), then 1.42 m at 0.6 m/s to within 0.4 m of the goal.
  const double analytic = 0.6 + (1.6 - 0.18) / 0.6;
  EXPECT_NEAR(m.time_to_goal_s, analytic, 2 * TICK_S);
  EXPECT_NEAR(m.path_length_m, 1.6, 0.6 * (0.05 + TICK_S) + 1e-6) << "runs on to the frame after reaching it";
  EXPECT_NEAR(m.min_obstacle_clearance_m, 1.0 - 0.2, 1e-9) << "the wall behind the start";
  EXPECT_EQ(m.min_human_clearance_m, NO_HIT) << "no humans";
  EXPECT_EQ(m.human_contacts + m.obstacle_contacts, 0);
  EXPECT_LT(m.max_stall_s, 0.05);
}

TEST(Results, JsonHasTheDesignFieldsInOrder)
{
  RunResult r;
  r.scenario = "two_humans_one_wall";
  r.seed = 7;
  r.mode = "stack";
  r.metrics.reached_goal = true;
  r.metrics.time_to_goal_s = 14.2;
  r.metrics.sim_time_s = 14.2;
  r.metrics.path_length_m = 7.9;
  r.metrics.min_human_clearance_m = 0.61;
  r.metrics.min_obstacle_clearance_m = 0.12;
  r.metrics.max_stall_s = 0.4;
  DetectionCounts d;
  d.zone_frames = 4000;
  d.tp = 310;
  d.fp = 4;
  d.fn = 2;
  d.tn = 3684;
  r.detection = d;
  r.latency = LatencyStats{0.2, 0.6, 1.1};
  r.wall_time_s = 0.01;
  EXPECT_EQ(toJson(r),
            "{\"scenario\": \"two_humans_one_wall\", \"seed\": 7, \"mode\": \"stack\", \"reached_goal\": true, "
            "\"time_to_goal_s\": 14.2, \"sim_time_s\": 14.2, \"path_length_m\": 7.9, \"human_contacts\": 0, "
            "\"human_contacts_by_robot\": 0, \"obstacle_contacts\": 0, \"min_human_clearance_m\": 0.61, \"min_obstacle_clearance_m\": 0.12, "
            "\"time_within_0_45m_of_human_s\": 0, \"max_stall_s\": 0.4, "
            "\"detection\": {\"zone_frames\": 4000, \"tp\": 310, \"fp\": 4, \"fn\": 2, \"tn\": 3684}, "
            "\"latency_ms\": {\"p50\": 0.2, \"p99\": 0.6, \"max\": 1.1}, \"wall_time_s\": 0.01, \"passed\": true, "
            "\"failures\": []}");
  RunResult empty;
  empty.failures = {"say \"why\""};
  empty.passed = false;
  const std::string j = toJson(empty);
  EXPECT_NE(j.find("\"time_to_goal_s\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"min_human_clearance_m\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"detection\": null, \"latency_ms\": null"), std::string::npos) << j;
  EXPECT_NE(j.find("\"passed\": false, \"failures\": [\"say \\\"why\\\"\"]"), std::string::npos) << j;
}

TEST(Results, ExpectationsSayWhatFailedAndByHowMuch)
{
  ExpectSpec x;
  x.reach_goal = true;
  x.max_time_s = 20.0;
  x.human_contacts = 0;
  x.min_human_clearance_m = 0.30;
  x.max_obstacle_contacts = 0;
  RunMetrics m;
  m.reached_goal = true;
  m.time_to_goal_s = 10.0;
  m.min_human_clearance_m = 0.5;
  EXPECT_TRUE(checkExpectations(x, m).empty());
  m.time_to_goal_s = 22.5;
  m.human_contacts = 2;
  m.min_human_clearance_m = 0.12;
  m.obstacle_contacts = 1;
  const std::vector<std::string> f = checkExpectations(x, m);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "max_time_s: reached after 22.50 s > 20.00 s (over by 2.50 s)");
  EXPECT_EQ(f[1], "human_contacts: 2 > 0");
  EXPECT_EQ(f[2], "min_human_clearance_m: 0.12 m < 0.30 m (short by 0.18 m)");
  EXPECT_EQ(f[3], "max_obstacle_contacts: 1 > 0");
  m.reached_goal = false;
  m.min_goal_distance_m = 0.83;
  EXPECT_EQ(checkExpectations(x, m)[0], "reach_goal: the goal was not reached (closest 0.83 m)");
  const LatencyStats l = latencyStats({5.0, 1.0, 3.0, 2.0, 4.0});
  EXPECT_NEAR(l.p50_ms, 3.0, EXACT);
  EXPECT_NEAR(l.p99_ms, 5.0, EXACT);
  EXPECT_NEAR(l.max_ms, 5.0, EXACT);
}

TEST(GroundTruth, HumanBodiesAreFoundInTheirZones)
{
  // Reference-like zones: 8 sectors of 45 deg centred on i * 45 deg, 0.2 .. 3.2 m.
  std::vector<ZoneSector> zones;
  for (int i = 0; i < 8; ++i)
    zones.push_back(ZoneSector{wrapAngle((i - 0.5) * PI / 4), wrapAngle((i + 0.5) * PI / 4), 0.2, 3.2});
  Scenario s = emptyRoom();
  HumanSpec ahead;
  ahead.start_m = Vec2(2.0, 4.5);  // robot faces +y: 1.5 m straight ahead
  s.humans.push_back(ahead);
  HumanSpec behind;
  behind.start_m = Vec2(2.0, 1.0);  // 2 m behind: the zone across the +-pi seam
  s.humans.push_back(behind);
  s.robot_start = Pose2{2.0, 3.0, PI / 2};
  const World w(s);
  const std::vector<bool> in = humansInZones(w, s.robot_start, zones);
  const std::vector<bool> expect = {true, false, false, false, true, false, false, false};
  EXPECT_EQ(in, expect);
  // A body whose centre lies 7.5 deg outside zone 0 still reaches into it.
  const Vec2 c = 1.5 * Vec2(std::cos(PI / 6), std::sin(PI / 6));
  EXPECT_NEAR(distanceToSector(c, zones[0]), 1.5 * std::sin(PI / 24), 1e-9);
  EXPECT_TRUE(discInSector(c, 0.25, zones[0]));
  EXPECT_FALSE(discInSector(c, 0.15, zones[0]));
  EXPECT_TRUE(discInSector(c, 0.15, zones[1]));
  EXPECT_NEAR(distanceToSector(Vec2(3.5, 0.0), zones[0]), 0.3, 1e-12) << "beyond the outer radius";
  EXPECT_NEAR(distanceToSector(Vec2(0.05, 0.0), zones[0]), 0.15, 1e-12) << "inside the inner radius";
  ZoneReport report;
  report.bearing_min_rad = 1.0;
  report.bearing_max_rad = 2.0;
  report.range_max_m = 3.0;
  EXPECT_NEAR(ZoneSector::fromReport(report).bearing_max_rad, 2.0, EXACT);
}
