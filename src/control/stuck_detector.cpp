#include "human_friendly_robot/control/stuck_detector.h"

#include <cmath>

namespace hfr::control {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

std::vector<std::string> StuckParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(progress_window_s)) e.push_back("progress_window_s must be > 0 s");
  if (!positiveFinite(min_progress_m)) e.push_back("min_progress_m must be > 0 m");
  if (!positiveFinite(oscillation_window_s)) e.push_back("oscillation_window_s must be > 0 s");
  if (oscillation_flips < 2 || oscillation_flips > 32) e.push_back("oscillation_flips must be in [2, 32]");
  if (!(std::isfinite(oscillation_min_omega_rad_s) && oscillation_min_omega_rad_s >= 0.0))
    e.push_back("oscillation_min_omega_rad_s must be >= 0 rad/s");
  if (!positiveFinite(escape_time_s)) e.push_back("escape_time_s must be > 0 s");
  if (!positiveFinite(escape_speed_m_s)) e.push_back("escape_speed_m_s must be > 0 m/s");
  if (!positiveFinite(follow_clearance_m)) e.push_back("follow_clearance_m must be > 0 m");
  if (!positiveFinite(follow_jump_m)) e.push_back("follow_jump_m must be > 0 m");
  if (max_escapes < 0 || max_escapes > 100) e.push_back("max_escapes must be in [0, 100]");
  return e;
}

void StuckDetector::reset(double now_s, double d_goal_m)
{
  started_ = true;
  last_s_ = now_s;
  best_d_goal_m_ = d_goal_m;
  best_time_s_ = now_s;
  last_sign_ = 0;
  flip_count_ = 0;
}

int StuckDetector::recentFlips(double now_s) const
{
  const int stored = flip_count_ < MAX_FLIPS ? flip_count_ : MAX_FLIPS;
  int n = 0;
  for (int i = 0; i < stored; ++i)
  {
    const double t = flip_times_s_[static_cast<size_t>((flip_count_ - 1 - i) % MAX_FLIPS)];
    if (now_s - t > params_.oscillation_window_s) break;  // stored newest first: older ones are older still
    ++n;
  }
  return n;
}

StuckKind StuckDetector::update(double now_s, double d_goal_m, double omega_rad_s)
{
  if (!params_.enabled) return StuckKind::NONE;
  if (!started_ || now_s < last_s_ || !std::isfinite(d_goal_m)) reset(now_s, d_goal_m);
  last_s_ = now_s;

  // Local minimum: the best goal distance must keep improving by min_progress_m.
  if (d_goal_m < best_d_goal_m_ - params_.min_progress_m)
  {
    best_d_goal_m_ = d_goal_m;
    best_time_s_ = now_s;
  }
  if (now_s - best_time_s_ > params_.progress_window_s) return StuckKind::NO_PROGRESS;

  // Oscillation: count sign changes of the turn rate, ignoring near-zero turns.
  if (std::fabs(omega_rad_s) >= params_.oscillation_min_omega_rad_s && omega_rad_s != 0.0)
  {
    const int sign = omega_rad_s > 0.0 ? 1 : -1;
    if (last_sign_ != 0 && sign != last_sign_)
    {
      flip_times_s_[static_cast<size_t>(flip_count_ % MAX_FLIPS)] = now_s;
      ++flip_count_;
      if (flip_count_ >= 2 * MAX_FLIPS) flip_count_ -= MAX_FLIPS;  // keep the ring index bounded
    }
    last_sign_ = sign;
  }
  if (recentFlips(now_s) >= params_.oscillation_flips) return StuckKind::OSCILLATION;
  return StuckKind::NONE;
}

}  // namespace hfr::control
