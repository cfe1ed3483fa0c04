# LCM bridge parameters (bridge::BridgeParams; in-class defaults apply to every
# key left out). Loaded into the bridge nodelet's private namespace.
bridge:
  lcm_url: "udpm://239.255.76.67:7667?ttl=0"   # ttl=0: LCM never leaves this host
  frame_period_s: 0.05          # the MCU's frame period (paper: 0.05 s)
  cmd_vel_timeout_s: 0.25       # no cmd_vel for this long -> zero command
  sensor_timeout_frames: 3      # no usable frame for 3 periods -> zero command
  driver_timeout_ms: 300        # the driver stops by itself without commands
