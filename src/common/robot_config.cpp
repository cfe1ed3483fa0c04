#include "human_friendly_robot/common/robot_config.h"

#include "human_friendly_robot/common/geometry.h"

#include <cmath>
#include <set>
#include <sstream>

namespace hfr {

RobotConfig RobotConfig::reference()
{
  RobotConfig c;
  for (int i = 0; i < 8; ++i)
  {
    SonarConfig s;
    s.frame_id = "sonar_" + std::to_string(i);
    s.yaw_rad = wrapAngle(i * PI / 4.0);
    s.x_m = c.radius_m * std::cos(s.yaw_rad);
    s.y_m = c.radius_m * std::sin(s.yaw_rad);
    c.sonars.push_back(s);
  }
  for (int j = 0; j < 4; ++j)
  {
    PirConfig p;
    p.frame_id = "pir_" + std::to_string(j);
    p.yaw_rad = wrapAngle(j * PI / 2.0);
    p.x_m = 0.9 * c.radius_m * std::cos(p.yaw_rad);
    p.y_m = 0.9 * c.radius_m * std::sin(p.yaw_rad);
    c.pirs.push_back(p);
  }
  return c;
}

namespace {

void check(bool ok, const std::string& what, std::vector<std::string>& out)
{
  if (!ok) out.push_back(what);
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

std::vector<std::string> RobotConfig::validate() const
{
  std::vector<std::string> e;
  check(finite(radius_m) && radius_m > 0.0 && radius_m < 5.0, "radius_m must be in (0, 5) m", e);
  check(!base_frame.empty(), "base_frame must not be empty", e);
  check(!odom_frame.empty() && odom_frame != base_frame, "odom_frame must be set and differ from base_frame", e);
  check(finite(drive.wheel_radius_m) && drive.wheel_radius_m > 0.0, "drive.wheel_radius_m must be > 0", e);
  check(finite(drive.wheel_separation_m) && drive.wheel_separation_m > 0.0, "drive.wheel_separation_m must be > 0", e);
  check(drive.ticks_per_rev > 0, "drive.ticks_per_rev must be > 0", e);
  check(finite(drive.max_wheel_speed_rad_s) && drive.max_wheel_speed_rad_s > 0.0,
        "drive.max_wheel_speed_rad_s must be > 0", e);
  check(finite(drive.max_wheel_accel_rad_s2) && drive.max_wheel_accel_rad_s2 > 0.0,
        "drive.max_wheel_accel_rad_s2 must be > 0", e);
  check(!sonars.empty(), "at least one sonar is required", e);
  check(sonars.size() <= 32, "at most 32 sonars are supported by the LCM sensor frame", e);
  check(pirs.size() <= 16, "at most 16 PIRs are supported by the LCM sensor frame", e);

  std::set<std::string> frames{base_frame, odom_frame};
  for (size_t i = 0; i < sonars.size(); ++i)
  {
    const SonarConfig& s = sonars[i];
    const std::string p = "sonars[" + std::to_string(i) + "].";
    check(frames.insert(s.frame_id).second && !s.frame_id.empty(), p + "frame_id must be unique and not empty", e);
    check(finite(s.x_m) && finite(s.y_m) && finite(s.yaw_rad), p + "x_m, y_m, yaw_rad must be finite", e);
    check(finite(s.fov_rad) && s.fov_rad > 0.0 && s.fov_rad < PI, p + "fov_rad must be in (0, pi)", e);
    check(finite(s.min_range_m) && s.min_range_m >= 0.0, p + "min_range_m must be >= 0", e);
    check(finite(s.max_range_m) && s.max_range_m > s.min_range_m, p + "max_range_m must be > min_range_m", e);
  }
  for (size_t j = 0; j < pirs.size(); ++j)
  {
    const PirConfig& s = pirs[j];
    const std::string p = "pirs[" + std::to_string(j) + "].";
    check(frames.insert(s.frame_id).second && !s.frame_id.empty(), p + "frame_id must be unique and not empty", e);
    check(finite(s.x_m) && finite(s.y_m) && finite(s.yaw_rad), p + "x_m, y_m, yaw_rad must be finite", e);
    check(finite(s.fov_rad) && s.fov_rad > 0.0 && s.fov_rad <= 2.0 * PI, p + "fov_rad must be in (0, 2 pi]", e);
    check(finite(s.max_range_m) && s.max_range_m > 0.0, p + "max_range_m must be > 0", e);
  }
  return e;
}

}  // namespace hfr
