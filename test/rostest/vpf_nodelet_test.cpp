// rostest: the VPF nodelet, loaded from launch/vpf.launch, answers every
// human_zones with one cmd_vel and a navigation_status; it refuses bad goals
// and stops on stale or untrusted input; with vpf/prediction it draws and
// reports the walkers it tracks.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <human_friendly_robot/HumanZones.h>
#include <human_friendly_robot/NavigationStatus.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>

namespace {

using human_friendly_robot::HumanZones;
using human_friendly_robot::NavigationStatus;
using human_friendly_robot::ZoneState;

constexpr double PERIOD_S = 0.05;
constexpr double STOPPED_M_S = 1e-9;
constexpr float INF = std::numeric_limits<float>::infinity();

class VpfNodelet : public ::testing::Test
{
protected:
  void SetUp() override
  {
    // map -> odom = (1, 0): goals given in map must be transformed with tf2.
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time::now();
    t.header.frame_id = "map";
    t.child_frame_id = "odom";
    t.transform.translation.x = 1.0;
    t.transform.rotation.w = 1.0;
    static_tf_.sendTransform(t);
    zones_pub_ = nh_.advertise<HumanZones>("human_zones", 10);
    odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
    goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 10, true);
    cmd_sub_ = nh_.subscribe("cmd_vel", 50, &VpfNodelet::onCmd, this);
    status_sub_ = nh_.subscribe("navigation_status", 50, &VpfNodelet::onStatus, this);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while ((zones_pub_.getNumSubscribers() == 0 || cmd_sub_.getNumPublishers() == 0) &&
           ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    ASSERT_GT(zones_pub_.getNumSubscribers(), 0u) << "the vpf nodelet did not subscribe human_zones";
  }

  void onCmd(const geometry_msgs::TwistConstPtr& m) { cmd_ = m; ++cmds_; }
  void onStatus(const human_friendly_robot::NavigationStatusConstPtr& m) { status_ = m; }

  static HumanZones freeZones()
  {
    HumanZones z;
    z.header.frame_id = "base_link";
    z.trusted = true;
    for (int i = 0; i < 8; ++i)
    {
      ZoneState s;
      s.bearing_min_rad = static_cast<float>(-M_PI / 8 + i * M_PI / 4);
      s.bearing_max_rad = static_cast<float>(M_PI / 8 + i * M_PI / 4);
      s.range_min_m = 0.2f;
      s.range_max_m = 3.2f;
      s.range_m = INF;
      s.decision = ZoneState::FREE;
      z.zones.push_back(s);
    }
    return z;
  }

  void sendGoal(const std::string& frame, double x, double y)
  {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = frame;
    g.header.stamp = ros::Time::now();
    g.pose.position.x = x;
    g.pose.position.y = y;
    g.pose.orientation.w = 1.0;
    goal_pub_.publish(g);
    ros::WallDuration(0.3).sleep();  // the nodelet's goal callback
  }

  /// @p frames cycles of odom (robot at the origin of odom) + zones; returns the last command.
  void cycle(int frames, const std::function<void(HumanZones&)>& edit = {}, bool send_odom = true)
  {
    for (int k = 0; k < frames; ++k)
    {
      if (send_odom)
      {
        nav_msgs::Odometry o;
        o.header.stamp = ros::Time::now();
        o.header.frame_id = "odom";
        o.child_frame_id = "base_link";
        o.pose.pose.orientation.w = 1.0;
        odom_pub_.publish(o);
      }
      HumanZones z = freeZones();
      z.header.stamp = ros::Time::now();
      z.sensor_seq = ++seq_;
      if (edit) edit(z);
      const int before = cmds_;
      zones_pub_.publish(z);
      waitFor([&] { return cmds_ > before && status_; }, 2.0);
      ros::WallDuration(PERIOD_S).sleep();
    }
  }

  bool waitFor(const std::function<bool()>& done, double timeout_s)
  {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (!done() && ros::WallTime::now() < deadline)
    {
      ros::spinOnce();
      ros::WallDuration(0.002).sleep();
    }
    return done();
  }

