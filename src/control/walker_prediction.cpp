#include "human_friendly_robot/control/walker_prediction.h"

#include "human_friendly_robot/control/echo_history.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::control {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();
// Echoes merged between two beams are points, known to about this [m].
constexpr double POINT_SIGMA_M = 0.2;

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// One acceleration-limited step of at most @p rate * dt from @p from toward @p to.
double toward(double from, double to, double rate, double dt)
{
  const double step = rate * dt;
  return from + std::min(std::max(to - from, -step), step);
}

}  // namespace

std::vector<std::string> PredictionParams::validate() const
{
  std::vector<std::string> e;
  if (!positiveFinite(merge_m)) e.push_back("merge_m must be > 0 m");
  if (!positiveFinite(gate_m)) e.push_back("gate_m must be > 0 m");
  if (!(std::isfinite(alpha) && alpha > 0.0 && alpha <= 1.0)) e.push_back("alpha must be in (0, 1]");
  if (!(std::isfinite(beta) && beta >= 0.0 && beta <= 1.0)) e.push_back("beta must be in [0, 1]");
  if (!positiveFinite(coast_s)) e.push_back("coast_s must be > 0 s");
  if (!(std::isfinite(min_track_age_s) && min_track_age_s >= 0.0)) e.push_back("min_track_age_s must be >= 0 s");
  if (!positiveFinite(max_speed_m_s)) e.push_back("max_speed_m_s must be > 0 m/s");
  if (!(std::isfinite(fit_window_s) && fit_window_s >= 0.0 && fit_window_s <= 10.0))
    e.push_back("fit_window_s must be in [0, 10] s");
  if (!(std::isfinite(fit_min_s) && fit_min_s >= 0.0 && (fit_window_s == 0.0 || fit_min_s <= fit_window_s)))
    e.push_back("fit_min_s must be in [0, fit_window_s]");
  if (!positiveFinite(range_sigma_m)) e.push_back("range_sigma_m must be > 0 m");
  if (!positiveFinite(max_fit_rms_m)) e.push_back("max_fit_rms_m must be > 0 m");
  if (!(std::isfinite(fit_trim_sigma) && fit_trim_sigma >= 0.0)) e.push_back("fit_trim_sigma must be >= 0");
  if (!(std::isfinite(restart_keep_s) && restart_keep_s >= 0.0 && restart_keep_s <= fit_window_s))
    e.push_back("restart_keep_s must be in [0, fit_window_s]");
  if (!(std::isfinite(restart_believed_s) && restart_believed_s >= 0.0))
    e.push_back("restart_believed_s must be >= 0 s");
  if (!(std::isfinite(body_radius_m) && body_radius_m >= 0.0)) e.push_back("body_radius_m must be >= 0 m");
  if (!(std::isfinite(min_walker_speed_m_s) && min_walker_speed_m_s >= 0.0))
    e.push_back("min_walker_speed_m_s must be >= 0 m/s");
  if (!(dodge_range_m > 0.0)) e.push_back("dodge_range_m must be > 0 m");
  if (!positiveFinite(horizon_s) || horizon_s > 10.0) e.push_back("horizon_s must be in (0, 10] s");
  if (!positiveFinite(step_s) || !(step_s <= horizon_s)) e.push_back("step_s must be in (0, horizon_s]");
  if (!(std::isfinite(min_clearance_m) && min_clearance_m >= 0.0)) e.push_back("min_clearance_m must be >= 0 m");
  if (!(std::isfinite(min_static_clearance_m) && min_static_clearance_m >= 0.0))
    e.push_back("min_static_clearance_m must be >= 0 m");
  if (speed_samples < 2 || speed_samples > 50) e.push_back("speed_samples must be in [2, 50]");
  if (turn_samples < 2 || turn_samples > 50) e.push_back("turn_samples must be in [2, 50]");
  if (!(std::isfinite(max_reverse_speed_m_s) && max_reverse_speed_m_s >= 0.0 && max_reverse_speed_m_s <= 2.0))
    e.push_back("max_reverse_speed_m_s must be in [0, 2] m/s");
  if (reverse_samples < 1 || reverse_samples > 50) e.push_back("reverse_samples must be in [1, 50]");
  if (!(std::isfinite(standing_range_m) && standing_range_m >= 0.0))
    e.push_back("standing_range_m must be >= 0 m (0 = off)");
  if (!(std::isfinite(standing_max_fit_cost) && standing_max_fit_cost >= 0.0))
    e.push_back("standing_max_fit_cost must be >= 0 (squared sigmas per echo)");
  if (!positiveFinite(standing_fit_window_s) || !(standing_fit_window_s <= EchoHistory::KEEP_S))
    e.push_back("standing_fit_window_s must be in (0, 3] s (EchoHistory::KEEP_S)");
  if (!positiveFinite(standing_horizon_s) || !(standing_horizon_s <= horizon_s))
    e.push_back("standing_horizon_s must be in (0, horizon_s]");
  if (!(std::isfinite(standing_leave_m) && standing_leave_m >= 0.0)) e.push_back("standing_leave_m must be >= 0 m");
  if (!(std::isfinite(standing_stop_cost) && standing_stop_cost >= 0.0))
    e.push_back("standing_stop_cost must be >= 0");
  return e;
}

