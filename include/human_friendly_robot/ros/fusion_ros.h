/// @file fusion_ros.h
/// ROS wrapper of the fusion core: one fusion cycle per `sensor_frame`
/// message, published as `human_zones` and as zone markers on `visualization`.
///
/// Subscribed: `sensor_frame` (human_friendly_robot/SensorFrame, from the bridge).
/// Published: `human_zones` (HumanZones), `visualization` (MarkerArray),
/// `diagnostics` (via diagnostic_updater).
/// Private parameters: `robot` (config/robot.yaml), `fusion` (config/fusion.yaml),
/// `stale_timeout_s` (no frame for this long -> every zone UNKNOWN, untrusted,
/// diagnostics ERROR; default 3 frame periods; measured in sim time under
/// /use_sim_time, else on the wall clock), `frame_period_s` (expected
/// period, default the paper's 0.05 s), `inline_callbacks` (default true:
/// fuse in the thread that delivers the frame, see inline_callback_queue.h).
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"
#include "human_friendly_robot/ros/inline_callback_queue.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <human_friendly_robot/HumanZones.h>
#include <human_friendly_robot/SensorFrame.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <mutex>
#include <string>

namespace hfr {

class FusionRos
{
public:
  /// Loads and validates the parameters of @p pnh; logs every problem and
  /// throws config::ConfigError when any is found.
  FusionRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~FusionRos();

private:
  /// Built under mutex_, published after it is released.
  struct Outgoing
  {
    human_friendly_robot::HumanZonesConstPtr zones;
    visualization_msgs::MarkerArrayConstPtr markers;
  };

  void onFrame(const human_friendly_robot::SensorFrameConstPtr& msg);
  void onStaleCheck(const ros::WallTimerEvent& event);
  Outgoing makeMessages(const evidence::FusionOutput& out, const std_msgs::Header& header, bool markers) const;
  void send(const Outgoing& outgoing);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  InlineCallbackQueue inline_queue_;  // outlives frame_sub_
  RobotConfig robot_;
  std::unique_ptr<evidence::FusionCycle> fusion_;
  double stale_timeout_s_ = 0.15;
  double frame_period_s_ = 0.05;

  evidence::SensorFrame frame_;       // reused: no allocation per frame
  evidence::FusionOutput out_;
  ros::Subscriber frame_sub_;
  ros::Publisher zones_pub_;
  ros::Publisher markers_pub_;
  ros::WallTimer stale_timer_;
  diagnostic_updater::Updater updater_;

  // Frame callbacks may run in the bridge's thread, the timer in a worker.
  std::mutex mutex_;  // guards fusion_, frame_, out_ and the counters below
  ros::WallTime last_frame_wall_;
  ros::Time last_frame_stamp_;
  bool stale_ = true;
  uint32_t last_seq_ = 0;
  uint64_t frames_ = 0;
  uint64_t rejected_frames_ = 0;
  uint64_t untrusted_frames_ = 0;
  int still_person_zones_ = 0;  ///< zones of the last frame decided HUMAN by the still-person memory
  uint64_t stale_events_ = 0;
  std::string last_problem_;
};

}  // namespace hfr
