#include "human_friendly_robot/evidence/free_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hfr::evidence {

FreeSpaceMemory::FreeSpaceMemory(double cell_m, double half_size_m, double occupied_depth_m, double occupied_hold_s,
                                 const std::vector<SonarConfig>& sonars)
  : cell_m_(cell_m),
    half_size_m_(half_size_m),
    occupied_depth_m_(occupied_depth_m),
    occupied_hold_s_(occupied_hold_s),
    side_(static_cast<int>(std::ceil(2.0 * half_size_m / cell_m)))
{
  const std::size_t cells = static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_);
  free_s_.resize(cells);
  occupied_s_.resize(cells);
  clear();
  // Rays across each cone, spaced at most a cell apart at full range and
  // kept a cell's half diagonal inside the cone's edges; samples along each
  // ray a cell apart, nearest first. A sample's cell is free space when the
  // sample is that margin short of the echo.
  margin_m_ = 0.5 * std::sqrt(2.0) * cell_m_;
  cones_.resize(sonars.size());
  for (std::size_t i = 0; i < sonars.size(); ++i)
  {
    const SonarConfig& s = sonars[i];
    Cone& cone = cones_[i];
    for (double d = cell_m_; d < s.max_range_m; d += cell_m_) cone.ranges_m.push_back(d);
    const double half_rad = std::max(0.0, 0.5 * s.fov_rad - std::asin(std::min(1.0, margin_m_ / s.max_range_m)));
    const int n = std::max(1, static_cast<int>(std::ceil(2.0 * half_rad * s.max_range_m / cell_m_)));
    for (int k = 0; k <= n; ++k)
    {
      const double a = s.yaw_rad - half_rad + 2.0 * half_rad * k / n;
      std::vector<Vec2> ray;
      for (const double d : cone.ranges_m) ray.emplace_back(s.x_m + d * std::cos(a), s.y_m + d * std::sin(a));
      cone.rays.push_back(std::move(ray));
    }
  }
}

void FreeSpaceMemory::clear()
{
  std::fill(free_s_.begin(), free_s_.end(), -std::numeric_limits<double>::infinity());
  std::fill(occupied_s_.begin(), occupied_s_.end(), -std::numeric_limits<double>::infinity());
}

int FreeSpaceMemory::cellIndex(const Vec2& p_odom) const
{
  const int cx = static_cast<int>(std::floor((p_odom.x() - center_.x() + half_size_m_) / cell_m_));
  const int cy = static_cast<int>(std::floor((p_odom.y() - center_.y() + half_size_m_) / cell_m_));
  if (cx < 0 || cy < 0 || cx >= side_ || cy >= side_) return -1;
  return cy * side_ + cx;
}

void FreeSpaceMemory::mark(const Pose2& odom_pose, const std::vector<SonarReading>& readings, double stamp_s)
{
  // Follow the robot: far from the grid's centre, start a new grid around it.
  if ((odom_pose.position() - center_).cwiseAbs().maxCoeff() > 0.5 * half_size_m_)
  {
    center_ = cell_m_ * (odom_pose.position() / cell_m_).array().round().matrix();
    clear();
  }
  const std::size_t n = std::min(cones_.size(), readings.size());
  // base_link -> grid cells, the trigonometry done once per frame. Locals
  // rather than members in the loops: the stores into the grids could alias them.
  const double inv = 1.0 / cell_m_;
  const double c = std::cos(odom_pose.yaw_rad) * inv, s = std::sin(odom_pose.yaw_rad) * inv;
  const double ox = (odom_pose.x_m - center_.x() + half_size_m_) * inv;
  const double oy = (odom_pose.y_m - center_.y() + half_size_m_) * inv;
  const int side = side_;
  const double side_d = side_;
  auto cellOf = [&](const Vec2& p) {
    const double fx = ox + c * p.x() - s * p.y(), fy = oy + s * p.x() + c * p.y();
    if (!(fx >= 0.0 && fy >= 0.0 && fx < side_d && fy < side_d)) return -1;
    return static_cast<int>(fy) * side + static_cast<int>(fx);
  };
  double* const free_s = free_s_.data();
  double* const occupied_s = occupied_s_.data();
  const double occupied_since_s = stamp_s - occupied_hold_s_;
  // Every other sonar per frame (each cone at 10 Hz at the MCU's 20 Hz): the
  // memory is asked about seconds, and this halves its cost.
  parity_ ^= 1u;
  // Echoes first: the band behind each echo is occupied.
  for (std::size_t i = parity_; i < n; i += 2)
  {
    const SonarReading& r = readings[i];
    if (r.kind != SonarReadingKind::ECHO) continue;
    const std::vector<double>& ranges = cones_[i].ranges_m;
    const std::size_t first = std::lower_bound(ranges.begin(), ranges.end(), r.range_m) - ranges.begin();
    const std::size_t end =
        std::upper_bound(ranges.begin(), ranges.end(), r.range_m + occupied_depth_m_) - ranges.begin();
    for (const std::vector<Vec2>& ray : cones_[i].rays)
      for (std::size_t k = first; k < end; ++k)
      {
        const int cell = cellOf(ray[k]);
        if (cell >= 0) occupied_s[cell] = stamp_s;
      }
  }
  // Then free space. A ray without an echo stops at a cell with a recent echo:
  // the echo was lost (a dropout), the wall is still there.
  for (std::size_t i = parity_; i < n; i += 2)
  {
    const SonarReading& r = readings[i];
    if (r.kind == SonarReadingKind::FAULT) continue;
    const bool echo = r.kind == SonarReadingKind::ECHO;
    const std::vector<double>& ranges = cones_[i].ranges_m;
    const std::size_t end =
        echo ? std::upper_bound(ranges.begin(), ranges.end(), r.range_m - margin_m_) - ranges.begin() : ranges.size();
    for (const std::vector<Vec2>& ray : cones_[i].rays)
      for (std::size_t k = 0; k < end; ++k)
      {
        const int cell = cellOf(ray[k]);
        if (cell < 0) continue;
        if (occupied_s[cell] >= occupied_since_s)
        {
          if (!echo) break;
          continue;
        }
        free_s[cell] = stamp_s;
      }
  }
}

double FreeSpaceMemory::lastFree(const Vec2& p_odom) const
{
  const int c = cellIndex(p_odom);
  return c < 0 ? -std::numeric_limits<double>::infinity() : free_s_[static_cast<std::size_t>(c)];
}

}  // namespace hfr::evidence
