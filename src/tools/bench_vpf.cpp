// Times one VpfController::step (the frame -> command part, median and p99
// in ns) and the walker tracker's update that follows the command
// (VpfController::track(): the nodelet runs it after sending).
//   bench_vpf [iterations] [--walkers N]   (default 200000, 0): library
//     defaults over a mix of perception frames: free space, an obstacle in
//     A1, a human in A0, unknown zones. With --walkers N, vpf/prediction is
//     on and N people walk round the robot across its sonars' cones (the
//     tracker's fit over 3 s of echoes each frame).
//   bench_vpf --replay [CONFIG_DIR] [SCENARIO] [samples]   (defaults config,
//     scenarios/two_humans_one_wall.yaml, 20000; from the repository root):
//     the controller as CONFIG_DIR/vpf.yaml configures it, on the inputs it
//     had in an in-process run of SCENARIO, replayed in order from a fresh
//     controller each pass (the replay's commands are checked against the run's).
#include "human_friendly_robot/control/vpf_controller.h"
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/results.h"
#include "human_friendly_robot/sim/scenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using hfr::PI;

hfr::Perception eightZones()
{
  hfr::Perception p;
  p.trusted = true;
  for (int i = 0; i < 8; ++i)
  {
    hfr::ZoneReport z;
    const double c = hfr::wrapAngle(i * PI / 4.0);
    z.bearing_min_rad = c - PI / 8.0;
    z.bearing_max_rad = c + PI / 8.0;
    z.range_min_m = 0.2;
    z.range_max_m = 3.0;
    z.bearing_rad = c;
    z.decision = hfr::ZoneClass::FREE;
    p.zones.push_back(z);
  }
  return p;
}

std::vector<hfr::Perception> frames()
{
  std::vector<hfr::Perception> f(4, eightZones());
  f[1].zones[7].decision = hfr::ZoneClass::OBJECT;  // obstacle ahead-right in A1
  f[1].zones[7].range_m = 0.7;
  f[1].zones[7].bearing_rad = -0.7;
  f[2] = f[1];
  f[2].zones[1].decision = hfr::ZoneClass::HUMAN;  // human ahead-left in A0
  f[2].zones[1].range_m = 0.4;
  f[2].zones[1].bearing_rad = 0.5;
  f[3].zones[0].decision = hfr::ZoneClass::UNKNOWN;
  f[3].zones[2].decision = hfr::ZoneClass::HUMAN;  // human on the left, outside A0
  f[3].zones[2].range_m = 1.5;
  f[3].zones[2].bearing_rad = 1.6;
  return f;
}

/// People walking round the robot (at the origin, facing +x) at 0.8 m/s on
/// circles of 1.2, 1.8, 2.4 m ...: each as fusion reports them, a HUMAN
/// echo that arrived, on the axis of the sonar whose cone their body reaches.
void addWalkers(hfr::Perception& p, const std::vector<hfr::SonarConfig>& sonars, int walkers, double t_s)
{
  constexpr double BODY_M = 0.25, SPEED_M_S = 0.8;
  for (int w = 0; w < walkers; ++w)
  {
    const double radius_m = 1.2 + 0.6 * w;
    const double bearing = hfr::wrapAngle(2.0 * w + (w % 2 ? -1.0 : 1.0) * SPEED_M_S / radius_m * t_s);
    for (size_t k = 0; k < sonars.size() && k < p.zones.size(); ++k)
    {
      const double off = std::fabs(hfr::angleDiff(bearing, sonars[k].yaw_rad));
      if (off > 0.5 * sonars[k].fov_rad + std::asin(BODY_M / radius_m)) continue;
      hfr::ZoneReport& z = p.zones[k];
      z.decision = hfr::ZoneClass::HUMAN;
      z.range_m = radius_m - BODY_M;
      z.bearing_rad = sonars[k].yaw_rad;
      z.arrived = true;
    }
  }
}

using Clock = std::chrono::steady_clock;

double elapsedMs(Clock::time_point start, Clock::time_point stop)
{
  return std::chrono::duration<double, std::milli>(stop - start).count();
}

/// One step() and the track() after it, each timed into @p step_ms and @p track_ms.
hfr::control::VpfOutput timedStep(hfr::control::VpfController& controller, const hfr::control::RobotState& state,
                                  const std::optional<hfr::Vec2>& goal, const hfr::Perception& perception,
                                  std::vector<double>& step_ms, std::vector<double>& track_ms)
{
  const auto start = Clock::now();
  const hfr::control::VpfOutput out = controller.step(state, goal, perception, perception.stamp_s);
  const auto mid = Clock::now();
  controller.track();
  const auto stop = Clock::now();
  step_ms.push_back(elapsedMs(start, mid));
  track_ms.push_back(elapsedMs(mid, stop));
  return out;
}

/// @p target: print the verdict on the 2 us step target (which is for the
/// controller as configured, not for the synthetic walkers' worst case).
void print(const char* what, const std::vector<double>& step_ms, const std::vector<double>& track_ms, bool target)
{
  constexpr double NS_PER_MS = 1e6;
  const hfr::sim::LatencyStats step = hfr::sim::latencyStats(step_ms), track = hfr::sim::latencyStats(track_ms);
  std::printf("%s\n  step (frame -> command): median %.0f ns, p99 %.0f ns, max %.0f ns\n"
              "  track (after the command): median %.0f ns, p99 %.0f ns, max %.0f ns\n",
              what, NS_PER_MS * step.p50_ms, NS_PER_MS * step.p99_ms, NS_PER_MS * step.max_ms,
              NS_PER_MS * track.p50_ms, NS_PER_MS * track.p99_ms, NS_PER_MS * track.max_ms);
  if (target)
    std::printf("target: step median <= 2000 ns -> %s\n", NS_PER_MS * step.p50_ms <= 2000.0 ? "met" : "NOT met");
}

