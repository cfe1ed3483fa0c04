// Seeded generator of varied scenarios for the benchmark (issue 7): writes N
// scenario YAML files (DESIGN section 5) into a folder. The same seed always
// gives the same files, so anyone can reproduce the benchmark table.
//
//   hfr_generate --seed S --count N --out DIR [--robot-radius R]
//
// Kinds, in turn: crossing, head_on, overtaking, corridor, standing,
// heat_decoy, crowd (1-5 people, some reactive), with random speeds
// (0.2-0.8 m/s), positions and sensor noise seeds. Every file is read back
// with the strict loader (sim::loadScenario), which also checks that the
// robot's start overlaps nothing; a draw that fails is redrawn.
#include "human_friendly_robot/config/yaml_reader.h"
#include "human_friendly_robot/sim/scenario.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Redraws allowed per file before giving up (a bug, not bad luck).
constexpr int MAX_DRAWS = 50;
// Humans start at least this far from the robot's start [m].
constexpr double HUMAN_START_CLEARANCE_M = 1.5;

const char* const KINDS[] = {"crossing", "head_on", "overtaking", "corridor", "standing", "heat_decoy", "crowd"};
constexpr int N_KINDS = sizeof(KINDS) / sizeof(KINDS[0]);

struct Human
{
  double x, y, radius, speed;
  std::vector<std::pair<double, double>> waypoints;
  bool loop = false;
  double pause_s = 0.0;
  bool reactive = false;
};

struct Draw
{
  std::string kind;
  double w = 8.0, h = 6.0;
  double sx = 1.0, sy = 3.0, syaw = 0.0, gx = 7.0, gy = 3.0;
  std::vector<Human> humans;
  std::vector<std::string> obstacles;  // YAML flow mappings
  std::vector<std::string> heat;       // YAML flow mappings
  double heat_trigger = 0.3;
  double pir_detection = 0.9;
};

