// rostest: the bridge nodelet against a fake MCU and motor driver speaking
// LCM over udpm in the private network namespace: ranges appear on ROS,
// cmd_vel reaches the driver, the watchdogs stop the motors in time, and bad
// packets are refused without harm.
#include "human_friendly_robot/bridge/codec.h"
#include "netns_guard.h"

#include <geometry_msgs/Twist.h>
#include <human_friendly_robot/SensorFrame.h>
#include <lcm/lcm-cpp.hpp>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <mutex>
#include <thread>

namespace {

using human_friendly_robot::SensorFrame;

constexpr int SONARS = 8;  // config/robot.yaml
constexpr int PIRS = 4;
constexpr double WHEEL_RADIUS_M = 0.05;
constexpr double WHEEL_SEPARATION_M = 0.30;
constexpr double TICKS_PER_REV = 4096;
constexpr double SPEED_TOLERANCE = 1e-6;
constexpr double CMD_VEL_TIMEOUT_S = 0.25;
constexpr double WATCHDOG_SLACK_S = 0.1;  // one timer period plus transport

double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The fake MCU + motor driver: publishes frames and states, records commands.
class FakeHardware
{
public:
  FakeHardware() : lcm_(hfr::test::lcmUrl())
  {
    lcm_.subscribe(hfr::channel::MOTOR_COMMAND, &FakeHardware::onCommand, this);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(20);
    });
  }
  ~FakeHardware()
  {
    stop_ = true;
    thread_.join();
  }

  void sendFrame(int32_t seq, float front_range_m, bool pir0, int sonars = SONARS)
  {
    hfr::McuFrame f;
    f.utime = 50000LL * seq;
    f.seq = seq;
    f.sonar_range_m.assign(sonars, 0.0f);
    f.sonar_status.assign(sonars, hfr::SonarStatus::NO_ECHO);
    if (sonars > 0)
    {
      f.sonar_range_m[0] = front_range_m;
      f.sonar_status[0] = hfr::SonarStatus::OK;
    }
    f.pir_triggered.assign(PIRS, false);
    f.pir_triggered[0] = pir0;
    publish(hfr::channel::SENSOR_FRAME, hfr::bridge::encode(f));
  }

  void sendState(int32_t seq, int32_t left_ticks, int32_t right_ticks, int32_t faults = 0)
  {
    hfr::MotorState s;
    s.utime = 20000LL * seq;
    s.seq = seq;
    s.left_ticks = left_ticks;
    s.right_ticks = right_ticks;
    s.fault_flags = faults;
    publish(hfr::channel::MOTOR_STATE, hfr::bridge::encode(s));
  }

  void publish(const char* channel, const std::vector<uint8_t>& bytes)
  {
    lcm_.publish(channel, bytes.data(), static_cast<unsigned>(bytes.size()));
  }

  struct Received
  {
    hfr::MotorCommand command;
    double at_s = 0.0;
  };

  std::vector<Received> commands()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_;
  }
  void clear()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.clear();
  }

private:
  void onCommand(const lcm::ReceiveBuffer* rbuf, const std::string&)
  {
    hfr::MotorCommand c;
    std::string error;
    if (!hfr::bridge::decode(rbuf->data, rbuf->data_size, c, error)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back({c, steadyNow()});
  }

  lcm::LCM lcm_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<Received> commands_;
};

class BridgeNodelet : public ::testing::Test
{
protected:
  void SetUp() override
  {
    std::string why;
    ASSERT_TRUE(hfr::test::insidePrivateNetns(why)) << why;
    hw_ = std::make_unique<FakeHardware>();
    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    frame_sub_ = nh_.subscribe("sensor_frame", 50, &BridgeNodelet::onFrame, this);
    range_sub_ = nh_.subscribe("sonar/0", 50, &BridgeNodelet::onRange, this);
    odom_sub_ = nh_.subscribe("odom", 50, &BridgeNodelet::onOdom, this);
    ASSERT_TRUE(waitFor([&] { return cmd_pub_.getNumSubscribers() > 0 && frame_sub_.getNumPublishers() > 0; }, 20.0))
        << "the bridge nodelet did not come up";
  }

  void onFrame(const human_friendly_robot::SensorFrameConstPtr& m) { frame_ = m; }
  void onRange(const sensor_msgs::RangeConstPtr& m) { range_ = m; }
  void onOdom(const nav_msgs::OdometryConstPtr& m) { odom_ = m; }

