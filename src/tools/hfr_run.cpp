// The scenario runner (DESIGN section 7): runs scenario files through the
// stack, in process (the same core objects as the nodelets, no ROS or LCM) or
// through the full ROS + LCM stack (roslaunch sim.launch inside scripts/netns),
// repeats them with seeds, writes the results and prints a summary table.
//
//   hfr_run --scenario FILE|DIR [--scenario ...] [--mode inprocess|stack]
//           [--seeds N] [--results FILE] [--render FILE.avi|DIR] [--config DIR]
//           [--quiet]
#include "human_friendly_robot/config/bridge_params_yaml.h"
#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/config/vpf_params_yaml.h"
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/renderer.h"
#include "human_friendly_robot/sim/simulator.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Options
{
  std::vector<std::string> scenarios;
  std::string mode = "inprocess";
  int seeds = 1;
  std::string results;
  std::string render;
  std::string config_dir = "config";
  bool quiet = false;
};

int usage(const char* why)
{
  std::fprintf(stderr,
               "%s\nusage: hfr_run --scenario FILE|DIR [--scenario ...] [--mode inprocess|stack] [--seeds N]\n"
               "               [--results FILE] [--render FILE.avi|DIR] [--config DIR] [--quiet]\n",
               why);
  return 2;
}

bool isDir(const std::string& p)
{
  struct stat st{};
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::vector<std::string> expand(const std::string& path)
{
  if (!isDir(path)) return {path};
  std::vector<std::string> files;
  if (DIR* d = opendir(path.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") files.push_back(path + "/" + n);
    }
    closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

YAML::Node loadYaml(const std::string& file)
{
  hfr::config::ReadErrors errors{file, {}};
  YAML::Node n = hfr::config::loadFile(file, errors);
  if (!errors.empty()) throw hfr::config::ConfigError(errors.items);
  return n;
}

/// The same config files the nodelets load, through the same loaders.
hfr::pipeline::PipelineParams loadParams(const std::string& dir)
{
  hfr::pipeline::PipelineParams p;
  p.robot = hfr::config::loadRobotConfig(loadYaml(dir + "/robot.yaml"), dir + "/robot.yaml");
  p.fusion = hfr::config::loadFusionParams(loadYaml(dir + "/fusion.yaml"), dir + "/fusion.yaml");
  p.vpf = hfr::config::loadVpfParams(loadYaml(dir + "/vpf.yaml"), dir + "/vpf.yaml", p.robot);
  hfr::config::ReadErrors errors{dir + "/bridge.yaml", {}};
  hfr::config::YamlReader top(loadYaml(dir + "/bridge.yaml"), "", errors);
  hfr::config::YamlReader b = top.child("bridge");
  hfr::config::read(b, p.bridge);
  if (!errors.empty()) throw hfr::config::ConfigError(errors.items);
  return p;
}

std::string readFile(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Full stack: roslaunch sim.launch in the private network namespace; the
/// simulator writes the results JSON. Needs the workspace sourced.
std::string runStack(const std::string& scenario_file, int seed, const std::string& render, std::string& error)
{
  char tmpl[] = "/tmp/hfr_run_XXXXXX";
  const std::string dir = mkdtemp(tmpl) ? tmpl : "/tmp";
  const std::string results = dir + "/results.json";
  std::string cmd = "\"${HFR_NETNS:-scripts/netns}\" roslaunch human_friendly_robot sim.launch scenario:=" +
                    scenario_file + " results:=" + results + " seed:=" + std::to_string(seed);
  if (!render.empty()) cmd += " video:=" + render;
  cmd += " > " + dir + "/roslaunch.log 2>&1";
  if (std::getenv("HFR_NETNS") && std::string(std::getenv("HFR_NETNS")) == "1")
    cmd = cmd.substr(cmd.find(' ') + 1);  // already inside the namespace
  const int rc = std::system(cmd.c_str());
  std::string json = readFile(results);
  if (json.empty()) error = "stack run failed (exit " + std::to_string(rc) + "), see " + dir + "/roslaunch.log";
  return json;
}

std::string field(const std::string& json, const std::string& key)
{
  const size_t k = json.find("\"" + key + "\": ");
  if (k == std::string::npos) return "";
  const size_t start = k + key.size() + 4;
  const size_t end = json.find_first_of(",}", start);
  return json.substr(start, end - start);
}

}  // namespace

int main(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--scenario") o.scenarios.push_back(value());
    else if (a == "--mode") o.mode = value();
    else if (a == "--seeds") o.seeds = std::atoi(value().c_str());
    else if (a == "--results") o.results = value();
    else if (a == "--render") o.render = value();
    else if (a == "--config") o.config_dir = value();
    else if (a == "--quiet") o.quiet = true;
    else return usage(("unknown argument " + a).c_str());
  }
  if (o.scenarios.empty()) return usage("no --scenario given");
  if (o.mode != "inprocess" && o.mode != "stack") return usage("--mode must be inprocess or stack");
  if (o.seeds < 1) return usage("--seeds must be >= 1");

  std::vector<std::string> files;
  for (const auto& s : o.scenarios)
    for (const auto& f : expand(s)) files.push_back(f);

  hfr::pipeline::PipelineParams params;
  std::vector<hfr::sim::Scenario> scenarios;
  try
  {
    params = loadParams(o.config_dir);
    for (const auto& f : files) scenarios.push_back(hfr::sim::loadScenario(f, params.robot.radius_m));
  }
  catch (const hfr::config::ConfigError& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }

  const size_t total = scenarios.size() * static_cast<size_t>(o.seeds);
  std::vector<std::string> jsons;
  int passed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("%-28s %5s %6s %8s %7s %7s %9s %8s  %s\n", "scenario", "seed", "goal", "time_s", "h_cont", "o_cont",
              "min_h_m", "near_s", "result");
  for (size_t k = 0; k < total; ++k)
  {
    hfr::sim::Scenario sc = scenarios[k / o.seeds];
    sc.seed += static_cast<int>(k % o.seeds);
    std::string json, error;
    const auto r0 = std::chrono::steady_clock::now();
    if (o.mode == "inprocess")
    {
      std::unique_ptr<hfr::sim::Renderer> renderer;
      hfr::pipeline::FrameObserver observer;
      if (!o.render.empty())
      {
        renderer = std::make_unique<hfr::sim::Renderer>(sc.world_size_m);
        const std::string video = isDir(o.render) ? o.render + "/" + sc.name + "_" + std::to_string(sc.seed) + ".avi"
                                                  : o.render;
        renderer->openVideo(video, 20.0);
        observer = [&](const hfr::sim::Simulator& sim, const hfr::pipeline::Pipeline& p) {
          renderer->render(sim, &p.fusion().perception);
          renderer->writeVideoFrame();
        };
      }
      hfr::sim::RunResult r = hfr::pipeline::runInProcess(sc, params, observer);
      r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      json = hfr::sim::toJson(r);
    }
    else
    {
      json = runStack(sc.source, sc.seed, o.render, error);
    }
    if (json.empty())
    {
      std::printf("%-28s %5d  %s\n", sc.name.c_str(), sc.seed, error.c_str());
      continue;
    }
    jsons.push_back(json);
    const bool ok = field(json, "passed") == "true";
    passed += ok;
    std::printf("%-28s %5d %6s %8s %7s %7s %9s %8s  %s\n", sc.name.c_str(), sc.seed,
                field(json, "reached_goal") == "true" ? "yes" : "no", field(json, "time_to_goal_s").c_str(),
                field(json, "human_contacts").c_str(), field(json, "obstacle_contacts").c_str(),
                field(json, "min_human_clearance_m").c_str(), field(json, "time_within_0_45m_of_human_s").c_str(),
                ok ? "passed" : "FAILED");
    if (!o.quiet)
    {
      const int width = 40;
      const int done = static_cast<int>(width * (k + 1) / total);
      std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(done, '#').c_str(), std::string(width - done, '.').c_str(),
                   k + 1, total);
      if (k + 1 == total) std::fprintf(stderr, "\n");
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.results.empty())
  {
    std::ofstream out(o.results);
    out << "[\n";
    for (size_t i = 0; i < jsons.size(); ++i) out << "  " << jsons[i] << (i + 1 < jsons.size() ? ",\n" : "\n");
    out << "]\n";
  }
  std::printf("%d passed, %zu failed (%s, %zu runs, %.2f s wall)\n", passed, total - passed, o.mode.c_str(), total,
              wall_s);
  return passed == static_cast<int>(total) ? 0 : 1;
}
