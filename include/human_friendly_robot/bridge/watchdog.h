/// @file watchdog.h
/// A timeout on a stream of events, on a time axis the caller supplies (the
/// bridge uses the steady clock, so it works under sim time too).
#pragma once

#include <cstdint>

namespace hfr::bridge {

class Watchdog
{
public:
  /// @param timeout_s silence longer than this is expired [s]
  explicit Watchdog(double timeout_s) : timeout_s_(timeout_s) {}

  /// An event arrived at @p now_s.
  void kick(double now_s)
  {
    last_s_ = now_s;
    kicked_ = true;
  }

  /// True when no event ever arrived, or the last one is older than the timeout.
  bool expired(double now_s) const { return !kicked_ || now_s - last_s_ > timeout_s_; }

  /// Like expired(), and counts each transition from alive to expired as a trip.
  bool poll(double now_s)
  {
    const bool e = expired(now_s);
    if (e && was_alive_) ++trips_;
    was_alive_ = !e;
    return e;
  }

  uint64_t trips() const { return trips_; }
  bool everKicked() const { return kicked_; }
  /// Age of the last event [s] (+inf-like large value if none).
  double age(double now_s) const { return kicked_ ? now_s - last_s_ : 1e9; }
  double timeout() const { return timeout_s_; }

private:
  double timeout_s_;
  double last_s_ = 0.0;
  bool kicked_ = false;
  bool was_alive_ = false;
  uint64_t trips_ = 0;
};

}  // namespace hfr::bridge
