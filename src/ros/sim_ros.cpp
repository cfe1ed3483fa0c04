#include "human_friendly_robot/ros/sim_ros.h"

#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/bridge/codec.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/ros/conversions.h"
#include "human_friendly_robot/ros/params.h"
#include "human_friendly_robot/sim/ground_truth.h"

#include <geometry_msgs/PoseStamped.h>
#include <human_friendly_robot/GroundTruth.h>
#include <ros/master.h>
#include <ros/network.h>
#include <rosgraph_msgs/Clock.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <thread>

namespace hfr {

namespace {

double wallNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ros::Time simStamp(int64_t us)
{
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(us) * 1000u);
  return t;
}

}  // namespace

SimRos::SimRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh)
{
  robot_ = RobotConfig::reference();
  loadParams(pnh, [&](config::YamlReader& r) {
    Options& o = options_;
    r.require("scenario", o.scenario_file);
    r.get("time_mode", o.time_mode);
    r.get("rate", o.rate);
    r.get("lockstep_timeout_s", o.lockstep_timeout_s);
    r.get("startup_timeout_s", o.startup_timeout_s);
    r.get("lcm_url", o.lcm_url);
    r.get("results", o.results_file);
    r.get("video", o.video_file);
    r.get("snapshot_dir", o.snapshot_dir);
    r.get("snapshot_times_s", o.snapshot_times_s);
    r.get("trajectory_png", o.trajectory_png);
    r.get("pixels_per_m", o.pixels_per_m);
    r.get("world_frame", o.world_frame);
    r.get("seed", o.seed);
    r.get("stack_node", o.stack_node);
    r.get("truth_subscribers", o.truth_subscribers);
    config::YamlReader robot = r.child("robot");
    config::read(robot, robot_);
    if (o.time_mode != "lockstep" && o.time_mode != "realtime")
      r.error("time_mode", "must be lockstep or realtime, got '" + o.time_mode + "'");
    if (!(o.rate > 0.0)) r.error("rate", "must be > 0");
    if (!(o.lockstep_timeout_s > 0.0)) r.error("lockstep_timeout_s", "must be > 0");
    if (!(o.startup_timeout_s > 0.0)) r.error("startup_timeout_s", "must be > 0");
    if (o.truth_subscribers < 0) r.error("truth_subscribers", "must be >= 0");
    std::string why;
    if (!bridge::lcmUrlStaysOnHost(o.lcm_url, why)) r.error("lcm_url", why);
    if (!(o.pixels_per_m > 0.0)) r.error("pixels_per_m", "must be > 0");
    for (size_t i = 1; i < o.snapshot_times_s.size(); ++i)
      if (o.snapshot_times_s[i] < o.snapshot_times_s[i - 1]) r.error("snapshot_times_s", "must be increasing");
    r.finish();
  });
  // Scenario errors name the file, the key and the reason (ConfigError).
  try
  {
    scenario_ = sim::loadScenario(options_.scenario_file, robot_.radius_m);
  }
  catch (const config::ConfigError& e)
  {
    for (const std::string& line : e.errors()) ROS_ERROR_STREAM(line);
    throw;
  }
  if (options_.seed >= 0) scenario_.seed = options_.seed;
  sim_ = std::make_unique<sim::Simulator>(scenario_, robot_);

  if (!options_.video_file.empty() || !options_.snapshot_dir.empty() || !options_.trajectory_png.empty())
  {
    sim::RenderParams rp;
    rp.pixels_per_m = options_.pixels_per_m;
    renderer_ = std::make_unique<sim::Renderer>(scenario_.world_size_m, rp);
    if (!options_.video_file.empty() &&
        !renderer_->openVideo(options_.video_file, 1e6 / static_cast<double>(sim_->params().sensor_period_us)))
      throw std::runtime_error("cannot open video file '" + options_.video_file + "'");
  }

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  truth_pub_ = nh_.advertise<human_friendly_robot::GroundTruth>("ground_truth", 10);
  goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1, true);
  zones_sub_ = nh_.subscribe("human_zones", 10, &SimRos::onZones, this, ros::TransportHints().tcpNoDelay());
  status_sub_ = nh_.subscribe("navigation_status", 10, &SimRos::onStatus, this);

  link_ = std::make_unique<bridge::LcmLink>(options_.lcm_url);
  link_->subscribe(channel::MOTOR_COMMAND,
                   [this](const std::string&, const uint8_t* d, size_t n) { onMotorCommand(d, n); });
  link_->subscribe(channel::HEARTBEAT_HOST,
                   [this](const std::string&, const uint8_t* d, size_t n) { onHeartbeat(d, n); });
  link_->start(10);
  ROS_INFO_STREAM("simulator: scenario '" << scenario_.name << "' (" << options_.scenario_file << "), "
                                          << options_.time_mode << ", LCM " << options_.lcm_url);
}

