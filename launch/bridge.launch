<!-- The LCM bridge nodelet in an existing nodelet manager. -->
<launch>
  <arg name="manager" default="hfr_manager" doc="nodelet manager to load into"/>
  <arg name="robot_config" default="$(find human_friendly_robot)/config/robot.yaml"/>
  <arg name="bridge_config" default="$(find human_friendly_robot)/config/bridge.yaml"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"
       doc="udpm on the robot (keep ttl=0), file:///path.log to replay a log"/>
  <arg name="stamp_from_peer_clock" default="false"
       doc="stamp with the MCU/driver utime (true for the simulator, whose clock is ROS time)"/>
  <arg name="watchdogs_on_peer_clock" default="false"
       doc="cmd_vel and sensor watchdogs on the MCU/driver clock (true only for the simulator in lockstep)"/>

  <arg name="inline_callbacks" default="true"
       doc="run the per-frame callbacks in the thread that delivers the message (no worker-thread hop)"/>

  <!-- no bond: Debian's bondcpp crashes the manager at teardown (boost::lock_error) -->
  <node pkg="nodelet" type="nodelet" name="lcm_bridge" required="true" output="screen"
        args="load human_friendly_robot/BridgeNodelet $(arg manager) --no-bond">
    <!-- the loader only asks the manager to load: spare it the /clock of a simulator -->
    <remap from="/clock" to="clock_unused"/>
    <rosparam command="load" file="$(arg robot_config)"/>
    <rosparam command="load" file="$(arg bridge_config)"/>
    <param name="bridge/lcm_url" value="$(arg lcm_url)"/>
    <param name="bridge/stamp_from_peer_clock" value="$(arg stamp_from_peer_clock)"/>
    <param name="bridge/watchdogs_on_peer_clock" value="$(arg watchdogs_on_peer_clock)"/>
    <param name="inline_callbacks" value="$(arg inline_callbacks)"/>
  </node>
</launch>
