// The scenario runner (DESIGN section 7): runs scenario files through the
// stack, in process (the same core objects as the nodelets, no ROS or LCM) or
// through the full ROS + LCM stack (roslaunch sim.launch inside scripts/netns),
// repeats them with seeds, writes the results and prints a summary table.
//
//   hfr_run --scenario FILE|DIR [--scenario ...] [--mode inprocess|stack]
//           [--controller vpf|vpf_no_priority|apf] [--seeds N] [--results FILE]
//           [--render FILE.avi|DIR] [--trace FILE.csv] [--config DIR] [--quiet] [--summary-only]
//           [--walker-truth[=all|seen|trackable|matched|matched-velocity|matched-state|future|future-seen]]
//           [--walker-truth-delay S] [--walker-truth-known S] [--side-truth]
//
// --trace (in process) writes one CSV row per sensor frame: the ground truth
// (robot pose, human positions), fusion's zone decisions (one letter per zone:
// F free, O object, H human, S human by the still-person memory, U unknown;
// lower case = no echo in the zone), the echoes that moved (m, see
// evidence::MotionCue), the nearest human and obstacle, and the command with
// the controller's case and the governor's speed cap (99 = none) and its
// cause, the velocity terms V_a, V_rephuman, V_roth and V_sum in the robot
// frame ("x y" each), whether the stuck escape runs (1/0), whether the
// walker prediction dodges (1/0), how many standing bodies it keeps clear
// of (PredictionParams::standing_range_m), the confident walkers it tracks (world
// frame, "x y vx vy" each; under --walker-truth the walkers it was given),
// per zone whether its echo arrived where the sonars saw free space (a),
// lies on a line with its neighbours (p), both (b)
// or neither (.): the tracker takes the HUMAN echoes not marked p or b (with
// vpf/prediction/arrived_only only those marked a); and all of
// the tracker's tracks ("x y vx vy age_s fit_rms_m confident" each; fit_rms_m
// -1 before the first fit).
//
// --walker-truth (in process, vpf/prediction enabled) gives the walker
// prediction the simulator's people instead of its tracker's estimates: all
// of them, those a HUMAN zone's echo saw lately (seen) or only by the echoes
// the tracker takes (trackable), after --walker-truth-delay S [s] of sightings;
// or the tracker's own confident tracks near a person, without its false
// tracks (matched), also with the person's true velocity (matched-velocity)
// or position and velocity (matched-state), one frame late; or every person
// with the path they will walk over the prediction's horizon (future; the
// simulator's for --walker-truth-known S [s], default all of it, then at
// their last velocity), which tells what the dodge could do with prediction
// no tracker can give; future-seen gives those paths only for the people
// seen gives.
//
// --side-truth (in process) chooses the side V_rot turns round an obstacle by
// the bearing of the simulator's person nearest its echo (within 0.8 m)
// instead of the echo's, which is its sonar's axis: what knowing where in a
// cone a person who stands is would give.
//
// --controller picks the benchmark baseline in process (the nodelets always
// run the VPF): vpf = the paper's VPF with human priority (config/vpf.yaml),
// vpf_no_priority = the same with vpf.human_priority false, apf = a plain
// Khatib potential field (control::ApfController, default ApfParams).
// After the table it prints aggregate metrics over all runs, including
// detection precision/recall of fusion, PIR alone and sonar alone.
#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/renderer.h"
#include "human_friendly_robot/sim/simulator.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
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
  std::string trace;
  std::string config_dir = "config";
  std::string controller = "vpf";
  bool quiet = false;
  bool summary_only = false;
  hfr::pipeline::WalkerTruth walker_truth;
};

/// Sums over all runs for the aggregate summary.
struct Totals
{
  int runs = 0;
  int reached = 0;
  int human_contacts = 0;
  int human_contacts_by_robot = 0;
  int obstacle_contacts = 0;
  int runs_with_human_contact = 0;
  double min_human_clearance_m = std::numeric_limits<double>::infinity();
  double sum_min_human_clearance_m = 0.0;
  int runs_with_human = 0;
  double near_s = 0.0;
  double sim_s = 0.0;
  double sum_time_to_goal_s = 0.0;
  int stalls = 0;  ///< runs with a stall longer than STALL_S
  hfr::sim::DetectionCounts fusion, pir, sonar;
};

// A stall longer than this before the goal counts in the summary [s].
constexpr double STALL_S = 3.0;