SimRos::~SimRos()
{
  if (link_) link_->stop();
}

void SimRos::onMotorCommand(const uint8_t* data, size_t size)
{
  MotorCommand c;
  std::string error;
  if (!bridge::decode(data, size, c, error))
  {
    ROS_WARN_STREAM_THROTTLE(1.0, "simulator: MOTOR_COMMAND dropped: " << error);
    return;
  }
  const double now = wallNow();
  std::lock_guard<std::mutex> lock(mutex_);
  if (c.sensor_seq >= 0 && static_cast<size_t>(c.sensor_seq) < frame_sent_wall_s_.size() &&
      frame_sent_wall_s_[c.sensor_seq] > 0.0)
  {
    latency_ms_.push_back(1e3 * (now - frame_sent_wall_s_[c.sensor_seq]));
    frame_sent_wall_s_[c.sensor_seq] = -1.0;  // first answer only
  }
  commands_.push_back(c);
  cv_.notify_all();
}

void SimRos::onHeartbeat(const uint8_t* data, size_t size)
{
  Heartbeat hb;
  std::string error;
  if (!bridge::decode(data, size, hb, error)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  host_alive_ = true;
  cv_.notify_all();
}

void SimRos::onZones(const human_friendly_robot::HumanZonesConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  zones_ = msg;
  cv_.notify_all();
}

void SimRos::onStatus(const human_friendly_robot::NavigationStatusConstPtr& msg)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!msg->goal.header.frame_id.empty() && msg->reason != human_friendly_robot::NavigationStatus::REASON_INVALID_GOAL)
    goal_acknowledged_ = true;
  cv_.notify_all();
}

void SimRos::publishClock()
{
  rosgraph_msgs::Clock c;
  c.clock = simStamp(sim_->timeUs());
  clock_pub_.publish(c);
}

bool SimRos::stackUp() const { return host_alive_ && zones_sub_.getNumPublishers() > 0; }

std::vector<std::string> topicsWithoutInbound(XmlRpc::XmlRpcValue bus_info, const std::vector<std::string>& topics)
{
  using V = XmlRpc::XmlRpcValue;
  std::set<std::string> inbound;
  if (bus_info.getType() == V::TypeArray && bus_info.size() == 3 && bus_info[2].getType() == V::TypeArray)
  {
    for (int i = 0; i < bus_info[2].size(); ++i)
    {
      V& c = bus_info[2][i];
      if (c.getType() == V::TypeArray && c.size() >= 5 && c[2].getType() == V::TypeString &&
          c[4].getType() == V::TypeString && std::string(c[2]) == "i")
        inbound.insert(std::string(c[4]));
    }
  }
  std::vector<std::string> missing;
  for (const std::string& t : topics)
    if (!inbound.count(t)) missing.push_back(t);
  return missing;
}

std::vector<std::string> SimRos::unconnectedStackInputs() const
{
  const std::string node = ros::names::resolve(options_.stack_node);
  XmlRpc::XmlRpcValue args, response, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, response, payload, false) ||
      payload.getType() != XmlRpc::XmlRpcValue::TypeString)
    return {"no node " + node + " at the master"};
  const std::string uri = payload;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(uri, host, port)) return {"unreadable URI " + uri + " of " + node};
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue request, info;
  request[0] = ros::this_node::getName();
  const bool ok = client.execute("getBusInfo", request, info);
  client.close();
  if (!ok) return {"no getBusInfo from " + node};
  std::vector<std::string> chain;
  for (const char* topic : {"sensor_frame", "odom", "human_zones", "cmd_vel"})
    chain.push_back(ros::names::resolve(topic));
  return topicsWithoutInbound(info, chain);
}

