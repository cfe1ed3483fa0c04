// The simulator node (see ros/sim_ros.h): the robot's stand-in on LCM.
#include "human_friendly_robot/ros/sim_ros.h"

#include <ros/ros.h>

int main(int argc, char** argv)
{
  ros::init(argc, argv, "simulator");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  int rc = 1;
  try
  {
    hfr::SimRos sim(nh, pnh);
    rc = sim.run();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL_STREAM("simulator: " << e.what());
  }
  ros::shutdown();
  return rc;
}
