// InlineCallbackQueue without a ROS master: what it does with each answer of
// CallbackInterface::call(). The intra-process behaviour is in
// test/rostest/inline_queue_test.cpp.
#include "human_friendly_robot/ros/inline_callback_queue.h"

#include <ros/callback_queue.h>

#include <gtest/gtest.h>

namespace {

class Scripted : public ros::CallbackInterface
{
public:
  explicit Scripted(CallResult answer, bool ready = true) : answer_(answer), ready_(ready) {}
  CallResult call() override
  {
    ++calls;
    return answer_;
  }
  bool ready() override { return ready_; }
  int calls = 0;

private:
  CallResult answer_;
  bool ready_;
};

TEST(InlineCallbackQueue, RunsACallbackAtOnce)
{
  ros::CallbackQueue fallback;
  hfr::InlineCallbackQueue queue(&fallback);
  auto cb = boost::make_shared<Scripted>(ros::CallbackInterface::Success);
  queue.addCallback(cb, 1);
  EXPECT_EQ(cb->calls, 1);
  EXPECT_TRUE(fallback.empty());
}

TEST(InlineCallbackQueue, HandsABusyCallbackToTheFallbackQueue)
{
  ros::CallbackQueue fallback;
  hfr::InlineCallbackQueue queue(&fallback);
  auto cb = boost::make_shared<Scripted>(ros::CallbackInterface::TryAgain);
  queue.addCallback(cb, 1);
  EXPECT_EQ(cb->calls, 1);
  ASSERT_FALSE(fallback.empty());
  // removeByID reaches the fallback queue too (a subscriber shut down meanwhile).
  queue.removeByID(1);
  EXPECT_TRUE(fallback.empty());
}

TEST(InlineCallbackQueue, DefersACallbackThatIsNotReady)
{
  ros::CallbackQueue fallback;
  hfr::InlineCallbackQueue queue(&fallback);
  auto cb = boost::make_shared<Scripted>(ros::CallbackInterface::Success, false);
  queue.addCallback(cb, 2);
  EXPECT_EQ(cb->calls, 0);
  EXPECT_FALSE(fallback.empty());
}

}  // namespace
