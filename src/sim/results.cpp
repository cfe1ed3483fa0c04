#include "human_friendly_robot/sim/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace hfr::sim {

namespace {

std::string num(double v)
{
  if (!std::isfinite(v)) return "null";
  if (v == 0.0) return "0";  // also folds -0
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string quote(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    switch (c)
    {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        }
        else
          out += c;
    }
  }
  return out + "\"";
}

std::string fixed2(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

}  // namespace

void DetectionCounts::add(bool human_present, bool decided_human)
{
  ++zone_frames;
  if (human_present)
    ++(decided_human ? tp : fn);
  else
    ++(decided_human ? fp : tn);
}

LatencyStats latencyStats(std::vector<double> samples_ms)
{
  LatencyStats s;
  if (samples_ms.empty()) return s;
  std::sort(samples_ms.begin(), samples_ms.end());
  auto rank = [&samples_ms](double q) {
    const size_t n = samples_ms.size();
    const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(n)));
    return samples_ms[std::min(n - 1, k == 0 ? 0 : k - 1)];
  };
  s.p50_ms = rank(0.50);
  s.p99_ms = rank(0.99);
  s.max_ms = samples_ms.back();
  return s;
}

std::vector<std::string> checkExpectations(const ExpectSpec& x, const RunMetrics& m)
{
  std::vector<std::string> f;
  if (x.reach_goal && !m.reached_goal)
    f.push_back("reach_goal: the goal was not reached (closest " + fixed2(m.min_goal_distance_m) + " m)");
  if (x.max_time_s && m.reached_goal && m.time_to_goal_s > *x.max_time_s)
    f.push_back("max_time_s: reached after " + fixed2(m.time_to_goal_s) + " s > " + fixed2(*x.max_time_s) +
                " s (over by " + fixed2(m.time_to_goal_s - *x.max_time_s) + " s)");
  if (x.human_contacts && m.human_contacts > *x.human_contacts)
    f.push_back("human_contacts: " + std::to_string(m.human_contacts) + " > " + std::to_string(*x.human_contacts));
  if (x.min_human_clearance_m && m.min_human_clearance_m < *x.min_human_clearance_m)
    f.push_back("min_human_clearance_m: " + fixed2(m.min_human_clearance_m) + " m < " +
                fixed2(*x.min_human_clearance_m) + " m (short by " +
                fixed2(*x.min_human_clearance_m - m.min_human_clearance_m) + " m)");
  if (x.max_obstacle_contacts && m.obstacle_contacts > *x.max_obstacle_contacts)
    f.push_back("max_obstacle_contacts: " + std::to_string(m.obstacle_contacts) + " > " +
                std::to_string(*x.max_obstacle_contacts));
  if (x.min_obstacle_clearance_m && m.min_obstacle_clearance_m < *x.min_obstacle_clearance_m)
    f.push_back("min_obstacle_clearance_m: " + fixed2(m.min_obstacle_clearance_m) + " m < " +
                fixed2(*x.min_obstacle_clearance_m) + " m (short by " +
                fixed2(*x.min_obstacle_clearance_m - m.min_obstacle_clearance_m) + " m)");
  if (x.max_time_near_human_s && m.time_within_0_45m_of_human_s > *x.max_time_near_human_s)
    f.push_back("max_time_near_human_s: " + fixed2(m.time_within_0_45m_of_human_s) + " s > " +
                fixed2(*x.max_time_near_human_s) + " s");
  if (x.max_fault_stop_s && m.max_fault_stop_s > *x.max_fault_stop_s)
    f.push_back("max_fault_stop_s: still moving " + fixed2(m.max_fault_stop_s) + " s into a fault > " +
                fixed2(*x.max_fault_stop_s) + " s");
  if (x.max_stall_s && m.max_stall_s > *x.max_stall_s)
    f.push_back("max_stall_s: " + fixed2(m.max_stall_s) + " s > " + fixed2(*x.max_stall_s) + " s");
  return f;
}

RunResult makeResult(const Scenario& scenario, const RunMetrics& metrics)
{
  RunResult r;
  r.scenario = scenario.name;
  r.seed = scenario.seed;
  r.metrics = metrics;
  r.failures = checkExpectations(scenario.expect, metrics);
  r.passed = r.failures.empty();
  return r;
}

std::string toJson(const RunResult& r)
{
  const RunMetrics& m = r.metrics;
  std::string s = "{";
  s += "\"scenario\": " + quote(r.scenario);
  s += ", \"seed\": " + std::to_string(r.seed);
  s += ", \"mode\": " + quote(r.mode);
  s += ", \"reached_goal\": " + std::string(m.reached_goal ? "true" : "false");
  s += ", \"time_to_goal_s\": " + num(m.reached_goal ? m.time_to_goal_s : NAN);
  s += ", \"sim_time_s\": " + num(m.sim_time_s);
  s += ", \"path_length_m\": " + num(m.path_length_m);
  s += ", \"human_contacts\": " + std::to_string(m.human_contacts);
  s += ", \"human_contacts_by_robot\": " + std::to_string(m.human_contacts_by_robot);
  s += ", \"obstacle_contacts\": " + std::to_string(m.obstacle_contacts);
  s += ", \"min_human_clearance_m\": " + num(m.min_human_clearance_m);
  s += ", \"min_obstacle_clearance_m\": " + num(m.min_obstacle_clearance_m);
  s += ", \"time_within_0_45m_of_human_s\": " + num(m.time_within_0_45m_of_human_s);
  s += ", \"max_stall_s\": " + num(m.max_stall_s);
  if (r.detection)
  {
    const DetectionCounts& d = *r.detection;
    s += ", \"detection\": {\"zone_frames\": " + std::to_string(d.zone_frames) + ", \"tp\": " + std::to_string(d.tp) +
         ", \"fp\": " + std::to_string(d.fp) + ", \"fn\": " + std::to_string(d.fn) +
         ", \"tn\": " + std::to_string(d.tn) + "}";
  }
  else
    s += ", \"detection\": null";
  if (r.latency)
    s += ", \"latency_ms\": {\"p50\": " + num(r.latency->p50_ms) + ", \"p99\": " + num(r.latency->p99_ms) +
         ", \"max\": " + num(r.latency->max_ms) + "}";
  else
    s += ", \"latency_ms\": null";
  s += ", \"wall_time_s\": " + num(r.wall_time_s);
  s += ", \"passed\": " + std::string(r.passed ? "true" : "false");
  s += ", \"failures\": [";
  for (size_t i = 0; i < r.failures.size(); ++i) s += (i ? ", " : "") + quote(r.failures[i]);
  s += "]}";
  return s;
}

bool writeJson(const RunResult& result, const std::string& file)
{
  std::ofstream out(file);
  if (!out) return false;
  out << toJson(result) << "\n";
  return static_cast<bool>(out);
}

}  // namespace hfr::sim
