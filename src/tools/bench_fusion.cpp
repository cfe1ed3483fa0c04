// Benchmark of the evidence-fusion core: one full 8-zone fusion cycle with all
// sensors (8 sonars, 4 PIRs, default DISCOUNTED_MEMORY mode) and one two-source
// Dempster combination, and the construction. Prints median and p99 in nanoseconds
// (construction in microseconds).
//
// Usage: bench_fusion [samples] [config dir] [scenario.yaml]   (defaults 20000,
// config, scenarios/two_humans_one_wall.yaml: run from the repository root).
// Three cycle figures: default parameters on random frames; as the config
// dir's fusion.yaml configures it on random frames with moving odometry (the
// worst case: every echo jumps every frame, so every zone keeps deciding and
// anchoring new people); and as configured on the frames the robot's sensors
// gave in an in-process run of the scenario (the paper's by default).
// Target: full cycle <= 5 us median. Wall-clock time is used here only; the
// core itself never reads a clock.
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/combination.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/scenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using hfr::evidence::FusionCycle;
using hfr::evidence::FusionOutput;
using hfr::evidence::FusionParams;
using hfr::evidence::MassFunction;
using hfr::evidence::SensorFrame;

constexpr double PERIOD_S = 0.05;    // the paper's fusion period
constexpr int FRAME_VARIANTS = 64;   // pre-built frames, cycled so branches are not all predicted
constexpr int COMBINE_BATCH = 256;   // one combination is below the clock's resolution: time batches
constexpr double TARGET_CYCLE_NS = 5000.0;

struct Stats
{
  double median_ns = 0.0;
  double p99_ns = 0.0;
};

Stats summarise(std::vector<double>& ns)
{
  std::sort(ns.begin(), ns.end());
  Stats s;
  s.median_ns = ns[ns.size() / 2];
  s.p99_ns = ns[std::min(ns.size() - 1, static_cast<std::size_t>(0.99 * ns.size()))];
  return s;
}

/// Realistic frames: a few echoes at random ranges, some faults-free no-echo
/// beams, PIRs firing now and then (seeded, so every run measures the same).
std::vector<SensorFrame> makeFrames(std::mt19937& rng)
{
  std::uniform_real_distribution<double> range(0.1, 2.9);
  std::uniform_int_distribution<int> pick(0, 3);
  std::vector<SensorFrame> frames(FRAME_VARIANTS);
  for (SensorFrame& f : frames)
  {
    f.sonar_range_m.resize(8);
    for (double& r : f.sonar_range_m) r = pick(rng) == 0 ? std::numeric_limits<double>::infinity() : range(rng);
    f.pir_triggered.resize(4);
    for (std::size_t j = 0; j < 4; ++j) f.pir_triggered[j] = pick(rng) == 0;
  }
  return frames;
}

/// Median and p99 of fuse() over @p samples frames, after a warm-up that
/// sizes the output and the caches. With @p moving the frames carry odometry
/// of a robot driving at 0.5 m/s on a wide circle (what still-person tracking
/// needs).
Stats timeCycles(const FusionParams& params, const hfr::RobotConfig& robot, std::vector<SensorFrame>& frames,
                 int samples, bool moving, double& sink)
{
  FusionCycle cycle(params, robot);
  FusionOutput out;
  constexpr int WARMUP = 2000;
  std::vector<double> ns(samples);
  for (int i = 0; i < WARMUP + samples; ++i)
  {
    SensorFrame& f = frames[i % FRAME_VARIANTS];
    f.stamp_s = i * PERIOD_S;
    f.odom_valid = moving;
    const double yaw = 0.05 * f.stamp_s;  // 10 m radius at 0.5 m/s
    f.odom_pose = hfr::Pose2{10.0 * std::sin(yaw), 10.0 * (1.0 - std::cos(yaw)), yaw};
    const auto start = Clock::now();
    cycle.fuse(f, out);
    const auto stop = Clock::now();
    if (i >= WARMUP) ns[i - WARMUP] = std::chrono::duration<double, std::nano>(stop - start).count();
    sink += out.perception.zones[i % 8].p_human;
  }
  return summarise(ns);
}

/// The fusion inputs of an in-process run of @p scenario_file, in order.
std::vector<SensorFrame> recordFrames(const std::string& scenario_file, const hfr::pipeline::PipelineParams& params)
{
  std::vector<SensorFrame> frames;
  const hfr::sim::Scenario scenario = hfr::sim::loadScenario(scenario_file, params.robot.radius_m);
  hfr::pipeline::runInProcess(scenario, params, [&](const hfr::sim::Simulator&, const hfr::pipeline::Pipeline& p) {
    // A frame the bridge dropped leaves the previous input in place.
    if (frames.empty() || p.fusionInput().stamp_s != frames.back().stamp_s) frames.push_back(p.fusionInput());
  });
  return frames;
}

