#include "human_friendly_robot/ros/vpf_ros.h"

#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/config/vpf_params_yaml.h"
#include "human_friendly_robot/ros/conversions.h"
#include "human_friendly_robot/ros/markers.h"
#include "human_friendly_robot/ros/params.h"

#include <geometry_msgs/Twist.h>
#include <human_friendly_robot/NavigationStatus.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace hfr {

namespace {

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

bool finite(const geometry_msgs::Pose& p)
{
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z) &&
         std::isfinite(p.orientation.w);
}

}  // namespace

VpfRos::VpfRos(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh), inline_queue_(nh.getCallbackQueue()), tf_listener_(tf_buffer_, nh), updater_(nh, pnh)
{
  control::VpfParams params;
  bool inline_callbacks = true;
  robot_ = RobotConfig::reference();
  loadParams(pnh, [&](config::YamlReader& r) {
    config::YamlReader robot = r.child("robot");
    config::read(robot, robot_);
    config::YamlReader vpf = r.child("vpf");
    config::read(vpf, params, robot_);
    r.get("inline_callbacks", inline_callbacks);
    r.finish();
  });
  controller_ = std::make_unique<control::VpfController>(params, robot_);
  const control::HumanZoneModel& hz = controller_->humanZoneModel();
  ROS_INFO_STREAM("vpf: worst-case human zone r_0 = " << hz.radius_m << " m, configured A0 radius "
                                                      << params.human_zone.zone.radius_m << " m");

  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  status_pub_ = nh_.advertise<human_friendly_robot::NavigationStatus>("navigation_status", 10, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("visualization", 2);
  goal_sub_ = nh_.subscribe("move_base_simple/goal", 5, &VpfRos::onGoal, this);
  // odom and human_zones both inline: each frame's zones then see the
  // odometry of the motor states the driver sent before that frame.
  ros::CallbackQueueInterface* queue = inline_callbacks ? &inline_queue_ : nullptr;
  ros::SubscribeOptions odom = ros::SubscribeOptions::create<nav_msgs::Odometry>(
      "odom", 20, [this](const nav_msgs::OdometryConstPtr& m) { onOdom(m); }, ros::VoidPtr(), queue);
  ros::SubscribeOptions zones = ros::SubscribeOptions::create<human_friendly_robot::HumanZones>(
      "human_zones", 10, [this](const human_friendly_robot::HumanZonesConstPtr& m) { onZones(m); }, ros::VoidPtr(),
      queue);
  odom.transport_hints = zones.transport_hints = ros::TransportHints().tcpNoDelay();
  updater_.setHardwareID("vpf");
  updater_.add("vpf controller", this, &VpfRos::diagnose);
  last_zones_ = ros::SteadyTime::now();
  last_zones_stamp_ = ros::Time::now();
  // Callbacks run in other threads from here on: everything they use is set.
  odom_sub_ = nh_.subscribe(odom);
  zones_sub_ = nh_.subscribe(zones);
  stale_timer_ = nh_.createSteadyTimer(ros::WallDuration(params.max_input_age_s / 2.0), &VpfRos::onStaleCheck, this);
}

VpfRos::~VpfRos()
{
  // Each waits for a running callback (odom and zones may be in the bridge's thread).
  zones_sub_.shutdown();
  odom_sub_.shutdown();
  goal_sub_.shutdown();
  stale_timer_.stop();
}

void VpfRos::onGoal(const geometry_msgs::PoseStampedConstPtr& msg)
{
  human_friendly_robot::NavigationStatusConstPtr status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status = acceptGoal(*msg);
  }
  status_pub_.publish(status);
}

