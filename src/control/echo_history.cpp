#include "human_friendly_robot/control/echo_history.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::control {

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();
// Candidate bearings of the body's centre, each side of the echo [rad]:
// a 30 deg cone plus the body's angular radius near the robot.
constexpr int CANDIDATES_PER_SIDE = 25;
constexpr double CANDIDATE_STEP_RAD = PI / 180.0;

}  // namespace

void EchoHistory::record(const Pose2& pose, const Perception& perception, double now_s)
{
  echoes_.erase(std::remove_if(echoes_.begin(), echoes_.end(),
                               [&](const Echo& e) { return now_s - e.t_s > KEEP_S || e.t_s > now_s; }),
                echoes_.end());
  for (std::size_t i = 0; i < perception.zones.size() && i < sonars_.size(); ++i)
  {
    const ZoneReport& z = perception.zones[i];
    if (!(z.range_m < INF) || !std::isfinite(z.bearing_rad) || z.decision == ZoneClass::FREE) continue;
    const SonarConfig& so = sonars_[i];
    const Vec2 sonar_base(so.x_m, so.y_m);
    const Vec2 point_base = z.range_m * Vec2(std::cos(z.bearing_rad), std::sin(z.bearing_rad));
    echoes_.push_back(Echo{now_s, pose.toParent(sonar_base), wrapAngle(pose.yaw_rad + so.yaw_rad), 0.5 * so.fov_rad,
                           (point_base - sonar_base).norm(), pose.toParent(point_base)});
  }
}

EchoHistory::Fit EchoHistory::fit(const Pose2& pose, const Vec2& echo_base_m, double since_s) const
{
  const double own = std::atan2(echo_base_m.y(), echo_base_m.x());
  const Vec2 echo = pose.toParent(echo_base_m);
  const double range = echo_base_m.norm(), centre = pose.yaw_rad + own;
  cluster_.clear();
  // record() keeps the echoes in time order (it drops those from the future).
  const auto first =
      std::partition_point(echoes_.begin(), echoes_.end(), [&](const Echo& e) { return e.t_s < since_s; });
  for (auto e = first; e != echoes_.end(); ++e)
    if ((e->point_m - echo).norm() <= CLUSTER_M) cluster_.push_back(&*e);
  // The best candidate on each side (the echo's own bearing counts for both).
  double best_cost[2] = {INF, INF}, best_rad[2] = {centre, centre};
  for (int k = -CANDIDATES_PER_SIDE; k <= CANDIDATES_PER_SIDE; ++k)
  {
    const double b = centre + k * CANDIDATE_STEP_RAD;
    const Vec2 body = pose.position() + (range + BODY_RADIUS_M) * Vec2(std::cos(b), std::sin(b));
    double cost = 0.0;
    for (const Echo* c : cluster_)
    {
      const Echo& e = *c;
      const Vec2 d = body - e.sonar_m;
      const double dist = d.norm();
      const double off = std::fabs(angleDiff(std::atan2(d.y(), d.x()), e.yaw_rad));
      // The body is seen while any of it is in the cone.
      if (off > e.half_rad + std::asin(std::min(1.0, BODY_RADIUS_M / std::max(dist, BODY_RADIUS_M))))
      {
        cost += MISS_COST;
        continue;
      }
      const double r = (dist - BODY_RADIUS_M - e.range_m) / SIGMA_M;
      cost += std::min(r * r, MISS_COST);
    }
    for (const int side : {0, 1})
      if ((side == 1 ? k >= 0 : k <= 0) && cost < best_cost[side])
      {
        best_cost[side] = cost;
        best_rad[side] = b;
      }
  }
  Fit f;
  f.echoes = cluster_.size();
  f.cost_per_echo = f.echoes > 0 ? std::min(best_cost[0], best_cost[1]) / static_cast<double>(f.echoes) : 0.0;
  f.bearing_rad = !(std::fabs(best_cost[0] - best_cost[1]) >= TIE_COST)
                      ? own
                      : wrapAngle((best_cost[1] < best_cost[0] ? best_rad[1] : best_rad[0]) - pose.yaw_rad);
  return f;
}

}  // namespace hfr::control
