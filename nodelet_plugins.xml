<library path="lib/libhfr_nodelets">
  <class name="human_friendly_robot/FusionNodelet" type="hfr::FusionNodelet" base_class_type="nodelet::Nodelet">
    <description>
      Dempster-Shafer fusion of sonar and PIR evidence over 8 zones, once per
      sensor_frame; publishes human_zones, zone markers and diagnostics.
    </description>
  </class>
  <class name="human_friendly_robot/BridgeNodelet" type="hfr::BridgeNodelet" base_class_type="nodelet::Nodelet">
    <description>
      LCM bridge to the sensor MCU and the motor driver: sensor frames to
      sonar/PIR topics, cmd_vel to motor commands with watchdogs, encoders to
      odom and tf.
    </description>
  </class>
  <class name="human_friendly_robot/VpfNodelet" type="hfr::VpfNodelet" base_class_type="nodelet::Nodelet">
    <description>
      Velocity potential field controller with human priority: one cmd_vel per
      human_zones, navigation_status, velocity-term markers.
    </description>
  </class>
  <class name="human_friendly_robot/BenchLatencyNodelet" type="hfr::BenchLatencyNodelet" base_class_type="nodelet::Nodelet">
    <description>
      Benchmark only (launch/bench_latency.launch): LCM frame -> ROS and
      cmd_vel -> LCM latency through the bridge in the same manager.
    </description>
  </class>
</library>
