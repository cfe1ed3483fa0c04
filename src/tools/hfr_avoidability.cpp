// Could any drive have avoided each human contact? An oracle for the
// benchmark's zero-contact target (docs/benchmark.md, "Eleventh round").
//
//   hfr_avoidability --scenario FILE|DIR [--scenario ...] [--seeds N] [--config DIR]
//                    [--after S] [--beam N] [--clearance M] [--walker-truth] [--quiet]
//
// Runs each scenario in process as hfr_run does, keeping the last
// seconds of the world (people included) at every sensor frame. At each human
// contact the simulator counts, it goes back LEAD seconds and searches, with
// the world's future known (scripted people walk their paths, reactive ones
// answer the searched robot as they would the real one), for a drive that
// touches no person and nothing static from there until S seconds after the
// contact. Drives are wheel-speed targets held for 0.25 s and ramped within
// the drive's acceleration limit: either the controller's envelope (forward
// at 0, half or full vpf limits.max_speed_m_s, five yaw rates up to
// max_angular_speed_rad_s) or the drive's (each wheel at -max, -max/2, 0,
// max/2, max: reversing included). A beam search over those (states merged
// on a 3 cm / 5 deg / 1 rad/s grid, the beam cut to the ones farthest from
// people) finds an escape or does not: "none" is "none found", a lower bound
// on what is avoidable. Prints one line per contact: the shortest lead that
// had an escape for each envelope, how long the person had been within the
// sensors' 3 m, what the stack knew of them in the 0.5 s up to the
// controller's lead (a HUMAN zone's echo within 0.5 m of their body: H; one
// that arrived where the sonars saw free space, off wall lines, as the
// tracker takes them: A; a confident vpf/prediction track within 0.5 m,
// prediction on only: T), the robot's v/omega then and the commands the
// escapes begin with (drives that reach the same state are merged); then
// the counts. Two contacts that begin in the same frame are one line.
// --walker-truth runs the stack as hfr_run --walker-truth does.
// --clearance M (> 0) asks the same of every time someone comes within M of
// the robot (rim to body; gone again beyond M + 5 cm) instead of every
// contact, an escape keeping everyone beyond M: with 0.45, for the
// benchmark's time-within-0.45 m target.
#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/control/vpf_terms.h"
#include "human_friendly_robot/pipeline/inprocess.h"
#include "human_friendly_robot/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

