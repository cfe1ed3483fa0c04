/// @file lcm_link.h
/// The bridge's LCM connection: raw payloads in on its own thread, raw
/// payloads out from any thread. Decoding stays in codec.h, so the same code
/// path serves udpm (robot), file:// (log replay) and memq:// (tests).
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace hfr::bridge {

class LcmLink
{
public:
  /// Called on the link thread with the channel and the raw payload.
  using Handler = std::function<void(const std::string& channel, const uint8_t* data, size_t size)>;

  /// Opens @p url. @throws std::runtime_error when LCM cannot open it.
  explicit LcmLink(const std::string& url);
  /// Stops and joins the thread.
  ~LcmLink();
  LcmLink(const LcmLink&) = delete;
  LcmLink& operator=(const LcmLink&) = delete;

  /// Registers @p handler for @p channel (exact name). Call before start().
  void subscribe(const std::string& channel, Handler handler);
  /// Starts the receive thread (handleTimeout loop, checks the stop flag
  /// every @p poll_ms).
  void start(int poll_ms = 50);
  /// Stops the thread (idempotent).
  void stop();
  /// Publishes a payload; thread safe. False when LCM refuses it.
  bool publish(const std::string& channel, const std::vector<uint8_t>& payload);

  /// False when the receive loop hit an LCM error (e.g. the end of a replayed log).
  bool healthy() const { return healthy_; }
  const std::string& url() const { return url_; }

private:
  struct Subscription
  {
    Handler handler;
    void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  };

  std::string url_;
  lcm::LCM lcm_;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> healthy_{true};
};

}  // namespace hfr::bridge
