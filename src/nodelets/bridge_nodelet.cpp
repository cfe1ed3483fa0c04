// Nodelet shim around BridgeRos (the LCM link runs on BridgeRos's own thread).
#include "human_friendly_robot/ros/bridge_ros.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace hfr {

class BridgeNodelet : public nodelet::Nodelet
{
  void onInit() override { bridge_ = std::make_unique<BridgeRos>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<BridgeRos> bridge_;
};

}  // namespace hfr

PLUGINLIB_EXPORT_CLASS(hfr::BridgeNodelet, nodelet::Nodelet)
