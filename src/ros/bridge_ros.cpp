#include "human_friendly_robot/ros/bridge_ros.h"

#include "human_friendly_robot/bridge/codec.h"
#include "human_friendly_robot/bridge/fusion_input.h"
#include "human_friendly_robot/config/bridge_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/ros/conversions.h"
#include "human_friendly_robot/ros/params.h"

#include <human_friendly_robot/PirState.h>
#include <human_friendly_robot/SensorFrame.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Range.h>

#include <algorithm>
#include <chrono>

namespace hfr {

double BridgeRos::steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double BridgeRos::watchdogNow() const { return params_.watchdogs_on_peer_clock ? peer_now_s_ : steadyNow(); }

ros::Time BridgeRos::peerStamp(int64_t utime)
{
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(std::max<int64_t>(utime, 0)) * 1000u);
  return t;
}

BridgeRos::BridgeRos(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh), inline_queue_(nh.getCallbackQueue()), updater_(nh, pnh)
{
  robot_ = RobotConfig::reference();
  bool inline_callbacks = true;
  loadParams(pnh, [&](config::YamlReader& r) {
    config::YamlReader robot = r.child("robot");
    config::read(robot, robot_);
    config::YamlReader bridge = r.child("bridge");
    config::read(bridge, params_);
    r.get("inline_callbacks", inline_callbacks);
    r.finish();
  });
  validator_ = std::make_unique<bridge::FrameValidator>(robot_, params_.validator);
  commander_ = std::make_unique<bridge::MotorCommander>(robot_, params_);
  odometry_ = std::make_unique<bridge::Odometry>(robot_.drive);
  start_s_ = steadyNow();

  frame_pub_ = nh_.advertise<human_friendly_robot::SensorFrame>("sensor_frame", 10);
  pir_pub_ = nh_.advertise<human_friendly_robot::PirState>("pir", 10);
  for (size_t i = 0; i < robot_.sonars.size(); ++i)
    sonar_pubs_.push_back(nh_.advertise<sensor_msgs::Range>("sonar/" + std::to_string(i), 10));
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 20);

  std::vector<geometry_msgs::TransformStamped> statics;
  for (const SonarConfig& s : robot_.sonars)
    statics.push_back(sensorTransform(robot_, s.frame_id, s.x_m, s.y_m, s.yaw_rad));
  for (const PirConfig& p : robot_.pirs)
    statics.push_back(sensorTransform(robot_, p.frame_id, p.x_m, p.y_m, p.yaw_rad));
  for (auto& t : statics) t.header.stamp = ros::Time::now();
  static_tf_.sendTransform(statics);

  updater_.setHardwareID("lcm:" + params_.lcm_url);
  frame_rate_min_hz_ = 0.8 / params_.frame_period_s;
  frame_rate_max_hz_ = 1.2 / params_.frame_period_s;
  frame_rate_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
      diagnostic_updater::FrequencyStatusParam(&frame_rate_min_hz_, &frame_rate_max_hz_, 0.0, 10), "sensor frames");
  updater_.add(*frame_rate_);
  // The driver sends at >= 50 Hz; a slower stream makes odometry coarse.
  state_rate_min_hz_ = 0.8 / 0.02;
  state_rate_max_hz_ = 1e6;
  state_rate_ = std::make_unique<diagnostic_updater::FrequencyStatus>(
      diagnostic_updater::FrequencyStatusParam(&state_rate_min_hz_, &state_rate_max_hz_, 0.0, 10), "motor states");
  updater_.add(*state_rate_);
  updater_.add("lcm bridge", this, &BridgeRos::diagnose);

  link_ = std::make_unique<bridge::LcmLink>(params_.lcm_url);
  link_->subscribe(channel::SENSOR_FRAME,
                   [this](const std::string&, const uint8_t* d, size_t n) { onSensorFrame(d, n); });
  link_->subscribe(channel::MOTOR_STATE,
                   [this](const std::string&, const uint8_t* d, size_t n) { onMotorState(d, n); });
  link_->subscribe(channel::HEARTBEAT_MCU,
                   [this](const std::string&, const uint8_t* d, size_t n) { onMcuHeartbeat(d, n); });
  link_->start();

  // The callbacks below send on link_, so they start after it exists: the
  // timer fired before link_ was made (a stalled start-up) and crashed the manager.
  ros::SubscribeOptions cmd = ros::SubscribeOptions::create<geometry_msgs::Twist>(
      "cmd_vel", 10, [this](const geometry_msgs::TwistConstPtr& m) { onCmdVel(m); }, ros::VoidPtr(),
      inline_callbacks ? &inline_queue_ : nullptr);
  cmd.transport_hints = ros::TransportHints().tcpNoDelay();
  cmd_sub_ = nh_.subscribe(cmd);
  // Steady clock on purpose: watchdogs must fire also when sim time stops.
  timer_ = nh_.createSteadyTimer(ros::WallDuration(params_.frame_period_s), &BridgeRos::onTimer, this);
  ROS_INFO_STREAM("lcm bridge on " << params_.lcm_url << " with " << robot_.sonars.size() << " sonars, "
                                   << robot_.pirs.size() << " PIRs");
}

