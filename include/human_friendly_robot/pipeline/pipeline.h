/// @file pipeline.h
/// The whole host stack as one ROS-free object: sensor frame + motor state +
/// goal -> motor command, through the very same core objects the nodelets
/// run (FrameValidator, toFusionInput, FusionCycle, VpfController, Odometry,
/// MotorCommander). The in-process scenario runner uses it, so an in-process
/// run and a full ROS + LCM run differ only in transport.
///
/// Time is the peer's clock (utime of frames and states, as the bridge does
/// with stamp_from_peer_clock): deterministic and independent of the host.
#pragma once

#include "human_friendly_robot/bridge/bridge_params.h"
#include "human_friendly_robot/bridge/frame_validator.h"
#include "human_friendly_robot/bridge/motor_commander.h"
#include "human_friendly_robot/bridge/odometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/control/apf_controller.h"
#include "human_friendly_robot/control/vpf_controller.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace hfr::pipeline {

/// Which controller turns perception into the command (benchmark baselines;
/// the nodelets always run the VPF).
enum class ControllerKind
{
  VPF = 0,  ///< the paper's VPF with human priority (vpf.human_priority decides the baseline variant)
  APF = 1,  ///< plain artificial potential field (Khatib 1986), control::ApfController
};

/// "vpf" / "apf".
const char* toString(ControllerKind kind);

/// A research knob of runInProcess(): the VPF's walkers (vpf.prediction) are
/// the simulator's people, at their true positions and velocities, instead of
/// its tracker's estimates. With SEEN and TRACKABLE only those fusion sees:
/// what a perfect tracker could give, which tells coverage and confirmation
/// time from estimation error (docs/benchmark.md, "Ninth round").
struct WalkerTruth
{
  enum class Source
  {
    TRACKER = 0,    ///< the controller's own tracker, as the nodelets run it
    ALL = 1,        ///< every person, wherever they are
    SEEN = 2,       ///< the people a HUMAN zone's echo lay on lately (see runInProcess())
    TRACKABLE = 3,  ///< the same, counting only arrived echoes off wall lines (the tracker's with arrived_only)
    /// The tracker's own confident tracks, only those within NEAR_PERSON_M
    /// of a person's body (no false tracks), as the tracker estimates them.
    MATCHED = 4,
    MATCHED_VELOCITY = 5,  ///< the same, each with its person's true velocity
    MATCHED_STATE = 6,     ///< the same, each with its person's true position and velocity
    /// Every person with their path over the prediction's horizon
    /// (WalkerTrack::path_m; see known_s): what no tracker can give, a
    /// ceiling for the dodge itself.
    FUTURE = 7,
    /// FUTURE for the people SEEN gives: their paths, but only once the
    /// sensors could have told anyone about them (docs/benchmark.md,
    /// "Eighteenth round").
    FUTURE_SEEN = 8,
  };
  Source source = Source::TRACKER;
  /// SEEN / TRACKABLE / FUTURE_SEEN: a person is given only once seen this
  /// long without a gap longer than vpf.prediction.coast_s [s], >= 0 (a
  /// tracker's confirmation time: PredictionParams::min_track_age_s).
  double delay_s = 0.0;
  /// FUTURE / FUTURE_SEEN: the path is the simulator's for this long ahead
  /// (its people walked on with the robot held still), then at their last
  /// velocity [s], >= 0; 0 is constant velocity, as ALL.
  double known_s = std::numeric_limits<double>::infinity();
  /// V_rot's side from where the simulator's people are, not from the
  /// obstacle echo's bearing (VpfController::overrideObstacleSide), with any
  /// source: what knowing where a person who stands lies in a sonar's cone
  /// would give (docs/benchmark.md, "Twenty-fifth round").
  bool obstacle_side = false;

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
  /// Only the people fusion saw lately (SEEN, TRACKABLE, FUTURE_SEEN).
  bool seenOnly() const
  {
    return source == Source::SEEN || source == Source::TRACKABLE || source == Source::FUTURE_SEEN;
  }
  /// With their paths (FUTURE, FUTURE_SEEN).
  bool withPaths() const { return source == Source::FUTURE || source == Source::FUTURE_SEEN; }
};

struct PipelineParams
{
  RobotConfig robot = RobotConfig::reference();
  evidence::FusionParams fusion;
  control::VpfParams vpf;
  bridge::BridgeParams bridge;
  ControllerKind controller = ControllerKind::VPF;
  control::ApfParams apf;  ///< used when controller is APF
  /// runInProcess() only: where the VPF's walkers (vpf.prediction) come from.
  WalkerTruth walker_truth;
};

class Pipeline
{
public:
  /// @throws std::invalid_argument when any of the params is invalid.
  explicit Pipeline(const PipelineParams& params);

  /// Goal in the odom frame [m] (odom starts at the robot's first pose).
  void setGoal(const Vec2& goal_odom_m) { goal_ = goal_odom_m; }

  /// The VPF's walkers for the next frames (VpfController::overrideWalkers).
  void overrideWalkers(std::vector<control::WalkerTrack> tracks) { controller_.overrideWalkers(std::move(tracks)); }
  /// V_rot's side from these people (VpfController::overrideObstacleSide).
  void overrideObstacleSide(std::vector<Vec2> people_m) { controller_.overrideObstacleSide(std::move(people_m)); }

  /// Encoder feedback from the driver (odometry, fault flags).
  void onMotorState(const MotorState& state);

  /// One MCU frame in, the motor command answering it out (what the bridge
  /// would send after fusion and the controller ran on this frame). A frame
  /// the validator drops as a duplicate returns std::nullopt.
  std::optional<MotorCommand> onSensorFrame(const McuFrame& frame);

  /// The last frame's fusion input (what FusionCycle::fuse() was given).
  const evidence::SensorFrame& fusionInput() const { return fusion_in_; }
  const evidence::FusionOutput& fusion() const { return fusion_out_; }
  /// The fusion core (zone geometry and sensor footprints).
  const evidence::FusionCycle& fusionCycle() const { return fusion_; }
  const control::VpfOutput& control() const { return control_out_; }
  /// The odometry and goal the controller is given with the next frame (and
  /// was given with the last, until onMotorState()).
  const control::RobotState& controllerState() const { return state_; }
  const std::optional<Vec2>& goal() const { return goal_; }
  /// Frames the controller has been stepped with.
  std::uint64_t controlSteps() const { return control_steps_; }
  /// The VPF controller (also built, but not stepped, when params.controller is APF).
  const control::VpfController& vpf() const { return controller_; }
  const bridge::FrameCheck& lastCheck() const { return check_; }
  const bridge::Odometry& odometry() const { return odometry_; }

private:
  PipelineParams params_;
  bridge::FrameValidator validator_;
  evidence::FusionCycle fusion_;
  control::VpfController controller_;
  std::optional<control::ApfController> apf_;  ///< set when params.controller is APF
  bridge::Odometry odometry_;
  bridge::MotorCommander commander_;
  std::optional<Vec2> goal_;
  control::RobotState state_;
  bool has_state_ = false;
  bridge::FrameCheck check_;
  evidence::SensorFrame fusion_in_;
  evidence::FusionOutput fusion_out_;
  control::VpfOutput control_out_;
  std::uint64_t control_steps_ = 0;
};

}  // namespace hfr::pipeline
