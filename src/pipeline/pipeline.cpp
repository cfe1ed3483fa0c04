#include "human_friendly_robot/pipeline/pipeline.h"

#include "human_friendly_robot/bridge/fusion_input.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hfr::pipeline {

namespace {

// The bridge's watchdogs and commander run on this (BridgeRos::peer_now_s_);
// message stamps are peerStampSeconds().
double seconds(int64_t utime) { return 1e-6 * static_cast<double>(utime); }

}  // namespace

const char* toString(ControllerKind kind)
{
  switch (kind)
  {
    case ControllerKind::VPF: return "vpf";
    case ControllerKind::APF: return "apf";
  }
  return "unknown";
}

std::vector<std::string> WalkerTruth::validate() const
{
  std::vector<std::string> e;
  if (!(std::isfinite(delay_s) && delay_s >= 0.0)) e.push_back("walker_truth.delay_s must be finite and >= 0 s");
  if (delay_s > 0.0 && !seenOnly())
    e.push_back("walker_truth.delay_s needs source seen, trackable or future-seen");
  if (!(known_s >= 0.0)) e.push_back("walker_truth.known_s must be >= 0 s");
  if (known_s != std::numeric_limits<double>::infinity() && !withPaths())
    e.push_back("walker_truth.known_s needs source future or future-seen");
  return e;
}

Pipeline::Pipeline(const PipelineParams& params)
  : params_(params),
    validator_(params.robot, params.bridge.validator),
    fusion_(params.fusion, params.robot),
    controller_(params.vpf, params.robot),
    odometry_(params.robot.drive),
    commander_(params.robot, params.bridge)
{
  if (const std::vector<std::string> e = params.walker_truth.validate(); !e.empty())
    throw std::invalid_argument("invalid pipeline params: " + e.front());
  state_.stamp_s = -1e9;  // no odometry yet: the controller reports stale input
  if (params.controller == ControllerKind::APF) apf_.emplace(params.apf, params.robot);
}

void Pipeline::onMotorState(const MotorState& state)
{
  const double t = seconds(state.utime);
  commander_.motorState(state, t);
  odometry_.update(state.left_ticks, state.right_ticks, state.utime);
  state_.stamp_s = peerStampSeconds(state.utime);  // the odom message's stamp
  state_.pose = odometry_.pose();
  state_.pose.yaw_rad = yawThroughQuaternion(state_.pose.yaw_rad);  // as the odom message carries it
  state_.v_m_s = odometry_.twist().v_m_s;
  state_.omega_rad_s = odometry_.twist().omega_rad_s;
  has_state_ = true;
}

std::optional<MotorCommand> Pipeline::onSensorFrame(const McuFrame& frame)
{
  const double t = seconds(frame.utime);
  check_ = validator_.check(frame);
  if (check_.drop) return std::nullopt;
  if (check_.usable) commander_.sensorFrame(frame.seq, t, t);
  // Same order as the ROS path: bridge -> fusion -> controller -> bridge.
  bridge::toFusionInput(frame, check_, peerStampSeconds(frame.utime), fusion_in_);  // the sensor_frame stamp
  fusion_in_.odom_valid = has_state_;  // the motion cue needs a pose: any encoder sample gives one
  fusion_in_.odom_pose = odometry_.pose();
  fusion_.fuse(fusion_in_, fusion_out_);
  control_out_ = apf_ ? apf_->step(state_, goal_, fusion_out_.perception, fusion_out_.perception.stamp_s)
                      : controller_.step(state_, goal_, fusion_out_.perception, fusion_out_.perception.stamp_s);
  ++control_steps_;
  commander_.setTwist({control_out_.v_m_s, control_out_.omega_rad_s}, t);
  const std::optional<MotorCommand> command = commander_.next(t, frame.utime);
  controller_.track();  // after the command, as the nodelet does
  return command;
}

}  // namespace hfr::pipeline
