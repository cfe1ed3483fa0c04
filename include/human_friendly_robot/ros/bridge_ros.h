/// @file bridge_ros.h
/// ROS wrapper of the LCM bridge: the only place where LCM meets ROS.
///
/// LCM in (link thread): SENSOR_FRAME -> `sensor_frame` (SensorFrame),
/// `sonar/<i>` (sensor_msgs/Range, REP 117), `pir` (PirState); MOTOR_STATE ->
/// `odom` (nav_msgs/Odometry) + tf odom -> base_link; HEARTBEAT_MCU monitored.
/// ROS in: `cmd_vel` (geometry_msgs/Twist) -> MOTOR_COMMAND at once, with the
/// seq of the last sensor frame. A steady-clock timer sends zero commands
/// while a watchdog holds the motors and HEARTBEAT_HOST every second.
/// Also: static tf base_link -> every sensor, `diagnostics`.
/// Private parameters: `robot` (config/robot.yaml), `bridge` (config/bridge.yaml),
/// `inline_callbacks` (default true: cmd_vel is handled in the thread that
/// delivers it, see inline_callback_queue.h; within one manager the whole
/// frame -> command chain then runs in the link thread).
#pragma once

#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/bridge/frame_validator.h"
#include "human_friendly_robot/bridge/lcm_link.h"
#include "human_friendly_robot/bridge/motor_commander.h"
#include "human_friendly_robot/bridge/odometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/ros/inline_callback_queue.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <diagnostic_updater/update_functions.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>

namespace hfr {

class BridgeRos
{
public:
  /// Loads and validates the parameters (logs each problem and throws
  /// config::ConfigError), opens the LCM URL and starts the link thread.
  BridgeRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Stops cmd_vel and the link thread before anything they use goes away.
  ~BridgeRos();

private:
  void onSensorFrame(const uint8_t* data, size_t size);
  void onMotorState(const uint8_t* data, size_t size);
  void onMcuHeartbeat(const uint8_t* data, size_t size);
  void onCmdVel(const geometry_msgs::TwistConstPtr& msg);
  void onTimer(const ros::SteadyTimerEvent& event);
  void sendCommand(double now_s, bool answers_frame);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  static double steadyNow();
  /// The commander's clock [s]: steadyNow(), or with watchdogs_on_peer_clock
  /// the newest MCU / driver time received. Call with mutex_ held.
  double watchdogNow() const;
  static ros::Time peerStamp(int64_t utime);

  ros::NodeHandle nh_;
  InlineCallbackQueue inline_queue_;  // outlives cmd_sub_
  RobotConfig robot_;
  bridge::BridgeParams params_;

  std::mutex mutex_;  // guards everything below that both threads touch
  std::unique_ptr<bridge::FrameValidator> validator_;
  std::unique_ptr<bridge::MotorCommander> commander_;
  std::unique_ptr<bridge::Odometry> odometry_;
  double last_motor_state_s_ = -1.0;
  double peer_now_s_ = 0.0;  // newest usable frame or motor state utime [s]
  double last_mcu_heartbeat_s_ = -1.0;
  double last_heartbeat_sent_s_ = -1.0;
  int32_t heartbeat_seq_ = 0;
  double start_s_ = 0.0;
  uint64_t decode_errors_ = 0;
  uint64_t frames_published_ = 0;
  uint64_t commands_sent_ = 0;
  uint64_t odom_rejected_ = 0;
  uint64_t motor_states_ = 0;
  std::string last_problem_;
  uint32_t last_stop_reasons_ = 0;
  ros::Time last_tf_stamp_;

  ros::Publisher frame_pub_;
  ros::Publisher pir_pub_;
  std::vector<ros::Publisher> sonar_pubs_;
  ros::Publisher odom_pub_;
  ros::Subscriber cmd_sub_;
  ros::SteadyTimer timer_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  diagnostic_updater::Updater updater_;
  double frame_rate_min_hz_ = 0.0, frame_rate_max_hz_ = 0.0;
  double state_rate_min_hz_ = 0.0, state_rate_max_hz_ = 0.0;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> frame_rate_;
  std::unique_ptr<diagnostic_updater::FrequencyStatus> state_rate_;
  std::unique_ptr<bridge::LcmLink> link_;  // last: destroyed (thread joined) first
};

}  // namespace hfr
