// ROS <-> core conversions (ros/conversions.h): round trips and REP 117
// semantics, without a roscore.
#include "human_friendly_robot/bridge/fusion_input.h"
#include "human_friendly_robot/ros/conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

constexpr double FLOAT_TOLERANCE = 1e-6;  // messages carry float32
using FrameMsg = human_friendly_robot::SensorFrame;

hfr::McuFrame frame()
{
  hfr::McuFrame f;
  f.seq = 42;
  f.sonar_range_m = {1.5f, 0.0f, -1.0f};
  f.sonar_status = {hfr::SonarStatus::OK, hfr::SonarStatus::NO_ECHO, hfr::SonarStatus::OK};
  f.pir_triggered = {true, false};
  return f;
}

}  // namespace

TEST(Conversions, ValidatedFrameToMsgToFusionInput)
{
  hfr::bridge::FrameCheck check;
  check.usable = true;
  check.sonar_ok = {1, 1, 0};  // the validator refused the negative range
  check.pir_ok = {1, 0};
  std_msgs::Header h;
  h.stamp.fromSec(12.5);
  hfr::evidence::SensorFrame fused_in;
  hfr::bridge::toFusionInput(frame(), check, 12.5, fused_in);
  FrameMsg msg;
  hfr::toMsg(fused_in, check, 0, h, msg);
  EXPECT_TRUE(msg.valid);
  EXPECT_EQ(msg.seq, 42u);
  EXPECT_FLOAT_EQ(msg.range_m[0], 1.5f);
  EXPECT_EQ(msg.sonar_status[0], FrameMsg::STATUS_OK);
  EXPECT_TRUE(std::isinf(msg.range_m[1]) && msg.range_m[1] > 0) << "no echo is +inf (REP 117)";
  EXPECT_TRUE(std::isnan(msg.range_m[2])) << "a refused reading is NaN";
  EXPECT_EQ(msg.sonar_status[2], FrameMsg::STATUS_FAULT);

  hfr::evidence::SensorFrame in;
  hfr::fromMsg(msg, in);
  EXPECT_NEAR(in.stamp_s, 12.5, FLOAT_TOLERANCE);
  EXPECT_EQ(in.seq, 42u);
  EXPECT_NEAR(in.sonar_range_m[0], 1.5, FLOAT_TOLERANCE);
  EXPECT_TRUE(std::isinf(in.sonar_range_m[1]));
  EXPECT_EQ(in.sonar_valid[2], 0);
  EXPECT_EQ(in.sonar_valid[0], 1);
  EXPECT_TRUE(in.pir_triggered[0]);
  EXPECT_EQ(in.pir_valid[1], 0) << "PIR refused by the validator";
}

TEST(Conversions, RejectedFrameInvalidatesEverySensor)
{
  hfr::bridge::FrameCheck check;
  check.usable = false;
  check.reason = "frame has 3 sonar readings, the robot has 8";
  hfr::evidence::SensorFrame fused_in;
  hfr::bridge::toFusionInput(frame(), check, 0.0, fused_in);
  FrameMsg msg;
  hfr::toMsg(fused_in, check, 0, std_msgs::Header(), msg);
  EXPECT_FALSE(msg.valid);
  EXPECT_EQ(msg.invalid_reason, check.reason);
  hfr::evidence::SensorFrame in;
  hfr::fromMsg(msg, in);
  for (uint8_t v : in.sonar_valid) EXPECT_EQ(v, 0);
  for (uint8_t v : in.pir_valid) EXPECT_EQ(v, 0);
}

