// Nodelet shim around FusionRos (all logic lives in the core and the wrapper).
#include "human_friendly_robot/ros/fusion_ros.h"

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace hfr {

class FusionNodelet : public nodelet::Nodelet
{
  void onInit() override { fusion_ = std::make_unique<FusionRos>(getNodeHandle(), getPrivateNodeHandle()); }
  std::unique_ptr<FusionRos> fusion_;
};

}  // namespace hfr

PLUGINLIB_EXPORT_CLASS(hfr::FusionNodelet, nodelet::Nodelet)
