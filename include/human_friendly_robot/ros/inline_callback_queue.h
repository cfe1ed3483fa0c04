/// @file inline_callback_queue.h
/// A callback queue that runs each callback at once, in the thread that
/// delivers the message, instead of handing it to a nodelet worker thread.
///
/// Used on the per-frame path (sensor_frame -> fusion -> human_zones -> vpf
/// -> cmd_vel -> bridge): inside one manager the whole chain then runs in the
/// bridge's LCM thread, without the two thread wake-ups per hop of the
/// nodelet callback queue manager, which were most of the frame-to-command
/// latency on 2 cores.
///
/// roscpp calls addCallback with its topic locks held (a publish also holds
/// TopicManager's recursive mutex), so, to stay free of lock-order
/// deadlocks, a callback on this queue locks only its own object's data
/// mutex, and no code publishes or calls diagnostic_updater::Updater::update()
/// while holding such a mutex.
/// A callback that cannot run now (its subscription is busy in another
/// thread: SubscriptionQueue answers TryAgain) goes to the fallback queue.
#pragma once

#include <ros/callback_queue_interface.h>

namespace hfr {

class InlineCallbackQueue : public ros::CallbackQueueInterface
{
public:
  /// @p fallback (e.g. the nodelet's NodeHandle::getCallbackQueue(); null =
  /// the global queue) takes what cannot run at once.
  explicit InlineCallbackQueue(ros::CallbackQueueInterface* fallback);

  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id) override;
  void removeByID(uint64_t owner_id) override { fallback_->removeByID(owner_id); }

private:
  ros::CallbackQueueInterface* fallback_;
};

}  // namespace hfr