void WalkerTracker::dropOlderThan(std::vector<std::pair<double, Echo>>& history, double now_s, double keep_s)
{
  history.erase(history.begin(), std::find_if(history.begin(), history.end() - 1, [&](const auto& m) {
                  return now_s - m.first <= keep_s;
                }));
}

Vec2 WalkerTracker::nearestOn(const Echo& e, const Vec2& q)
{
  if (!(e.half_rad > 0.0)) return e.point_m;
  const Vec2 d = q - e.centre_m;
  const double off = std::min(std::max(angleDiff(std::atan2(d.y(), d.x()), e.yaw_rad), -e.half_rad), e.half_rad);
  return e.centre_m + e.radius_m * Vec2(std::cos(e.yaw_rad + off), std::sin(e.yaw_rad + off));
}

double WalkerTracker::arcGap(const std::vector<std::pair<double, Echo>>& history, const Echo& e, const Vec2& shift_m)
{
  // Where in its last cone the person was is unknown: from anywhere there,
  // an echo in the neighbouring cone is the same person crossing over.
  constexpr int SAMPLES = 7;
  if (history.empty() || !(history.back().second.half_rad > 0.0)) return INF;
  const Echo& last = history.back().second;
  double best = INF;
  for (int k = 0; k < SAMPLES; ++k)
  {
    const double a = last.yaw_rad + last.half_rad * (2.0 * k / (SAMPLES - 1) - 1.0);
    const Vec2 q = last.centre_m + last.radius_m * Vec2(std::cos(a), std::sin(a)) + shift_m;
    best = std::min(best, (nearestOn(e, q) - q).norm());
  }
  return best;
}

bool WalkerTracker::makeEcho(const Pose2& pose, const ZoneReport& z, Echo& e) const
{
  if (!(z.range_m < INF) || !std::isfinite(z.bearing_rad)) return false;
  const Vec2 p_base = z.range_m * Vec2(std::cos(z.bearing_rad), std::sin(z.bearing_rad));
  e = Echo{};
  // The body's centre is behind the echo, seen from the robot.
  e.point_m = pose.toParent(p_base + params_.body_radius_m * p_base.normalized());
  for (const SonarConfig& so : sonars_)
  {
    const Vec2 axis(std::cos(so.yaw_rad), std::sin(so.yaw_rad));
    const Vec2 rel = p_base - Vec2(so.x_m, so.y_m);
    const double along = rel.dot(axis);
    if (!(along > 0.0) || std::fabs(axis.x() * rel.y() - axis.y() * rel.x()) > 1e-6) continue;
    e.centre_m = pose.toParent(Vec2(so.x_m, so.y_m));
    e.radius_m = along + params_.body_radius_m;
    e.yaw_rad = wrapAngle(so.yaw_rad + pose.yaw_rad);
    e.axis = Vec2(std::cos(e.yaw_rad), std::sin(e.yaw_rad));
    e.cone_half_rad = 0.5 * so.fov_rad;
    e.cos_cone_half = std::cos(e.cone_half_rad);
    e.sin_cone_half = std::sin(e.cone_half_rad);
    // The body's centre may lie beyond the cone's edge by its own angular radius.
    e.half_rad = 0.5 * so.fov_rad + std::asin(std::min(1.0, params_.body_radius_m / e.radius_m));
    return true;
  }
  // Off every axis: fusion's held echo (TemporalParams::echo_hold_s), where
  // the person was, not where they are: no measurement.
  return sonars_.empty();
}

