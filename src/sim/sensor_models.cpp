#include "human_friendly_robot/sim/sensor_models.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hfr::sim {

SonarModel::SonarModel(const std::vector<SonarConfig>& sonars, const SonarModelParams& params, uint32_t seed)
  : sonars_(sonars), params_(params), rng_(seed)
{
  if (!params_.validate().empty()) throw std::invalid_argument("SonarModel: invalid parameters");
  for (const SonarConfig& s : sonars_)
  {
    std::vector<double> offsets;
    const int n = params_.rays_per_beam;
    for (int k = 0; k < n; ++k) offsets.push_back(n == 1 ? 0.0 : s.fov_rad * (double(k) / (n - 1) - 0.5));
    ray_offsets_rad_.push_back(offsets);
  }
}

SonarTruth SonarModel::truth(const World& world, const Pose2& robot, size_t i) const
{
  const SonarConfig& s = sonars_[i];
  const Vec2 origin = robot.toParent(Vec2(s.x_m, s.y_m));
  const double axis = robot.yaw_rad + s.yaw_rad;
  SonarTruth best;
  for (double offset : ray_offsets_rad_[i])
  {
    const Vec2 dir(std::cos(axis + offset), std::sin(axis + offset));
    const RayHit hit = world.castRay(origin, dir, s.max_range_m, true);
    if (hit.kind == HitKind::NONE || hit.distance_m >= best.range_m) continue;
    if (params_.specular_miss && hit.kind != HitKind::HUMAN && hit.distance_m > 0.0 &&
        incidenceRad(dir, hit.normal) > params_.specular_max_incidence_rad)
      continue;  // the echo is reflected away from the receiver
    best.range_m = hit.distance_m;
    best.kind = hit.kind;
    best.index = hit.index;
  }
  return best;
}

void SonarModel::measure(const World& world, const Pose2& robot, std::vector<float>& range_m,
                         std::vector<SonarStatus>& status)
{
  range_m.resize(sonars_.size());
  status.resize(sonars_.size());
  for (size_t i = 0; i < sonars_.size(); ++i)
  {
    const SonarConfig& s = sonars_[i];
    // Both draws every time, so one sonar's outcome never shifts the others' noise.
    const bool dropout = uniform_(rng_) < params_.dropout_probability;
    const double noise = params_.noise_sigma_m * normal_(rng_);
    const SonarTruth t = truth(world, robot, i);
    SonarStatus st = SonarStatus::OK;
    double r = 0.0;
    if (dropout)
      st = params_.dropout_status;
    else if (t.kind == HitKind::NONE)
      st = SonarStatus::NO_ECHO;
    else
      r = std::clamp(t.range_m + noise, s.min_range_m, s.max_range_m);
    if (st == SonarStatus::NO_ECHO) r = s.max_range_m;
    if (st == SonarStatus::FAULT) r = 0.0;
    range_m[i] = static_cast<float>(r);
    status[i] = st;
  }
}

PirModel::PirModel(const std::vector<PirConfig>& pirs, const PirModelParams& params, uint32_t seed)
  : pirs_(pirs), params_(params), last_trigger_s_(pirs.size(), -1e300), rng_(seed)
{
  if (!params_.validate().empty()) throw std::invalid_argument("PirModel: invalid parameters");
}

bool PirModel::inView(const World& world, const Pose2& robot, size_t i, const Vec2& center_m, double radius_m) const
{
  const PirConfig& p = pirs_[i];
  const Vec2 origin = robot.toParent(Vec2(p.x_m, p.y_m));
  const Vec2 rel = center_m - origin;
  const double d = rel.norm();
  if (d - radius_m > p.max_range_m) return false;
  if (d <= radius_m) return true;  // the sensor is inside the body
  if (p.fov_rad < 2.0 * PI)
  {
    const double off_axis = std::abs(angleDiff(std::atan2(rel.y(), rel.x()), robot.yaw_rad + p.yaw_rad));
    if (off_axis > 0.5 * p.fov_rad + std::asin(radius_m / d)) return false;
  }
  return !params_.line_of_sight || world.lineOfSight(origin, center_m, radius_m);
}

bool PirModel::movingHumanInView(const World& world, const Pose2& robot, const RobotMotion& motion, size_t i) const
{
  const PirConfig& p = pirs_[i];
  const Vec2 mount = robot.rotateToParent(Vec2(p.x_m, p.y_m));
  const Vec2 sensor_velocity = motion.velocity_m_s + motion.yaw_rate_rad_s * Vec2(-mount.y(), mount.x());
  for (size_t h = 0; h < world.humans().size(); ++h)
  {
    const HumanState& s = world.humans()[h];
    const Vec2 v = params_.relative_motion ? Vec2(s.velocity_m_s - sensor_velocity) : s.velocity_m_s;
    if (v.norm() > params_.motion_threshold_m_s && inView(world, robot, i, s.position_m, s.radius_m)) return true;
  }
  return false;
}

void PirModel::measure(const World& world, const Pose2& robot, const RobotMotion& motion, double now_s,
                       std::vector<bool>& triggered)
{
  triggered.assign(pirs_.size(), false);
  if (warmingUp(now_s)) return;
  for (size_t i = 0; i < pirs_.size(); ++i)
  {
    bool fired = false;
    if (movingHumanInView(world, robot, motion, i)) fired = uniform_(rng_) < params_.detection_probability;
    for (const HeatSourceSpec& hs : world.heatSources())
      if (inView(world, robot, i, hs.center_m, hs.radius_m) && uniform_(rng_) < params_.heat_trigger_probability)
        fired = true;
    if (params_.spurious_probability > 0.0 && uniform_(rng_) < params_.spurious_probability) fired = true;
    if (fired) last_trigger_s_[i] = now_s;
    triggered[i] = fired || (params_.hold_s > 0.0 && now_s - last_trigger_s_[i] <= params_.hold_s);
  }
}

}  // namespace hfr::sim