namespace {

using hfr::Pose2;
using hfr::Vec2;
using hfr::sim::World;

constexpr double LEADS_S[] = {0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0};
constexpr double MAX_LEAD_S = 4.0;
constexpr double CHOICE_S = 0.25;   // a drive is held this long
constexpr double STEP_S = 0.025;    // integration and check step
// A gap at a check must exceed this: between checks people and robot close
// by up to (0.8 + 0.6) m/s * STEP_S.
constexpr double MARGIN_M = 0.035;
// --clearance: someone within M who has not been beyond M + this since is the same episode.
constexpr double RELEASE_M = 0.05;
constexpr double SENSOR_RANGE_M = 3.0;

// What the stack knew of a person at a frame (bits): a HUMAN zone's echo
// near them (hfr::pipeline::echoNearPerson()), one that arrived, a confident
// track near them (within hfr::pipeline::NEAR_PERSON_M as well).
constexpr char SEEN = 1, ARRIVED = 2, TRACKED = 4;

/// The world and the robot at one sensor frame.
struct Snapshot
{
  double t_s;
  Pose2 pose;
  double wheel_rad_s[2];  // left, right
  World world;
  std::vector<char> known;  // per person: SEEN | ARRIVED | TRACKED
};

/// SEEN | ARRIVED | TRACKED per person at this frame.
std::vector<char> knowledge(const hfr::sim::Simulator& sim, const hfr::pipeline::Pipeline& p, const Pose2& odom_origin)
{
  const std::vector<hfr::sim::HumanState>& humans = sim.world().humans();
  std::vector<char> known(humans.size(), 0);
  for (size_t i = 0; i < humans.size(); ++i)
  {
    const hfr::sim::HumanState& h = humans[i];
    for (const hfr::ZoneReport& z : p.fusion().perception.zones)
    {
      if (z.decision != hfr::ZoneClass::HUMAN || !hfr::pipeline::echoNearPerson(z, sim.robotPose(), h)) continue;
      known[i] |= SEEN;
      if (z.arrived && !z.planar) known[i] |= ARRIVED;
    }
    const hfr::control::WalkerTracker& tracker = p.vpf().walkers();
    for (const hfr::control::WalkerTrack& t : tracker.tracks())
      if (tracker.confident(t) &&
          (odom_origin.toParent(t.position_m) - h.position_m).norm() - h.radius_m <= hfr::pipeline::NEAR_PERSON_M)
        known[i] |= TRACKED;
  }
  return known;
}

struct Node
{
  Pose2 pose;
  double wheel_rad_s[2];
  World world;
  double gap_m;  // nearest person, now
  int first;     // index of its first drive
};

struct Drive
{
  double max_wheel_accel_rad_s2, wheel_radius_m, separation_m, robot_radius_m;
  double human_clearance_m;  // an escape keeps people beyond this (--clearance; 0: not touching)
};

struct Envelope
{
  const char* name;
  std::vector<std::pair<double, double>> targets;  // wheel speed targets [rad/s]
};

double nearestHuman(const World& w, const Vec2& c, double robot_radius_m)
{
  double g = std::numeric_limits<double>::infinity();
  for (const hfr::sim::HumanState& h : w.humans())
    g = std::min(g, (c - h.position_m).norm() - robot_radius_m - h.radius_m);
  return g;
}

double nearestStatic(const World& w, const Vec2& c, double robot_radius_m)
{
  double g = std::numeric_limits<double>::infinity();
  for (int i = 0; i < w.staticCount(); ++i) g = std::min(g, w.staticDistance(i, c) - robot_radius_m);
  return g;
}

/// Holds @p target for CHOICE_S from @p n; false when it touches something.
bool advance(Node& n, const std::pair<double, double>& target, const Drive& d)
{
  const double max_dw = d.max_wheel_accel_rad_s2 * STEP_S;
  for (double t = 0.0; t < CHOICE_S - 1e-9; t += STEP_S)
  {
    double mean[2];
    const double goal[2] = {target.first, target.second};
    for (int k = 0; k < 2; ++k)
    {
      const double before = n.wheel_rad_s[k];
      n.wheel_rad_s[k] = before + std::clamp(goal[k] - before, -max_dw, max_dw);
      mean[k] = 0.5 * (before + n.wheel_rad_s[k]);
    }
    const double v = 0.5 * d.wheel_radius_m * (mean[0] + mean[1]);
    const double w = d.wheel_radius_m * (mean[1] - mean[0]) / d.separation_m;
    const double th = n.pose.yaw_rad + 0.5 * w * STEP_S;
    n.pose.x_m += v * STEP_S * std::cos(th);
    n.pose.y_m += v * STEP_S * std::sin(th);
    n.pose.yaw_rad = hfr::wrapAngle(n.pose.yaw_rad + w * STEP_S);
    n.world.stepHumans(STEP_S, n.pose.position(), d.robot_radius_m);
    n.gap_m = nearestHuman(n.world, n.pose.position(), d.robot_radius_m);
    if (n.gap_m <= d.human_clearance_m + MARGIN_M ||
        nearestStatic(n.world, n.pose.position(), d.robot_radius_m) <= MARGIN_M)
      return false;
  }
  return true;
}

int64_t key(const Node& n)
{
  const int64_t x = std::llround(n.pose.x_m / 0.03), y = std::llround(n.pose.y_m / 0.03);
  const int64_t th = std::llround(n.pose.yaw_rad / (M_PI / 36.0));
  const int64_t l = std::llround(n.wheel_rad_s[0]), r = std::llround(n.wheel_rad_s[1]);
  return (((x * 4096 + y) * 128 + th) * 64 + l + 32) * 64 + r + 32;
}

/// Bit i set when some drive of @p env that begins with target i keeps
/// clear from @p from for @p duration_s; 0 when none does.
uint32_t escapes(const Snapshot& from, double duration_s, const Envelope& env, const Drive& d, size_t beam)
{
  std::vector<Node> layer{Node{from.pose, {from.wheel_rad_s[0], from.wheel_rad_s[1]}, from.world, 0.0, -1}};
  const int choices = static_cast<int>(std::ceil(duration_s / CHOICE_S - 1e-9));
  std::vector<Node> next;
  std::unordered_set<int64_t> seen;
  for (int c = 0; c < choices && !layer.empty(); ++c)
  {
    next.clear();
    seen.clear();
    for (const Node& n : layer)
      for (size_t i = 0; i < env.targets.size(); ++i)
      {
        Node m = n;
        if (c == 0) m.first = static_cast<int>(i);
        if (advance(m, env.targets[i], d) && seen.insert(key(m)).second) next.push_back(std::move(m));
      }
    if (next.size() > beam)
    {
      std::nth_element(next.begin(), next.begin() + static_cast<long>(beam), next.end(),
                       [](const Node& a, const Node& b) { return a.gap_m > b.gap_m; });
      next.erase(next.begin() + static_cast<long>(beam), next.end());
    }
    layer.swap(next);
  }
  uint32_t firsts = 0;
  for (const Node& n : layer) firsts |= 1u << n.first;
  return firsts;
}

struct Event
{
  std::string run;
  double t_s;
  int person;
  bool reactive;
  double robot_v_m_s;
  double in_range_s;
  double lead_s[2];  // per envelope: shortest lead with an escape, NaN for none
  char known;        // SEEN | ARRIVED | TRACKED over the 0.5 s up to the controller's lead
  uint32_t firsts;   // the controller's envelope: escapes begin with these drives (bits)
  double v_m_s, omega_rad_s;  // the robot's at that lead
};

}  // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> inputs;
  std::string config_dir = "config";
  int seeds = 1;
  double after_s = 2.0;
  size_t beam = 1500;
  double clearance_m = 0.0;
  bool quiet = false;
  bool walker_truth = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--scenario") inputs.push_back(value());
    else if (a == "--config") config_dir = value();
    else if (a == "--seeds") seeds = std::atoi(value().c_str());
    else if (a == "--after") after_s = std::atof(value().c_str());
    else if (a == "--beam") beam = static_cast<size_t>(std::atol(value().c_str()));
    else if (a == "--clearance") clearance_m = std::atof(value().c_str());
    else if (a == "--quiet") quiet = true;
    else if (a == "--walker-truth") walker_truth = true;
    else
    {
      std::fprintf(stderr, "unknown argument %s\nusage: hfr_avoidability --scenario FILE|DIR [--scenario ...] "
                           "[--seeds N] [--config DIR] [--after S] [--beam N] [--clearance M] [--walker-truth] "
                           "[--quiet]\n", a.c_str());
      return 2;
    }
  }
  if (inputs.empty() || seeds < 1 || !(after_s > 0.0) || beam < 1 || !(clearance_m >= 0.0 && clearance_m < 3.0))
  {
    std::fprintf(stderr, "need --scenario, --seeds >= 1, --after > 0, --beam >= 1 and --clearance in [0, 3) m\n");
    return 2;
  }
  std::vector<std::string> files;
  for (const std::string& in : inputs)
  {
    if (!std::filesystem::is_directory(in))
    {
      files.push_back(in);
      continue;
    }
    std::vector<std::string> dir;
    for (const auto& e : std::filesystem::directory_iterator(in))
      if (e.path().extension() == ".yaml") dir.push_back(e.path().string());
    std::sort(dir.begin(), dir.end());
    files.insert(files.end(), dir.begin(), dir.end());
  }

  hfr::pipeline::PipelineParams params;
  std::vector<hfr::sim::Scenario> scenarios;
  try
  {
    params = hfr::pipeline::loadPipelineParams(config_dir);
    if (walker_truth) params.walker_truth.source = hfr::pipeline::WalkerTruth::Source::ALL;
    if (walker_truth && !params.vpf.prediction.enabled)
    {
      std::fprintf(stderr, "--walker-truth needs vpf/prediction/enabled in %s/vpf.yaml\n", config_dir.c_str());
      return 2;
    }
    for (const auto& f : files) scenarios.push_back(hfr::sim::loadScenario(f, params.robot.radius_m));
  }
  catch (const hfr::config::ConfigError& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }

  const hfr::DriveConfig& dc = params.robot.drive;
  const Drive drive{dc.max_wheel_accel_rad_s2, dc.wheel_radius_m, dc.wheel_separation_m, params.robot.radius_m,
                    clearance_m};
  const char* what = clearance_m > 0.0 ? "times someone came within the clearance" : "human contacts";
  Envelope envs[2] = {{"controller", {}}, {"drive", {}}};
  const hfr::control::LimitParams& lim = params.vpf.limits;
  std::vector<std::pair<double, double>> ctrl_cmds;  // (v, omega) of envs[0]'s targets
  for (double v : {0.0, 0.5, 1.0})
    for (double w : {-1.0, -0.5, 0.0, 0.5, 1.0})
    {
      const double vv = v * lim.max_speed_m_s, ww = w * lim.max_angular_speed_rad_s;
      ctrl_cmds.emplace_back(vv, ww);
      const double half = 0.5 * ww * dc.wheel_separation_m;
      auto clamp = [&](double s) { return std::clamp(s, -dc.max_wheel_speed_rad_s, dc.max_wheel_speed_rad_s); };
      envs[0].targets.emplace_back(clamp((vv - half) / dc.wheel_radius_m), clamp((vv + half) / dc.wheel_radius_m));
    }
  for (double l : {-1.0, -0.5, 0.0, 0.5, 1.0})
    for (double r : {-1.0, -0.5, 0.0, 0.5, 1.0})
      envs[1].targets.emplace_back(l * dc.max_wheel_speed_rad_s, r * dc.max_wheel_speed_rad_s);

  std::vector<Event> events;
  int runs = 0;
  for (const hfr::sim::Scenario& base : scenarios)
    for (int s = 0; s < seeds; ++s)
    {
      hfr::sim::Scenario sc = base;
      sc.seed += s;
      ++runs;
      std::deque<Snapshot> past;
      std::vector<double> far_since_s(sc.humans.size(), 0.0);  // last frame each person was beyond sensor range
      std::vector<char> near(sc.humans.size(), 0);             // --clearance: within it, not yet released
      int contacts = 0;
      auto observer = [&](const hfr::sim::Simulator& sim, const hfr::pipeline::Pipeline& pipeline) {
        const double now_s = sim.timeS();
        const Pose2 pose = sim.robotPose();
        const double wheels[2] = {sim.robot().wheelSpeed(hfr::sim::Wheel::LEFT),
                                  sim.robot().wheelSpeed(hfr::sim::Wheel::RIGHT)};
        past.push_back(Snapshot{now_s, pose, {wheels[0], wheels[1]}, sim.world(),
                                knowledge(sim, pipeline, sc.robot_start)});
        while (!past.empty() && past.front().t_s < now_s - MAX_LEAD_S - 1e-6) past.pop_front();
        const World& w = sim.world();
        int nearest = -1;
        double nearest_gap = std::numeric_limits<double>::infinity();
        int came_near = -1;  // --clearance: the nearest of those who came within it this frame
        double came_gap = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < w.humans().size(); ++i)
        {
          const double d = (w.humans()[i].position_m - pose.position()).norm();
          if (d - drive.robot_radius_m > SENSOR_RANGE_M) far_since_s[i] = now_s;
          const double gap = d - drive.robot_radius_m - w.humans()[i].radius_m;
          if (gap < nearest_gap)
          {
            nearest_gap = gap;
            nearest = static_cast<int>(i);
          }
          if (!near[i] && gap <= clearance_m && gap < came_gap)
          {
            came_gap = gap;
            came_near = static_cast<int>(i);
          }
          near[i] = gap <= clearance_m || (near[i] && gap <= clearance_m + RELEASE_M);
        }
        if (clearance_m > 0.0)
        {
          if (came_near < 0) return;
          nearest = came_near;  // the episode is theirs, not someone's already near
        }
        else
        {
          if (sim.metrics().human_contacts <= contacts) return;
          contacts = sim.metrics().human_contacts;
        }
        const size_t who = static_cast<size_t>(nearest);
        Event e{sc.name + ":" + std::to_string(sc.seed), now_s, nearest, sc.humans[who].reactive,
                sim.robot().linearSpeed(), now_s - far_since_s[who], {std::nan(""), std::nan("")}, 0, 0, 0.0, 0.0};
        for (int k = 0; k < 2; ++k)
          for (double lead : LEADS_S)
          {
            // The frame nearest to lead before the contact (runs start at t = 0).
            const Snapshot* from = &past.front();
            for (const Snapshot& p : past)
              if (std::abs(p.t_s - (now_s - lead)) < std::abs(from->t_s - (now_s - lead))) from = &p;
            if (from->t_s > now_s - lead + 0.03) break;  // not that far into the run
            if (const uint32_t firsts = escapes(*from, now_s + after_s - from->t_s, envs[k], drive, beam))
            {
              e.lead_s[k] = now_s - from->t_s;
              if (k == 0)
              {
                e.firsts = firsts;
                const double r = drive.wheel_radius_m;
                e.v_m_s = 0.5 * r * (from->wheel_rad_s[0] + from->wheel_rad_s[1]);
                e.omega_rad_s = r * (from->wheel_rad_s[1] - from->wheel_rad_s[0]) / drive.separation_m;
              }
              break;
            }
          }
        if (!std::isnan(e.lead_s[0]))
          for (const Snapshot& p : past)
            if (p.t_s <= now_s - e.lead_s[0] + 1e-6 && p.t_s >= now_s - e.lead_s[0] - 0.5 - 1e-6)
              e.known |= p.known[who];
        if (!quiet)
        {
          std::printf("%-30s t %6.2f person %d%s v %+.2f in range %4.1f s  escape from:", e.run.c_str(), e.t_s,
                      e.person, e.reactive ? " (reactive)" : "", e.robot_v_m_s, e.in_range_s);
          for (int k = 0; k < 2; ++k)
            if (std::isnan(e.lead_s[k])) std::printf(" %s none", envs[k].name);
            else std::printf(" %s %.2f s", envs[k].name, e.lead_s[k]);
          std::printf("  knew %c%c%c", e.known & SEEN ? 'H' : '-', e.known & ARRIVED ? 'A' : '-',
                      e.known & TRACKED ? 'T' : '-');
          if (e.firsts)
          {
            // What the robot did at the controller's lead, and how the escapes begin (v/omega).
            std::printf("  was %.2f/%+.2f, escapes begin", e.v_m_s, e.omega_rad_s);
            for (size_t i = 0; i < ctrl_cmds.size(); ++i)
              if (e.firsts >> i & 1u) std::printf(" %.2f/%+.2f", ctrl_cmds[i].first, ctrl_cmds[i].second);
          }
          std::printf("\n");
          std::fflush(stdout);
        }
        events.push_back(e);
      };
      hfr::pipeline::runInProcess(sc, params, observer);
    }

  std::printf("%zu %s in %d runs; after each an escape must stay clear for %.1f s\n", events.size(), what, runs,
              after_s);
  if (clearance_m > 0.0) std::printf("clearance: %.2f m from every person\n", clearance_m);
  std::printf("%-12s", "lead <= s");
  for (double lead : LEADS_S) std::printf(" %6.2f", lead);
  std::printf("   none\n");
  for (int k = 0; k < 2; ++k)
  {
    std::printf("%-12s", envs[k].name);
    for (double lead : LEADS_S)
      std::printf(" %6ld", std::count_if(events.begin(), events.end(),
                                         [&](const Event& e) { return e.lead_s[k] <= lead + 0.03; }));
    std::printf(" %6ld\n", std::count_if(events.begin(), events.end(),
                                         [&](const Event& e) { return std::isnan(e.lead_s[k]); }));
  }
  auto avoidable = [&](char bit) {
    return std::count_if(events.begin(), events.end(),
                         [&](const Event& e) { return !std::isnan(e.lead_s[0]) && (e.known & bit); });
  };
  std::printf("avoidable in the controller's envelope: %ld; in the 0.5 s up to that lead the person was in a HUMAN "
              "zone %ld, by an arrived echo %ld, tracked %ld\n",
              std::count_if(events.begin(), events.end(), [](const Event& e) { return !std::isnan(e.lead_s[0]); }),
              avoidable(SEEN), avoidable(ARRIVED), avoidable(TRACKED));
  return 0;
}
