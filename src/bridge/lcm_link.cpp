#include "human_friendly_robot/bridge/lcm_link.h"

#include <stdexcept>

namespace hfr::bridge {

void LcmLink::Subscription::onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel)
{
  handler(channel, static_cast<const uint8_t*>(rbuf->data), rbuf->data_size);
}

LcmLink::LcmLink(const std::string& url) : url_(url), lcm_(url)
{
  if (!lcm_.good()) throw std::runtime_error("LCM cannot open '" + url + "'");
}

LcmLink::~LcmLink()
{
  stop();
}

void LcmLink::subscribe(const std::string& channel, Handler handler)
{
  subscriptions_.push_back(std::make_unique<Subscription>(Subscription{std::move(handler)}));
  // LCM channel names are regular expressions; ours are plain words.
  lcm_.subscribe(channel, &Subscription::onMessage, subscriptions_.back().get());
}

void LcmLink::start(int poll_ms)
{
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this, poll_ms] {
    while (!stop_)
    {
      if (lcm_.handleTimeout(poll_ms) < 0)
      {
        healthy_ = false;  // e.g. a file:// log ended; keep the thread alive until stopped
        std::this_thread::sleep_for(std::chrono::milliseconds(poll_ms));
      }
    }
  });
}

void LcmLink::stop()
{
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

bool LcmLink::publish(const std::string& channel, const std::vector<uint8_t>& payload)
{
  return lcm_.publish(channel, payload.data(), static_cast<unsigned int>(payload.size())) == 0;
}

}  // namespace hfr::bridge
