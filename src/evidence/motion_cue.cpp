#include "human_friendly_robot/evidence/motion_cue.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::evidence {

namespace {

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr uint8_t NOT_COMPUTED = 0, STILL = 1, MOVING = 2;
// The outermost arc samples sit this share of the half beam width off the
// axis: on the edge itself a point is in or out of an earlier cone by rounding.
constexpr double ARC_EDGE_SHARE = 0.98;
// The approach test: frames it needs, the closing beyond the sensor's own
// motion it needs (8 sigma of the 1 cm range noise: the sum telescopes to
// the first and last readings), the most the sonar may turn per frame (a
// turning cone brings nearer parts of a slanted wall into view: each turn
// also allows r * angle / tan(20 deg) of closing), and what one frame's
// reading may do before it is another reflector.
constexpr int APPROACH_MIN_STEPS = 3;
constexpr double APPROACH_EXCESS_M = 0.08;
constexpr double APPROACH_MAX_TURN_RAD = 0.01;
constexpr double APPROACH_TURN_SLANT = 2.75;  // 1 / tan(20 deg)
constexpr double APPROACH_NOISE_M = 0.03;
constexpr double APPROACH_MAX_STEP_M = 0.15;

}  // namespace

std::vector<std::string> MotionCueParams::validate(const std::string& prefix) const
{
  std::vector<std::string> e;
  if (!(std::isfinite(history_s) && history_s > 0.0)) e.push_back(prefix + "history_s must be > 0 s");
  if (max_history_frames < 1 || max_history_frames > 1000)
    e.push_back(prefix + "max_history_frames must be in [1, 1000]");
  if (!(std::isfinite(free_margin_m) && free_margin_m >= 0.0)) e.push_back(prefix + "free_margin_m must be >= 0 m");
  if (arc_samples < 1 || arc_samples > 63 || arc_samples % 2 == 0)
    e.push_back(prefix + "arc_samples must be odd, in [1, 63]");
  if (min_free_cones < 1) e.push_back(prefix + "min_free_cones must be >= 1");
  if (!(std::isfinite(hold_s) && hold_s >= 0.0)) e.push_back(prefix + "hold_s must be >= 0 s");
  if (!(std::isfinite(hold_range_tolerance_m) && hold_range_tolerance_m > 0.0))
    e.push_back(prefix + "hold_range_tolerance_m must be > 0 m");
  return e;
}

MotionCue::MotionCue(const MotionCueParams& params, const std::vector<SonarConfig>& sonars)
  : params_(params), sonars_(sonars)
{
  for (const SonarConfig& s : sonars_)
  {
    const double c = std::cos(0.5 * s.fov_rad);
    cos2_half_fov_.push_back(c * c);
  }
  // One slot more than the history: the current frame's slot is not history.
  const std::size_t slots = static_cast<std::size_t>(std::max(1, params_.max_history_frames)) + 1;
  cones_.resize(slots * sonars_.size());
  stamps_.resize(slots);
  state_.resize(sonars_.size());
  clear();
}

void MotionCue::clear()
{
  std::fill(stamps_.begin(), stamps_.end(), NaN);
  std::fill(state_.begin(), state_.end(), STILL);
  current_valid_ = false;
}

bool MotionCue::seenFree(const Vec2& p) const
{
  // One vote per earlier frame whose cones contain the point: free when one
  // of them was free there, blocked otherwise. The point was free when the
  // free votes are enough and outnumber the blocked ones: a dropout (a cone
  // with no echo in front of a wall) is outvoted by the frames that saw the
  // wall, while a person closing in leaves only the last frame or two blocked.
  const std::size_t n = sonars_.size();
  int free_votes = 0, blocked_votes = 0;
  for (std::size_t slot = 0; slot < stamps_.size(); ++slot)
  {
    if (slot == current_slot_ || std::isnan(stamps_[slot])) continue;
    bool inside = false, free = false;
    for (std::size_t i = 0; i < n && !free; ++i)
    {
      const Cone& c = cones_[slot * n + i];
      if (!c.valid) continue;
      const Vec2 d = p - c.origin;
      const double along = d.dot(c.dir);
      const double dist2 = d.squaredNorm();
      if (!(along > 0.0 && along * along >= cos2_half_fov_[i] * dist2)) continue;  // outside the cone
      inside = true;
      free = dist2 < c.free_m * c.free_m;
    }
    if (free) ++free_votes;
    else if (inside) ++blocked_votes;
  }
  return free_votes >= params_.min_free_cones && free_votes > blocked_votes;
}