human_friendly_robot::NavigationStatusConstPtr VpfRos::acceptGoal(const geometry_msgs::PoseStamped& msg)
{
  goal_problem_.clear();
  if (!finite(msg.pose))
  {
    goal_problem_ = "goal refused: NaN or inf in the pose";
  }
  else
  {
    try
    {
      geometry_msgs::PoseStamped in = msg;
      in.header.stamp = ros::Time(0);  // latest transform: goals are static in the world
      // No timeout: under sim time a wait would block this callback until
      // /clock moves, and the clock may wait for us. A goal that arrives
      // before its transform is refused; send it again.
      const geometry_msgs::PoseStamped goal = tf_buffer_.transform(in, robot_.odom_frame);
      goal_odom_ = Vec2(goal.pose.position.x, goal.pose.position.y);
      ROS_INFO_STREAM("vpf: new goal (" << goal.pose.position.x << ", " << goal.pose.position.y << ") in "
                                        << robot_.odom_frame);
      return goalStatus();
    }
    catch (const tf2::TransformException& e)
    {
      goal_problem_ = "goal refused: cannot transform from frame '" + msg.header.frame_id + "' to '" +
                      robot_.odom_frame + "': " + e.what();
    }
  }
  // A refused goal stops the robot (the core answers STOPPED(invalid goal))
  // rather than letting it drive on toward an older one.
  ++refused_goals_;
  goal_odom_ = Vec2(NaN, NaN);
  ROS_ERROR_STREAM("vpf: " << goal_problem_);
  return goalStatus();
}

human_friendly_robot::NavigationStatusConstPtr VpfRos::goalStatus() const
{
  // Immediate feedback on a goal (RViz users, the simulator's start-up
  // handshake); the command itself waits for the next human_zones.
  control::VpfOutput out;
  out.status = goal_problem_.empty() ? control::NavStatus::MOVING : control::NavStatus::STOPPED;
  out.reason = goal_problem_.empty() ? control::StopReason::NONE : control::StopReason::INVALID_GOAL;
  return makeStatus(out, goal_problem_.empty() ? "goal accepted" : goal_problem_);
}

void VpfRos::onOdom(const nav_msgs::OdometryConstPtr& msg)
{
  const geometry_msgs::Quaternion& q = msg->pose.pose.orientation;
  std::lock_guard<std::mutex> lock(mutex_);
  state_.stamp_s = msg->header.stamp.toSec();
  state_.pose.x_m = msg->pose.pose.position.x;
  state_.pose.y_m = msg->pose.pose.position.y;
  state_.pose.yaw_rad = yawFromQuaternion(q.x, q.y, q.z, q.w);
  state_.v_m_s = msg->twist.twist.linear.x;
  state_.omega_rad_s = msg->twist.twist.angular.z;
  has_odom_ = true;
}

void VpfRos::onZones(const human_friendly_robot::HumanZonesConstPtr& msg)
{
  const bool markers = markers_pub_.getNumSubscribers() > 0;  // not under mutex_: roscpp locks inside
  Outgoing outgoing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_zones_ = ros::SteadyTime::now();
    last_zones_stamp_ = ros::Time::now();
    stale_reported_ = false;
    control::RobotState state = state_;
    if (!has_odom_) state.stamp_s = -1e9;  // no odometry yet: the core reports stale input
    // The controller's clock is the time of the sensor frame these zones
    // come from: steps are then exactly one frame apart and a lockstep
    // simulation is deterministic. A stalled pipeline is caught by the
    // steady stale timer.
    const control::VpfOutput out = controller_->step(state, goal_odom_, fromMsg(*msg), msg->header.stamp.toSec());
    ++steps_;
    outgoing = makeMessages(out, goal_problem_);
  }
  send(outgoing);
  // The walker tracker's fits after the command, off the frame -> command
  // path; the markers after them, so that the walkers drawn include this frame.
  visualization_msgs::MarkerArrayConstPtr array;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto start = std::chrono::steady_clock::now();
    if (controller_->track())  // a refused step leaves nothing to track
    {
      track_last_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      track_max_ms_ = std::max(track_max_ms_, track_last_ms_);
    }
    if (markers) array = makeMarkers(msg->header.stamp);
  }
  if (array) markers_pub_.publish(array);
}

void VpfRos::onStaleCheck(const ros::SteadyTimerEvent&)
{
  Outgoing outgoing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Sim time under /use_sim_time (a pausing simulator pauses the zones
    // too), else the steady clock.
    const double age_s = ros::Time::isSimTime() ? (ros::Time::now() - last_zones_stamp_).toSec()
                                                : (ros::SteadyTime::now() - last_zones_).toSec();
    if (age_s > controller_->params().max_input_age_s)
    {
      if (!stale_reported_) ++stale_stops_;
      stale_reported_ = true;
      control::VpfOutput out;
      out.status = control::NavStatus::STOPPED;
      out.reason = control::StopReason::STALE_INPUT;
      char text[96];
      std::snprintf(text, sizeof(text), "no human_zones for %.2f s", age_s);
      // Before the first zones the bridge's own watchdog holds the motors:
      // only report. Afterwards a zero command makes the stop explicit.
      if (steps_ == 0)
        outgoing.status = makeStatus(out, text);
      else
        outgoing = makeMessages(out, text);
    }
  }
  send(outgoing);
  updater_.update();  // here, not per step: it locks mutex_ (diagnose) and publishes
}

