// Parameter-server values (XmlRpc) become YAML for the shared strict loaders,
// so a nodelet names the bad parameter exactly like a YAML file would.
#include "human_friendly_robot/config/robot_config_yaml.h"
#include "human_friendly_robot/ros/params.h"

#include <gtest/gtest.h>

namespace {

XmlRpc::XmlRpcValue robotParams()
{
  XmlRpc::XmlRpcValue robot;
  robot["radius_m"] = 0.25;
  robot["base_frame"] = std::string("base_link");
  XmlRpc::XmlRpcValue drive;
  drive["ticks_per_rev"] = 2048;
  robot["drive"] = drive;
  XmlRpc::XmlRpcValue sonar;
  sonar["frame_id"] = std::string("s0");
  sonar["yaw_rad"] = 0.5;
  XmlRpc::XmlRpcValue sonars;
  sonars.setSize(1);
  sonars[0] = sonar;
  robot["sonars"] = sonars;
  XmlRpc::XmlRpcValue top;
  top["robot"] = robot;
  return top;
}

}  // namespace

TEST(RosParams, XmlRpcValuesReadLikeYaml)
{
  const YAML::Node root = hfr::toYaml(robotParams());
  const hfr::RobotConfig c = hfr::config::loadRobotConfig(root, "/fusion");
  EXPECT_DOUBLE_EQ(c.radius_m, 0.25);
  EXPECT_EQ(c.drive.ticks_per_rev, 2048);
  ASSERT_EQ(c.sonars.size(), 1u);
  EXPECT_DOUBLE_EQ(c.sonars[0].yaw_rad, 0.5);
}

TEST(RosParams, BadParameterIsNamedWithTheNamespace)
{
  XmlRpc::XmlRpcValue top = robotParams();
  top["robot"]["radius_m"] = std::string("wide");
  top["robot"]["colour"] = std::string("red");
  try
  {
    hfr::config::loadRobotConfig(hfr::toYaml(top), "parameters of /fusion");
    FAIL() << "bad parameters were accepted";
  }
  catch (const hfr::config::ConfigError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("parameters of /fusion: robot.radius_m: expected a number, got 'wide'"), std::string::npos)
        << what;
    EXPECT_NE(what.find("parameters of /fusion: robot.colour: unknown key"), std::string::npos) << what;
  }
}

TEST(RosParams, BooleansAndIntegersSurviveTheConversion)
{
  XmlRpc::XmlRpcValue v;
  v["flag"] = true;
  v["n"] = 7;
  v["x"] = 0.1;
  const YAML::Node y = hfr::toYaml(v);
  EXPECT_EQ(y["flag"].Scalar(), "true");
  EXPECT_EQ(y["n"].Scalar(), "7");
  EXPECT_DOUBLE_EQ(std::stod(y["x"].Scalar()), 0.1);
}
