// The simulator's start-up check: which of the stack's topics a node's
// getBusInfo shows no inbound connection for.
#include "human_friendly_robot/ros/sim_ros.h"

#include <gtest/gtest.h>

namespace {

XmlRpc::XmlRpcValue connection(const std::string& direction, const std::string& topic)
{
  XmlRpc::XmlRpcValue c;
  c[0] = 1;
  c[1] = std::string("/peer");
  c[2] = direction;
  c[3] = std::string("INTRAPROCESS");
  c[4] = topic;
  c[5] = true;
  return c;
}

XmlRpc::XmlRpcValue busInfo(const std::vector<XmlRpc::XmlRpcValue>& connections)
{
  XmlRpc::XmlRpcValue list;
  list.setSize(static_cast<int>(connections.size()));
  for (std::size_t i = 0; i < connections.size(); ++i) list[static_cast<int>(i)] = connections[i];
  XmlRpc::XmlRpcValue info;
  info[0] = 1;
  info[1] = std::string("");
  info[2] = list;
  return info;
}

const std::vector<std::string> CHAIN = {"/sensor_frame", "/odom", "/human_zones", "/cmd_vel"};

TEST(SimStartCheck, NamesTheChainTopicsWithoutAnInboundConnection)
{
  EXPECT_TRUE(hfr::topicsWithoutInbound(busInfo({connection("i", "/sensor_frame"), connection("i", "/odom"),
                                                 connection("i", "/human_zones"), connection("i", "/cmd_vel")}),
                                        CHAIN)
                  .empty());
  // odom only published (outbound), cmd_vel not there at all.
  const std::vector<std::string> missing = hfr::topicsWithoutInbound(
      busInfo({connection("i", "/sensor_frame"), connection("o", "/odom"), connection("i", "/human_zones")}), CHAIN);
  EXPECT_EQ(missing, (std::vector<std::string>{"/odom", "/cmd_vel"}));
}

TEST(SimStartCheck, AnUnreadableAnswerConnectsNothing)
{
  XmlRpc::XmlRpcValue error;
  error[0] = -1;
  error[1] = std::string("no such method");
  EXPECT_EQ(hfr::topicsWithoutInbound(error, CHAIN), CHAIN);
  EXPECT_EQ(hfr::topicsWithoutInbound(XmlRpc::XmlRpcValue(), CHAIN), CHAIN);
  XmlRpc::XmlRpcValue short_entry;
  short_entry[0] = std::string("i");
  EXPECT_EQ(hfr::topicsWithoutInbound(busInfo({short_entry}), CHAIN), CHAIN);
}

}  // namespace
