// PIR detection, miss and false-trigger rates; sonar noise and dropouts.
#include "human_friendly_robot/sim/sensor_models.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr int SEEDS = 200;
constexpr int FRAMES = 100;
constexpr double FRAME_S = 0.05;
// 20000 Bernoulli samples: the standard error of a rate near 0.1-0.3 is
// <= 0.0033, so 0.015 is more than 4 sigma.
constexpr double RATE_TOL = 0.015;

Scenario room()
{
  Scenario s;
  s.name = "sensor_test";
  s.world_size_m = Vec2(10.0, 10.0);
  s.robot_start = Pose2{2.0, 5.0, 0.0};
  s.goal_m = Vec2(9.0, 9.0);
  return s;
}

// A human pacing across the front PIR's view, 2 m ahead of a robot at (2, 5).
HumanSpec pacing()
{
  HumanSpec h;
  h.start_m = Vec2(4.0, 4.0);
  h.speed_m_s = 0.8;
  h.waypoints_m = {Vec2(4.0, 6.0)};
  h.loop = true;
  return h;
}

PirModelParams quietPir()
{
  PirModelParams p;
  p.heat_trigger_probability = 0.0;
  p.spurious_probability = 0.0;
  return p;
}

const Pose2 ROBOT{2.0, 5.0, 0.0};

}  // namespace

TEST(Pir, MissRateMatchesTheDetectionProbability)
{
  Scenario s = room();
  s.humans.push_back(pacing());
  const RobotConfig rc = RobotConfig::reference();
  PirModelParams p = quietPir();
  p.detection_probability = 0.9;
  int in_view = 0, missed = 0, back_fired = 0;
  for (int seed = 0; seed < SEEDS; ++seed)
  {
    World w(s);
    PirModel pir(rc.pirs, p, static_cast<uint32_t>(seed));
    std::vector<bool> out;
    for (int k = 0; k < FRAMES; ++k)
    {
      w.stepHumans(FRAME_S, ROBOT.position(), rc.radius_m);
      pir.measure(w, ROBOT, RobotMotion(), k * FRAME_S, out);
      if (pir.movingHumanInView(w, ROBOT, RobotMotion(), 0))
      {
        ++in_view;
        missed += out[0] ? 0 : 1;
      }
      back_fired += out[2] ? 1 : 0;
    }
  }
  ASSERT_GT(in_view, SEEDS * FRAMES / 2);
  EXPECT_NEAR(double(missed) / in_view, 1.0 - p.detection_probability, RATE_TOL);
  EXPECT_EQ(back_fired, 0) << "the rear PIR never sees the person in front";
}

TEST(Pir, HeatSourceFalseTriggerRateMatchesTheConfiguredValue)
{
  Scenario s = room();
  s.heat_sources.push_back(HeatSourceSpec{Vec2(4.0, 5.5), 0.2});
  const RobotConfig rc = RobotConfig::reference();
  PirModelParams p = quietPir();
  p.heat_trigger_probability = 0.3;
  int fired = 0, side_fired = 0;
  for (int seed = 0; seed < SEEDS; ++seed)
  {
    const World w(s);
    PirModel pir(rc.pirs, p, static_cast<uint32_t>(seed));
    std::vector<bool> out;
    for (int k = 0; k < FRAMES; ++k)
    {
      pir.measure(w, ROBOT, RobotMotion(), k * FRAME_S, out);
      fired += out[0] ? 1 : 0;
      side_fired += out[3] ? 1 : 0;
    }
  }
  EXPECT_NEAR(double(fired) / (SEEDS * FRAMES), p.heat_trigger_probability, RATE_TOL);
  EXPECT_EQ(side_fired, 0) << "pir_3 looks right, away from the heat source";
}

TEST(Pir, StandingOrHiddenPeopleAreInvisible)
{
  const RobotConfig rc = RobotConfig::reference();
  PirModelParams p = quietPir();
  p.detection_probability = 1.0;
  // Standing right in front.
  Scenario standing = room();
  HumanSpec h;
  h.start_m = Vec2(3.5, 5.0);
  h.speed_m_s = 0.0;
  standing.humans.push_back(h);
  // Pacing, but behind a wall.
  Scenario hidden = room();
  hidden.humans.push_back(pacing());
  ObstacleSpec wall;
  wall.type = ObstacleType::BOX;
  wall.box = Box{Vec2(3.0, 5.0), Vec2(0.1, 4.0), 0.0};
  hidden.obstacles.push_back(wall);
  for (const Scenario* s : {&standing, &hidden})
  {
    World w(*s);
    PirModel pir(rc.pirs, p, 1);
    std::vector<bool> out;
    int fired = 0;
    for (int k = 0; k < FRAMES; ++k)
    {
      w.stepHumans(FRAME_S, ROBOT.position(), rc.radius_m);
      pir.measure(w, ROBOT, RobotMotion(), k * FRAME_S, out);
      for (bool b : out) fired += b ? 1 : 0;
    }
    EXPECT_EQ(fired, 0) << (s == &standing ? "standing" : "hidden");
  }
  // Line of sight off: the hidden walker is seen through the wall.
  p.line_of_sight = false;
  World w(hidden);
  PirModel pir(rc.pirs, p, 1);
  w.stepHumans(FRAME_S, ROBOT.position(), rc.radius_m);
  std::vector<bool> out;
  pir.measure(w, ROBOT, RobotMotion(), 0.0, out);
  EXPECT_TRUE(out[0]);
}

