#include "human_friendly_robot/evidence/free_space.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
    cone.n_rays = static_cast<std::size_t>(n) + 1;
    for (int k = 0; k <= n; ++k)
    {
      const double a = s.yaw_rad - half_rad + 2.0 * half_rad * k / n;
      for (const double d : cone.ranges_m)
      {
        cone.x_m.push_back(s.x_m + d * std::cos(a));
        cone.y_m.push_back(s.y_m + d * std::sin(a));
        reach_m_ = std::max(reach_m_, std::hypot(cone.x_m.back(), cone.y_m.back()));
      }
    }
    cells_.resize(std::max(cells_.size(), cone.ranges_m.size()));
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
  // Every sample lies within reach_m_ of the robot, and the grid follows the
  // robot: unless the grid is smaller than the sonars' reach, all of them
  // are inside it and their cells need no bounds test (the same cells).
  const bool inside = (odom_pose.position() - center_).cwiseAbs().maxCoeff() + reach_m_ < half_size_m_ - cell_m_;
  int* const cells = cells_.data();
  // The cells of samples [first, end) of one ray into cells[], -1 outside the grid.
  auto cellsOf = [&](const Cone& cone, std::size_t ray, std::size_t first, std::size_t end) {
    const double* const x = cone.x_m.data() + ray * cone.ranges_m.size();
    const double* const y = cone.y_m.data() + ray * cone.ranges_m.size();
    for (std::size_t k = first; k < end; ++k)
    {
      const double fx = ox + c * x[k] - s * y[k], fy = oy + s * x[k] + c * y[k];
      if (inside || (fx >= 0.0 && fy >= 0.0 && fx < side_d && fy < side_d))
        cells[k] = static_cast<int>(fy) * side + static_cast<int>(fx);
      else
        cells[k] = -1;
    }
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
    const Cone& cone = cones_[i];
    const std::vector<double>& ranges = cone.ranges_m;
    const std::size_t first = std::lower_bound(ranges.begin(), ranges.end(), r.range_m) - ranges.begin();
    const std::size_t end =
        std::upper_bound(ranges.begin(), ranges.end(), r.range_m + occupied_depth_m_) - ranges.begin();
    for (std::size_t ray = 0; ray < cone.n_rays; ++ray)
    {
      cellsOf(cone, ray, first, end);
      for (std::size_t k = first; k < end; ++k)
        if (cells[k] >= 0) occupied_s[cells[k]] = stamp_s;
    }
  }
  // Then free space. A ray without an echo stops at a cell with a recent echo:
  // the echo was lost (a dropout), the wall is still there.
  for (std::size_t i = parity_; i < n; i += 2)
  {
    const SonarReading& r = readings[i];
    if (r.kind == SonarReadingKind::FAULT) continue;
    const bool echo = r.kind == SonarReadingKind::ECHO;
    const Cone& cone = cones_[i];
    const std::vector<double>& ranges = cone.ranges_m;
    const std::size_t end =
        echo ? std::upper_bound(ranges.begin(), ranges.end(), r.range_m - margin_m_) - ranges.begin() : ranges.size();
    for (std::size_t ray = 0; ray < cone.n_rays; ++ray)
    {
      cellsOf(cone, ray, 0, end);
      for (std::size_t k = 0; k < end; ++k)
      {
        const int cell = cells[k];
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
}

double FreeSpaceMemory::lastFree(const Vec2& p_odom) const
{
  const int c = cellIndex(p_odom);
  return c < 0 ? -std::numeric_limits<double>::infinity() : free_s_[static_cast<std::size_t>(c)];
}

}  // namespace hfr::evidence