  ros::NodeHandle nh_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher zones_pub_, odom_pub_, goal_pub_;
  ros::Subscriber cmd_sub_, status_sub_;
  geometry_msgs::TwistConstPtr cmd_;
  human_friendly_robot::NavigationStatusConstPtr status_;
  int cmds_ = 0;
  uint32_t seq_ = 0;
};

TEST_F(VpfNodelet, OneCommandPerZonesMessage)
{
  const int before = cmds_;
  cycle(10);
  EXPECT_EQ(cmds_ - before, 10);
}

TEST_F(VpfNodelet, GoalInAnotherFrameIsTransformedAndDrivenTo)
{
  // odom's origin is at map (1, 0): a goal at map (3, 0) is odom (2, 0), straight ahead.
  sendGoal("map", 3.0, 0.0);
  cycle(20);
  ASSERT_TRUE(cmd_ && status_);
  EXPECT_EQ(status_->state, NavigationStatus::MOVING) << status_->message;
  EXPECT_GT(cmd_->linear.x, 0.05);
  EXPECT_NEAR(status_->goal.pose.position.x, 2.0, 1e-6);
  EXPECT_EQ(status_->goal.header.frame_id, "odom");
  EXPECT_NEAR(status_->distance_to_goal_m, 2.0, 1e-3);
}

TEST_F(VpfNodelet, NanGoalIsRefusedAndStops)
{
  sendGoal("odom", std::nan(""), 1.0);
  cycle(3);
  ASSERT_TRUE(cmd_ && status_);
  EXPECT_EQ(status_->state, NavigationStatus::STOPPED);
  EXPECT_EQ(status_->reason, NavigationStatus::REASON_INVALID_GOAL) << status_->message;
  EXPECT_NEAR(cmd_->linear.x, 0.0, STOPPED_M_S);
  EXPECT_NE(status_->message.find("NaN"), std::string::npos) << status_->message;
}

TEST_F(VpfNodelet, GoalInUnknownFrameIsRefused)
{
  sendGoal("nowhere", 1.0, 1.0);
  cycle(3);
  ASSERT_TRUE(status_);
  EXPECT_EQ(status_->reason, NavigationStatus::REASON_INVALID_GOAL) << status_->message;
  EXPECT_NE(status_->message.find("nowhere"), std::string::npos) << status_->message;
  EXPECT_NEAR(cmd_->linear.x, 0.0, STOPPED_M_S);
}

TEST_F(VpfNodelet, UntrustedPerceptionStops)
{
  sendGoal("odom", 2.0, 0.0);
  cycle(10);
  cycle(3, [](HumanZones& z) { z.trusted = false; });
  EXPECT_EQ(status_->state, NavigationStatus::STOPPED);
  EXPECT_EQ(status_->reason, NavigationStatus::REASON_UNTRUSTED_PERCEPTION) << status_->message;
  EXPECT_NEAR(cmd_->linear.x, 0.0, STOPPED_M_S);
}

TEST_F(VpfNodelet, StaleOdometryStops)
{
  sendGoal("odom", 2.0, 0.0);
  cycle(5);
  cycle(15, {}, false);  // zones keep coming, odometry does not (0.75 s > 0.3 s)
  EXPECT_EQ(status_->state, NavigationStatus::STOPPED);
  EXPECT_EQ(status_->reason, NavigationStatus::REASON_STALE_INPUT) << status_->message;
  EXPECT_NEAR(cmd_->linear.x, 0.0, STOPPED_M_S);
}

TEST_F(VpfNodelet, MissingZonesStopWithAZeroCommand)
{
  sendGoal("odom", 2.0, 0.0);
  cycle(10);
  ASSERT_GT(cmd_->linear.x, 0.0);
  EXPECT_TRUE(waitFor([&] { return status_->reason == NavigationStatus::REASON_STALE_INPUT; }, 1.0));
  EXPECT_NEAR(cmd_->linear.x, 0.0, STOPPED_M_S);
  EXPECT_NE(status_->message.find("no human_zones"), std::string::npos) << status_->message;
}

TEST_F(VpfNodelet, HumanAheadInTheHumanZoneTakesPriority)
{
  sendGoal("odom", 3.0, 0.0);
  cycle(10);
  cycle(5, [](HumanZones& z) {
    z.zones[0].decision = ZoneState::HUMAN;
    z.zones[0].range_m = 0.45f;  // 0.25 m beyond the 0.2 m rim: inside A0 (0.30 m)
    z.zones[0].bearing_rad = 0.0f;
    z.human_detected = true;
    z.human_range_m = 0.45f;
    z.human_bearing_rad = 0.0f;
  });
  EXPECT_EQ(status_->vpf_case, "HUMAN") << status_->message;
  EXPECT_LT(cmd_->linear.x, 0.05) << "must not drive on into a person";
}

TEST_F(VpfNodelet, TrackedWalkersAreDrawnInOdomAndReportedInDiagnostics)
{
  // config/vpf.yaml ships vpf/prediction on.
  visualization_msgs::MarkerArrayConstPtr markers;
  std::map<std::string, std::string> diagnostics;
  ros::Subscriber marker_sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "visualization", 10, [&](const visualization_msgs::MarkerArrayConstPtr& m) { markers = m; });
  ros::Subscriber diagnostics_sub = nh_.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 10, [&](const diagnostic_msgs::DiagnosticArrayConstPtr& a) {
        for (const diagnostic_msgs::DiagnosticStatus& s : a->status)
          if (s.name.find("vpf controller") != std::string::npos)
            for (const diagnostic_msgs::KeyValue& kv : s.values) diagnostics[kv.key] = kv.value;
      });
  ASSERT_TRUE(waitFor([&] { return marker_sub.getNumPublishers() > 0; }, 10.0));
  sendGoal("odom", 3.0, 0.0);
  // Someone walking at the robot from 2.5 m ahead at 0.4 m/s for 2 s.
  int k = 0;
  cycle(40, [&](HumanZones& z) {
    z.zones[0].decision = ZoneState::HUMAN;
    z.zones[0].range_m = static_cast<float>(2.5 - 0.02 * k++);
    z.zones[0].bearing_rad = 0.0f;
  });
  // A report from after the walk (the first ones may be from before it).
  EXPECT_TRUE(waitFor(
      [&] { return diagnostics.count("walkers tracked") > 0 && std::stoi(diagnostics["walkers tracked"]) >= 1; },
      3.0));
  EXPECT_EQ(diagnostics["walker prediction"], "on");
  ASSERT_EQ(diagnostics.count("walker tracker update [ms]"), 1u);
  const double update_ms = std::stod(diagnostics["walker tracker update [ms]"]);
  EXPECT_TRUE(std::isfinite(update_ms) && update_ms > 0.0) << update_ms;
  ASSERT_TRUE(markers);
  bool walker = false;
  for (const visualization_msgs::Marker& m : markers->markers)
    walker = walker || (m.ns == "walkers" && m.action == visualization_msgs::Marker::ADD &&
                        m.header.frame_id == "odom" && m.pose.position.x > 1.5);
  EXPECT_TRUE(walker) << "no walker marker in odom ahead of the robot";
}

