// rostest: InlineCallbackQueue runs an intra-process callback in the
// publisher's thread before publish() returns, and shutting a subscriber
// down while its callback runs in another thread waits for that callback.
// (The fallback for a busy callback: test/unit/ros/test_inline_callback_queue.cpp.)
#include "human_friendly_robot/ros/inline_callback_queue.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Int32.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace {

using std_msgs::Int32;

class InlineQueue : public ::testing::Test
{
protected:
  void SetUp() override { nh_.setCallbackQueue(&fallback_); }

  /// Subscribes @p topic on the inline queue and waits for the intra-process link.
  ros::Subscriber subscribe(const std::string& topic, ros::Publisher& pub,
                            const boost::function<void(const std_msgs::Int32ConstPtr&)>& cb)
  {
    pub = nh_.advertise<Int32>(topic, 10);
    ros::SubscribeOptions o = ros::SubscribeOptions::create<Int32>(topic, 10, cb, ros::VoidPtr(), &inline_);
    ros::Subscriber sub = nh_.subscribe(o);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(10.0);
    while (pub.getNumSubscribers() == 0 && ros::WallTime::now() < deadline) ros::WallDuration(0.01).sleep();
    EXPECT_GT(pub.getNumSubscribers(), 0u);
    return sub;
  }

  static Int32::ConstPtr msg(int v)
  {
    auto m = boost::make_shared<Int32>();
    m->data = v;
    return m;
  }

  ros::NodeHandle nh_;
  ros::CallbackQueue fallback_;
  hfr::InlineCallbackQueue inline_{&fallback_};
};

TEST_F(InlineQueue, CallbackRunsInThePublishersThreadBeforePublishReturns)
{
  std::vector<int> seen;
  std::thread::id thread;
  ros::Publisher pub;
  ros::Subscriber sub = subscribe("inline_a", pub, [&](const std_msgs::Int32ConstPtr& m) {
    seen.push_back(m->data);
    thread = std::this_thread::get_id();
  });
  for (int i = 1; i <= 3; ++i)
  {
    pub.publish(msg(i));
    ASSERT_EQ(seen.size(), static_cast<size_t>(i)) << "not called inside publish()";
    EXPECT_EQ(seen.back(), i);
    EXPECT_EQ(thread, std::this_thread::get_id());
  }
  EXPECT_TRUE(fallback_.empty());
}

TEST_F(InlineQueue, ShutdownWaitsForARunningCallback)
{
  std::atomic<bool> running{false}, done{false};
  ros::Publisher pub;
  ros::Subscriber sub = subscribe("inline_c", pub, [&](const std_msgs::Int32ConstPtr&) {
    running = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    done = true;
  });
  std::thread publisher([&] { pub.publish(msg(1)); });
  while (!running) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  sub.shutdown();
  EXPECT_TRUE(done) << "shutdown returned while the callback still ran";
  publisher.join();
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "inline_queue_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
