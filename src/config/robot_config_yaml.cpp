#include "human_friendly_robot/config/robot_config_yaml.h"

namespace hfr::config {

namespace {

void readPose(YamlReader& r, double& x_m, double& y_m, double& yaw_rad)
{
  r.get("x_m", x_m);
  r.get("y_m", y_m);
  r.get("yaw_rad", yaw_rad);
}

}  // namespace

void read(YamlReader& r, RobotConfig& c)
{
  r.get("radius_m", c.radius_m);
  r.get("base_frame", c.base_frame);
  r.get("odom_frame", c.odom_frame);

  YamlReader d = r.child("drive");
  d.get("wheel_radius_m", c.drive.wheel_radius_m);
  d.get("wheel_separation_m", c.drive.wheel_separation_m);
  d.get("ticks_per_rev", c.drive.ticks_per_rev);
  d.get("max_wheel_speed_rad_s", c.drive.max_wheel_speed_rad_s);
  d.get("max_wheel_accel_rad_s2", c.drive.max_wheel_accel_rad_s2);
  d.finish();

  if (r.has("sonars"))
  {
    c.sonars.clear();
    for (YamlReader& s : r.list("sonars"))
    {
      SonarConfig sc;
      s.require("frame_id", sc.frame_id);
      readPose(s, sc.x_m, sc.y_m, sc.yaw_rad);
      s.get("fov_rad", sc.fov_rad);
      s.get("min_range_m", sc.min_range_m);
      s.get("max_range_m", sc.max_range_m);
      s.finish();
      c.sonars.push_back(sc);
    }
  }
  if (r.has("pirs"))
  {
    c.pirs.clear();
    for (YamlReader& p : r.list("pirs"))
    {
      PirConfig pc;
      p.require("frame_id", pc.frame_id);
      readPose(p, pc.x_m, pc.y_m, pc.yaw_rad);
      p.get("fov_rad", pc.fov_rad);
      p.get("max_range_m", pc.max_range_m);
      p.finish();
      c.pirs.push_back(pc);
    }
  }
  r.finish();
  for (const std::string& problem : c.validate()) r.errors().add(r.path(), problem);
}

RobotConfig loadRobotConfig(const YAML::Node& root, const std::string& source)
{
  ReadErrors errors{source, {}};
  RobotConfig c = RobotConfig::reference();
  YamlReader top(root, "", errors);
  YamlReader r = top.child("robot");
  read(r, c);
  if (!errors.empty()) throw ConfigError(errors.items);
  return c;
}

}  // namespace hfr::config