TEST_F(VpfNodelet, TheMarkersOfAFrameDrawItsWalkers)
{
  // The tracker takes a frame's echoes after its command; the markers must
  // come after that, not show the frame before (no walker, on a first echo).
  std::map<ros::Time, visualization_msgs::MarkerArrayConstPtr> by_stamp;
  ros::Subscriber marker_sub = nh_.subscribe<visualization_msgs::MarkerArray>(
      "visualization", 50, [&](const visualization_msgs::MarkerArrayConstPtr& m) {
        if (!m->markers.empty()) by_stamp[m->markers.front().header.stamp] = m;
      });
  ASSERT_TRUE(waitFor([&] { return marker_sub.getNumPublishers() > 0; }, 10.0));
  sendGoal("odom", 3.0, 0.0);
  cycle(20);  // nobody: earlier tests' tracks coast out
  ros::Time stamp;
  cycle(1, [&](HumanZones& z) {
    z.zones[0].decision = ZoneState::HUMAN;
    z.zones[0].range_m = 2.0f;
    z.zones[0].bearing_rad = 0.0f;
    stamp = z.header.stamp;
  });
  ASSERT_TRUE(waitFor([&] { return by_stamp.count(stamp) > 0; }, 3.0)) << "no markers stamped with the frame";
  int walkers = 0;
  for (const visualization_msgs::Marker& m : by_stamp[stamp]->markers)
    if (m.ns == "walkers" && m.action == visualization_msgs::Marker::ADD &&
        m.type == visualization_msgs::Marker::CYLINDER)
    {
      ++walkers;
      // The body's centre behind the echo (PredictionParams::body_radius_m 0.25).
      EXPECT_NEAR(m.pose.position.x, 2.25, 1e-3);
      EXPECT_NEAR(m.pose.position.y, 0.0, 1e-3);
    }
  EXPECT_EQ(walkers, 1);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vpf_nodelet_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