double precision(const hfr::sim::DetectionCounts& d)
{
  return d.tp + d.fp > 0 ? static_cast<double>(d.tp) / static_cast<double>(d.tp + d.fp) : 0.0;
}

double recall(const hfr::sim::DetectionCounts& d)
{
  return d.tp + d.fn > 0 ? static_cast<double>(d.tp) / static_cast<double>(d.tp + d.fn) : 0.0;
}

void addCounts(hfr::sim::DetectionCounts& to, const hfr::sim::DetectionCounts& from)
{
  to.zone_frames += from.zone_frames;
  to.tp += from.tp;
  to.fp += from.fp;
  to.fn += from.fn;
  to.tn += from.tn;
}

std::string countsJson(const hfr::sim::DetectionCounts& d)
{
  char buf[160];
  std::snprintf(buf, sizeof(buf), "{\"zone_frames\": %lld, \"tp\": %lld, \"fp\": %lld, \"fn\": %lld, \"tn\": %lld}",
                static_cast<long long>(d.zone_frames), static_cast<long long>(d.tp), static_cast<long long>(d.fp),
                static_cast<long long>(d.fn), static_cast<long long>(d.tn));
  return buf;
}

char zoneLetter(const hfr::ZoneReport& z)
{
  const bool echo = std::isfinite(z.range_m);
  switch (z.decision)
  {
    case hfr::ZoneClass::FREE: return echo ? 'F' : 'f';
    case hfr::ZoneClass::OBJECT: return echo ? 'O' : 'o';
    case hfr::ZoneClass::HUMAN: return z.still_person ? 'S' : (echo ? 'H' : 'h');  // S: fusion's still-person memory
    default: return echo ? 'U' : 'u';
  }
}

/// One --trace row: what the world was, what fusion saw and what the controller did.
void writeTraceRow(std::ostream& out, const hfr::sim::Scenario& sc, const hfr::sim::Simulator& sim,
                   const hfr::pipeline::Pipeline& p)
{
  const hfr::Perception& per = p.fusion().perception;
  const hfr::control::VpfOutput& c = p.control();
  std::string zones, moving;
  for (const hfr::ZoneReport& z : per.zones) zones += zoneLetter(z);
  for (const hfr::evidence::ZoneEvidence& z : p.fusion().zones) moving += z.moving_echo ? 'm' : '.';
  auto nearest = [](const hfr::Nearest& n) {
    char buf[48];
    if (n.valid) std::snprintf(buf, sizeof(buf), "%.3f,%.3f", n.range_m, n.bearing_rad);
    else std::snprintf(buf, sizeof(buf), ",");
    return std::string(buf);
  };
  char head[160];
  const hfr::Pose2& pose = sim.robotPose();
  std::snprintf(head, sizeof(head), "%s,%d,%.3f,%.3f,%.3f,%.4f,", sc.name.c_str(), sc.seed, sim.timeS(), pose.x_m,
                pose.y_m, pose.yaw_rad);
  static const char* const CAUSES[] = {"", "human", "unknown", "obstacle", "human_stop"};
  const auto cause = static_cast<unsigned>(c.speed_cap.cause);
  char cmd[128];
  std::snprintf(cmd, sizeof(cmd), "%.3f,%.3f,%s,%s,%.3f,%s", c.v_m_s, c.omega_rad_s, hfr::control::toString(c.vpf_case),
                hfr::control::toString(c.status), std::min(c.speed_cap.max_forward_m_s, 99.0),
                cause < std::size(CAUSES) ? CAUSES[cause] : "?");
  std::string humans;
  for (const hfr::sim::HumanState& h : sim.world().humans())
  {
    char buf[48];
    std::snprintf(buf, sizeof(buf), "%s%.3f %.3f", humans.empty() ? "" : " ", h.position_m.x(), h.position_m.y());
    humans += buf;
  }
  // Velocity terms in the robot frame: V_a, V_rephuman, V_roth, V_sum (eq. 7-11).
  std::string terms;
  for (const hfr::Vec2& v : {c.terms.v_a, c.terms.v_rep_human, c.terms.v_rot_human, c.terms.v_sum})
  {
    char buf[48];
    std::snprintf(buf, sizeof(buf), ",%.3f %.3f", v.x(), v.y());
    terms += buf;
  }
  // Walkers followed for vpf/prediction, in the world frame: x y vx vy each
  // (under --walker-truth those it was given). And every track, with its
  // age, its fit's residual and whether it is believed.
  std::string walkers, tracks;
  auto addWalker = [&](const hfr::control::WalkerTrack& t) {
    const hfr::Vec2 w = sc.robot_start.toParent(t.position_m);
    const hfr::Vec2 v = sc.robot_start.rotateToParent(t.velocity_m_s);
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%s%.2f %.2f %.2f %.2f", walkers.empty() ? "" : " ", w.x(), w.y(), v.x(), v.y());
    walkers += buf;
  };
  const std::vector<hfr::control::WalkerTrack>* given = p.vpf().walkerOverride();
  if (given)
    for (const hfr::control::WalkerTrack& t : *given) addWalker(t);
  const hfr::control::WalkerTracker& tracker = p.vpf().walkers();
  for (const hfr::control::WalkerTrack& t : tracker.tracks())
  {
    const hfr::Vec2 w = sc.robot_start.toParent(t.position_m);
    const hfr::Vec2 v = sc.robot_start.rotateToParent(t.velocity_m_s);
    const bool confident = tracker.confident(t);
    char buf[96];
    if (confident && !given) addWalker(t);
    std::snprintf(buf, sizeof(buf), "%s%.2f %.2f %.2f %.2f %.2f %.4f %d", tracks.empty() ? "" : " ", w.x(), w.y(),
                  v.x(), v.y(), t.last_s - t.first_s, std::isfinite(t.fit_rms_m) ? t.fit_rms_m : -1.0,
                  confident ? 1 : 0);
    tracks += buf;
  }
  std::string flags;
  for (const hfr::ZoneReport& z : per.zones) flags += z.arrived ? (z.planar ? 'b' : 'a') : (z.planar ? 'p' : '.');
  out << head << zones << ',' << moving << ',' << nearest(per.nearest_human) << ',' << nearest(per.nearest_obstacle)
      << ',' << cmd << ',' << humans << terms << ',' << (c.escaping ? 1 : 0) << ',' << (c.dodging ? 1 : 0) << ','
      << c.standing_bodies << ',' << walkers << ',' << flags << ',' << tracks << ',' << (c.following ? 1 : 0) << '\n';
}

