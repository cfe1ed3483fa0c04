/// @file sim_ros.h
/// The simulator node: runs the ROS-free sim::Simulator and speaks LCM exactly
/// as the sensor MCU and the motor driver would (SENSOR_FRAME at 20 Hz,
/// MOTOR_STATE at 50 Hz, HEARTBEAT_MCU at 1 Hz; consumes MOTOR_COMMAND), so
/// that the unchanged stack (robot.launch) drives the simulated robot.
///
/// ROS side: publishes `/clock` (it is the time source: run the stack with
/// /use_sim_time), `ground_truth` (GroundTruth), static tf `map -> odom` (the
/// robot's start pose), and the scenario's goal on `move_base_simple/goal`
/// in `map`; subscribes `human_zones` (zone colouring in the video, detection
/// scoring) and `navigation_status` (start-up handshake only).
/// In lockstep, `/clock` and `ground_truth` of frame k go out after its
/// motor command arrived (the world has not moved yet): /clock wakes every
/// node, and that burst delayed the frame -> command chain.
///
/// Time modes (private param `time_mode`):
/// * `lockstep`: the simulator advances past sensor frame k only when the
///   motor command answering k (sensor_seq == k) has arrived, or after
///   `lockstep_timeout_s` of wall time (a missed cycle, counted). Runs are
///   deterministic and as fast as the stack allows.
/// * `realtime`: sim time follows wall time times `rate` (1 = real time);
///   commands apply when they arrive.
///
/// Private parameters: `scenario` (file, required), `time_mode`, `rate`,
/// `lockstep_timeout_s`, `startup_timeout_s`, `lcm_url`, `results` (JSON
/// file), `video` (.avi), `snapshot_dir` + `snapshot_times_s` (PNG files),
/// `trajectory_png`, `pixels_per_m`, `seed` (>= 0 overrides the scenario's),
/// `stack_node` (the nodelet manager; the run starts only once its
/// subscriptions of the frame -> command chain are connected, so a slow
/// start cannot cost the first frames and shift a lockstep run),
/// `truth_subscribers` (the run starts only once `ground_truth` has this many
/// connected subscribers, e.g. a rostest checker), `robot/*`
/// (config/robot.yaml).
#pragma once

#include "human_friendly_robot/bridge/lcm_link.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/sim/renderer.h"
#include "human_friendly_robot/sim/results.h"
#include "human_friendly_robot/sim/scenario.h"
#include "human_friendly_robot/sim/simulator.h"

#include <human_friendly_robot/HumanZones.h>
#include <human_friendly_robot/NavigationStatus.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace hfr {

/// The names of @p topics that have no inbound ("i") connection in
/// @p bus_info, a node's XML-RPC getBusInfo result [code, status,
/// [[id, peer, direction, transport, topic, ...], ...]]; all of them when
/// the result cannot be read.
std::vector<std::string> topicsWithoutInbound(XmlRpc::XmlRpcValue bus_info, const std::vector<std::string>& topics);

class SimRos
{
public:
  /// Loads the scenario and the parameters; throws config::ConfigError (each
  /// problem logged) when anything is invalid.
  SimRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~SimRos();

  /// Runs the scenario to its end (goal reached or duration elapsed) and
  /// writes the results. @return the process exit code (0 = ran to the end).
  int run();

private:
  struct Options
  {
    std::string scenario_file;
    std::string time_mode = "lockstep";
    double rate = 1.0;
    double lockstep_timeout_s = 1.0;
    double startup_timeout_s = 60.0;
    std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
    std::string results_file;
    std::string video_file;
    std::string snapshot_dir;
    std::vector<double> snapshot_times_s;
    std::string trajectory_png;
    double pixels_per_m = 80.0;
    std::string world_frame = "map";
    int seed = -1;  ///< >= 0 replaces the scenario's seed (repeated runs)
    /// Node whose subscriptions of the frame -> command chain must be
    /// connected before the run starts (the nodelet manager); empty = no check.
    std::string stack_node;
    /// Connected `ground_truth` subscribers the run waits for: a lockstep run
    /// of a short scenario can end before a late subscription connects.
    int truth_subscribers = 0;
  };

  /// The bridge heartbeats and fusion's human_zones are connected (mutex_ held).
  bool stackUp() const;
  bool waitForStack();
  /// The chain's topics (sensor_frame, odom, human_zones, cmd_vel) that
  /// options_.stack_node subscribes without a connected publisher yet, from
  /// its XML-RPC getBusInfo; a failed query is reported as the one entry.
  std::vector<std::string> unconnectedStackInputs() const;
  void publishFrameOutputs(const sim::StepOutput& out);
  void publishClock();
  void publishGroundTruth();
  void sendHeartbeat();
  std::optional<MotorCommand> waitForCommand(int32_t sensor_seq, double timeout_s);
  void applyPendingCommands();
  void scoreDetection(int32_t sensor_seq, double timeout_s);
  void render();
  void finish(double wall_time_s);
  void onMotorCommand(const uint8_t* data, size_t size);
  void onHeartbeat(const uint8_t* data, size_t size);
  void onZones(const human_friendly_robot::HumanZonesConstPtr& msg);
  void onStatus(const human_friendly_robot::NavigationStatusConstPtr& msg);

  ros::NodeHandle nh_;
  Options options_;
  RobotConfig robot_;
  sim::Scenario scenario_;
  std::unique_ptr<sim::Simulator> sim_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<bridge::LcmLink> link_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<MotorCommand> commands_;
  bool host_alive_ = false;
  bool goal_acknowledged_ = false;
  human_friendly_robot::HumanZonesConstPtr zones_;

  std::vector<double> latency_ms_;
  std::vector<double> frame_sent_wall_s_;  // by sensor seq
  sim::DetectionCounts detection_;
  int missed_cycles_ = 0;
  int64_t last_heartbeat_us_ = -1;
  int32_t heartbeat_seq_ = 0;
  size_t next_snapshot_ = 0;

  ros::Publisher clock_pub_;
  ros::Publisher truth_pub_;
  ros::Publisher goal_pub_;
  ros::Subscriber zones_sub_;
  ros::Subscriber status_sub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace hfr
