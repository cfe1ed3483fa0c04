<!-- The VPF controller nodelet in an existing nodelet manager. -->
<launch>
  <arg name="manager" default="hfr_manager" doc="nodelet manager to load into"/>
  <arg name="robot_config" default="$(find human_friendly_robot)/config/robot.yaml"/>
  <arg name="vpf_config" default="$(find human_friendly_robot)/config/vpf.yaml"/>

  <arg name="inline_callbacks" default="true"
       doc="run the per-frame callbacks in the thread that delivers the message (no worker-thread hop)"/>

  <!-- no bond: Debian's bondcpp crashes the manager at teardown (boost::lock_error) -->
  <node pkg="nodelet" type="nodelet" name="vpf" required="true" output="screen"
        args="load human_friendly_robot/VpfNodelet $(arg manager) --no-bond">
    <!-- the loader only asks the manager to load: spare it the /clock of a simulator -->
    <remap from="/clock" to="clock_unused"/>
    <rosparam command="load" file="$(arg robot_config)"/>
    <rosparam command="load" file="$(arg vpf_config)"/>
    <param name="inline_callbacks" value="$(arg inline_callbacks)"/>
  </node>
</launch>