int usage(const char* why)
{
  std::fprintf(stderr,
               "%s\nusage: hfr_run --scenario FILE|DIR [--scenario ...] [--mode inprocess|stack] [--seeds N]\n"
               "               [--controller vpf|vpf_no_priority|apf] [--results FILE] [--render FILE.avi|DIR]\n"
               "               [--trace FILE.csv] [--config DIR] [--quiet] [--summary-only]\n"
               "               [--walker-truth[=all|seen|trackable|matched|matched-velocity|matched-state|future|future-seen]]\n"
               "               [--walker-truth-delay S] [--walker-truth-known S] [--side-truth]\n"
               "--walker-truth: in process, vpf/prediction gets the simulator's people instead of its tracker's\n"
               "estimates (all, those fusion saw as HUMAN, those by arrived echoes off wall lines), or its\n"
               "tracker's tracks near a person (matched), with their velocity or position too from the simulator,\n"
               "or every person with the path they will walk (future; known for S s, then constant velocity),\n"
               "or only those fusion saw as HUMAN with theirs (future-seen)\n"
               "--side-truth: in process, V_rot turns round the obstacle by the bearing of the simulator's\n"
               "person nearest its echo, not the echo's (its sonar's axis)\n",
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

std::string readFile(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Full stack: roslaunch sim.launch in the private network namespace; the
/// simulator writes the results JSON. Needs the workspace sourced.
std::string runStack(const std::string& scenario_file, int seed, const std::string& render,
                     const std::string& config_dir, std::string& error)
{
  char tmpl[] = "/tmp/hfr_run_XXXXXX";
  const std::string dir = mkdtemp(tmpl) ? tmpl : "/tmp";
  const std::string results = dir + "/results.json";
  // roslaunch starts the simulator in ROS_HOME: relative paths would not resolve there.
  std::string cmd = "\"${HFR_NETNS:-scripts/netns}\" roslaunch human_friendly_robot sim.launch scenario:=" +
                    std::filesystem::absolute(scenario_file).string() + " results:=" + results +
                    " seed:=" + std::to_string(seed);
  // The same config files as in process (--config), not the package's.
  for (const char* name : {"robot", "bridge", "fusion", "vpf"})
    cmd += std::string(" ") + name + "_config:=" +
           std::filesystem::absolute(config_dir + "/" + name + ".yaml").string();
  if (!render.empty()) cmd += " video:=" + std::filesystem::absolute(render).string();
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
    else if (a == "--trace") o.trace = value();
    else if (a == "--config") o.config_dir = value();
    else if (a == "--quiet") o.quiet = true;
    else if (a == "--summary-only") o.summary_only = o.quiet = true;
    else if (a == "--walker-truth" || a.rfind("--walker-truth=", 0) == 0)
    {
      using Source = hfr::pipeline::WalkerTruth::Source;
      const std::string from = a == "--walker-truth" ? "all" : a.substr(a.find('=') + 1);
      if (from == "all") o.walker_truth.source = Source::ALL;
      else if (from == "seen") o.walker_truth.source = Source::SEEN;
      else if (from == "trackable") o.walker_truth.source = Source::TRACKABLE;
      else if (from == "matched") o.walker_truth.source = Source::MATCHED;
      else if (from == "matched-velocity") o.walker_truth.source = Source::MATCHED_VELOCITY;
      else if (from == "matched-state") o.walker_truth.source = Source::MATCHED_STATE;
      else if (from == "future") o.walker_truth.source = Source::FUTURE;
      else if (from == "future-seen") o.walker_truth.source = Source::FUTURE_SEEN;
      else return usage("--walker-truth=all|seen|trackable|matched|matched-velocity|matched-state|future|future-seen");
    }
    else if (a == "--side-truth") o.walker_truth.obstacle_side = true;
    else if (a == "--walker-truth-delay" || a == "--walker-truth-known")
    {
      const std::string v = value();
      char* end = nullptr;
      (a == "--walker-truth-delay" ? o.walker_truth.delay_s : o.walker_truth.known_s) = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0') return usage((a + ": not a number of seconds: " + v).c_str());
    }
    else if (a == "--controller") o.controller = value();
    else return usage(("unknown argument " + a).c_str());
  }
  if (o.scenarios.empty()) return usage("no --scenario given");
  if (o.mode != "inprocess" && o.mode != "stack") return usage("--mode must be inprocess or stack");
  if (o.seeds < 1) return usage("--seeds must be >= 1");
  if (o.controller != "vpf" && o.controller != "vpf_no_priority" && o.controller != "apf")
    return usage("--controller must be vpf, vpf_no_priority or apf");
  if (o.mode == "stack" && o.controller != "vpf") return usage("--controller: the stack always runs the VPF");
  if (o.mode == "stack" && !o.trace.empty()) return usage("--trace works in process only");
  const bool walker_truth = o.walker_truth.source != hfr::pipeline::WalkerTruth::Source::TRACKER;
  if (o.mode == "stack" && walker_truth) return usage("--walker-truth works in process only");
  if (o.mode == "stack" && o.walker_truth.obstacle_side) return usage("--side-truth works in process only");
  if (const std::vector<std::string> e = o.walker_truth.validate(); !e.empty()) return usage(e.front().c_str());

  std::vector<std::string> files;
  for (const auto& s : o.scenarios)
    for (const auto& f : expand(s)) files.push_back(f);

  hfr::pipeline::PipelineParams params;
  std::vector<hfr::sim::Scenario> scenarios;
  try
  {
    params = hfr::pipeline::loadPipelineParams(o.config_dir);
    if (o.controller == "vpf_no_priority") params.vpf.human_priority = false;
    if (o.controller == "apf") params.controller = hfr::pipeline::ControllerKind::APF;
    params.walker_truth = o.walker_truth;
    if (walker_truth && !params.vpf.prediction.enabled)
    {
      std::fprintf(stderr, "--walker-truth needs vpf/prediction/enabled in %s/vpf.yaml\n", o.config_dir.c_str());
      return 2;
    }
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
  Totals tot;
  std::unique_ptr<std::ofstream> trace;
  if (!o.trace.empty())
  {
    trace = std::make_unique<std::ofstream>(o.trace);
    if (!*trace)
    {
      std::fprintf(stderr, "cannot write --trace file %s\n", o.trace.c_str());
      return 2;
    }
    *trace << "scenario,seed,t_s,x_m,y_m,yaw_rad,zones,moving,human_r_m,human_b_rad,obstacle_r_m,obstacle_b_rad,"
              "v_m_s,omega_rad_s,case,status,cap_m_s,cap_cause,humans_xy_m,v_a,v_rep_human,v_rot_human,v_sum,escaping,"
              "dodging,standing,walkers_xy_v,arrived_planar,tracks,following\n";
  }
  if (!o.summary_only)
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
      if (!o.render.empty())
      {
        renderer = std::make_unique<hfr::sim::Renderer>(sc.world_size_m);
        const std::string video = isDir(o.render) ? o.render + "/" + sc.name + "_" + std::to_string(sc.seed) + ".avi"
                                                  : o.render;
        renderer->openVideo(video, 20.0);
      }
      hfr::pipeline::FrameObserver observer;
      if (renderer || trace)
        observer = [&](const hfr::sim::Simulator& sim, const hfr::pipeline::Pipeline& p) {
          if (renderer)
          {
            renderer->render(sim, &p.fusion().perception);
            renderer->writeVideoFrame();
          }
          if (trace) writeTraceRow(*trace, sc, sim, p);
        };
      hfr::pipeline::SingleSensorDetection single;
      hfr::sim::RunResult r = hfr::pipeline::runInProcess(sc, params, observer, &single);
      r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      json = hfr::sim::toJson(r);
      // Extra keys beyond DESIGN section 6: the controller and the single-sensor detectors.
      const size_t close = json.rfind('}');
      if (close != std::string::npos)
        json.insert(close, ", \"controller\": \"" + o.controller + "\", \"detection_pir_only\": " +
                               countsJson(single.pir_only) + ", \"detection_sonar_only\": " +
                               countsJson(single.sonar_only));
      const hfr::sim::RunMetrics& m = r.metrics;
      ++tot.runs;
      tot.reached += m.reached_goal;
      tot.human_contacts += m.human_contacts;
      tot.human_contacts_by_robot += m.human_contacts_by_robot;
      tot.obstacle_contacts += m.obstacle_contacts;
      tot.runs_with_human_contact += m.human_contacts > 0;
      if (std::isfinite(m.min_human_clearance_m))
      {
        tot.min_human_clearance_m = std::min(tot.min_human_clearance_m, m.min_human_clearance_m);
        tot.sum_min_human_clearance_m += m.min_human_clearance_m;
        ++tot.runs_with_human;
      }
      tot.near_s += m.time_within_0_45m_of_human_s;
      tot.sim_s += m.sim_time_s;
      if (m.reached_goal) tot.sum_time_to_goal_s += m.time_to_goal_s;
      tot.stalls += m.max_stall_s > STALL_S;
      if (r.detection) addCounts(tot.fusion, *r.detection);
      addCounts(tot.pir, single.pir_only);
      addCounts(tot.sonar, single.sonar_only);
    }
    else
    {
      json = runStack(sc.source, sc.seed, o.render, o.config_dir, error);
    }
    if (json.empty())
    {
      std::printf("%-28s %5d  %s\n", sc.name.c_str(), sc.seed, error.c_str());
      continue;
    }
    jsons.push_back(json);
    const bool ok = field(json, "passed") == "true";
    passed += ok;
    if (!o.summary_only)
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
  if (tot.runs > 0)
  {
    std::printf("summary (%s, %d runs): success %.3f, human contacts %d (in %d runs; %d driven into by the robot),\n"
                "  obstacle contacts %d,",
                o.controller.c_str(), tot.runs, static_cast<double>(tot.reached) / tot.runs, tot.human_contacts,
                tot.runs_with_human_contact, tot.human_contacts_by_robot, tot.obstacle_contacts);
    std::printf(" min human clearance %.3f m (mean of per-run minima %.3f m), time within 0.45 m %.2f %%,\n",
                std::isfinite(tot.min_human_clearance_m) ? tot.min_human_clearance_m : 0.0,
                tot.runs_with_human > 0 ? tot.sum_min_human_clearance_m / tot.runs_with_human : 0.0,
                tot.sim_s > 0.0 ? 100.0 * tot.near_s / tot.sim_s : 0.0);
    std::printf("  mean time to goal %.2f s, runs with a stall > %.0f s: %d\n",
                tot.reached > 0 ? tot.sum_time_to_goal_s / tot.reached : 0.0, STALL_S, tot.stalls);
    std::printf("  detection precision/recall: fusion %.3f/%.3f, PIR alone %.3f/%.3f, sonar alone %.3f/%.3f\n",
                precision(tot.fusion), recall(tot.fusion), precision(tot.pir), recall(tot.pir), precision(tot.sonar),
                recall(tot.sonar));
  }
  std::printf("%d passed, %zu failed (%s, %zu runs, %.2f s wall)\n", passed, total - passed, o.mode.c_str(), total,
              wall_s);
  return passed == static_cast<int>(total) ? 0 : 1;
}