/// One input of the controller: what the pipeline gave it for one frame, and the command it gave back.
struct Input
{
  hfr::control::RobotState state;
  std::optional<hfr::Vec2> goal;
  hfr::Perception perception;
  double v_m_s = 0.0, omega_rad_s = 0.0;
};

int replay(const std::string& config_dir, const std::string& scenario_file, long samples)
{
  const hfr::pipeline::PipelineParams params = hfr::pipeline::loadPipelineParams(config_dir);
  const hfr::sim::Scenario scenario = hfr::sim::loadScenario(scenario_file, params.robot.radius_m);
  std::vector<Input> inputs;
  std::uint64_t steps = 0;
  hfr::pipeline::runInProcess(scenario, params, [&](const hfr::sim::Simulator&, const hfr::pipeline::Pipeline& p) {
    // A dropped or missing frame (sensor dropout) was not stepped.
    if (p.controlSteps() == steps) return;
    steps = p.controlSteps();
    inputs.push_back(
        Input{p.controllerState(), p.goal(), p.fusion().perception, p.control().v_m_s, p.control().omega_rad_s});
  });
  if (inputs.empty())
  {
    std::fprintf(stderr, "bench_vpf: %s gave no frames\n", scenario_file.c_str());
    return 1;
  }
  std::vector<double> step_ms, track_ms;
  step_ms.reserve(static_cast<size_t>(samples) + inputs.size());
  track_ms.reserve(step_ms.capacity());
  long mismatches = 0, dodging = 0;
  double checksum = 0.0;
  for (bool first = true; step_ms.size() < static_cast<size_t>(samples); first = false)
  {
    hfr::control::VpfController controller(params.vpf, params.robot);
    for (const Input& in : inputs)
    {
      const hfr::control::VpfOutput out = timedStep(controller, in.state, in.goal, in.perception, step_ms, track_ms);
      checksum += out.v_m_s + out.omega_rad_s;
      if (!first) continue;
      mismatches += out.v_m_s != in.v_m_s || out.omega_rad_s != in.omega_rad_s;
      dodging += out.dodging;
    }
  }
  char what[512];
  std::snprintf(what, sizeof(what),
                "VpfController as %s/vpf.yaml configures it, the %zu frames of %s replayed (%zu steps, "
                "prediction %s, dodging in %ld frames; commands differing from the run's: %ld; checksum %.3f):",
                config_dir.c_str(), inputs.size(), scenario_file.c_str(), step_ms.size(),
                params.vpf.prediction.enabled ? "on" : "off", dodging, mismatches, checksum);
  print(what, step_ms, track_ms, true);
  return mismatches == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc > 1 && std::string(argv[1]) == "--replay")
  {
    try
    {
      return replay(argc > 2 ? argv[2] : "config", argc > 3 ? argv[3] : "scenarios/two_humans_one_wall.yaml",
                    argc > 4 ? std::max(1000L, std::atol(argv[4])) : 20000L);
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "bench_vpf: %s\n", e.what());
      return 2;
    }
  }
  long iterations = 200000L;
  int walkers = 0;
  for (int a = 1; a < argc; ++a)
  {
    if (std::string(argv[a]) == "--walkers" && a + 1 < argc)
      walkers = std::max(0, std::min(4, std::atoi(argv[++a])));
    else
      iterations = std::max(1000L, std::atol(argv[a]));
  }
  hfr::control::VpfParams params;
  params.prediction.enabled = walkers > 0;
  // Keep stuck detection running (it is part of every step) but never firing:
  // the benchmark's robot does not move, which would otherwise end in STOPPED.
  params.stuck.progress_window_s = 1e12;
  params.stuck.oscillation_window_s = 1e-3;
  const hfr::RobotConfig robot = hfr::RobotConfig::reference();
  hfr::control::VpfController controller(params, robot);
  std::vector<hfr::Perception> f = frames();
  const hfr::Vec2 goal(8.0, 3.0);

  std::vector<double> step_ms, track_ms;
  step_ms.reserve(static_cast<size_t>(iterations));
  track_ms.reserve(step_ms.capacity());
  double checksum = 0.0;
  for (long i = 0; i < iterations; ++i)
  {
    const double t = 0.05 * static_cast<double>(i);
    hfr::Perception p = f[static_cast<size_t>(i % 4)];
    p.stamp_s = t;
    addWalkers(p, robot.sonars, walkers, t);
    hfr::control::RobotState s;
    s.stamp_s = t;
    s.pose.x_m = 1.0 + 1e-4 * static_cast<double>(i % 1000);
    s.pose.y_m = 2.0;
    s.pose.yaw_rad = 0.3;
    s.v_m_s = 0.2;
    const hfr::control::VpfOutput out = timedStep(controller, s, goal, p, step_ms, track_ms);
    checksum += out.v_m_s + out.omega_rad_s;
  }
  char what[160];
  std::snprintf(what, sizeof(what), "VpfController (library defaults) over %ld iterations%s (checksum %.3f):",
                iterations, walkers > 0 ? (", prediction on, " + std::to_string(walkers) + " walkers").c_str() : "",
                checksum);
  print(what, step_ms, track_ms, walkers == 0);
  return 0;
}
