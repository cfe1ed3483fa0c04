// rostest: the fusion nodelet, loaded from launch/fusion.launch into a nodelet
// manager, turns synthetic sensor_frame messages into human_zones decisions.
#include <human_friendly_robot/HumanZones.h>
#include <human_friendly_robot/SensorFrame.h>
#include <ros/ros.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

namespace {

using human_friendly_robot::HumanZones;
using human_friendly_robot::SensorFrame;
using human_friendly_robot::ZoneState;

constexpr int SONARS = 8;  // config/robot.yaml
constexpr int PIRS = 4;
constexpr double PERIOD_S = 0.05;
constexpr double RANGE_TOLERANCE_M = 0.1;
constexpr double BEARING_TOLERANCE_RAD = 0.3;

class FusionNodelet : public ::testing::Test
{
protected:
  void SetUp() override
  {
    pub_ = nh_.advertise<SensorFrame>("sensor_frame", 10);
    sub_ = nh_.subscribe("human_zones", 50, &FusionNodelet::onZones, this);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while ((pub_.getNumSubscribers() == 0 || sub_.getNumPublishers() == 0) && ros::WallTime::now() < deadline)
      ros::WallDuration(0.05).sleep();
    ASSERT_GT(pub_.getNumSubscribers(), 0u) << "the fusion nodelet did not subscribe sensor_frame";
  }

  void onZones(const human_friendly_robot::HumanZonesConstPtr& msg) { last_ = msg; ++received_; }

  /// Publishes @p frames frames made by @p fill at 20 Hz; returns the last human_zones answering one.
  HumanZones::ConstPtr run(int frames, const std::function<void(SensorFrame&)>& fill)
  {
    for (int k = 0; k < frames; ++k)
    {
      SensorFrame f;
      f.header.stamp = ros::Time::now();
      f.header.frame_id = "base_link";
      f.seq = ++seq_;
      f.range_m.assign(SONARS, std::numeric_limits<float>::infinity());
      f.sonar_status.assign(SONARS, SensorFrame::STATUS_NO_ECHO);
      f.pir_triggered.assign(PIRS, false);
      f.valid = true;
      fill(f);
      pub_.publish(f);
      waitFor([&] { return last_ && last_->sensor_seq == seq_; }, 2.0);
      ros::WallDuration(PERIOD_S).sleep();
    }
    return last_;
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

  /// The zone whose sector contains @p bearing_rad.
  static const ZoneState* zoneAt(const HumanZones& z, double bearing_rad)
  {
    for (const ZoneState& s : z.zones)
    {
      const double width = std::remainder(s.bearing_max_rad - s.bearing_min_rad, 2 * M_PI);
      const double off = std::remainder(bearing_rad - s.bearing_min_rad, 2 * M_PI);
      const double w = width <= 0 ? width + 2 * M_PI : width;
      if ((off >= 0 ? off : off + 2 * M_PI) < w) return &s;
    }
    return nullptr;
  }

  ros::NodeHandle nh_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  HumanZones::ConstPtr last_;
  int received_ = 0;
  uint32_t seq_ = 0;
};

TEST_F(FusionNodelet, FreeSurroundingsGiveTrustedFreeZones)
{
  const HumanZones::ConstPtr z = run(10, [](SensorFrame&) {});
  ASSERT_TRUE(z);
  EXPECT_EQ(z->header.frame_id, "base_link");
  EXPECT_EQ(z->zones.size(), 8u);
  EXPECT_TRUE(z->trusted);
  EXPECT_FALSE(z->human_detected);
  for (const ZoneState& s : z->zones) EXPECT_NE(s.decision, ZoneState::HUMAN);
}

TEST_F(FusionNodelet, EchoWithTriggeredPirIsAHumanAhead)
{
  const HumanZones::ConstPtr z = run(20, [](SensorFrame& f) {
    f.range_m[0] = 1.0f;
    f.sonar_status[0] = SensorFrame::STATUS_OK;
    f.pir_triggered[0] = true;
  });
  ASSERT_TRUE(z);
  EXPECT_TRUE(z->trusted);
  const ZoneState* ahead = zoneAt(*z, 0.0);
  ASSERT_NE(ahead, nullptr);
  EXPECT_EQ(ahead->decision, ZoneState::HUMAN);
  EXPECT_GT(ahead->p_human, 0.6);
  ASSERT_TRUE(z->human_detected);
  EXPECT_NEAR(z->human_range_m, 1.2, RANGE_TOLERANCE_M);  // 1.0 m from a sonar on the 0.2 m rim
  EXPECT_NEAR(z->human_bearing_rad, 0.0, BEARING_TOLERANCE_RAD);
}

TEST_F(FusionNodelet, EchoWithSilentPirIsAnObstacleNotAHuman)
{
  const HumanZones::ConstPtr z = run(40, [](SensorFrame& f) {
    f.range_m[2] = 0.8f;  // sonar_2 looks left
    f.sonar_status[2] = SensorFrame::STATUS_OK;
  });
  ASSERT_TRUE(z);
  const ZoneState* left = zoneAt(*z, M_PI / 2);
  ASSERT_NE(left, nullptr);
  EXPECT_NE(left->decision, ZoneState::HUMAN);
  EXPECT_NEAR(left->range_m, 1.0, RANGE_TOLERANCE_M);
  ASSERT_TRUE(z->obstacle_detected);
  EXPECT_NEAR(z->obstacle_bearing_rad, M_PI / 2, BEARING_TOLERANCE_RAD);
}

TEST_F(FusionNodelet, FrameRejectedByTheBridgeIsUntrusted)
{
  const HumanZones::ConstPtr z = run(3, [](SensorFrame& f) {
    f.valid = false;
    f.invalid_reason = "test";
  });
  ASSERT_TRUE(z);
  EXPECT_FALSE(z->trusted);
}

TEST_F(FusionNodelet, MissingFramesMakeEveryZoneUnknown)
{
  ASSERT_TRUE(run(5, [](SensorFrame&) {}));
  ASSERT_TRUE(last_->trusted);
  const uint32_t seq = seq_;
  // Stop publishing: within the stale timeout (3 periods) plus a check period,
  // fusion must announce that it no longer knows anything.
  EXPECT_TRUE(waitFor([&] { return last_ && !last_->trusted; }, 1.0));
  EXPECT_EQ(last_->sensor_seq, seq);
  for (const ZoneState& s : last_->zones) EXPECT_EQ(s.decision, ZoneState::UNKNOWN);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fusion_nodelet_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
