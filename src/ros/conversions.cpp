#include "human_friendly_robot/ros/conversions.h"

#include <cmath>
#include <limits>

namespace hfr {

namespace {

using ZoneMsg = human_friendly_robot::ZoneState;
using FrameMsg = human_friendly_robot::SensorFrame;

uint8_t toMsg(ZoneClass c)
{
  switch (c)
  {
    case ZoneClass::FREE: return ZoneMsg::FREE;
    case ZoneClass::OBJECT: return ZoneMsg::OBJECT;
    case ZoneClass::HUMAN: return ZoneMsg::HUMAN;
    case ZoneClass::UNKNOWN: break;
  }
  return ZoneMsg::UNKNOWN;
}

ZoneClass fromMsg(uint8_t c)
{
  switch (c)
  {
    case ZoneMsg::FREE: return ZoneClass::FREE;
    case ZoneMsg::OBJECT: return ZoneClass::OBJECT;
    case ZoneMsg::HUMAN: return ZoneClass::HUMAN;
    default: return ZoneClass::UNKNOWN;  // includes values this build does not know
  }
}

}  // namespace

void fromMsg(const FrameMsg& msg, evidence::SensorFrame& out)
{
  out.stamp_s = msg.header.stamp.toSec();
  out.seq = msg.seq;
  const size_t n = msg.range_m.size();
  out.sonar_range_m.resize(n);
  out.sonar_valid.assign(n, msg.valid ? 1 : 0);
  for (size_t i = 0; i < n; ++i)
  {
    const uint8_t status = i < msg.sonar_status.size() ? msg.sonar_status[i] : uint8_t{FrameMsg::STATUS_FAULT};
    switch (status)
    {
      case FrameMsg::STATUS_OK: out.sonar_range_m[i] = msg.range_m[i]; break;
      case FrameMsg::STATUS_NO_ECHO: out.sonar_range_m[i] = std::numeric_limits<double>::infinity(); break;
      default:
        out.sonar_range_m[i] = std::numeric_limits<double>::quiet_NaN();
        out.sonar_valid[i] = 0;
    }
  }
  out.pir_triggered.assign(msg.pir_triggered.begin(), msg.pir_triggered.end());
  out.pir_valid.assign(msg.pir_triggered.size(), msg.valid ? 1 : 0);
  for (size_t j = 0; j < out.pir_valid.size(); ++j)
    if (j < msg.pir_valid.size() && !msg.pir_valid[j]) out.pir_valid[j] = 0;
  out.odom_valid = msg.odom_valid;
  out.odom_pose = Pose2{msg.odom_pose.x, msg.odom_pose.y, msg.odom_pose.theta};
}

void toMsg(const evidence::FusionOutput& fusion, const std_msgs::Header& header,
           human_friendly_robot::HumanZones& msg)
{
  const Perception& p = fusion.perception;
  msg.header = header;
  msg.sensor_seq = p.sensor_seq;
  msg.trusted = p.trusted;
  msg.zones.resize(p.zones.size());
  for (size_t i = 0; i < p.zones.size(); ++i)
  {
    const ZoneReport& r = p.zones[i];
    ZoneMsg& z = msg.zones[i];
    z.bearing_min_rad = r.bearing_min_rad;
    z.bearing_max_rad = r.bearing_max_rad;
    z.range_min_m = r.range_min_m;
    z.range_max_m = r.range_max_m;
    if (i < fusion.zones.size())
    {
      const evidence::MassFunction& m = fusion.zones[i].mass;
      z.m_human = m.mass(evidence::HUMAN);
      z.m_object = m.mass(evidence::OBJECT);
      z.m_free = m.mass(evidence::FREE);
      z.m_occupied = m.mass(evidence::OCCUPIED);
      z.m_not_human = m.mass(evidence::NOT_HUMAN);
      z.m_human_or_free = m.mass(evidence::HUMAN | evidence::FREE);
      z.m_unknown = m.mass(evidence::THETA);
    }
    z.belief_human = r.belief_human;
    z.plausibility_human = r.plausibility_human;
    z.p_human = r.p_human;
    z.conflict = r.conflict;
    z.range_m = r.range_m;
    z.bearing_rad = r.bearing_rad;
    z.decision = toMsg(r.decision);
    z.still_person = r.still_person;
    z.planar = r.planar;
    z.arrived = r.arrived;
  }
  msg.human_detected = p.nearest_human.valid;
  msg.human_range_m = p.nearest_human.range_m;
  msg.human_bearing_rad = p.nearest_human.bearing_rad;
  msg.obstacle_detected = p.nearest_obstacle.valid;
  msg.obstacle_range_m = p.nearest_obstacle.range_m;
  msg.obstacle_bearing_rad = p.nearest_obstacle.bearing_rad;
}

Perception fromMsg(const human_friendly_robot::HumanZones& msg)
{
  Perception p;
  p.stamp_s = msg.header.stamp.toSec();
  p.sensor_seq = msg.sensor_seq;
  p.trusted = msg.trusted;
  p.zones.resize(msg.zones.size());
  for (size_t i = 0; i < msg.zones.size(); ++i)
  {
    const ZoneMsg& z = msg.zones[i];
    ZoneReport& r = p.zones[i];
    r.bearing_min_rad = z.bearing_min_rad;
    r.bearing_max_rad = z.bearing_max_rad;
    r.range_min_m = z.range_min_m;
    r.range_max_m = z.range_max_m;
    r.range_m = z.range_m;
    r.bearing_rad = z.bearing_rad;
    r.p_human = z.p_human;
    r.belief_human = z.belief_human;
    r.plausibility_human = z.plausibility_human;
    r.conflict = z.conflict;
    r.decision = fromMsg(z.decision);
    r.still_person = z.still_person != 0;
    r.planar = z.planar != 0;
    r.arrived = z.arrived != 0;
  }
  p.nearest_human = {msg.human_detected != 0, msg.human_range_m, msg.human_bearing_rad};
  p.nearest_obstacle = {msg.obstacle_detected != 0, msg.obstacle_range_m, msg.obstacle_bearing_rad};
  return p;
}

namespace {

geometry_msgs::Quaternion yawQuaternion(double yaw_rad)
{
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw_rad);
  q.w = std::cos(0.5 * yaw_rad);
  return q;
}

}  // namespace