BridgeRos::~BridgeRos()
{
  cmd_sub_.shutdown();  // waits for a cmd_vel callback running in the controller's thread
  if (link_) link_->stop();
}

void BridgeRos::onSensorFrame(const uint8_t* data, size_t size)
{
  McuFrame frame;
  std::string error;
  ros::Time stamp = ros::Time::now();
  bridge::FrameCheck check;
  bool odom_valid = false;
  Pose2 odom_pose;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    odom_valid = motor_states_ > 0;  // any encoder sample gives a pose
    odom_pose = odometry_->pose();
    if (!bridge::decode(data, size, frame, error))
    {
      ++decode_errors_;
      last_problem_ = error;
      ROS_WARN_STREAM_THROTTLE(1.0, "SENSOR_FRAME dropped: " << error);
      return;
    }
    check = validator_->check(frame);
    if (check.drop) return;
    if (params_.stamp_from_peer_clock) stamp = peerStamp(frame.utime);
    const double frame_time_s = 1e-6 * static_cast<double>(frame.utime);
    if (check.usable) peer_now_s_ = std::max(peer_now_s_, frame_time_s);
    if (check.usable) commander_->sensorFrame(frame.seq, watchdogNow(), frame_time_s);
    if (check.problems)
      last_problem_ = "frame " + std::to_string(frame.seq) + ": " + bridge::describeProblems(check.problems);
    if (!check.usable) ROS_WARN_STREAM_THROTTLE(1.0, "SENSOR_FRAME " << frame.seq << " rejected: " << check.reason);
    ++frames_published_;
  }
  frame_rate_->tick();

  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = robot_.base_frame;
  evidence::SensorFrame fusion_input;
  bridge::toFusionInput(frame, check, stamp.toSec(), fusion_input);
  fusion_input.odom_valid = odom_valid;
  fusion_input.odom_pose = odom_pose;
  auto frame_msg = boost::make_shared<human_friendly_robot::SensorFrame>();
  toMsg(fusion_input, check, frame.mcu_status, header, *frame_msg);
  frame_pub_.publish(boost::shared_ptr<const human_friendly_robot::SensorFrame>(frame_msg));
  if (!check.usable) return;  // Range and PIR topics carry data only

  for (size_t i = 0; i < robot_.sonars.size(); ++i)
  {
    auto range = boost::make_shared<sensor_msgs::Range>();
    toMsg(robot_.sonars[i], frame.sonar_status[i], frame.sonar_range_m[i], check.sonar_ok[i] != 0, stamp,
          params_.sonar_field_of_view_margin, *range);
    sonar_pubs_[i].publish(boost::shared_ptr<const sensor_msgs::Range>(range));
  }
  auto pir = boost::make_shared<human_friendly_robot::PirState>();
  toMsg(frame, robot_, header, *pir);
  pir_pub_.publish(boost::shared_ptr<const human_friendly_robot::PirState>(pir));
}

void BridgeRos::onMotorState(const uint8_t* data, size_t size)
{
  MotorState state;
  std::string error;
  auto odom = boost::make_shared<nav_msgs::Odometry>();
  geometry_msgs::TransformStamped tf;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!bridge::decode(data, size, state, error))
    {
      ++decode_errors_;
      last_problem_ = error;
      ROS_WARN_STREAM_THROTTLE(1.0, "MOTOR_STATE dropped: " << error);
      return;
    }
    ++motor_states_;
    last_motor_state_s_ = steadyNow();
    // A utime from the future only makes the peer-clock watchdogs stop the motors sooner.
    peer_now_s_ = std::max(peer_now_s_, 1e-6 * static_cast<double>(state.utime));
    const int32_t old_faults = commander_->lastMotorFaults();
    commander_->motorState(state, watchdogNow());
    if (commander_->lastMotorFaults() && !old_faults)
      ROS_ERROR_STREAM("motor driver fault flags 0x" << std::hex << state.fault_flags << ": stopping");
    const bridge::OdomUpdate u = odometry_->update(state.left_ticks, state.right_ticks, state.utime);
    if (u == bridge::OdomUpdate::IMPLAUSIBLE)
    {
      ++odom_rejected_;
      last_problem_ = "implausible encoder jump in motor state " + std::to_string(state.seq);
    }
    toMsg(odometry_->pose(), odometry_->twist(), robot_,
          params_.stamp_from_peer_clock ? peerStamp(state.utime) : ros::Time::now(), *odom, tf);
  }
  state_rate_->tick();
  odom_pub_.publish(boost::shared_ptr<const nav_msgs::Odometry>(odom));
  // tf2 rejects a second transform with the same stamp (a driver whose clock
  // has not started yet, or two states within a clock tick).
  if (tf.header.stamp != last_tf_stamp_)
  {
    tf_.sendTransform(tf);
    last_tf_stamp_ = tf.header.stamp;
  }
}

