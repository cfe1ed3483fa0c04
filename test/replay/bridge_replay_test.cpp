// rostest: the bridge replays an LCM log (file:// provider) whose content is
// known (replay_pattern.h); every frame it publishes must carry exactly the
// recorded readings, in order, and odometry must follow the encoder ticks.
#include "replay_pattern.h"

#include <human_friendly_robot/SensorFrame.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

constexpr double WHEEL_RADIUS_M = 0.05;     // config/robot.yaml
constexpr double TICKS_PER_REV = 4096;
constexpr double ODOM_TOLERANCE_M = 1e-3;
constexpr size_t MIN_FRAMES = 60;           // of 200 in the 10 s log; the first ones may precede our subscription

struct Recorder
{
  std::vector<human_friendly_robot::SensorFrameConstPtr> frames;
  nav_msgs::OdometryConstPtr odom;
  sensor_msgs::RangeConstPtr range3;
  void onFrame(const human_friendly_robot::SensorFrameConstPtr& m) { frames.push_back(m); }
  void onOdom(const nav_msgs::OdometryConstPtr& m) { odom = m; }
  void onRange(const sensor_msgs::RangeConstPtr& m) { range3 = m; }
};

}  // namespace

TEST(BridgeReplay, ReplayedLogComesOutAsRecorded)
{
  ros::NodeHandle nh;
  Recorder rec;
  ros::Subscriber a = nh.subscribe("sensor_frame", 500, &Recorder::onFrame, &rec);
  ros::Subscriber b = nh.subscribe("odom", 500, &Recorder::onOdom, &rec);
  ros::Subscriber c = nh.subscribe("sonar/3", 500, &Recorder::onRange, &rec);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
  while (ros::WallTime::now() < deadline && (rec.frames.empty() || rec.frames.back()->seq < 199))
  {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ASSERT_GE(rec.frames.size(), MIN_FRAMES) << "too few frames replayed";
  EXPECT_EQ(rec.frames.back()->seq, 199u) << "the log's last frame did not come out";
  for (size_t n = 0; n < rec.frames.size(); ++n)
  {
    const auto& f = *rec.frames[n];
    if (n > 0)
    {
      EXPECT_EQ(f.seq, rec.frames[n - 1]->seq + 1) << "frames lost or reordered in the replay";
    }
    ASSERT_TRUE(f.valid) << f.invalid_reason;
    ASSERT_EQ(f.range_m.size(), static_cast<size_t>(hfr::test::REPLAY_SONARS));
    const int32_t k = static_cast<int32_t>(f.seq);
    for (int i = 0; i < 7; ++i) EXPECT_FLOAT_EQ(f.range_m[i], hfr::test::replayRange(k, i)) << "frame " << k;
    EXPECT_TRUE(std::isinf(f.range_m[7]));
    EXPECT_EQ(f.pir_triggered[0] != 0, k % 2 == 0);
  }
  ASSERT_TRUE(rec.range3);
  EXPECT_EQ(rec.range3->header.frame_id, "sonar_3");
  ASSERT_TRUE(rec.odom);
  // Straight ahead: x = ticks * 2 pi r / ticks_per_rev, relative to the first state replayed.
  EXPECT_NEAR(rec.odom->pose.pose.position.y, 0.0, ODOM_TOLERANCE_M);
  EXPECT_GT(rec.odom->pose.pose.position.x, 0.0);
  const double per_state_m = hfr::test::REPLAY_TICKS_PER_STATE * 2 * M_PI * WHEEL_RADIUS_M / TICKS_PER_REV;
  EXPECT_NEAR(std::fmod(rec.odom->pose.pose.position.x, per_state_m), 0.0, ODOM_TOLERANCE_M)
      << "odometry is not a whole number of encoder steps";
  EXPECT_NEAR(rec.odom->twist.twist.linear.x, per_state_m / 0.02, 1e-6 + 0.01 * per_state_m / 0.02);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bridge_replay_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