TEST(Pir, RelativeMotionSeesAStandingPersonFromAMovingRobot)
{
  const RobotConfig rc = RobotConfig::reference();
  Scenario s = room();
  HumanSpec h;
  h.start_m = Vec2(3.5, 5.0);
  h.speed_m_s = 0.0;
  s.humans.push_back(h);
  World w(s);
  w.stepHumans(FRAME_S, ROBOT.position(), rc.radius_m);
  PirModelParams p = quietPir();
  RobotMotion moving;
  moving.velocity_m_s = Vec2(0.4, 0.0);
  EXPECT_FALSE(PirModel(rc.pirs, p, 1).movingHumanInView(w, ROBOT, moving, 0));
  p.relative_motion = true;
  EXPECT_TRUE(PirModel(rc.pirs, p, 1).movingHumanInView(w, ROBOT, moving, 0));
}

TEST(Pir, HoldKeepsTheOutputAfterTheLastTrigger)
{
  const RobotConfig rc = RobotConfig::reference();
  Scenario s = room();
  HumanSpec h;
  h.start_m = Vec2(3.5, 5.0);
  h.speed_m_s = 1.0;
  h.waypoints_m = {Vec2(3.5, 5.1)};  // moves for 0.1 s, then stands
  s.humans.push_back(h);
  PirModelParams p = quietPir();
  p.detection_probability = 1.0;
  p.hold_s = 0.22;  // clear of the 0.05 s frame grid
  World w(s);
  PirModel pir(rc.pirs, p, 1);
  std::vector<bool> out;
  std::vector<bool> history;
  for (int k = 0; k < 12; ++k)
  {
    w.stepHumans(FRAME_S, ROBOT.position(), rc.radius_m);
    pir.measure(w, ROBOT, RobotMotion(), k * FRAME_S, out);
    history.push_back(out[0]);
  }
  // Moving in frames 0-1, held 0.22 s after frame 1 (frames 2-5), then off.
  const std::vector<bool> expect = {true, true, true, true, true, true, false, false, false, false, false, false};
  EXPECT_EQ(history, expect);
}

TEST(Sonar, NoiseAndDropoutRatesMatchTheConfiguredValues)
{
  Scenario s = room();
  const World w(s);
  const RobotConfig rc = RobotConfig::reference();
  SonarModelParams p;
  p.noise_sigma_m = 0.02;
  p.dropout_probability = 0.1;
  p.dropout_status = SonarStatus::FAULT;
  // sonar_0 of a robot at (8, 5) facing the right wall: 2 - 0.2 = 1.8 m.
  const Pose2 robot{8.0, 5.0, 0.0};
  const double truth = 1.8;
  int n = 0, faults = 0, other = 0;
  double sum = 0.0, sum2 = 0.0;
  for (int seed = 0; seed < SEEDS; ++seed)
  {
    SonarModel sonar(rc.sonars, p, static_cast<uint32_t>(seed));
    std::vector<float> r;
    std::vector<SonarStatus> st;
    for (int k = 0; k < FRAMES; ++k)
    {
      sonar.measure(w, robot, r, st);
      if (st[0] == SonarStatus::FAULT)
        ++faults;
      else if (st[0] == SonarStatus::OK)
      {
        ++n;
        const double e = r[0] - truth;
        sum += e;
        sum2 += e * e;
      }
      else
        ++other;
    }
  }
  const double total = SEEDS * FRAMES;
  EXPECT_NEAR(faults / total, p.dropout_probability, RATE_TOL);
  EXPECT_EQ(other, 0) << "dropouts report FAULT as configured";
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  constexpr double MEAN_TOL_M = 0.001;  // 18000 samples: standard error 0.00015 m
  constexpr double SIGMA_TOL_M = 0.001;
  EXPECT_NEAR(mean, 0.0, MEAN_TOL_M);
  EXPECT_NEAR(sigma, p.noise_sigma_m, SIGMA_TOL_M);
}
