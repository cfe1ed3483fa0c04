<!-- The VPF controller nodelet in an existing nodelet manager. -->
<launch>
  <arg name="manager" default="hfr_manager" doc="nodelet manager to load into"/>
  <arg name="robot_config" default="$(find human_friendly_robot)/config/robot.yaml"/>
  <arg name="vpf_config" default="$(find human_friendly_robot)/config/vpf.yaml"/>

  <!-- no bond: Debian's bondcpp crashes the manager at teardown (boost::lock_error) -->
  <node pkg="nodelet" type="nodelet" name="vpf" required="true" output="screen"
        args="load human_friendly_robot/VpfNodelet $(arg manager) --no-bond">
    <rosparam command="load" file="$(arg robot_config)"/>
    <rosparam command="load" file="$(arg vpf_config)"/>
  </node>
</launch>
