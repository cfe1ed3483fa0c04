#include "human_friendly_robot/ros/inline_callback_queue.h"

#include <ros/callback_queue.h>
#include <ros/init.h>

namespace hfr {

InlineCallbackQueue::InlineCallbackQueue(ros::CallbackQueueInterface* fallback)
  : fallback_(fallback ? fallback : ros::getGlobalCallbackQueue())
{
}

void InlineCallbackQueue::addCallback(const ros::CallbackInterfacePtr& callback, uint64_t owner_id)
{
  if (!callback->ready() || callback->call() == ros::CallbackInterface::TryAgain)
    fallback_->addCallback(callback, owner_id);
}

}  // namespace hfr