bool SimRos::waitForStack()
{
  // The map -> odom transform is the start pose: odometry starts at zero there.
  geometry_msgs::TransformStamped t;
  t.header.stamp = simStamp(sim_->timeUs());
  t.header.frame_id = options_.world_frame;
  t.child_frame_id = robot_.odom_frame;
  t.transform.translation.x = scenario_.robot_start.x_m;
  t.transform.translation.y = scenario_.robot_start.y_m;
  t.transform.rotation.z = std::sin(0.5 * scenario_.robot_start.yaw_rad);
  t.transform.rotation.w = std::cos(0.5 * scenario_.robot_start.yaw_rad);
  static_tf_.sendTransform(t);

  const double deadline = wallNow() + options_.startup_timeout_s;
  // 1. The bridge is up (its heartbeat), while the stack sees time and
  //    odometry, and fusion's human_zones reach us (else the first frames'
  //    zones could be lost on a cold start and the detection counts differ).
  // 2. The controller has the goal (navigation_status says so).
  for (int phase = 0; phase < 2; ++phase)
  {
    while (ros::ok() && wallNow() < deadline)
    {
      publishClock();
      if (phase == 1)
      {
        geometry_msgs::PoseStamped goal;
        goal.header.stamp = simStamp(sim_->timeUs());
        goal.header.frame_id = options_.world_frame;
        goal.pose.position.x = scenario_.goal_m.x();
        goal.pose.position.y = scenario_.goal_m.y();
        goal.pose.orientation.w = 1.0;
        goal_pub_.publish(goal);
      }
      std::unique_lock<std::mutex> lock(mutex_);
      if (cv_.wait_for(lock, std::chrono::milliseconds(200),
                       [&] { return phase == 0 ? stackUp() : goal_acknowledged_; }))
        break;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (!(phase == 0 ? stackUp() : goal_acknowledged_))
    {
      const char* what = phase == 1   ? "the controller did not acknowledge the goal"
                         : host_alive_ ? "fusion's human_zones did not connect"
                                       : "no HEARTBEAT_HOST from the bridge";
      ROS_ERROR_STREAM("simulator: " << what << " within " << options_.startup_timeout_s << " s");
      return false;
    }
  }
  // 3. The stack's own links are connected: a subscription made before its
  //    publisher was advertised connects later, and a frame sent before
  //    then is lost (a missed cycle that shifts the whole run).
  if (!options_.stack_node.empty())
  {
    std::vector<std::string> missing = unconnectedStackInputs();
    while (!missing.empty() && ros::ok() && wallNow() < deadline)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      missing = unconnectedStackInputs();
    }
    if (!missing.empty())
    {
      std::string what;
      for (const std::string& m : missing) what += (what.empty() ? "" : ", ") + m;
      ROS_ERROR_STREAM("simulator: " << options_.stack_node << " still lacks " << what << " after "
                                     << options_.startup_timeout_s << " s");
      return false;
    }
  }
  // 4. Whoever watches the ground truth is connected: a lockstep run can end
  //    (goal_near_wall: 12.7 s of sim time in 0.3 s) before a subscription
  //    made before it has connected, and the rostest checker saw nothing.
  auto watchers = [this] { return static_cast<int>(truth_pub_.getNumSubscribers()); };
  while (watchers() < options_.truth_subscribers && ros::ok() && wallNow() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (watchers() < options_.truth_subscribers)
  {
    ROS_ERROR_STREAM("simulator: " << watchers() << " of " << options_.truth_subscribers
                                   << " ground_truth subscribers connected after " << options_.startup_timeout_s
                                   << " s");
    return false;
  }
  // The status was only the goal handshake: its per-frame TCP message would
  // compete with the frame -> command chain for the CPUs.
  status_sub_.shutdown();
  std::lock_guard<std::mutex> lock(mutex_);
  commands_.clear();  // stop commands sent before the run began answer no frame
  return true;
}

void SimRos::publishFrameOutputs(const sim::StepOutput& out)
{
  for (const MotorState& s : out.motor_states) link_->publish(channel::MOTOR_STATE, bridge::encode(s));
  for (const McuFrame& f : out.sensor_frames)
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (f.seq >= 0)
      {
        if (frame_sent_wall_s_.size() <= static_cast<size_t>(f.seq)) frame_sent_wall_s_.resize(f.seq + 1, 0.0);
        frame_sent_wall_s_[f.seq] = wallNow();
      }
    }
    link_->publish(channel::SENSOR_FRAME, bridge::encode(f));
  }
}