/// Median and p99 of fuse() over the recorded @p frames, replayed in order
/// as often as @p samples needs, each pass from a fresh cycle (built outside
/// the timing) as the run's was.
Stats timeReplay(const hfr::pipeline::PipelineParams& params, const std::vector<SensorFrame>& frames, int samples,
                 double& sink)
{
  std::vector<double> ns;
  ns.reserve(static_cast<std::size_t>(samples) + frames.size());
  FusionOutput out;
  while (ns.size() < static_cast<std::size_t>(samples))
  {
    FusionCycle cycle(params.fusion, params.robot);
    for (const SensorFrame& f : frames)
    {
      const auto start = Clock::now();
      cycle.fuse(f, out);
      const auto stop = Clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
      sink += out.perception.zones[ns.size() % 8].p_human;
    }
  }
  return summarise(ns);
}

const char* verdict(const Stats& s) { return s.median_ns <= TARGET_CYCLE_NS ? "met" : "MISSED"; }

}  // namespace

int main(int argc, char** argv)
{
  const int samples = argc > 1 ? std::max(100, std::atoi(argv[1])) : 20000;
  const std::string config_dir = argc > 2 ? argv[2] : "config";
  const std::string scenario_file = argc > 3 ? argv[3] : "scenarios/two_humans_one_wall.yaml";
  hfr::pipeline::PipelineParams shipped;
  std::vector<SensorFrame> recorded;
  try
  {
    shipped = hfr::pipeline::loadPipelineParams(config_dir);
    recorded = recordFrames(scenario_file, shipped);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "bench_fusion: %s\n", e.what());
    return 2;
  }
  if (recorded.empty())
  {
    std::fprintf(stderr, "bench_fusion: %s gave no sensor frames\n", scenario_file.c_str());
    return 2;
  }
  std::mt19937 rng(12345);
  std::vector<SensorFrame> frames = makeFrames(rng);
  double sink = 0.0;
  const FusionParams params;
  const Stats c = timeCycles(params, shipped.robot, frames, samples, false, sink);
  const Stats ct = timeCycles(shipped.fusion, shipped.robot, frames, samples, true, sink);
  const Stats cr = timeReplay(shipped, recorded, samples, sink);
  // Construction (the sensor footprints over the zones): once per nodelet
  // start, but once per run for the in-process scenario runner.
  std::vector<double> build_ns(static_cast<std::size_t>(std::max(1, samples / 100)));
  for (double& ns : build_ns)
  {
    const auto start = Clock::now();
    const FusionCycle cycle(shipped.fusion, shipped.robot);
    const auto stop = Clock::now();
    sink += static_cast<double>(cycle.params().zones.size());
    ns = std::chrono::duration<double, std::nano>(stop - start).count();
  }
  const Stats build = summarise(build_ns);

  // Two sonar/PIR-like sources, varied so the compiler cannot fold them.
  std::vector<MassFunction> a(COMBINE_BATCH), b(COMBINE_BATCH);
  std::uniform_real_distribution<double> mass(0.0, 0.95);
  for (int i = 0; i < COMBINE_BATCH; ++i)
  {
    a[i] = MassFunction::simpleSupport(hfr::evidence::OCCUPIED, mass(rng));
    b[i] = MassFunction::simpleSupport(i % 2 ? hfr::evidence::HUMAN : hfr::evidence::NOT_HUMAN, mass(rng));
  }
  std::vector<double> combine_ns(samples);
  for (int i = 0; i < samples; ++i)
  {
    const auto start = Clock::now();
    for (int k = 0; k < COMBINE_BATCH; ++k)
      sink += hfr::evidence::combineDempster(a[k], b[k]).mass.mass(hfr::evidence::HUMAN);
    const auto stop = Clock::now();
    combine_ns[i] = std::chrono::duration<double, std::nano>(stop - start).count() / COMBINE_BATCH;
  }

  const Stats d = summarise(combine_ns);
  std::printf("bench_fusion: %d samples\n", samples);
  std::printf("full 8-zone cycle (8 sonars, 4 PIRs, %s), random frames: median %.0f ns, p99 %.0f ns"
              "  [target median <= %.0f ns: %s]\n",
              hfr::evidence::toString(params.temporal.mode), c.median_ns, c.p99_ns, TARGET_CYCLE_NS, verdict(c));
  std::printf("as %s/fusion.yaml configures it, random frames (moving odometry): median %.0f ns, p99 %.0f ns"
              "  [target: %s]\n",
              config_dir.c_str(), ct.median_ns, ct.p99_ns, verdict(ct));
  std::printf("as configured, the %zu frames of %s: median %.0f ns, p99 %.0f ns  [target: %s]\n", recorded.size(),
              scenario_file.c_str(), cr.median_ns, cr.p99_ns, verdict(cr));
  std::printf("construction as configured (%zu samples): median %.0f us, p99 %.0f us\n", build_ns.size(),
              1e-3 * build.median_ns, 1e-3 * build.p99_ns);
  std::printf("two-source Dempster combination (mean of %d per sample): median %.1f ns, p99 %.1f ns\n",
              COMBINE_BATCH, d.median_ns, d.p99_ns);
  std::printf("(checksum %.3f)\n", sink);
  return c.median_ns <= TARGET_CYCLE_NS && ct.median_ns <= TARGET_CYCLE_NS && cr.median_ns <= TARGET_CYCLE_NS ? 0 : 1;
}
