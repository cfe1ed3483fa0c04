/// @file vpf_ros.h
/// ROS wrapper of the VPF controller: one cmd_vel per `human_zones` message.
///
/// Subscribed: `move_base_simple/goal` (geometry_msgs/PoseStamped, any frame tf
/// can transform to odom), `odom` (nav_msgs/Odometry), `human_zones`.
/// Published: `cmd_vel` (geometry_msgs/Twist), `navigation_status`
/// (NavigationStatus), `visualization` (MarkerArray of the velocity terms
/// and, with vpf/prediction, the tracked walkers in odom), `diagnostics`
/// (with vpf/prediction also the walkers tracked and believed, the frames
/// dodged and the tracker's update time, which runs after the command).
/// Private parameters: `robot` (config/robot.yaml), `vpf` (config/vpf.yaml).
/// The controller's time is the stamp of the human_zones message (the sensor
/// frame's time). navigation_status is also published when a goal is
/// accepted or refused. A steady-clock timer publishes a zero command and STOPPED(stale input)
/// when human_zones stop arriving for vpf/max_input_age_s.
/// Private parameter `inline_callbacks` (default true): run the odom and
/// human_zones callbacks in the thread that delivers them (see
/// inline_callback_queue.h).
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/control/vpf_controller.h"
#include "human_friendly_robot/ros/inline_callback_queue.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <human_friendly_robot/HumanZones.h>
#include <human_friendly_robot/NavigationStatus.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace hfr {

class VpfRos
{
public:
  /// Loads and validates the parameters (logs each problem and throws config::ConfigError).
  VpfRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~VpfRos();

private:
  /// Built under mutex_, published after it is released (any may be null).
  struct Outgoing
  {
    geometry_msgs::TwistConstPtr cmd;
    human_friendly_robot::NavigationStatusConstPtr status;
  };

  void onGoal(const geometry_msgs::PoseStampedConstPtr& msg);
  void onOdom(const nav_msgs::OdometryConstPtr& msg);
  void onZones(const human_friendly_robot::HumanZonesConstPtr& msg);
  void onStaleCheck(const ros::SteadyTimerEvent& event);
  // The helpers below run with mutex_ held.
  human_friendly_robot::NavigationStatusConstPtr acceptGoal(const geometry_msgs::PoseStamped& msg);
  human_friendly_robot::NavigationStatusConstPtr goalStatus() const;
  Outgoing makeMessages(const control::VpfOutput& out, const std::string& message);
  /// The last step's terms (base_link) and the walker tracks (odom) at @p stamp.
  visualization_msgs::MarkerArrayConstPtr makeMarkers(const ros::Time& stamp) const;
  human_friendly_robot::NavigationStatusConstPtr makeStatus(const control::VpfOutput& out,
                                                            const std::string& message) const;
  void send(const Outgoing& outgoing);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  InlineCallbackQueue inline_queue_;  // outlives odom_sub_ and zones_sub_
  RobotConfig robot_;
  std::unique_ptr<control::VpfController> controller_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  std::mutex mutex_;  // odom and zones may arrive in the bridge's thread; guards controller_ and all state below
  std::optional<Vec2> goal_odom_;           // NaN inside when the last goal was refused
  std::string goal_problem_;
  control::RobotState state_;
  bool has_odom_ = false;
  ros::SteadyTime last_zones_;
  ros::Time last_zones_stamp_;
  bool stale_reported_ = false;
  control::VpfOutput last_;
  uint64_t steps_ = 0;
  uint64_t refused_goals_ = 0;
  uint64_t stale_stops_ = 0;
  uint64_t frames_dodged_ = 0;
  uint64_t frames_following_ = 0;  // following a walker ahead (control::FollowParams)
  double track_last_ms_ = 0.0;  // the walker tracker's last update (VpfController::track())
  double track_max_ms_ = 0.0;   // its longest since the last diagnostics report

  ros::Subscriber goal_sub_;
  ros::Subscriber odom_sub_;
  ros::Subscriber zones_sub_;
  ros::Publisher cmd_pub_;
  ros::Publisher status_pub_;
  ros::Publisher markers_pub_;
  ros::SteadyTimer stale_timer_;
  diagnostic_updater::Updater updater_;
};

}  // namespace hfr