void SimRos::sendHeartbeat()
{
  if (last_heartbeat_us_ >= 0 && sim_->timeUs() - last_heartbeat_us_ < 1000000) return;
  last_heartbeat_us_ = sim_->timeUs();
  Heartbeat hb;
  hb.utime = sim_->timeUs();
  hb.seq = ++heartbeat_seq_;
  hb.name = "sensor_mcu (simulated)";
  hb.uptime_ms = sim_->timeUs() / 1000;
  link_->publish(channel::HEARTBEAT_MCU, bridge::encode(hb));
}

void SimRos::publishGroundTruth()
{
  auto gt = boost::make_shared<human_friendly_robot::GroundTruth>();
  gt->header.stamp = simStamp(sim_->timeUs());
  gt->header.frame_id = options_.world_frame;
  const Pose2& p = sim_->robotPose();
  gt->robot.x = p.x_m;
  gt->robot.y = p.y_m;
  gt->robot.theta = p.yaw_rad;
  const sim::RobotMotion m = sim_->robotMotion();
  const Vec2 v_body = Pose2{0.0, 0.0, p.yaw_rad}.toLocal(m.velocity_m_s);
  gt->robot_velocity.linear.x = v_body.x();
  gt->robot_velocity.linear.y = v_body.y();
  gt->robot_velocity.angular.z = m.yaw_rate_rad_s;
  for (const sim::HumanState& h : sim_->world().humans())
  {
    geometry_msgs::Pose2D hp;
    hp.x = h.position_m.x();
    hp.y = h.position_m.y();
    hp.theta = h.heading_rad;
    gt->humans.push_back(hp);
    geometry_msgs::Vector3 hv;
    hv.x = h.velocity_m_s.x();
    hv.y = h.velocity_m_s.y();
    gt->human_velocities.push_back(hv);
    gt->human_radii_m.push_back(static_cast<float>(h.radius_m));
  }
  const sim::RunMetrics& mt = sim_->metrics();
  gt->human_contacts = static_cast<uint32_t>(mt.human_contacts);
  gt->obstacle_contacts = static_cast<uint32_t>(mt.obstacle_contacts);
  gt->min_human_clearance_m = static_cast<float>(mt.min_human_clearance_m);
  gt->goal_reached = mt.reached_goal;
  gt->missed_cycles = static_cast<uint32_t>(missed_cycles_);
  truth_pub_.publish(boost::shared_ptr<const human_friendly_robot::GroundTruth>(gt));
}

std::optional<MotorCommand> SimRos::waitForCommand(int32_t sensor_seq, double timeout_s)
{
  std::unique_lock<std::mutex> lock(mutex_);
  std::optional<MotorCommand> found;
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] {
    while (!commands_.empty())
    {
      const MotorCommand c = commands_.front();
      commands_.pop_front();
      if (c.sensor_seq == sensor_seq)
      {
        found = c;
        return true;
      }
    }
    return !ros::ok();
  });
  return found;
}

void SimRos::applyPendingCommands()
{
  std::deque<MotorCommand> pending;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending.swap(commands_);
  }
  for (const MotorCommand& c : pending) sim_->applyCommand(c);
}

void SimRos::scoreDetection(int32_t sensor_seq, double timeout_s)
{
  human_friendly_robot::HumanZonesConstPtr zones;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                 [&] { return zones_ && static_cast<int32_t>(zones_->sensor_seq) >= sensor_seq; });
    zones = zones_;
  }
  if (!zones || static_cast<int32_t>(zones->sensor_seq) != sensor_seq || !zones->trusted) return;
  const Perception perception = fromMsg(*zones);
  const std::vector<bool> present =
      sim::humansInZones(sim_->world(), sim_->robotPose(), sim::sectorsOf(perception));
  for (size_t i = 0; i < present.size() && i < perception.zones.size(); ++i)
    detection_.add(present[i], perception.zones[i].decision == ZoneClass::HUMAN);
}

