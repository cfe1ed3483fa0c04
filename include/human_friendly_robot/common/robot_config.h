/// @file robot_config.h
/// The robot's body, drive and sensor layout: one description read by the bridge
/// (static tf, Range fields, kinematics), the fusion core (zones against sensor
/// cones) and the simulator (where to ray-cast). Defaults are the reference robot
/// of config/robot.yaml; every pose is in base_link (REP 103).
#pragma once

#include <string>
#include <vector>

namespace hfr {

/// One ultrasonic range sensor.
struct SonarConfig
{
  std::string frame_id;        ///< tf frame of the sensor, e.g. "sonar_0"
  double x_m = 0.0;            ///< position in base_link [m]
  double y_m = 0.0;            ///< position in base_link [m]
  double yaw_rad = 0.0;        ///< beam axis in base_link [rad]
  double fov_rad = 0.5236;     ///< full beam width [rad] (30 deg)
  double min_range_m = 0.05;   ///< closer echoes are not measurable [m]
  double max_range_m = 3.0;    ///< no echo beyond this [m]
};

/// One passive-infrared motion sensor.
struct PirConfig
{
  std::string frame_id;        ///< tf frame of the sensor, e.g. "pir_0"
  double x_m = 0.0;            ///< position in base_link [m]
  double y_m = 0.0;            ///< position in base_link [m]
  double yaw_rad = 0.0;        ///< view axis in base_link [rad]
  double fov_rad = 1.745;      ///< full field of view [rad] (100 deg)
  double max_range_m = 3.0;    ///< detection range [m]
};

/// Differential-drive geometry and the motor driver's limits.
struct DriveConfig
{
  double wheel_radius_m = 0.05;          ///< [m]
  double wheel_separation_m = 0.30;      ///< distance between the wheel contact points [m]
  int ticks_per_rev = 4096;              ///< encoder ticks per wheel revolution (after gearing)
  double max_wheel_speed_rad_s = 12.0;   ///< |wheel speed| limit [rad/s] (0.6 m/s at the rim)
  double max_wheel_accel_rad_s2 = 20.0;  ///< |wheel acceleration| limit [rad/s^2]
};

/// The whole robot.
struct RobotConfig
{
  double radius_m = 0.20;                 ///< radius of the body's enclosing circle [m]
  std::string base_frame = "base_link";   ///< REP 105 body frame
  std::string odom_frame = "odom";        ///< REP 105 odometry frame
  DriveConfig drive;
  std::vector<SonarConfig> sonars;
  std::vector<PirConfig> pirs;

  /// The reference layout: 8 sonars every 45 deg on the rim (sonar_0 forward,
  /// counter-clockwise) and 4 PIRs (front, left, back, right), each 100 deg wide.
  static RobotConfig reference();

  /// Every problem with the values, one readable sentence each; empty when valid.
  std::vector<std::string> validate() const;
};

}  // namespace hfr