VpfRos::Outgoing VpfRos::makeMessages(const control::VpfOutput& out, const std::string& message)
{
  last_ = out;
  if (out.dodging) ++frames_dodged_;
  if (out.following) ++frames_following_;
  Outgoing o;
  auto cmd = boost::make_shared<geometry_msgs::Twist>();
  cmd->linear.x = out.v_m_s;
  cmd->angular.z = out.omega_rad_s;
  o.cmd = cmd;
  o.status = makeStatus(out, message);
  return o;
}

visualization_msgs::MarkerArrayConstPtr VpfRos::makeMarkers(const ros::Time& stamp) const
{
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = robot_.base_frame;
  auto array = boost::make_shared<visualization_msgs::MarkerArray>();
  vpfMarkers(last_.terms, header, *array);
  if (controller_->predicting())
  {
    header.frame_id = robot_.odom_frame;
    walkerMarkers(controller_->walkers(), controller_->params().prediction.body_radius_m, header, *array);
  }
  return array;
}

void VpfRos::send(const Outgoing& o)
{
  if (o.cmd) cmd_pub_.publish(o.cmd);
  if (o.status) status_pub_.publish(o.status);
}

human_friendly_robot::NavigationStatusConstPtr VpfRos::makeStatus(const control::VpfOutput& out,
                                                                  const std::string& message) const
{
  auto status = boost::make_shared<human_friendly_robot::NavigationStatus>();
  status->header.stamp = ros::Time::now();
  status->header.frame_id = robot_.base_frame;
  status->state = static_cast<uint8_t>(out.status);
  status->reason = static_cast<uint8_t>(out.reason);
  status->vpf_case = control::toString(out.vpf_case);
  std::string text = control::toString(out.status);
  if (out.status == control::NavStatus::STOPPED) text += std::string(" (") + control::toString(out.reason) + ")";
  if (!message.empty()) text += ": " + message;
  status->message = text;
  if (goal_odom_ && goal_odom_->allFinite())  // a refused goal is not shown
  {
    status->goal.header.frame_id = robot_.odom_frame;
    status->goal.pose.position.x = goal_odom_->x();
    status->goal.pose.position.y = goal_odom_->y();
    status->goal.pose.orientation.w = 1.0;
  }
  status->distance_to_goal_m = out.d_goal_m;
  status->speed_cap_m_s = out.speed_cap.max_forward_m_s;
  return status;
}

void VpfRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  if (last_.status == control::NavStatus::STOPPED)
    status.summary(DiagnosticStatus::WARN, std::string("stopped: ") + control::toString(last_.reason));
  else
    status.summary(DiagnosticStatus::OK, control::toString(last_.status));
  status.add("steps", steps_);
  status.add("refused goals", refused_goals_);
  status.add("stale stops", stale_stops_);
  status.add("eq. 11 case", control::toString(last_.vpf_case));
  status.addf("distance to goal [m]", "%.3f", last_.d_goal_m);
  status.addf("human clearance [m]", "%.3f", last_.human_clearance_m);
  status.addf("obstacle clearance [m]", "%.3f", last_.obstacle_clearance_m);
  status.addf("speed cap [m/s]", "%.3f", last_.speed_cap.max_forward_m_s);
  status.add("last goal problem", goal_problem_);
  status.add("walker prediction", controller_->predicting() ? "on" : "off");
  if (!controller_->predicting()) return;
  const control::WalkerTracker& tracker = controller_->walkers();
  std::size_t believed = 0;
  for (const control::WalkerTrack& t : tracker.tracks()) believed += tracker.confident(t) ? 1 : 0;
  status.add("walkers tracked", tracker.tracks().size());
  status.add("walkers believed", believed);
  status.add("frames dodged", frames_dodged_);
  status.add("frames following a walker", frames_following_);
  status.addf("walker tracker update [ms]", "%.3f", track_last_ms_);
  status.addf("walker tracker update, max since last report [ms]", "%.3f", track_max_ms_);
  track_max_ms_ = 0.0;
}

}  // namespace hfr