void WalkerTracker::update(const Pose2& pose, const Perception& perception, double now_s)
{
  if (!std::isfinite(now_s) || !pose.isFinite()) return;
  if (has_last_ && now_s < last_s_) reset();
  const double dt = has_last_ ? std::max(0.0, now_s - last_s_) : 0.0;
  has_last_ = true;
  last_s_ = now_s;

  // This frame's people: HUMAN echoes; neighbours (one body in two beams)
  // are one point between them.
  echoes_.clear();
  for (const ZoneReport& z : perception.zones)
  {
    Echo e;
    if (z.decision != ZoneClass::HUMAN || z.planar || (params_.arrived_only && !z.arrived) || !makeEcho(pose, z, e))
      continue;
    bool merged = false;
    for (Echo& m : echoes_)
    {
      if ((m.point_m - e.point_m).norm() > params_.merge_m) continue;
      m.point_m = (m.count * m.point_m + e.point_m) / (m.count + 1);
      ++m.count;
      m.half_rad = 0.0;  // between the beams
      merged = true;
      break;
    }
    if (!merged) echoes_.push_back(e);
  }

  // Nearest pairs first: each echo continues at most one track.
  echo_used_.assign(echoes_.size(), 0);
  track_done_.assign(tracks_.size(), 0);
  // Each track-echo distance once: a match leaves the other pairs' as they are.
  const std::size_t n_echoes = echoes_.size();
  gap_m_.resize(tracks_.size() * n_echoes);
  for (std::size_t t = 0; t < tracks_.size(); ++t)
  {
    const Vec2 predicted = tracks_[t].position_m + dt * tracks_[t].velocity_m_s;
    for (std::size_t e = 0; e < n_echoes; ++e)
      gap_m_[t * n_echoes + e] = std::min((nearestOn(echoes_[e], predicted) - predicted).norm(),
                                          arcGap(history_[t], echoes_[e], dt * tracks_[t].velocity_m_s));
  }
  for (;;)
  {
    double best = params_.gate_m;
    std::size_t bt = tracks_.size(), be = n_echoes;
    for (std::size_t t = 0; t < tracks_.size(); ++t)
    {
      if (track_done_[t]) continue;
      for (std::size_t e = 0; e < n_echoes; ++e)
      {
        const double d = gap_m_[t * n_echoes + e];
        if (!echo_used_[e] && d <= best)
        {
          best = d;
          bt = t;
          be = e;
        }
      }
    }
    if (bt == tracks_.size()) break;
    WalkerTrack& tr = tracks_[bt];
    const Vec2 predicted = tr.position_m + dt * tr.velocity_m_s;
    const Vec2 residual = nearestOn(echoes_[be], predicted) - predicted;
    tr.position_m = predicted + params_.alpha * residual;
    if (dt > 0.0) tr.velocity_m_s += (params_.beta / dt) * residual;
    const double speed = tr.velocity_m_s.norm();
    if (speed > params_.max_speed_m_s) tr.velocity_m_s *= params_.max_speed_m_s / speed;
    tr.last_s = now_s;
    track_done_[bt] = 1;
    echo_used_[be] = 1;
    std::vector<std::pair<double, Echo>>& h = history_[bt];
    h.emplace_back(now_s, echoes_[be]);
    dropOlderThan(h, now_s, params_.fit_window_s);
    if (params_.fit_window_s > 0.0)
    {
      refit(tr, h, now_s);
      if (params_.restart_keep_s > 0.0) restartAfterTurn(tr, h, now_s);
    }
  }

  // Unseen tracks coast on their velocity until coast_s; new echoes start tracks.
  std::size_t kept = 0;
  for (std::size_t t = 0; t < tracks_.size(); ++t)
  {
    WalkerTrack tr = tracks_[t];
    if (!track_done_[t]) tr.position_m += dt * tr.velocity_m_s;
    if (now_s - tr.last_s > params_.coast_s) continue;
    tracks_[kept] = tr;
    if (kept != t) history_[kept] = std::move(history_[t]);  // a self-move would empty it
    ++kept;
  }
  tracks_.resize(kept);
  history_.resize(kept);
  for (std::size_t e = 0; e < echoes_.size(); ++e)
    if (!echo_used_[e])
    {
      tracks_.push_back(WalkerTrack{echoes_[e].point_m, Vec2::Zero(), now_s, now_s});
      history_.emplace_back(1, std::make_pair(now_s, echoes_[e]));
    }
}

