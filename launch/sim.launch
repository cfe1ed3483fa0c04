<!-- The unchanged stack (robot.launch) against the simulator, which speaks the
     MCU's and the motor driver's LCM channels. Run LCM inside scripts/netns. -->
<launch>
  <arg name="scenario" default="$(find human_friendly_robot)/scenarios/two_humans_one_wall.yaml"/>
  <arg name="time_mode" default="lockstep" doc="lockstep | realtime"/>
  <arg name="rate" default="1.0" doc="sim time per wall time in realtime mode"/>
  <arg name="lockstep_timeout_s" default="1.0" doc="wall time to wait for a motor command per frame"/>
  <arg name="results" default="" doc="results JSON file (DESIGN section 6); empty = none"/>
  <arg name="video" default="" doc="MJPG .avi file; empty = none"/>
  <arg name="snapshot_dir" default="" doc="folder for PNG snapshots"/>
  <arg name="snapshot_times" default="[]" doc="sim times of the snapshots [s], e.g. [2, 4, 6]"/>
  <arg name="trajectory_png" default="" doc="picture of the whole path at the end"/>
  <arg name="seed" default="-1" doc=">= 0 replaces the scenario's seed"/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="robot_config" default="$(find human_friendly_robot)/config/robot.yaml"/>
  <arg name="bridge_config" default="$(find human_friendly_robot)/config/bridge.yaml"/>
  <arg name="fusion_config" default="$(find human_friendly_robot)/config/fusion.yaml"/>
  <arg name="vpf_config" default="$(find human_friendly_robot)/config/vpf.yaml"/>
  <arg name="inline_callbacks" default="true" doc="see robot.launch"/>
  <!-- Lockstep is a strict ping-pong between the simulator and the stack; on
       the 2-vCPU VM we measured, a wake-up that crosses CPUs took 0.1-5 ms. -->
  <arg name="cpu" default="first" doc="run the simulator and the nodelet manager on this CPU: a number, first (allowed), none"/>
  <arg name="pin" value="$(find human_friendly_robot)/scripts/pin_cpu $(arg cpu)"/>
  <arg name="sim_required" default="true" doc="end the whole launch when the scenario ends"/>
  <arg name="manager" default="hfr_manager" doc="the stack's nodelet manager (robot.launch)"/>
  <arg name="truth_subscribers" default="0" doc="start the run once ground_truth has this many connected subscribers"/>

  <param name="/use_sim_time" value="true"/>

  <include file="$(find human_friendly_robot)/launch/robot.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="bridge_config" value="$(arg bridge_config)"/>
    <arg name="fusion_config" value="$(arg fusion_config)"/>
    <arg name="vpf_config" value="$(arg vpf_config)"/>
    <arg name="inline_callbacks" value="$(arg inline_callbacks)"/>
    <arg name="manager_prefix" value="$(arg pin)"/>
    <arg name="stamp_from_peer_clock" value="true"/>
    <!-- in lockstep the simulator's clock waits for the stack: a host stall must not trip a watchdog -->
    <arg name="watchdogs_on_peer_clock" value="$(eval time_mode == 'lockstep')"/>
  </include>

  <!-- required by default: when the scenario ends, the whole launch ends -->
  <node pkg="human_friendly_robot" type="simulator" name="simulator" required="$(arg sim_required)" output="screen"
        launch-prefix="$(arg pin)">
    <rosparam command="load" file="$(arg robot_config)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="time_mode" value="$(arg time_mode)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="lockstep_timeout_s" value="$(arg lockstep_timeout_s)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="results" value="$(arg results)"/>
    <param name="video" value="$(arg video)"/>
    <param name="snapshot_dir" value="$(arg snapshot_dir)"/>
    <rosparam param="snapshot_times_s" subst_value="true">$(arg snapshot_times)</rosparam>
    <param name="trajectory_png" value="$(arg trajectory_png)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="stack_node" value="$(arg manager)"/>
    <param name="truth_subscribers" value="$(arg truth_subscribers)"/>
  </node>
</launch>
