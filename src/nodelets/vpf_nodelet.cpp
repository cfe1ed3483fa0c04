// Nodelet shim around VpfRos.
#include "human_friendly_robot/ros/vpf_ros.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace hfr {

class VpfNodelet : public nodelet::Nodelet
{
  void onInit() override { vpf_ = std::make_unique<VpfRos>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<VpfRos> vpf_;
};

}  // namespace hfr

PLUGINLIB_EXPORT_CLASS(hfr::VpfNodelet, nodelet::Nodelet)
