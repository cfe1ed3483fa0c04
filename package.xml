<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>human_friendly_robot</name>
  <version>0.1.0</version>
  <description>
    A differential-drive robot that reaches its goal while keeping people safe
    first: Dempster-Shafer fusion of sonar and PIR evidence over 8 zones, a
    velocity potential field controller that avoids humans before obstacles,
    an LCM bridge to the sensor MCU and motor driver, and an off-screen
    OpenCV simulator that speaks the same LCM channels.
  </description>
  <maintainer email="dev@hfr.invalid">human_friendly_robot developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>

  <!-- system dependencies; scripts/debian-packages.txt installs them -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>lcm</depend>
  <depend>libopencv-dev</depend>

  <test_depend>roslaunch</test_depend>
  <exec_depend>roslaunch</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>genpy</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