void SimRos::render()
{
  if (!renderer_) return;
  const bool snapshot_due =
      next_snapshot_ < options_.snapshot_times_s.size() && sim_->timeS() >= options_.snapshot_times_s[next_snapshot_];
  if (!renderer_->videoOpen() && !snapshot_due) return;
  human_friendly_robot::HumanZonesConstPtr zones;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    zones = zones_;
  }
  const Perception perception = zones ? fromMsg(*zones) : Perception{};
  renderer_->render(*sim_, zones ? &perception : nullptr);
  if (renderer_->videoOpen()) renderer_->writeVideoFrame();
  while (snapshot_due && next_snapshot_ < options_.snapshot_times_s.size() &&
         sim_->timeS() >= options_.snapshot_times_s[next_snapshot_])
  {
    char name[64];
    std::snprintf(name, sizeof(name), "/snapshot_%c_%05.1fs.png", static_cast<char>('a' + next_snapshot_ % 26),
                  sim_->timeS());
    renderer_->writePng(options_.snapshot_dir + name);
    ++next_snapshot_;
  }
}

int SimRos::run()
{
  if (!waitForStack()) return 2;
  const double wall_start = wallNow();
  const bool lockstep = options_.time_mode == "lockstep";
  while (ros::ok() && !sim_->done())
  {
    if (lockstep)
    {
      const sim::StepOutput& out = sim_->runToNextSensorFrame();
      sendHeartbeat();
      publishFrameOutputs(out);
      if (out.sensor_frames.empty())
      {
        // A scripted sensor dropout: no frame to answer. Run in real time so
        // that the stack's wall-clock watchdogs see the silence as they would
        // on the robot, and apply the stop commands they send.
        publishClock();
        publishGroundTruth();
        std::this_thread::sleep_for(std::chrono::microseconds(sim_->params().sensor_period_us));
        applyPendingCommands();
        render();
        continue;
      }
      const int32_t seq = out.sensor_frames.back().seq;
      const std::optional<MotorCommand> c = waitForCommand(seq, options_.lockstep_timeout_s);
      // Time and ground truth of this frame (the world has not moved yet)
      // only now: /clock wakes every node of the stack, and on 2 cores that
      // burst delayed the frame -> command chain.
      publishClock();
      publishGroundTruth();
      if (c)
        sim_->applyCommand(*c);
      else
        ++missed_cycles_;
      scoreDetection(seq, c ? options_.lockstep_timeout_s : 0.0);
      render();
    }
    else
    {
      applyPendingCommands();
      const double target_s = (wallNow() - wall_start) * options_.rate;
      if (sim_->timeS() >= target_s)
      {
        std::this_thread::sleep_for(std::chrono::microseconds(500));
        continue;
      }
      const double dt_s = std::min(target_s - sim_->timeS(), 1e-6 * static_cast<double>(sim_->params().tick_us));
      const sim::StepOutput& out = sim_->step(dt_s);
      publishClock();
      sendHeartbeat();
      publishFrameOutputs(out);
      if (!out.sensor_frames.empty())
      {
        publishGroundTruth();
        scoreDetection(out.sensor_frames.back().seq - 1, 0.0);
        render();
      }
    }
  }
  finish(wallNow() - wall_start);
  return 0;
}

void SimRos::finish(double wall_time_s)
{
  sim::RunResult result = sim_->result();
  result.mode = "stack";
  result.wall_time_s = wall_time_s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!latency_ms_.empty()) result.latency = sim::latencyStats(latency_ms_);
  }
  result.detection = detection_;
  if (missed_cycles_ > 0)
  {
    result.passed = false;
    result.failures.push_back(std::to_string(missed_cycles_) + " lockstep cycles without a motor command");
  }
  if (renderer_)
  {
    renderer_->closeVideo();
    if (!options_.trajectory_png.empty())
    {
      renderer_->renderTrajectory(*sim_);
      renderer_->writePng(options_.trajectory_png);
    }
  }
  if (!options_.results_file.empty() && !sim::writeJson(result, options_.results_file))
    ROS_ERROR_STREAM("simulator: cannot write " << options_.results_file);
  const sim::RunMetrics& m = result.metrics;
  ROS_INFO_STREAM("simulator: '" << scenario_.name << "' "
                                 << (m.reached_goal ? "reached the goal" : "did not reach the goal") << " at sim "
                                 << m.sim_time_s << " s, min human clearance " << m.min_human_clearance_m
                                 << " m, contacts " << m.human_contacts << " human / " << m.obstacle_contacts
                                 << " obstacle, " << missed_cycles_ << " missed cycles, "
                                 << (result.passed ? "PASSED" : "FAILED"));
}

}  // namespace hfr
