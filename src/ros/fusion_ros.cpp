#include "human_friendly_robot/ros/fusion_ros.h"

#include "human_friendly_robot/config/fusion_params_yaml.h"
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/ros/conversions.h"
#include "human_friendly_robot/ros/markers.h"
#include "human_friendly_robot/ros/params.h"

#include <human_friendly_robot/HumanZones.h>
#include <visualization_msgs/MarkerArray.h>

namespace hfr {

FusionRos::FusionRos(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh), inline_queue_(nh.getCallbackQueue()), updater_(nh, pnh)
{
  bool inline_callbacks = true;
  evidence::FusionParams params;
  robot_ = RobotConfig::reference();
  loadParams(pnh, [&](config::YamlReader& r) {
    config::YamlReader robot = r.child("robot");
    config::read(robot, robot_);
    config::YamlReader fusion = r.child("fusion");
    config::read(fusion, params);
    r.get("frame_period_s", frame_period_s_);
    stale_timeout_s_ = 3.0 * frame_period_s_;
    r.get("stale_timeout_s", stale_timeout_s_);
    r.get("inline_callbacks", inline_callbacks);
    if (!(frame_period_s_ > 0.0)) r.error("frame_period_s", "must be > 0");
    if (!(stale_timeout_s_ > frame_period_s_)) r.error("stale_timeout_s", "must be > frame_period_s");
    for (const std::string& p : evidence::FusionCycle::problems(params, robot_)) r.error("fusion", p);
    r.finish();
  });
  fusion_ = std::make_unique<evidence::FusionCycle>(params, robot_);

  zones_pub_ = nh_.advertise<human_friendly_robot::HumanZones>("human_zones", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("visualization", 2);
  ros::SubscribeOptions frame_options = ros::SubscribeOptions::create<human_friendly_robot::SensorFrame>(
      "sensor_frame", 10, [this](const human_friendly_robot::SensorFrameConstPtr& m) { onFrame(m); }, ros::VoidPtr(),
      inline_callbacks ? &inline_queue_ : nullptr);
  frame_options.transport_hints = ros::TransportHints().tcpNoDelay();
  updater_.setHardwareID("fusion");
  updater_.add("fusion", this, &FusionRos::diagnose);
  last_frame_wall_ = ros::WallTime::now();
  last_frame_stamp_ = ros::Time::now();
  // Callbacks run in other threads from here on: everything they use is set.
  frame_sub_ = nh_.subscribe(frame_options);
  // The timer is on the wall clock so that it keeps checking when sim time
  // stops; the age itself is measured in sim time under /use_sim_time.
  stale_timer_ = nh_.createWallTimer(ros::WallDuration(stale_timeout_s_ / 3.0), &FusionRos::onStaleCheck, this);
}

FusionRos::~FusionRos()
{
  // Both wait for a running callback (the frame's may be in the bridge's thread).
  frame_sub_.shutdown();
  stale_timer_.stop();
}

void FusionRos::onFrame(const human_friendly_robot::SensorFrameConstPtr& msg)
{
  const bool markers = markers_pub_.getNumSubscribers() > 0;  // not under mutex_: roscpp locks inside
  Outgoing outgoing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_frame_wall_ = ros::WallTime::now();
    last_frame_stamp_ = ros::Time::now();
    stale_ = false;
    ++frames_;
    if (!msg->valid)
    {
      ++rejected_frames_;
      last_problem_ = "bridge rejected frame " + std::to_string(msg->seq) + ": " + msg->invalid_reason;
    }
    last_seq_ = msg->seq;
    fromMsg(*msg, frame_);
    fusion_->fuse(frame_, out_);
    if (!out_.perception.trusted) ++untrusted_frames_;
    still_person_zones_ = 0;
    for (const hfr::ZoneReport& z : out_.perception.zones) still_person_zones_ += z.still_person ? 1 : 0;
    const std::vector<std::string> problems = out_.diagnostics.describe();
    if (!problems.empty()) last_problem_ = problems.front();
    std_msgs::Header header = msg->header;
    header.frame_id = robot_.base_frame;
    outgoing = makeMessages(out_, header, markers);
  }
  send(outgoing);
}

void FusionRos::onStaleCheck(const ros::WallTimerEvent&)
{
  const bool markers = markers_pub_.getNumSubscribers() > 0;
  Outgoing outgoing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Under sim time, staleness is measured in sim time: a simulator that
    // pauses (lockstep) pauses its sensors too. Otherwise on the wall clock,
    // so that staleness is seen even if ROS time stops.
    const double age_s = ros::Time::isSimTime() ? (ros::Time::now() - last_frame_stamp_).toSec()
                                                : (ros::WallTime::now() - last_frame_wall_).toSec();
    // Before the first frame there is nothing to retract (the bridge holds
    // the motors); afterwards, tell the controller that nothing around the
    // robot is known any more.
    if (age_s > stale_timeout_s_ && frames_ > 0)
    {
      if (!stale_) ++stale_events_;
      stale_ = true;
      evidence::FusionOutput blind;
      fusion_->markBlind(ros::Time::now().toSec(), last_seq_, blind);
      std_msgs::Header header;
      header.stamp = ros::Time::now();
      header.frame_id = robot_.base_frame;
      outgoing = makeMessages(blind, header, markers);
    }
  }
  send(outgoing);
  updater_.update();  // here, not per frame: it locks mutex_ (diagnose) and publishes
}

FusionRos::Outgoing FusionRos::makeMessages(const evidence::FusionOutput& out, const std_msgs::Header& header,
                                            bool markers) const
{
  Outgoing o;
  auto zones = boost::make_shared<human_friendly_robot::HumanZones>();
  toMsg(out, header, *zones);
  o.zones = zones;
  if (markers)
  {
    auto array = boost::make_shared<visualization_msgs::MarkerArray>();
    zoneMarkers(out.perception, header, *array);
    o.markers = array;
  }
  return o;
}

void FusionRos::send(const Outgoing& o)
{
  if (o.zones) zones_pub_.publish(o.zones);
  if (o.markers) markers_pub_.publish(o.markers);
}

void FusionRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  if (stale_)
    status.summaryf(DiagnosticStatus::ERROR, "no sensor frame for more than %.2f s: zones UNKNOWN", stale_timeout_s_);
  else if (!out_.perception.trusted)
    status.summary(DiagnosticStatus::ERROR, "perception untrusted: " + last_problem_);
  else if (!out_.diagnostics.describe().empty())
    status.summary(DiagnosticStatus::WARN, last_problem_);
  else
    status.summary(DiagnosticStatus::OK, "fusing");
  status.add("frames", frames_);
  status.add("frames rejected by the bridge", rejected_frames_);
  status.add("untrusted frames", untrusted_frames_);
  status.add("zones held as still people (last frame)", still_person_zones_);
  status.add("stale events", stale_events_);
  status.add("last sensor seq", last_seq_);
  status.add("last problem", last_problem_);
}

}  // namespace hfr
