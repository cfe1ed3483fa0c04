# The robot: body, drive and sensor layout in base_link (REP 103: x forward,
# y left, angles counter-clockwise). Loaded into the private namespace of each
# nodelet and read by the simulator, so that the stack and the simulated robot
# agree. These are the values of RobotConfig::reference() (a test checks it).
robot:
  radius_m: 0.20
  base_frame: base_link
  odom_frame: odom
  drive:
    wheel_radius_m: 0.05
    wheel_separation_m: 0.30
    ticks_per_rev: 4096
    max_wheel_speed_rad_s: 12.0     # 0.6 m/s at the rim
    max_wheel_accel_rad_s2: 20.0
  # 8 sonars on the rim every 45 deg, sonar_0 forward; 30 deg beams, 0.05-3 m
  sonars:
    - {frame_id: sonar_0, x_m: 0.2, y_m: 0.0, yaw_rad: 0.0, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_1, x_m: 0.141421, y_m: 0.141421, yaw_rad: 0.785398, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_2, x_m: 0.0, y_m: 0.2, yaw_rad: 1.570796, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_3, x_m: -0.141421, y_m: 0.141421, yaw_rad: 2.356194, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_4, x_m: -0.2, y_m: 0.0, yaw_rad: 3.141593, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_5, x_m: -0.141421, y_m: -0.141421, yaw_rad: -2.356194, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_6, x_m: 0.0, y_m: -0.2, yaw_rad: -1.570796, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
    - {frame_id: sonar_7, x_m: 0.141421, y_m: -0.141421, yaw_rad: -0.785398, fov_rad: 0.5236, min_range_m: 0.05, max_range_m: 3.0}
  # 4 PIRs: front, left, back, right; 100 deg field of view, 3 m
  pirs:
    - {frame_id: pir_0, x_m: 0.18, y_m: 0.0, yaw_rad: 0.0, fov_rad: 1.745, max_range_m: 3.0}
    - {frame_id: pir_1, x_m: 0.0, y_m: 0.18, yaw_rad: 1.570796, fov_rad: 1.745, max_range_m: 3.0}
    - {frame_id: pir_2, x_m: -0.18, y_m: 0.0, yaw_rad: 3.141593, fov_rad: 1.745, max_range_m: 3.0}
    - {frame_id: pir_3, x_m: 0.0, y_m: -0.18, yaw_rad: -1.570796, fov_rad: 1.745, max_range_m: 3.0}