class Gen
{
public:
  explicit Gen(uint32_t seed) : rng_(seed) {}
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int i(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool b(double p) { return u(0.0, 1.0) < p; }

private:
  std::mt19937 rng_;
};

std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

bool farFromStart(const Draw& d, double x, double y)
{
  return std::hypot(x - d.sx, y - d.sy) >= HUMAN_START_CLEARANCE_M;
}

void drawKind(Gen& g, Draw& d)
{
  d.sy = g.u(2.2, 3.8);
  d.gy = g.u(2.2, 3.8);
  d.sx = g.u(0.8, 1.3);
  d.gx = g.u(6.7, 7.2);
  d.syaw = g.u(-0.4, 0.4);
  auto speed = [&]() { return g.u(0.2, 0.8); };
  if (d.kind == "crossing")
  {
    const int n = g.i(1, 3);
    for (int k = 0; k < n; ++k)
    {
      const double x = g.u(2.5, 5.5);
      const bool up = g.b(0.5);
      Human hu{x, up ? 0.6 : 5.4, 0.25, speed(), {{x + g.u(-0.5, 0.5), up ? 5.4 : 0.6}}};
      hu.loop = g.b(0.5);
      hu.pause_s = hu.loop ? g.u(0.0, 2.0) : 0.0;
      hu.reactive = g.b(0.3);
      d.humans.push_back(hu);
    }
  }
  else if (d.kind == "head_on")
  {
    Human hu{g.u(6.0, 7.4), d.gy + g.u(-0.3, 0.3), 0.25, g.u(0.3, 0.7), {{g.u(0.5, 1.0), d.sy + g.u(-0.3, 0.3)}}};
    if (std::hypot(hu.x - d.gx, hu.y - d.gy) < 0.7) hu.x = d.gx - 0.8;
    hu.reactive = g.b(0.3);
    d.humans.push_back(hu);
  }
  else if (d.kind == "overtaking")
  {
    // A slower person ahead walking the same way, to a spot well clear of the
    // goal (a person standing at the goal makes it unreachable, not a test).
    const double end_y = d.gy + (g.b(0.5) ? 1.0 : -1.0) * g.u(1.5, 2.2);
    Human hu{g.u(2.6, 3.4), d.sy + g.u(-0.2, 0.2), 0.25, g.u(0.15, 0.35),
             {{7.6, std::min(std::max(end_y, 0.6), d.h - 0.6)}}};
    d.humans.push_back(hu);
  }
  else if (d.kind == "corridor")
  {
    d.w = 10.0;
    d.h = g.u(2.6, 3.4);
    d.sx = 1.0;
    d.gx = 9.0;
    d.sy = d.gy = 0.5 * d.h;
    d.syaw = 0.0;
    const bool same_way = g.b(0.3);
    if (same_way)
      d.humans.push_back(Human{g.u(3.0, 4.0), 0.5 * d.h, 0.25, g.u(0.15, 0.3), {{9.6, 0.5 * d.h}}});
    else  // head-on, from beyond the goal (at 9.2 the start was within 0.5 m of it: every draw was redrawn)
      d.humans.push_back(Human{9.6, 0.5 * d.h + g.u(-0.3, 0.3), 0.25, g.u(0.3, 0.7), {{0.6, 0.5 * d.h}}});
    if (g.b(0.5))
      d.obstacles.push_back("{type: box, center: [" + num(g.u(3.0, 6.0)) + ", 0.15], size: [" + num(g.u(0.6, 1.2)) +
                            ", 0.3]}");
  }
  else if (d.kind == "standing")
  {
    const int n = g.i(1, 2);
    for (int k = 0; k < n; ++k)
    {
      Human hu{g.u(3.0, 5.5), 0.5 * (d.sy + d.gy) + g.u(-0.8, 0.8), 0.25, 0.0, {}};
      if (k == 1)
      {
        hu.speed = g.u(0.3, 0.6);
        hu.waypoints = {{hu.x + g.u(-0.5, 0.5), hu.y + (g.b(0.5) ? 1.5 : -1.5)}};
        hu.loop = true;
        hu.pause_s = g.u(2.0, 5.0);
      }
      d.humans.push_back(hu);
    }
  }
  else if (d.kind == "heat_decoy")
  {
    const int n = g.i(1, 3);
    for (int k = 0; k < n; ++k)
    {
      const double x = g.u(2.5, 5.5);
      const double side = g.b(0.5) ? 1.0 : -1.0;
      const double y = 0.5 * (d.sy + d.gy) + side * g.u(0.9, 1.6);
      const double r = g.u(0.1, 0.2);
      d.obstacles.push_back("{type: circle, center: [" + num(x) + ", " + num(y) + "], radius: " + num(r) + "}");
      d.heat.push_back("{center: [" + num(x) + ", " + num(y) + "], radius: " + num(r) + "}");
    }
    d.heat_trigger = g.u(0.1, 0.5);
    if (g.b(0.3))
    {
      const double x = g.u(3.0, 5.0);
      d.humans.push_back(Human{x, 5.4, 0.25, speed(), {{x, 0.6}}, true, 1.0});
    }
  }
  else  // crowd: 1-5 people on random loops, some reactive
  {
    const int n = g.i(1, 5);
    for (int k = 0; k < n; ++k)
    {
      Human hu{g.u(2.0, 6.5), g.u(0.6, 5.4), 0.25, speed(), {}};
      const int wps = g.i(1, 3);
      for (int j = 0; j < wps; ++j) hu.waypoints.push_back({g.u(0.6, 7.4), g.u(0.6, 5.4)});
      hu.loop = true;
      hu.pause_s = g.b(0.3) ? g.u(0.5, 3.0) : 0.0;
      hu.reactive = g.b(0.5);
      d.humans.push_back(hu);
    }
  }
  if (g.b(0.1)) d.pir_detection = g.u(0.5, 0.9);  // a weak PIR now and then
}

std::string toYaml(const Draw& d, const std::string& name, int seed)
{
  std::ostringstream y;
  y << "# Generated by hfr_generate (kind " << d.kind << "); do not edit by hand.\n";
  y << "name: " << name << "\n";
  y << "description: generated " << d.kind << " scenario\n";
  y << "duration_s: 60\n";
  y << "seed: " << seed << "\n";
  y << "world:\n  size: [" << num(d.w) << ", " << num(d.h) << "]\n";
  y << "obstacles:" << (d.obstacles.empty() ? " []\n" : "\n");
  for (const std::string& o : d.obstacles) y << "  - " << o << "\n";
  y << "heat_sources:" << (d.heat.empty() ? " []\n" : "\n");
  for (const std::string& h : d.heat) y << "  - " << h << "\n";
  y << "humans:" << (d.humans.empty() ? " []\n" : "\n");
  for (const Human& h : d.humans)
  {
    y << "  - start: [" << num(h.x) << ", " << num(h.y) << "]\n";
    y << "    radius: " << num(h.radius) << "\n";
    y << "    speed: " << num(h.speed) << "\n";
    y << "    waypoints: [";
    for (size_t k = 0; k < h.waypoints.size(); ++k)
      y << (k ? ", " : "") << "[" << num(h.waypoints[k].first) << ", " << num(h.waypoints[k].second) << "]";
    y << "]\n";
    y << "    loop: " << (h.loop ? "true" : "false") << "\n";
    y << "    pause_s: " << num(h.pause_s) << "\n";
    y << "    reactive: " << (h.reactive ? "true" : "false") << "\n";
  }
  y << "robot:\n  start: [" << num(d.sx) << ", " << num(d.sy) << ", " << num(d.syaw) << "]\n";
  y << "goal: [" << num(d.gx) << ", " << num(d.gy) << "]\n";
  y << "sensors:\n  pir:\n    detection_probability: " << num(d.pir_detection)
    << "\n    heat_trigger_probability: " << num(d.heat_trigger) << "\n";
  y << "expect:\n  reach_goal: true\n  max_time_s: 60\n  human_contacts: 0\n  max_obstacle_contacts: 0\n";
  return y.str();
}

bool humansClearOfStart(const Draw& d)
{
  for (const Human& h : d.humans)
    if (!farFromStart(d, h.x, h.y) || std::hypot(h.x - d.gx, h.y - d.gy) < 0.5) return false;
  return true;
}

int usage(const char* why)
{
  std::fprintf(stderr, "%s\nusage: hfr_generate --seed S --count N --out DIR [--robot-radius R]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv)
{
  long seed = -1, count = -1;
  std::string out;
  double robot_radius_m = hfr::RobotConfig().radius_m;
  for (int k = 1; k < argc; ++k)
  {
    const std::string a = argv[k];
    auto value = [&]() -> std::string { return k + 1 < argc ? argv[++k] : ""; };
    if (a == "--seed") seed = std::atol(value().c_str());
    else if (a == "--count") count = std::atol(value().c_str());
    else if (a == "--out") out = value();
    else if (a == "--robot-radius") robot_radius_m = std::atof(value().c_str());
    else return usage(("unknown argument " + a).c_str());
  }
  if (seed < 0) return usage("--seed must be given and >= 0");
  if (count < 1) return usage("--count must be >= 1");
  if (out.empty()) return usage("--out must be given");
  mkdir(out.c_str(), 0755);  // an existing folder is fine

  Gen g(static_cast<uint32_t>(seed));
  for (long n = 0; n < count; ++n)
  {
    const std::string kind = KINDS[n % N_KINDS];
    char name[64];
    std::snprintf(name, sizeof(name), "gen_%04ld_%s", n, kind.c_str());
    const std::string file = out + "/" + name + ".yaml";
    bool ok = false;
    std::string last_error;
    for (int attempt = 0; attempt < MAX_DRAWS && !ok; ++attempt)
    {
      Draw d;
      d.kind = kind;
      drawKind(g, d);
      if (!humansClearOfStart(d)) continue;
      {
        std::ofstream f(file);
        f << toYaml(d, name, static_cast<int>(seed * 1000 + n));
        if (!f) return usage(("cannot write " + file).c_str());
      }
      try
      {
        hfr::sim::loadScenario(file, robot_radius_m);  // the strict loader, incl. the start check
        ok = true;
      }
      catch (const hfr::config::ConfigError& e)
      {
        last_error = e.what();
      }
    }
    if (!ok)
    {
      std::fprintf(stderr, "hfr_generate: no valid draw for %s after %d tries: %s\n", file.c_str(), MAX_DRAWS,
                   last_error.c_str());
      return 1;
    }
  }
  std::printf("hfr_generate: wrote %ld scenarios (seed %ld) to %s\n", count, seed, out.c_str());
  return 0;
}