void MotionCue::update(double stamp_s, bool odom_valid, const Pose2& odom_pose,
                       const std::vector<SonarReading>& readings)
{
  if (!params_.enabled || !odom_valid || !odom_pose.isFinite() || readings.size() != sonars_.size())
  {
    clear();
    return;
  }
  // Forget what is too old, or from the future (a stamp that went back).
  for (double& s : stamps_)
    if (!std::isnan(s) && (stamp_s - s > params_.history_s || s > stamp_s)) s = NaN;

  const std::size_t n = sonars_.size();
  current_slot_ = (current_slot_ + 1) % stamps_.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const SonarConfig& s = sonars_[i];
    const SonarReading& r = readings[i];
    Cone& c = cones_[current_slot_ * n + i];
    c.valid = r.kind != SonarReadingKind::FAULT;
    c.echo = r.kind == SonarReadingKind::ECHO;
    c.range_m = r.range_m;
    state_[i] = (r.kind == SonarReadingKind::ECHO) ? NOT_COMPUTED : STILL;
    if (!c.valid) continue;
    c.origin = odom_pose.toParent(Vec2(s.x_m, s.y_m));
    c.dir = odom_pose.rotateToParent(Vec2(std::cos(s.yaw_rad), std::sin(s.yaw_rad)));
    c.free_m = r.kind == SonarReadingKind::ECHO ? std::max(0.0, r.range_m - params_.free_margin_m) : s.max_range_m;
  }
  stamps_[current_slot_] = stamp_s;
  current_valid_ = true;
}

bool MotionCue::approaching(std::size_t i) const
{
  const std::size_t n = sonars_.size(), slots = stamps_.size();
  const Cone* later = &cones_[current_slot_ * n + i];
  const double range_now_m = later->range_m;
  double path_m = 0.0, oldest_range_m = range_now_m;
  int steps = 0;
  for (std::size_t back = 1; back < slots; ++back)
  {
    const std::size_t slot = (current_slot_ + slots - back) % slots;
    if (std::isnan(stamps_[slot])) break;
    const Cone& c = cones_[slot * n + i];
    if (!c.valid || !c.echo) break;
    const double turn_rad = std::acos(std::min(1.0, c.dir.dot(later->dir)));
    if (turn_rad > APPROACH_MAX_TURN_RAD) break;
    const double moved_m = (later->origin - c.origin).norm() + APPROACH_TURN_SLANT * c.range_m * turn_rad;
    const double closed_m = c.range_m - later->range_m;
    if (closed_m < -APPROACH_NOISE_M || closed_m > APPROACH_MAX_STEP_M + moved_m) break;  // another reflector
    path_m += moved_m;
    oldest_range_m = c.range_m;
    later = &c;
    ++steps;
  }
  return steps >= APPROACH_MIN_STEPS && (oldest_range_m - range_now_m) - path_m >= APPROACH_EXCESS_M;
}

bool MotionCue::moving(std::size_t i)
{
  if (!current_valid_ || i >= state_.size()) return false;
  if (state_[i] == NOT_COMPUTED)
  {
    const Cone& c = cones_[current_slot_ * sonars_.size() + i];
    const double range_m = c.free_m + params_.free_margin_m;
    // Odd count, axis first (a wall square to the beam fails there at once),
    // then outwards to just inside the cone's edges.
    const int m = params_.arc_samples / 2;
    const double step = m > 0 ? ARC_EDGE_SHARE * 0.5 * sonars_[i].fov_rad / m : 0.0;
    bool all_free = true;
    for (int j = 0; j < params_.arc_samples && all_free; ++j)
    {
      const double a = step * ((j + 1) / 2) * ((j % 2) ? 1.0 : -1.0);
      all_free = seenFree(c.origin + range_m * Pose2{0.0, 0.0, a}.rotateToParent(c.dir));
    }
    state_[i] = (all_free || (params_.approach && approaching(i))) ? MOVING : STILL;
  }
  return state_[i] == MOVING;
}

}  // namespace hfr::evidence
