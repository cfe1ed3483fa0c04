// Simulator benchmark: steps per second and real-time factor of the in-process
// simulator core on the paper's scenario (one robot with the reference sensor
// set, two humans), headless and with MJPG video rendering. The robot is driven
// by a fixed wheel command (no controller), re-sent at every sensor frame the
// way the stack would.
//
//   bench_sim [--scenario FILE] [--budget SECONDS] [--fps FPS] [--ppm PX_PER_M] [--video FILE.avi]
//             [--snapshot FILE.png]
//
// --budget: wall time per measurement (default 2 s); --fps: video frames per
// simulated second (default 5); --ppm: video scale (default 50 px/m);
// --video keeps the video (default: a temp file, deleted); --snapshot writes
// the last video frame as PNG. The video figure is bound by JPEG encoding
// (libjpeg through cv::imencode, about 0.4 ms per 424x324 frame here, printed
// with the drawing time): 10 frames per sim second halve it.
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/sim/renderer.h"
#include "human_friendly_robot/sim/scenario.h"
#include "human_friendly_robot/sim/simulator.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

#ifdef HFR_SOURCE_DIR
const std::string DEFAULT_SCENARIO = std::string(HFR_SOURCE_DIR) + "/scenarios/two_humans_one_wall.yaml";
#else
const std::string DEFAULT_SCENARIO = "scenarios/two_humans_one_wall.yaml";
#endif

struct Figures
{
  int runs = 0;
  long long ticks = 0;
  long long frames = 0;
  long long video_frames = 0;
  double render_s = 0.0;  ///< wall time drawing video frames
  double encode_s = 0.0;  ///< wall time encoding and writing them
  double sim_s = 0.0;
  double wall_s = 0.0;
};

/// One scenario run with the fixed command; renders every 1/fps of sim time if @p renderer.
void runOnce(const hfr::sim::Scenario& scenario, const hfr::RobotConfig& robot, hfr::sim::Renderer* renderer,
             double fps, Figures& f)
{
  hfr::sim::Simulator sim(scenario, robot);
  hfr::MotorCommand cmd;
  cmd.left_rad_s = 9.0;
  cmd.right_rad_s = 10.0;
  cmd.enable = true;
  cmd.timeout_ms = 200;
  const int64_t frame_us = renderer ? std::llround(1e6 / fps) : 0;
  int64_t next_render_us = 0;
  while (!sim.timeUp())
  {
    const hfr::sim::StepOutput& out = sim.runToNextSensorFrame();
    cmd.seq++;
    cmd.sensor_seq = out.sensor_frames.back().seq;
    cmd.utime = sim.timeUs();
    sim.applyCommand(cmd);
    ++f.frames;
    if (renderer && sim.timeUs() >= next_render_us)
    {
      const Clock::time_point t0 = Clock::now();
      renderer->render(sim);
      const Clock::time_point t1 = Clock::now();
      renderer->writeVideoFrame();
      f.render_s += std::chrono::duration<double>(t1 - t0).count();
      f.encode_s += std::chrono::duration<double>(Clock::now() - t1).count();
      ++f.video_frames;
      next_render_us += frame_us;
    }
  }
  f.ticks += sim.timeUs() / sim.params().tick_us;
  f.sim_s += sim.timeS();
  ++f.runs;
}

Figures measure(const hfr::sim::Scenario& scenario, const hfr::RobotConfig& robot, hfr::sim::Renderer* renderer,
                double fps, double budget_s)
{
  Figures f;
  const Clock::time_point start = Clock::now();
  do
  {
    runOnce(scenario, robot, renderer, fps, f);
    f.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  } while (f.wall_s < budget_s);
  return f;
}

void print(const char* what, const Figures& f, double target)
{
  const double rtf = f.sim_s / f.wall_s;
  std::printf("%-9s %3d runs  %8.1f sim s in %6.3f wall s  %10.0f steps/s  %8.0f frames/s  real-time factor %7.0fx"
              "  (target >= %.0fx: %s)\n",
              what, f.runs, f.sim_s, f.wall_s, f.ticks / f.wall_s, f.frames / f.wall_s, rtf, target,
              rtf >= target ? "met" : "MISSED");
  if (f.video_frames > 0)
    std::printf("%-9s %lld video frames, %.0f frames/s written: %.2f ms drawing + %.2f ms encoding per frame\n", "",
                f.video_frames, f.video_frames / f.wall_s, 1e3 * f.render_s / f.video_frames,
                1e3 * f.encode_s / f.video_frames);
}

}  // namespace

int main(int argc, char** argv)
{
  std::string scenario_file = DEFAULT_SCENARIO, video_file, snapshot_file;
  double budget_s = 2.0, fps = 5.0, ppm = 50.0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "bench_sim: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--scenario")
      scenario_file = value();
    else if (a == "--budget")
      budget_s = std::atof(value().c_str());
    else if (a == "--fps")
      fps = std::atof(value().c_str());
    else if (a == "--ppm")
      ppm = std::atof(value().c_str());
    else if (a == "--video")
      video_file = value();
    else if (a == "--snapshot")
      snapshot_file = value();
    else
    {
      std::fprintf(stderr,
                   "usage: bench_sim [--scenario FILE] [--budget SECONDS] [--fps FPS] [--ppm PX_PER_M] "
                   "[--video FILE.avi] [--snapshot FILE.png]\n");
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  hfr::sim::RenderParams render;
  render.pixels_per_m = ppm;
  if (!(budget_s > 0.0) || !(fps > 0.0) || !render.validate().empty())
  {
    std::fprintf(stderr, "bench_sim: --budget, --fps and --ppm must be > 0 (ppm <= 1000)\n");
    return 2;
  }

  const hfr::RobotConfig robot = hfr::RobotConfig::reference();
  hfr::sim::Scenario scenario;
  try
  {
    scenario = hfr::sim::loadScenario(scenario_file, robot.radius_m);
  }
  catch (const hfr::config::ConfigError& e)
  {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 1;
  }
  std::printf("bench_sim: scenario %s (%.0f s, %zu humans, %zu obstacles), %zu sonars, %zu PIRs, tick %.1f ms\n",
              scenario.name.c_str(), scenario.duration_s, scenario.humans.size(), scenario.obstacles.size(),
              robot.sonars.size(), robot.pirs.size(), hfr::sim::SimParams().tick_us * 1e-3);

  const Figures headless = measure(scenario, robot, nullptr, fps, budget_s);
  print("headless", headless, 2000.0);

  const bool keep = !video_file.empty();
  if (!keep) video_file = "/tmp/hfr_bench_sim_" + std::to_string(getpid()) + ".avi";
  hfr::sim::Renderer renderer(scenario.world_size_m, render);
  if (!renderer.openVideo(video_file, fps))
  {
    std::fprintf(stderr, "bench_sim: cannot open video %s\n", video_file.c_str());
    return 1;
  }
  const Figures video = measure(scenario, robot, &renderer, fps, budget_s);
  renderer.closeVideo();
  print("video", video, 100.0);
  std::printf("%-9s %dx%d px MJPG at %.0f frames per sim second -> %s%s\n", "", renderer.width(), renderer.height(),
              fps, video_file.c_str(), keep ? "" : " (deleted)");
  if (!snapshot_file.empty() && renderer.writePng(snapshot_file))
    std::printf("%-9s last frame -> %s\n", "", snapshot_file.c_str());
  if (!keep) std::remove(video_file.c_str());
  return 0;
}