void toMsg(const evidence::SensorFrame& in, const bridge::FrameCheck& check, int32_t mcu_status,
           const std_msgs::Header& header, human_friendly_robot::SensorFrame& msg)
{
  msg.header = header;
  msg.seq = in.seq;
  msg.mcu_status = static_cast<uint32_t>(mcu_status);
  msg.valid = check.usable;
  msg.invalid_reason = check.reason;
  const size_t n = in.sonar_range_m.size();
  msg.range_m.resize(n);
  msg.sonar_status.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    const bool valid = i < in.sonar_valid.size() && in.sonar_valid[i];
    const double r = in.sonar_range_m[i];
    msg.range_m[i] = valid ? static_cast<float>(r) : std::numeric_limits<float>::quiet_NaN();
    msg.sonar_status[i] = !valid             ? FrameMsg::STATUS_FAULT
                          : std::isfinite(r) ? FrameMsg::STATUS_OK
                                             : FrameMsg::STATUS_NO_ECHO;
  }
  msg.pir_triggered.assign(in.pir_triggered.begin(), in.pir_triggered.end());
  msg.pir_valid.assign(in.pir_valid.begin(), in.pir_valid.end());
  msg.odom_valid = in.odom_valid;
  msg.odom_pose.x = in.odom_pose.x_m;
  msg.odom_pose.y = in.odom_pose.y_m;
  msg.odom_pose.theta = in.odom_pose.yaw_rad;
}

void toMsg(const SonarConfig& sonar, SonarStatus status, float range_m, bool usable, const ros::Time& stamp,
           double fov_margin, sensor_msgs::Range& msg)
{
  msg.header.stamp = stamp;
  msg.header.frame_id = sonar.frame_id;
  msg.radiation_type = sensor_msgs::Range::ULTRASOUND;
  msg.field_of_view = static_cast<float>(sonar.fov_rad * fov_margin);
  msg.min_range = static_cast<float>(sonar.min_range_m);
  msg.max_range = static_cast<float>(sonar.max_range_m);
  if (usable && status == SonarStatus::OK)
    msg.range = range_m;
  else if (usable && status == SonarStatus::NO_ECHO)
    msg.range = std::numeric_limits<float>::infinity();
  else
    msg.range = std::numeric_limits<float>::quiet_NaN();
}

void toMsg(const McuFrame& frame, const RobotConfig& robot, const std_msgs::Header& header,
           human_friendly_robot::PirState& msg)
{
  msg.header = header;
  msg.seq = static_cast<uint32_t>(frame.seq);
  msg.frame_ids.clear();
  for (const PirConfig& p : robot.pirs) msg.frame_ids.push_back(p.frame_id);
  msg.triggered.assign(frame.pir_triggered.begin(), frame.pir_triggered.end());
}

void toMsg(const Pose2& pose, const bridge::BodyTwist& twist, const RobotConfig& robot, const ros::Time& stamp,
           nav_msgs::Odometry& odom, geometry_msgs::TransformStamped& tf)
{
  odom.header.stamp = stamp;
  odom.header.frame_id = robot.odom_frame;
  odom.child_frame_id = robot.base_frame;
  odom.pose.pose.position.x = pose.x_m;
  odom.pose.pose.position.y = pose.y_m;
  odom.pose.pose.orientation = yawQuaternion(pose.yaw_rad);
  odom.twist.twist.linear.x = twist.v_m_s;
  odom.twist.twist.angular.z = twist.omega_rad_s;
  // Planar wheel odometry: x, y, yaw drift slowly; z, roll, pitch are fixed.
  constexpr double FIXED = 1e-9, DRIFT = 1e-3, UNUSED = 1e6;
  for (int i = 0; i < 36; ++i) odom.pose.covariance[i] = odom.twist.covariance[i] = 0.0;
  const double pose_var[6] = {DRIFT, DRIFT, FIXED, FIXED, FIXED, DRIFT};
  const double twist_var[6] = {DRIFT, UNUSED, FIXED, FIXED, FIXED, DRIFT};
  for (int i = 0; i < 6; ++i)
  {
    odom.pose.covariance[i * 7] = pose_var[i];
    odom.twist.covariance[i * 7] = twist_var[i];
  }
  tf.header = odom.header;
  tf.child_frame_id = robot.base_frame;
  tf.transform.translation.x = pose.x_m;
  tf.transform.translation.y = pose.y_m;
  tf.transform.rotation = odom.pose.pose.orientation;
}

geometry_msgs::TransformStamped sensorTransform(const RobotConfig& robot, const std::string& frame_id, double x_m,
                                                double y_m, double yaw_rad)
{
  geometry_msgs::TransformStamped t;
  t.header.frame_id = robot.base_frame;
  t.child_frame_id = frame_id;
  t.transform.translation.x = x_m;
  t.transform.translation.y = y_m;
  t.transform.rotation = yawQuaternion(yaw_rad);
  return t;
}

bridge::BodyTwist fromMsg(const geometry_msgs::Twist& msg)
{
  return {msg.linear.x, msg.angular.z};
}

}  // namespace hfr