void BridgeRos::onMcuHeartbeat(const uint8_t* data, size_t size)
{
  Heartbeat hb;
  std::string error;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bridge::decode(data, size, hb, error))
  {
    ++decode_errors_;
    last_problem_ = error;
    return;
  }
  last_mcu_heartbeat_s_ = steadyNow();
}

void BridgeRos::onCmdVel(const geometry_msgs::TwistConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const double now_s = watchdogNow();
  if (!commander_->setTwist(fromMsg(*msg), now_s))
  {
    last_problem_ = "cmd_vel with NaN or inf refused";
    ROS_ERROR_STREAM_THROTTLE(1.0, "cmd_vel with NaN or inf refused: motors stopped");
  }
  sendCommand(now_s, true);
}

void BridgeRos::sendCommand(double now_s, bool answers_frame)
{
  const MotorCommand c =
      commander_->next(now_s, static_cast<int64_t>(ros::WallTime::now().toNSec() / 1000), answers_frame);
  if (!c.enable) last_stop_reasons_ = commander_->stopReasons(now_s);
  link_->publish(channel::MOTOR_COMMAND, bridge::encode(c));
  ++commands_sent_;
}

void BridgeRos::onTimer(const ros::SteadyTimerEvent&)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now_s = watchdogNow();  // the heartbeat below keeps the steady clock
    const uint32_t reasons = commander_->stopReasons(now_s);
    if (reasons)
    {
      if (reasons != last_stop_reasons_)
        ROS_WARN_STREAM("motors stopped: " << bridge::describeStopReasons(reasons));
      last_stop_reasons_ = reasons;
      sendCommand(now_s, false);  // keep the driver at zero explicitly; answers no frame
    }
    else
    {
      last_stop_reasons_ = 0;
    }
    const double steady_s = steadyNow();
    if (last_heartbeat_sent_s_ < 0.0 || steady_s - last_heartbeat_sent_s_ >= params_.heartbeat_period_s)
    {
      Heartbeat hb;
      hb.utime = static_cast<int64_t>(ros::WallTime::now().toNSec() / 1000);
      hb.seq = ++heartbeat_seq_;
      hb.name = "lcm_bridge";
      hb.state = reasons ? Heartbeat::State::WARN : Heartbeat::State::OK;
      hb.uptime_ms = static_cast<int64_t>(1000.0 * (steady_s - start_s_));
      link_->publish(channel::HEARTBEAT_HOST, bridge::encode(hb));
      last_heartbeat_sent_s_ = steady_s;
    }
  }
  updater_.update();
}

void BridgeRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  const double now_s = steadyNow();
  const uint32_t reasons = commander_->stopReasons(watchdogNow());
  const bool motor_silent = last_motor_state_s_ < 0.0 || now_s - last_motor_state_s_ > params_.motor_state_timeout_s;
  const bool mcu_silent =
      last_mcu_heartbeat_s_ < 0.0 || now_s - last_mcu_heartbeat_s_ > params_.mcu_heartbeat_timeout_s;
  if (!link_->healthy())
    status.summary(DiagnosticStatus::ERROR, "LCM link failed");
  else if (reasons & (bridge::SENSOR_TIMEOUT | bridge::MOTOR_FAULT))
    status.summary(DiagnosticStatus::ERROR, "motors stopped: " + bridge::describeStopReasons(reasons));
  else if (motor_silent)
    status.summary(DiagnosticStatus::ERROR, "no motor state from the driver");
  else if (reasons)
    status.summary(DiagnosticStatus::WARN, "motors stopped: " + bridge::describeStopReasons(reasons));
  else if (mcu_silent)
    status.summary(DiagnosticStatus::WARN, "no MCU heartbeat");
  else
    status.summary(DiagnosticStatus::OK, "driving");
  const bridge::ValidatorCounters& v = validator_->counters();
  status.add("lcm url", params_.lcm_url);
  status.add("frames received", v.frames);
  status.add("frames published", frames_published_);
  status.add("frames rejected", v.rejected);
  status.add("duplicate frames", v.duplicates);
  status.add("lost frames (seq gaps)", v.lost_frames);
  status.add("seq resets", v.resets);
  status.add("bad ranges", v.bad_ranges);
  status.add("sonar faults", v.sonar_faults);
  status.add("MCU clock problems", v.clock_problems);
  status.add("decode errors", decode_errors_);
  status.add("motor states", motor_states_);
  status.add("odometry samples rejected", odom_rejected_);
  status.add("commands sent", commands_sent_);
  status.add("cmd_vel watchdog trips", commander_->cmdVelTrips());
  status.add("sensor watchdog trips", commander_->sensorTrips());
  status.add("motor fault stops", commander_->faultStops());
  status.add("invalid cmd_vel", commander_->invalidCmdVels());
  status.addf("cmd_vel age [s]", "%.3f", commander_->cmdVelAge(watchdogNow()));
  status.addf("sensor frame age [s]", "%.3f", commander_->sensorAge(watchdogNow()));
  status.add("watchdog clock", params_.watchdogs_on_peer_clock ? "peer (MCU / driver utime)" : "steady");
  status.add("last problem", last_problem_);
}

}  // namespace hfr
