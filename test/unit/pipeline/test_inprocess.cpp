// The in-process pipeline: the host stack's core objects against the
// simulator, deterministic for a seed, refusing invalid parameters.
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/simulator.h"

#include "shipped_config.h"

#include <gtest/gtest.h>

#include <limits>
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

TEST(InProcess, WalkerTruthGivesPeopleOnlyOnceSeenLongEnough)
{
  const hfr::sim::Scenario s = hfr::sim::loadScenario(ROOT + "/scenarios/crossing.yaml");
  hfr::pipeline::PipelineParams p = shippedParams();
  p.vpf.prediction.enabled = false;
  const std::string off = withoutWallTime(hfr::pipeline::runInProcess(s, p));
  p.vpf.prediction.enabled = true;
  p.vpf.prediction.dodge_range_m = std::numeric_limits<double>::infinity();  // every walker given
  using Source = hfr::pipeline::WalkerTruth::Source;
  auto run = [&](Source source, double delay_s, int& dodges) {
    p.walker_truth = hfr::pipeline::WalkerTruth{source, delay_s};
    dodges = 0;
    return withoutWallTime(hfr::pipeline::runInProcess(
        s, p, [&](const hfr::sim::Simulator&, const hfr::pipeline::Pipeline& pl) { dodges += pl.control().dodging; }));
  };
  int dodges = 0;
  // Nobody is seen for a day: no walkers, the controller's own command.
  EXPECT_EQ(run(Source::SEEN, 86400.0, dodges), off);
  EXPECT_EQ(dodges, 0);
  // The crossing person, once fusion sees them, makes the prediction dodge.
  EXPECT_NE(run(Source::SEEN, 0.0, dodges), off);
  EXPECT_GT(dodges, 0);
  EXPECT_NE(run(Source::ALL, 0.0, dodges), off);
  EXPECT_GT(dodges, 0);
  // Their path rather than their velocity: the walker turns at each end of
  // the crossing, which constant velocity does not foresee.
  const std::string all = run(Source::ALL, 0.0, dodges);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE, 0.0};
  dodges = 0;
  EXPECT_NE(withoutWallTime(hfr::pipeline::runInProcess(
                s, p, [&](const hfr::sim::Simulator&, const hfr::pipeline::Pipeline& pl) { dodges += pl.control().dodging; })),
            all);
  EXPECT_GT(dodges, 0);
  // Paths only for the people seen: nobody for a day is the controller's
  // own command; from the first sighting, someone's path.
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE_SEEN, 86400.0};
  EXPECT_EQ(withoutWallTime(hfr::pipeline::runInProcess(s, p)), off);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE_SEEN, 0.0};
  dodges = 0;
  const std::string future_seen = withoutWallTime(hfr::pipeline::runInProcess(
      s, p, [&](const hfr::sim::Simulator&, const hfr::pipeline::Pipeline& pl) { dodges += pl.control().dodging; }));
  EXPECT_NE(future_seen, off);
  EXPECT_NE(future_seen, run(Source::SEEN, 0.0, dodges));
}

TEST(InProcess, InvalidWalkerTruthIsRefused)
{
  hfr::pipeline::PipelineParams p = shippedParams();
  using Source = hfr::pipeline::WalkerTruth::Source;
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::SEEN, -1.0};
  EXPECT_THROW(hfr::pipeline::Pipeline{p}, std::invalid_argument);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::ALL, 1.0};  // ALL has no sightings to delay
  EXPECT_THROW(hfr::pipeline::Pipeline{p}, std::invalid_argument);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::TRACKABLE, 1.0};
  EXPECT_NO_THROW(hfr::pipeline::Pipeline{p});
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::ALL, 0.0, 1.0};  // only FUTURE has a path to know
  EXPECT_THROW(hfr::pipeline::Pipeline{p}, std::invalid_argument);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE, 0.0, -0.5};
  EXPECT_THROW(hfr::pipeline::Pipeline{p}, std::invalid_argument);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE, 0.0, 1.0};
  EXPECT_NO_THROW(hfr::pipeline::Pipeline{p});
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE, 1.0};  // FUTURE gives everyone at once
  EXPECT_THROW(hfr::pipeline::Pipeline{p}, std::invalid_argument);
  p.walker_truth = hfr::pipeline::WalkerTruth{Source::FUTURE_SEEN, 1.0, 1.0};
  EXPECT_NO_THROW(hfr::pipeline::Pipeline{p});
}

TEST(InProcess, MatchedTracksDropFalseTracksAndTakeThePersonsMotion)
{
  using Source = hfr::pipeline::WalkerTruth::Source;
  using hfr::Vec2;
  hfr::sim::HumanState person;
  person.position_m = Vec2(3.0, 2.0);
  person.velocity_m_s = Vec2(0.0, 0.8);
  const hfr::Pose2 odom_origin{1.0, 2.0, 0.5 * hfr::PI};  // odom x = world y
  // In odom: 0.3 m from the person's centre (inside the 0.5 m of the rim), and one 2 m from them.
  const hfr::Pose2 o = odom_origin;
  const Vec2 near_odom = o.toLocal(Vec2(3.3, 2.0)), far_odom = o.toLocal(Vec2(5.0, 4.0));
  const std::vector<hfr::control::WalkerTrack> tracks{{near_odom, Vec2(0.1, 0.0), 0.0, 2.0},
                                                      {far_odom, Vec2(0.5, 0.5), 0.0, 2.0}};
  const std::vector<hfr::sim::HumanState> people{person};

  const auto kept = hfr::pipeline::matchedTracks(tracks, Source::MATCHED, people, odom_origin, 0.0);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].position_m, near_odom);
  EXPECT_EQ(kept[0].velocity_m_s, Vec2(0.1, 0.0));  // the tracker's estimate

  const auto velocity = hfr::pipeline::matchedTracks(tracks, Source::MATCHED_VELOCITY, people, odom_origin, 0.0);
  ASSERT_EQ(velocity.size(), 1u);
  EXPECT_EQ(velocity[0].position_m, near_odom);
  EXPECT_NEAR(velocity[0].velocity_m_s.x(), 0.8, 1e-12);  // world +y is odom +x
  EXPECT_NEAR(velocity[0].velocity_m_s.y(), 0.0, 1e-12);

  const auto state = hfr::pipeline::matchedTracks(tracks, Source::MATCHED_STATE, people, odom_origin, 0.5);
  ASSERT_EQ(state.size(), 1u);
  EXPECT_NEAR((odom_origin.toParent(state[0].position_m) - person.position_m).norm(), 0.0, 1e-12);

  EXPECT_EQ(hfr::pipeline::matchedTracks(tracks, Source::TRACKER, people, odom_origin, 0.0).size(), 2u);
  // The tracker's tracks are of the frame before: moved on at their own
  // velocity (the person's position replaces it for MATCHED_STATE, above).
  const auto later = hfr::pipeline::matchedTracks(tracks, Source::MATCHED, people, odom_origin, 0.5);
  ASSERT_EQ(later.size(), 1u);
  EXPECT_NEAR((later[0].position_m - (near_odom + 0.5 * Vec2(0.1, 0.0))).norm(), 0.0, 1e-12);
}
