<!-- Benchmark: bridge latency each way, measured by a nodelet in the same
     manager (scripts/bench_latency runs this inside scripts/netns). -->
<launch>
  <arg name="samples" default="10000"/>
  <arg name="results" default=""/>
  <arg name="lcm_url" default="udpm://239.255.76.67:7667?ttl=0"/>
  <arg name="cpu" default="first" doc="run the manager on this CPU (as sim.launch): a number, first, none"/>
  <node pkg="nodelet" type="nodelet" name="hfr_manager" args="manager" required="true" output="screen"
        launch-prefix="$(find human_friendly_robot)/scripts/pin_cpu $(arg cpu)"/>
  <include file="$(find human_friendly_robot)/launch/bridge.launch">
    <arg name="manager" value="hfr_manager"/>
    <arg name="lcm_url" value="$(arg lcm_url)"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="bench_latency" required="true" output="screen"
        args="load human_friendly_robot/BenchLatencyNodelet hfr_manager --no-bond">
    <param name="samples" value="$(arg samples)"/>
    <param name="lcm_url" value="$(arg lcm_url)"/>
    <param name="results" value="$(arg results)"/>
  </node>
</launch>