  bool waitFor(const std::function<bool()>& done, double timeout_s)
  {
    const double deadline = steadyNow() + timeout_s;
    while (!done() && steadyNow() < deadline)
    {
      ros::spinOnce();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return done();
  }

  /// Sends frames at 20 Hz until one comes back on sensor_frame (the first
  /// ones may go out before the subscription is connected).
  bool sendFrameUntilSeen(float front_range_m, bool pir0, int sonars = SONARS)
  {
    for (int attempt = 0; attempt < 100; ++attempt)
    {
      hw_->sendFrame(++seq_, front_range_m, pir0, sonars);
      if (waitFor([&] { return frame_ && frame_->seq == static_cast<uint32_t>(seq_); }, 0.05)) return true;
    }
    return false;
  }

  /// Frames at 20 Hz (keeps the sensor watchdog fed) while cmd_vel is sent.
  void drive(double seconds, double v, double omega, bool send_cmd = true)
  {
    const double end = steadyNow() + seconds;
    while (steadyNow() < end)
    {
      hw_->sendFrame(++seq_, 1.5f, false);
      if (send_cmd)
      {
        geometry_msgs::Twist t;
        t.linear.x = v;
        t.angular.z = omega;
        cmd_pub_.publish(t);
      }
      waitFor([] { return false; }, 0.05);
    }
  }

  ros::NodeHandle nh_;
  std::unique_ptr<FakeHardware> hw_;
  ros::Publisher cmd_pub_;
  ros::Subscriber frame_sub_, range_sub_, odom_sub_;
  human_friendly_robot::SensorFrameConstPtr frame_;
  sensor_msgs::RangeConstPtr range_;
  nav_msgs::OdometryConstPtr odom_;
  // One MCU stream for all tests: the bridge drops frames older than the last
  // one it saw (reordering), so seq must keep increasing across tests.
  static int32_t seq_;
};

int32_t BridgeNodelet::seq_ = 1000;

TEST_F(BridgeNodelet, SensorFramesBecomeRangesAndFrames)
{
  // sonar/0 connects on its own, after sensor_frame on a loaded host: keep
  // sending until a range arrives, bounded by time, not by a frame count.
  ASSERT_TRUE(waitFor([&] { return range_sub_.getNumPublishers() > 0; }, 20.0)) << "no publisher on sonar/0";
  const double deadline = steadyNow() + 10.0;
  while (!range_ && steadyNow() < deadline) ASSERT_TRUE(sendFrameUntilSeen(1.25f, true));
  ASSERT_TRUE(range_) << "nothing on sonar/0";
  EXPECT_TRUE(frame_->valid) << frame_->invalid_reason;
  EXPECT_EQ(frame_->range_m.size(), static_cast<size_t>(SONARS));
  EXPECT_FLOAT_EQ(frame_->range_m[0], 1.25f);
  EXPECT_TRUE(std::isinf(frame_->range_m[1])) << "no echo is +inf (REP 117)";
  EXPECT_TRUE(frame_->pir_triggered[0]);
  EXPECT_EQ(range_->header.frame_id, "sonar_0");
  EXPECT_EQ(range_->radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_FLOAT_EQ(range_->range, 1.25f);
  EXPECT_NEAR(range_->max_range, 3.0, 1e-6);
  EXPECT_NEAR(range_->field_of_view, 0.5236, 1e-4);
}

TEST_F(BridgeNodelet, MalformedFramesNeverReachFusionAsData)
{
  // Wrong sonar count: published as invalid with the reason.
  ASSERT_TRUE(sendFrameUntilSeen(1.0f, false, 3));
  EXPECT_FALSE(frame_->valid);
  EXPECT_NE(frame_->invalid_reason.find("3 sonar readings"), std::string::npos) << frame_->invalid_reason;
  // Garbage bytes on the channel: dropped; the next good frame still works.
  hw_->publish(hfr::channel::SENSOR_FRAME, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  ASSERT_TRUE(sendFrameUntilSeen(-2.0f, false));  // negative range: that sonar becomes a fault
  EXPECT_TRUE(frame_->valid);
  EXPECT_EQ(frame_->sonar_status[0], SensorFrame::STATUS_FAULT);
  EXPECT_TRUE(std::isnan(frame_->range_m[0]));
}

TEST_F(BridgeNodelet, CmdVelReachesTheDriverAnsweringTheLastFrame)
{
  drive(0.6, 0.2, 0.5);
  // A cmd_vel (TCP) may overtake the frame sent just before it (LCM): send
  // one more once the bridge has published the last frame.
  ASSERT_TRUE(waitFor([&] { return frame_ && frame_->seq == static_cast<uint32_t>(seq_); }, 1.0));
  hw_->clear();
  geometry_msgs::Twist t;
  t.linear.x = 0.2;
  t.angular.z = 0.5;
  cmd_pub_.publish(t);
  ASSERT_TRUE(waitFor([&] { return !hw_->commands().empty(); }, 1.0));
  const auto cmds = hw_->commands();
  const hfr::MotorCommand& c = cmds.back().command;
  EXPECT_TRUE(c.enable);
  EXPECT_EQ(c.sensor_seq, seq_);
  // v = 0.2 m/s, omega = 0.5 rad/s: wheels (v -+ omega * b / 2) / r.
  EXPECT_NEAR(c.left_rad_s, (0.2 - 0.5 * WHEEL_SEPARATION_M / 2) / WHEEL_RADIUS_M, SPEED_TOLERANCE);
  EXPECT_NEAR(c.right_rad_s, (0.2 + 0.5 * WHEEL_SEPARATION_M / 2) / WHEEL_RADIUS_M, SPEED_TOLERANCE);
  EXPECT_EQ(c.timeout_ms, 300);
}

TEST_F(BridgeNodelet, WatchdogStopsTheMotorsWhenCmdVelStops)
{
  drive(0.5, 0.3, 0.0);
  hw_->clear();
  const double last_cmd_vel_s = steadyNow();
  drive(0.8, 0.0, 0.0, false);  // frames keep coming, cmd_vel does not
  const auto cmds = hw_->commands();
  bool stopped = false;
  for (const auto& r : cmds)
  {
    if (!r.command.enable)
    {
      EXPECT_LT(r.at_s - last_cmd_vel_s, CMD_VEL_TIMEOUT_S + WATCHDOG_SLACK_S) << "stop came too late";
      EXPECT_NEAR(r.command.left_rad_s, 0.0, SPEED_TOLERANCE);
      EXPECT_NEAR(r.command.right_rad_s, 0.0, SPEED_TOLERANCE);
      stopped = true;
      break;
    }
  }
  EXPECT_TRUE(stopped) << "no disabling command after cmd_vel stopped (" << cmds.size() << " commands)";
}

TEST_F(BridgeNodelet, WatchdogStopsTheMotorsWhenSensorFramesStop)
{
  drive(0.5, 0.3, 0.0);
  hw_->clear();
  // cmd_vel continues, frames do not: 3 periods (0.15 s) later every command is a stop.
  const double end = steadyNow() + 0.6;
  while (steadyNow() < end)
  {
    geometry_msgs::Twist t;
    t.linear.x = 0.3;
    cmd_pub_.publish(t);
    waitFor([] { return false; }, 0.05);
  }
  const auto cmds = hw_->commands();
  ASSERT_FALSE(cmds.empty());
  EXPECT_FALSE(cmds.back().command.enable);
  // Frames return: driving resumes.
  drive(0.4, 0.3, 0.0);
  EXPECT_TRUE(hw_->commands().back().command.enable);
}

TEST_F(BridgeNodelet, MotorFaultStopsUntilCleared)
{
  drive(0.3, 0.3, 0.0);
  hw_->sendState(1, 0, 0, hfr::motor_fault::OVERCURRENT);
  waitFor([] { return false; }, 0.1);
  hw_->clear();
  drive(0.3, 0.3, 0.0);
  ASSERT_FALSE(hw_->commands().empty());
  EXPECT_FALSE(hw_->commands().back().command.enable);
  hw_->sendState(2, 0, 0, 0);
  waitFor([] { return false; }, 0.1);
  drive(0.3, 0.3, 0.0);
  EXPECT_TRUE(hw_->commands().back().command.enable);
}

TEST_F(BridgeNodelet, EncoderTicksBecomeOdometry)
{
  // Both wheels one full turn forward: 2 pi r = 0.314 m straight ahead.
  int32_t s = 100;
  hw_->sendState(s++, 0, 0);
  for (int k = 1; k <= 20; ++k)
  {
    const int32_t t = static_cast<int32_t>(TICKS_PER_REV * k / 20);
    hw_->sendState(s++, t, t);
    waitFor([] { return false; }, 0.02);
  }
  ASSERT_TRUE(waitFor([&] { return odom_ && odom_->pose.pose.position.x > 0.3; }, 3.0));
  EXPECT_NEAR(odom_->pose.pose.position.x, 2 * M_PI * WHEEL_RADIUS_M, 1e-3);
  EXPECT_NEAR(odom_->pose.pose.position.y, 0.0, 1e-3);
  EXPECT_EQ(odom_->header.frame_id, "odom");
  EXPECT_EQ(odom_->child_frame_id, "base_link");
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bridge_nodelet_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
