# One complete sensor-MCU frame as the bridge validated it (published on
# `sensor_frame`). Fusion consumes this, so that it fuses exactly once per frame.
# Index i / j follow the sonar / PIR order of the robot config.
Header header             # stamp: host receive time mapped to ROS time; frame_id: base_link
uint32 seq                # MCU frame sequence number
float32[] range_m         # sonar ranges [m]; +inf = no echo (REP 117), NaN = fault
uint8[] sonar_status      # STATUS_* per sonar
bool[] pir_triggered      # per PIR
uint32 mcu_status         # MCU bit flags (lcm_types/sensor_frame_t.lcm)
bool[] pir_valid          # per PIR: false during PIR warm-up or a PIR fault; empty = all valid
bool valid                # false: the bridge rejected the frame (fusion must not trust it)
string invalid_reason     # why, when valid is false
bool odom_valid           # false: the bridge has no odometry yet (odom_pose is meaningless)
geometry_msgs/Pose2D odom_pose  # base_link in odom (REP 105) when the frame arrived, from the bridge's odometry

uint8 STATUS_OK=0
uint8 STATUS_NO_ECHO=1
uint8 STATUS_FAULT=2