double WalkerTracker::modelRange(const Echo& e, const Vec2& q, Vec2* grad) const
{
  const double r = params_.body_radius_m;
  // The range the sonar measures of a disc of radius r centred at q: its
  // nearest point inside the cone. Beyond the cone's edge by delta that is
  // on the edge ray, farther than the disc's nearest point.
  const Vec2 d = q - e.centre_m;
  const double dist = std::max(d.norm(), 1e-6);
  double range = dist - r, d_dist = 1.0, d_delta = 0.0;
  Vec2 ddelta_dq = Vec2::Zero();
  const double along = d.dot(e.axis), cross = e.axis.x() * d.y() - e.axis.y() * d.x();
  if (along < e.cos_cone_half * dist)  // beyond the cone's edge (the angle only then)
  {
    // delta, the angle beyond the edge (at most MAX_DELTA_RAD), by its
    // cosine and sine from the angle off the axis and the cone's half width:
    // no trigonometric call, the fit's largest cost.
    constexpr double MAX_DELTA_RAD = 1.5;
    const double ca = along / dist, sa = std::fabs(cross) / dist;
    double cs = ca * e.cos_cone_half + sa * e.sin_cone_half, sn = sa * e.cos_cone_half - ca * e.sin_cone_half;
    if (cs < std::cos(MAX_DELTA_RAD))
    {
      cs = std::cos(MAX_DELTA_RAD);
      sn = std::sin(MAX_DELTA_RAD);
    }
    ddelta_dq = (cross > 0.0 ? 1.0 : -1.0) * Vec2(-d.y(), d.x()) / (dist * dist);
    const double side = dist * sn;
    if (side < r)
    {
      const double root = std::max(std::sqrt(r * r - side * side), 1e-3);
      range = dist * cs - root;
      d_dist = cs + dist * sn * sn / root;
      d_delta = -dist * sn + dist * dist * sn * cs / root;
    }
    else
    {
      // Out of the cone altogether: a penalty that grows with the miss.
      constexpr double OUTSIDE = 3.0;
      range = dist * cs + OUTSIDE * (side - r);
      d_dist = cs + OUTSIDE * sn;
      d_delta = -dist * sn + OUTSIDE * dist * cs;
    }
  }
  if (grad) *grad = (d_dist / dist) * d + d_delta * ddelta_dq;
  return range;
}

double WalkerTracker::residual(const Echo& e, const Vec2& q, Vec2* grad) const
{
  if (!(e.half_rad > 0.0)) return (q - e.point_m).norm() / POINT_SIGMA_M;
  // Echo::radius_m is the sonar's range plus the body's radius.
  const double r = (modelRange(e, q, grad) - (e.radius_m - params_.body_radius_m)) / params_.range_sigma_m;
  if (grad) *grad /= params_.range_sigma_m;
  return r;
}

double WalkerTracker::fitCost(const std::vector<std::pair<double, Echo>>& history, double now_s, const Vec2& p_m,
                              const Vec2& v_m_s, Eigen::Matrix4d* jtj, Eigen::Vector4d* jtr) const
{
  // A weak prior on the velocity: what the ranges do not tell is taken as standing [m/s].
  constexpr double SPEED_SIGMA_M_S = 1.5;
  double cost = 0.0;
  if (jtj) jtj->setZero();
  if (jtr) jtr->setZero();
  // With fit_trim_sigma c, a Cauchy loss c^2 log(1 + r^2 / c^2): an echo of
  // something else, many sigmas off, barely pulls the walk (its
  // Gauss-Newton weight 1 / (1 + r^2 / c^2)).
  const double c2 = params_.fit_trim_sigma * params_.fit_trim_sigma;
  // One residual (scaled to unit variance) with its gradient d/d(p, v).
  auto add = [&](double residual, const Vec2& d_dp, double tau) {
    const double r2 = residual * residual;
    cost += c2 > 0.0 ? c2 * std::log1p(r2 / c2) : r2;
    if (!jtj) return;
    const double w = c2 > 0.0 ? 1.0 / (1.0 + r2 / c2) : 1.0;
    Eigen::Vector4d j;
    j << d_dp.x(), d_dp.y(), tau * d_dp.x(), tau * d_dp.y();
    *jtj += w * j * j.transpose();
    *jtr += w * j * residual;
  };
  for (const auto& [stamp_s, e] : history)
  {
    const double tau = stamp_s - now_s;
    const Vec2 q = p_m + tau * v_m_s;
    if (!(e.half_rad > 0.0))
    {
      add((q.x() - e.point_m.x()) / POINT_SIGMA_M, Vec2(1.0 / POINT_SIGMA_M, 0.0), tau);
      add((q.y() - e.point_m.y()) / POINT_SIGMA_M, Vec2(0.0, 1.0 / POINT_SIGMA_M), tau);
      continue;
    }
    Vec2 g;
    const double res = residual(e, q, &g);
    add(res, g, tau);
  }
  if (jtj)
    for (int a = 0; a < 2; ++a)
    {
      (*jtj)(2 + a, 2 + a) += 1.0 / (SPEED_SIGMA_M_S * SPEED_SIGMA_M_S);
      (*jtr)(2 + a) += v_m_s(a) / (SPEED_SIGMA_M_S * SPEED_SIGMA_M_S);
    }
  return cost + v_m_s.squaredNorm() / (SPEED_SIGMA_M_S * SPEED_SIGMA_M_S);
}

