// Benchmark nodelet (launch/bench_latency.launch, scripts/bench_latency): in
// the same manager as the bridge, it measures
//   1. an LCM SENSOR_FRAME published -> the bridge's sensor_frame received here,
//   2. a cmd_vel published here -> the bridge's MOTOR_COMMAND received on LCM,
// one at a time (ping-pong), for `~samples` rounds each, then prints p50 / p99
// / max and shuts ROS down. Not part of the robot stack.
#include "human_friendly_robot/bridge/codec.h"
#include "human_friendly_robot/bridge/lcm_link.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/sim/results.h"

#include <geometry_msgs/Twist.h>
#include <human_friendly_robot/SensorFrame.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

namespace hfr {

namespace {

double steadyNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

class BenchLatencyNodelet : public nodelet::Nodelet
{
public:
  ~BenchLatencyNodelet() override
  {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param("samples", samples_, 10000);
    pnh.param<std::string>("lcm_url", url_, "udpm://239.255.76.67:7667?ttl=0");
    pnh.param<std::string>("results", results_, "");
    frame_sub_ = nh.subscribe("sensor_frame", 10, &BenchLatencyNodelet::onFrame, this,
                              ros::TransportHints().tcpNoDelay());
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    link_ = std::make_unique<bridge::LcmLink>(url_);
    link_->subscribe(channel::MOTOR_COMMAND, [this](const std::string&, const uint8_t* d, size_t n) {
      MotorCommand c;
      std::string error;
      if (!bridge::decode(d, n, c, error)) return;
      std::lock_guard<std::mutex> lock(mutex_);
      last_command_s_ = steadyNow();
      ++commands_;
      cv_.notify_all();
    });
    link_->start(5);
    thread_ = std::thread([this] { run(); });
  }

  void onFrame(const human_friendly_robot::SensorFrameConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    last_frame_seq_ = static_cast<int64_t>(msg->seq);
    last_frame_s_ = steadyNow();
    cv_.notify_all();
  }

  McuFrame frame(int32_t seq) const
  {
    McuFrame f;
    f.seq = seq;
    f.utime = 50000LL * seq;  // the MCU's own 20 Hz clock, whatever the pace here
    f.sonar_range_m.assign(robot_.sonars.size(), 1.0f);
    f.sonar_status.assign(robot_.sonars.size(), SonarStatus::OK);
    f.pir_triggered.assign(robot_.pirs.size(), false);
    return f;
  }

  /// Waits for @p done (under the lock) up to 1 s; false on timeout.
  template <class Done>
  bool waitFor(std::unique_lock<std::mutex>& lock, Done done)
  {
    return cv_.wait_for(lock, std::chrono::seconds(1), done);
  }

  void run()
  {
    // Let the bridge and the subscriptions connect.
    std::this_thread::sleep_for(std::chrono::seconds(2));
    std::vector<double> frame_ms, cmd_ms;
    int lost_frames = 0, lost_cmds = 0;
    for (int32_t k = 1; k <= samples_ && !stop_ && ros::ok(); ++k)
    {
      const std::vector<uint8_t> bytes = bridge::encode(frame(k));
      const double t0 = steadyNow();
      link_->publish(channel::SENSOR_FRAME, bytes);
      {
        std::unique_lock<std::mutex> lock(mutex_);
        if (waitFor(lock, [&] { return last_frame_seq_ == k; }))
          frame_ms.push_back(1e3 * (last_frame_s_ - t0));
        else
          ++lost_frames;
      }
      geometry_msgs::Twist t;
      t.linear.x = 0.1;
      uint64_t before;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        before = commands_;
      }
      const double t1 = steadyNow();
      cmd_pub_.publish(t);
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // Frames and cmd_vel keep the bridge's watchdogs fed, so its timer
        // sends nothing: the next command is the answer to this cmd_vel.
        if (waitFor(lock, [&] { return commands_ > before; }))
          cmd_ms.push_back(1e3 * (last_command_s_ - t1));
        else
          ++lost_cmds;
      }
    }
    const sim::LatencyStats f = sim::latencyStats(frame_ms);
    const sim::LatencyStats c = sim::latencyStats(cmd_ms);
    char text[512];
    std::snprintf(text, sizeof(text),
                  "bench_latency: %zu frames  LCM SENSOR_FRAME -> ROS sensor_frame: p50 %.3f ms, p99 %.3f ms,"
                  " max %.3f ms (%d lost)\nbench_latency: %zu commands ROS cmd_vel -> LCM MOTOR_COMMAND: p50 %.3f ms,"
                  " p99 %.3f ms, max %.3f ms (%d lost)\nbench_latency: target p99 <= 0.5 ms each way: %s",
                  frame_ms.size(), f.p50_ms, f.p99_ms, f.max_ms, lost_frames, cmd_ms.size(), c.p50_ms, c.p99_ms,
                  c.max_ms, lost_cmds, (f.p99_ms <= 0.5 && c.p99_ms <= 0.5) ? "met" : "NOT met");
    std::printf("%s\n", text);
    std::fflush(stdout);
    if (!results_.empty())
      std::ofstream(results_) << "{\"frames\": " << frame_ms.size() << ", \"frame_ms\": {\"p50\": " << f.p50_ms
                              << ", \"p99\": " << f.p99_ms << ", \"max\": " << f.max_ms
                              << "}, \"commands\": " << cmd_ms.size() << ", \"command_ms\": {\"p50\": " << c.p50_ms
                              << ", \"p99\": " << c.p99_ms << ", \"max\": " << c.max_ms << "}}\n";
    ros::requestShutdown();
  }

  RobotConfig robot_ = RobotConfig::reference();
  int samples_ = 10000;
  std::string url_, results_;
  ros::Subscriber frame_sub_;
  ros::Publisher cmd_pub_;
  std::unique_ptr<bridge::LcmLink> link_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
  int64_t last_frame_seq_ = -1;
  double last_frame_s_ = 0.0;
  uint64_t commands_ = 0;
  double last_command_s_ = 0.0;
};

}  // namespace hfr

PLUGINLIB_EXPORT_CLASS(hfr::BenchLatencyNodelet, nodelet::Nodelet)
