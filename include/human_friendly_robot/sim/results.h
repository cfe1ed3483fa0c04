/// @file results.h
/// Per-run metrics, the scenario's expectations applied to them, and the
/// results JSON object of DESIGN section 6 (hand-written, no JSON library).
#pragma once

#include "human_friendly_robot/sim/scenario.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace hfr::sim {

/// What the simulator measures during a run (ground truth, not the robot's belief).
/// Gaps are body surface to body surface [m]; +inf when there was nothing to measure.
struct RunMetrics
{
  bool reached_goal = false;          ///< robot centre came within goal_tolerance_m of the goal
  double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();  ///< first time it did [s]; NaN if never
  double sim_time_s = 0.0;            ///< simulated time so far [s]
  double path_length_m = 0.0;         ///< distance travelled by the robot centre [m]
  int human_contacts = 0;             ///< contact events (touch, then separate by contact_release_m) with humans
  /// Of those, the events the robot drove into: as each began, its wheels
  /// drove it toward the person faster than SimParams::approach_speed_m_s.
  /// The others are a person walking into a robot that stood, turned, crept
  /// or drove away.
  int human_contacts_by_robot = 0;
  int obstacle_contacts = 0;          ///< contact events with obstacles and walls
  double min_human_clearance_m = std::numeric_limits<double>::infinity();     ///< [m], >= 0
  double min_obstacle_clearance_m = std::numeric_limits<double>::infinity();  ///< obstacles and walls [m], >= 0
  double time_within_0_45m_of_human_s = 0.0;  ///< time with some human gap below SimParams::near_human_m [s]
  double max_stall_s = 0.0;           ///< longest stretch slower than stall_speed_m_s before the goal [s]
  /// Over the scenario's faults: the latest time after a fault began at
  /// which the robot still moved faster than stall_speed_m_s [s]; 0 without faults.
  double max_fault_stop_s = 0.0;
  int commands_lost = 0;              ///< motor commands dropped by command_loss faults
  double min_goal_distance_m = std::numeric_limits<double>::infinity();  ///< closest approach to the goal [m]
};

/// Fusion decisions scored per zone and frame against ground truth (humanInZone).
struct DetectionCounts
{
  int64_t zone_frames = 0;
  int64_t tp = 0;  ///< decided HUMAN, a human is there
  int64_t fp = 0;  ///< decided HUMAN, no human there
  int64_t fn = 0;  ///< not decided HUMAN, a human is there
  int64_t tn = 0;

  /// Counts one zone of one frame.
  void add(bool human_present, bool decided_human);
};

/// Sensor-frame-to-motor-command latency summary [ms].
struct LatencyStats
{
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

/// Nearest-rank percentiles of @p samples_ms [ms]; all zero when empty.
LatencyStats latencyStats(std::vector<double> samples_ms);

/// One results JSON object. The simulator fills metrics; the caller fills the rest.
struct RunResult
{
  std::string scenario;                   ///< Scenario::name
  int seed = 0;
  std::string mode = "inprocess";         ///< "stack" or "inprocess"
  RunMetrics metrics;
  std::optional<DetectionCounts> detection;   ///< null in the JSON when absent
  std::optional<LatencyStats> latency;        ///< null in the JSON when absent
  double wall_time_s = 0.0;               ///< [s]
  bool passed = true;
  std::vector<std::string> failures;      ///< one sentence per failed expectation
};

/// Applies @p expect to @p metrics: one sentence per failed expectation, saying
/// by how much (e.g. "min_human_clearance_m: 0.12 m < 0.30 m (short by 0.18 m)").
/// Empty when every expectation holds.
std::vector<std::string> checkExpectations(const ExpectSpec& expect, const RunMetrics& metrics);

/// A RunResult for @p scenario with @p metrics, passed/failures from its expect block.
RunResult makeResult(const Scenario& scenario, const RunMetrics& metrics);

/// The DESIGN section 6 JSON object, one line, keys in the documented order.
/// Numbers are printed with up to 6 significant digits; NaN and +-inf are null.
std::string toJson(const RunResult& result);

/// Writes toJson(result) plus a newline to @p file. @return false on I/O error.
bool writeJson(const RunResult& result, const std::string& file);

}  // namespace hfr::sim