double WalkerTracker::descend(const std::vector<std::pair<double, Echo>>& history, double now_s, Vec2& p_m,
                              Vec2& v_m_s) const
{
  constexpr int ITERATIONS = 8;
  Eigen::Matrix4d jtj, jtj_new;
  Eigen::Vector4d jtr, jtr_new;
  double cost = fitCost(history, now_s, p_m, v_m_s, &jtj, &jtr);
  double lambda = 1e-3 * jtj.trace();
  for (int it = 0; it < ITERATIONS; ++it)
  {
    Eigen::Matrix4d a = jtj;
    a.diagonal().array() += lambda;
    const Eigen::Vector4d step = a.ldlt().solve(-jtr);
    const Vec2 p_new = p_m + step.head<2>(), v_new = v_m_s + step.tail<2>();
    const double c = fitCost(history, now_s, p_new, v_new, &jtj_new, &jtr_new);
    if (!(c < cost))
    {
      lambda *= 10.0;
      continue;
    }
    const bool converged = cost - c <= 1e-6 * cost;
    p_m = p_new;
    v_m_s = v_new;
    cost = c;
    jtj = jtj_new;  // an accepted step's normal equations are the next step's
    jtr = jtr_new;
    lambda *= 0.3;
    if (converged) break;
  }
  return cost;
}

void WalkerTracker::restartAfterTurn(WalkerTrack& track, std::vector<std::pair<double, Echo>>& history,
                                     double now_s) const
{
  // At least this much of the window to drop: a track that keeps missing
  // is cut every so often, not on every frame.
  constexpr double MIN_DROP_S = 0.5;
  if (confident(track))
  {
    if (!(track.believed_since_s < INF)) track.believed_since_s = now_s;
    track.was_believed = track.was_believed || now_s - track.believed_since_s >= params_.restart_believed_s;
    return;
  }
  track.believed_since_s = INF;
  // Not believed after having been (so old enough): its fit misses.
  if (!track.was_believed || now_s - history.front().first <= params_.restart_keep_s + MIN_DROP_S) return;
  dropOlderThan(history, now_s, params_.restart_keep_s);
  refit(track, history, now_s);
}