TEST(Conversions, PerceptionRoundTripThroughHumanZones)
{
  hfr::evidence::FusionOutput out;
  hfr::Perception& p = out.perception;
  p.stamp_s = 3.25;
  p.sensor_seq = 9;
  p.trusted = true;
  hfr::ZoneReport z;
  z.bearing_min_rad = -0.4;
  z.bearing_max_rad = 0.4;
  z.range_min_m = 0.2;
  z.range_max_m = 3.2;
  z.range_m = 1.1;
  z.bearing_rad = 0.1;
  z.p_human = 0.8;
  z.decision = hfr::ZoneClass::HUMAN;
  z.still_person = true;
  z.planar = true;
  z.arrived = true;
  p.zones = {z, hfr::ZoneReport{}};
  p.nearest_human = {true, 1.1, 0.1};
  out.zones.resize(2);
  std_msgs::Header h;
  h.stamp.fromSec(3.25);
  human_friendly_robot::HumanZones msg;
  hfr::toMsg(out, h, msg);
  EXPECT_NEAR(msg.zones[1].m_unknown, 1.0, FLOAT_TOLERANCE) << "default mass is vacuous";

  const hfr::Perception back = hfr::fromMsg(msg);
  EXPECT_NEAR(back.stamp_s, 3.25, FLOAT_TOLERANCE);
  EXPECT_EQ(back.sensor_seq, 9u);
  EXPECT_TRUE(back.trusted);
  ASSERT_EQ(back.zones.size(), 2u);
  EXPECT_EQ(back.zones[0].decision, hfr::ZoneClass::HUMAN);
  EXPECT_EQ(back.zones[1].decision, hfr::ZoneClass::UNKNOWN);
  EXPECT_TRUE(back.zones[0].still_person);
  EXPECT_FALSE(back.zones[1].still_person);
  EXPECT_TRUE(back.zones[0].planar);
  EXPECT_TRUE(back.zones[0].arrived);
  EXPECT_FALSE(back.zones[1].planar);
  EXPECT_FALSE(back.zones[1].arrived);
  EXPECT_NEAR(back.zones[0].range_m, 1.1, FLOAT_TOLERANCE);
  EXPECT_NEAR(back.zones[0].p_human, 0.8, FLOAT_TOLERANCE);
  EXPECT_TRUE(std::isinf(back.zones[1].range_m));
  EXPECT_TRUE(back.nearest_human.valid);
  EXPECT_FALSE(back.nearest_obstacle.valid);
}

TEST(Conversions, UnknownDecisionCodeIsUnknown)
{
  human_friendly_robot::HumanZones msg;
  msg.zones.resize(1);
  msg.zones[0].decision = 200;
  EXPECT_EQ(hfr::fromMsg(msg).zones[0].decision, hfr::ZoneClass::UNKNOWN);
}

TEST(Conversions, OdometryAndRanges)
{
  const hfr::RobotConfig robot = hfr::RobotConfig::reference();
  nav_msgs::Odometry odom;
  geometry_msgs::TransformStamped tf;
  hfr::toMsg(hfr::Pose2{1.0, 2.0, hfr::PI / 2}, {0.3, 0.1}, robot, ros::Time(5.0), odom, tf);
  EXPECT_EQ(odom.header.frame_id, "odom");
  EXPECT_EQ(odom.child_frame_id, "base_link");
  EXPECT_NEAR(odom.pose.pose.orientation.z, std::sin(hfr::PI / 4), FLOAT_TOLERANCE);
  EXPECT_NEAR(odom.twist.twist.linear.x, 0.3, FLOAT_TOLERANCE);
  EXPECT_EQ(tf.child_frame_id, "base_link");
  EXPECT_NEAR(tf.transform.translation.y, 2.0, FLOAT_TOLERANCE);

  sensor_msgs::Range r;
  hfr::toMsg(robot.sonars[3], hfr::SonarStatus::FAULT, 1.0f, true, ros::Time(1.0), 1.0, r);
  EXPECT_EQ(r.header.frame_id, "sonar_3");
  EXPECT_TRUE(std::isnan(r.range));
  hfr::toMsg(robot.sonars[3], hfr::SonarStatus::OK, 1.0f, false, ros::Time(1.0), 1.0, r);
  EXPECT_TRUE(std::isnan(r.range)) << "a reading the validator refused is not data";
}

// The in-process pipeline mirrors two roundings of the ROS path bit for bit
// (the stack and the in-process runs must take the same decisions).
TEST(Conversions, PeerStampSecondsIsWhatRosTimeGives)
{
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int64_t> utime(0, int64_t{4000000000} * 1000000);
  for (int i = 0; i < 100000; ++i)
  {
    const int64_t u = i < 2000 ? int64_t{50000} * i : utime(rng);  // frame times, then anything
    ros::Time t;
    t.fromNSec(static_cast<uint64_t>(u) * 1000u);
    ASSERT_EQ(hfr::peerStampSeconds(u), t.toSec()) << u;
  }
  EXPECT_EQ(hfr::peerStampSeconds(-5), 0.0);
}

TEST(Conversions, YawThroughQuaternionIsWhatTheOdomMessageCarries)
{
  const hfr::RobotConfig robot = hfr::RobotConfig::reference();
  for (double yaw = -3.2; yaw <= 3.2; yaw += 0.0137)
  {
    nav_msgs::Odometry odom;
    geometry_msgs::TransformStamped tf;
    hfr::toMsg(hfr::Pose2{0.0, 0.0, yaw}, hfr::bridge::BodyTwist{}, robot, ros::Time(1.0), odom, tf);
    const geometry_msgs::Quaternion& q = odom.pose.pose.orientation;
    ASSERT_EQ(hfr::yawThroughQuaternion(yaw), hfr::yawFromQuaternion(q.x, q.y, q.z, q.w)) << yaw;
  }
}
