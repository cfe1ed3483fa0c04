// The in-process pipeline: the host stack's core objects against the
// simulator, deterministic for a seed, refusing invalid parameters.
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/simulator.h"

#include "shipped_config.h"

#include <gtest/gtest.h>

#include <regex>

namespace {

using hfr::test::ROOT;
using hfr::test::shippedParams;

/// The results JSON without the wall time (the only field that may differ).
std::string withoutWallTime(const hfr::sim::RunResult& r)
{
  return std::regex_replace(hfr::sim::toJson(r), std::regex("\"wall_time_s\": [^,]*,"), "");
}

}  // namespace

TEST(InProcess, SameSeedGivesTheSameRunAndTheCrossingIsPassed)
{
  const hfr::sim::Scenario s = hfr::sim::loadScenario(ROOT + "/scenarios/crossing.yaml");
  const hfr::pipeline::PipelineParams p = shippedParams();
  const hfr::sim::RunResult a = hfr::pipeline::runInProcess(s, p);
  const hfr::sim::RunResult b = hfr::pipeline::runInProcess(s, p);
  EXPECT_EQ(withoutWallTime(a), withoutWallTime(b));
  EXPECT_EQ(a.mode, "inprocess");
  EXPECT_TRUE(a.passed) << hfr::sim::toJson(a);
  ASSERT_TRUE(a.detection.has_value());
  EXPECT_GT(a.detection->tp, 0) << "the crossing person was never detected";
}

TEST(InProcess, ObserverSeesEveryFrame)
{
  const hfr::sim::Scenario s = hfr::sim::loadScenario(ROOT + "/scenarios/goal_near_wall.yaml");
  int frames = 0;
  double last_t = -1.0;
  bool monotonic = true;
  const hfr::sim::RunResult r = hfr::pipeline::runInProcess(
      s, shippedParams(), [&](const hfr::sim::Simulator& sim, const hfr::pipeline::Pipeline&) {
        monotonic = monotonic && sim.timeS() > last_t;
        last_t = sim.timeS();
        ++frames;
      });
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(frames, static_cast<int>(std::llround(r.metrics.sim_time_s / 0.05)));
}

TEST(InProcess, InvalidParamsAreRefused)
{
  hfr::pipeline::PipelineParams p = shippedParams();
  p.bridge.lcm_url = "udpm://239.255.76.67:7667?ttl=1";
  EXPECT_THROW(hfr::pipeline::Pipeline{p}, std::invalid_argument);
}