void WalkerTracker::refit(WalkerTrack& track, const std::vector<std::pair<double, Echo>>& history,
                          double now_s) const
{
  constexpr std::size_t MIN_ECHOES = 8;
  // Across the line of sight, how fast someone walks shows in the ranges
  // sooner than to which side: start from the track, from its velocity
  // across mirrored, and from +-1 m/s across, and keep the best fit.
  constexpr double ACROSS_START_M_S = 1.0;
  if (history.size() < MIN_ECHOES || now_s - history.front().first < params_.fit_min_s) return;
  // The line of sight from the last sonar that saw the track (any, if only
  // points between beams did).
  Vec2 seen_from = track.position_m - Vec2::UnitX();
  for (auto it = history.rbegin(); it != history.rend(); ++it)
    if (it->second.half_rad > 0.0)
    {
      seen_from = it->second.centre_m;
      break;
    }
  const Vec2 los = (track.position_m - seen_from).normalized();
  const Vec2 across(-los.y(), los.x());
  const Vec2 v0 = track.velocity_m_s, v_along = v0 - v0.dot(across) * across;
  const Vec2 starts[] = {v0, v_along - v0.dot(across) * across, v_along + ACROSS_START_M_S * across,
                         v_along - ACROSS_START_M_S * across};
  double best_cost = INF;
  Vec2 best_p = track.position_m, best_v = v0;
  // A track the last fit explained starts from where that fit put it, but
  // every RESTART_S all starts are tried again: a fit good enough can still
  // be the mirror image, until the person crosses into another cone.
  constexpr double RESTART_S = 0.25;
  const double previous_s = history[history.size() - 2].first;
  // Counted from the track's birth, so that tracks restart in different
  // frames: a frame with every track's four fits was the controller's
  // worst-case step.
  const double since_s = now_s - track.first_s, previous_since_s = previous_s - track.first_s;
  const bool restart = !(track.fit_rms_m <= params_.max_fit_rms_m) ||
                       std::floor(since_s / RESTART_S) != std::floor(previous_since_s / RESTART_S);
  const int n_starts = restart ? 4 : 1;
  for (int k = 0; k < n_starts; ++k)
  {
    Vec2 p = track.position_m, v = starts[k];
    const double cost = descend(history, now_s, p, v);
    if (cost < best_cost)
    {
      best_cost = cost;
      best_p = p;
      best_v = v;
    }
  }
  if (!best_p.allFinite() || !best_v.allFinite()) return;
  // The fit's residual: over every echo, or with fit_trim_sigma over those
  // it explains, which must be at least half of them.
  double rms2 = best_cost / static_cast<double>(history.size());
  if (params_.fit_trim_sigma > 0.0)
  {
    double sum2 = 0.0;
    std::size_t inliers = 0;
    for (const auto& [stamp_s, e] : history)
    {
      const double r = residual(e, best_p + (stamp_s - now_s) * best_v, nullptr);
      if (std::fabs(r) > params_.fit_trim_sigma) continue;
      sum2 += r * r;
      ++inliers;
    }
    rms2 = inliers >= MIN_ECHOES && 2 * inliers >= history.size() ? sum2 / static_cast<double>(inliers) : INF;
  }
  const double speed = best_v.norm();
  if (speed > params_.max_speed_m_s) best_v *= params_.max_speed_m_s / speed;
  track.position_m = best_p;
  track.velocity_m_s = best_v;
  track.fit_rms_m = params_.range_sigma_m * std::sqrt(rms2);
}

namespace {

/// Per standing body, the clearance it must keep: min_clearance_m, or,
/// nearer already, what it has now less standing_leave_m. The same for
/// every candidate command, so chooseCommand() works it out once.
void standingRequired(const PredictionParams& params, double robot_radius_m, const PredictionScene& scene,
                      std::vector<double>& required_m)
{
  const double body_rim_m = params.body_radius_m + robot_radius_m;
  required_m.clear();
  for (const Vec2& b : scene.standing)
    required_m.push_back(std::min(params.min_clearance_m, b.norm() - body_rim_m - params.standing_leave_m));
}

/// predictClearance() with standingRequired()'s clearances.
PredictedClearance clearanceOf(const PredictionParams& params, const LimitParams& limits, double robot_radius_m,
                               double v0_m_s, double omega0_rad_s, double v_m_s, double omega_rad_s,
                               const PredictionScene& scene, const std::vector<double>& required_m)
{
  PredictedClearance c{INF, INF};
  if (scene.walker_positions.empty() && scene.standing.empty() && scene.statics.empty()) return c;
  // Squared distances in the loop, one root at the end: the candidates'
  // hypot calls were most of the dodge's time.
  double walker2 = INF, static2 = INF, standing_m = INF;
  const double body_rim_m = params.body_radius_m + robot_radius_m;
  double x = 0.0, y = 0.0, yaw = 0.0, v = v0_m_s, omega = omega0_rad_s;
  const double dt = params.step_s;
  const int steps = static_cast<int>(std::ceil(params.horizon_s / dt - 1e-9));
  for (int k = 1; k <= steps; ++k)
  {
    v = toward(v, v_m_s, std::fabs(v_m_s) > std::fabs(v) ? limits.max_accel_m_s2 : limits.max_decel_m_s2, dt);
    omega = toward(omega, omega_rad_s, limits.max_angular_accel_rad_s2, dt);
    yaw += omega * dt;
    x += v * std::cos(yaw) * dt;
    y += v * std::sin(yaw) * dt;
    const double t = k * dt;
    const Vec2 robot(x, y);
    for (std::size_t i = 0; i < scene.walker_positions.size(); ++i)
    {
      const std::vector<Vec2>* path = i < scene.walker_paths.size() ? &scene.walker_paths[i] : nullptr;
      const Vec2 w = path && !path->empty() ? (*path)[std::min<std::size_t>(k, path->size()) - 1]
                                            : Vec2(scene.walker_positions[i] + t * scene.walker_velocities[i]);
      walker2 = std::min(walker2, (w - robot).squaredNorm());
    }
    for (const Vec2& s : scene.statics) static2 = std::min(static2, (s - robot).squaredNorm());
    if (t > params.standing_horizon_s + 1e-9) continue;
    for (std::size_t i = 0; i < scene.standing.size(); ++i)
      standing_m = std::min(standing_m,
                            (scene.standing[i] - robot).norm() - body_rim_m + params.min_clearance_m - required_m[i]);
  }
  c.walkers_m = std::min(std::sqrt(walker2) - body_rim_m, standing_m);
  c.statics_m = std::sqrt(static2) - robot_radius_m;
  return c;
}

}  // namespace

