<!-- The whole stack on the robot computer: one nodelet manager with the LCM
     bridge, fusion and the VPF controller (zero-copy between them). -->
<launch>
  <arg name="manager" default="hfr_manager"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0" doc="keep ttl=0 on udpm"/>
  <arg name="robot_config" default="$(find human_friendly_robot)/config/robot.yaml"/>
  <arg name="bridge_config" default="$(find human_friendly_robot)/config/bridge.yaml"/>
  <arg name="fusion_config" default="$(find human_friendly_robot)/config/fusion.yaml"/>
  <arg name="vpf_config" default="$(find human_friendly_robot)/config/vpf.yaml"/>
  <arg name="num_worker_threads" default="4"/>
  <arg name="manager_prefix" default="" doc="launch-prefix of the nodelet manager (sim.launch pins it to a CPU)"/>
  <arg name="inline_callbacks" default="true"
       doc="frame -> zones -> cmd_vel -> motor command in the bridge's LCM thread, without worker-thread hops"/>
  <arg name="stamp_from_peer_clock" default="false" doc="true against the simulator"/>
  <arg name="watchdogs_on_peer_clock" default="false" doc="true against the simulator in lockstep"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" required="true" output="screen"
        launch-prefix="$(arg manager_prefix)">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
  <include file="$(find human_friendly_robot)/launch/bridge.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="inline_callbacks" value="$(arg inline_callbacks)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="bridge_config" value="$(arg bridge_config)"/>
    <arg name="stamp_from_peer_clock" value="$(arg stamp_from_peer_clock)"/>
    <arg name="watchdogs_on_peer_clock" value="$(arg watchdogs_on_peer_clock)"/>
  </include>
  <include file="$(find human_friendly_robot)/launch/fusion.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="inline_callbacks" value="$(arg inline_callbacks)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="fusion_config" value="$(arg fusion_config)"/>
  </include>
  <include file="$(find human_friendly_robot)/launch/vpf.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="inline_callbacks" value="$(arg inline_callbacks)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="vpf_config" value="$(arg vpf_config)"/>
  </include>
</launch>