PredictedClearance predictClearance(const PredictionParams& params, const LimitParams& limits,
                                    double robot_radius_m, double v0_m_s, double omega0_rad_s, double v_m_s,
                                    double omega_rad_s, const PredictionScene& scene)
{
  std::vector<double> required_m;
  standingRequired(params, robot_radius_m, scene, required_m);
  return clearanceOf(params, limits, robot_radius_m, v0_m_s, omega0_rad_s, v_m_s, omega_rad_s, scene, required_m);
}

DodgeChoice chooseCommand(const PredictionParams& params, const LimitParams& limits, double robot_radius_m,
                          double v0_m_s, double omega0_rad_s, double v_m_s, double omega_rad_s,
                          double max_forward_m_s, const PredictionScene& scene)
{
  std::vector<double> required_m;
  standingRequired(params, robot_radius_m, scene, required_m);
  const PredictedClearance own =
      clearanceOf(params, limits, robot_radius_m, v0_m_s, omega0_rad_s, v_m_s, omega_rad_s, scene, required_m);
  DodgeChoice kept{v_m_s, omega_rad_s, false, own.walkers_m};
  if (own.walkers_m >= params.min_clearance_m) return kept;
  const double v_max = std::max(0.0, std::min(limits.max_speed_m_s, max_forward_m_s));
  double best_cost = INF, best_clearance = -INF;
  DodgeChoice nearest = kept, safest = kept;
  // Negative i: backing away (max_reverse_speed_m_s).
  const int first = params.max_reverse_speed_m_s > 0.0 ? -params.reverse_samples : 0;
  for (int i = first; i < params.speed_samples; ++i)
    for (int j = 0; j < params.turn_samples; ++j)
    {
      const double v = i >= 0 ? v_max * i / (params.speed_samples - 1)
                              : params.max_reverse_speed_m_s * i / params.reverse_samples;
      const double omega = limits.max_angular_speed_rad_s * (2.0 * j / (params.turn_samples - 1) - 1.0);
      const PredictedClearance c =
          clearanceOf(params, limits, robot_radius_m, v0_m_s, omega0_rad_s, v, omega, scene, required_m);
      if (c.statics_m < params.min_static_clearance_m) continue;
      if (c.walkers_m >= params.min_clearance_m)
      {
        const double cost = std::fabs(v - v_m_s) / std::max(limits.max_speed_m_s, 1e-9) +
                            std::fabs(omega - omega_rad_s) / std::max(limits.max_angular_speed_rad_s, 1e-9) +
                            (v == 0.0 && !scene.standing.empty() ? params.standing_stop_cost : 0.0);
        if (cost < best_cost)
        {
          best_cost = cost;
          nearest = DodgeChoice{v, omega, true, c.walkers_m};
        }
      }
      else if (c.walkers_m > best_clearance && c.walkers_m > own.walkers_m)
      {
        best_clearance = c.walkers_m;
        safest = DodgeChoice{v, omega, true, c.walkers_m};
      }
    }
  return best_cost < INF ? nearest : safest;
}

}  // namespace hfr::control
