/// @file inprocess.h
/// A scenario run without ROS or LCM: the simulator and the Pipeline (the
/// same core objects the nodelets run) exchange frames, states and commands
/// directly, frame by frame, as the lockstep simulation does over LCM.
#pragma once

#include "human_friendly_robot/pipeline/pipeline.h"
#include "human_friendly_robot/sim/results.h"
#include "human_friendly_robot/sim/scenario.h"

#include <functional>
#include <string>

namespace hfr::sim {
class Simulator;
struct HumanState;
}

namespace hfr::pipeline {

/// Called after each frame's command was applied (rendering, tracing).
using FrameObserver = std::function<void(const sim::Simulator& sim, const Pipeline& pipeline)>;

/// Single-sensor detectors scored like fusion (benchmark: fusion vs PIR alone
/// vs sonar alone), on the same frames and zones.
struct SingleSensorDetection
{
  /// "Human" wherever a triggered PIR's field of view meets the zone.
  sim::DetectionCounts pir_only;
  /// "Human" wherever a sonar echo lies in the zone (a sonar cannot tell a
  /// person from a thing, so every echo counts).
  sim::DetectionCounts sonar_only;
};

/// The same config files the nodelets load (robot.yaml, fusion.yaml, vpf.yaml
/// and bridge.yaml in @p config_dir), through the same loaders.
/// @throws config::ConfigError on a missing file or a bad key.
PipelineParams loadPipelineParams(const std::string& config_dir);

/// An echo (or a track) this near a person's body rim saw that person [m].
constexpr double NEAR_PERSON_M = 0.5;

/// Whether @p zone's echo saw @p person: it lies within NEAR_PERSON_M of their body's
/// rim (the echo is put on the zone's sonar axis, the person may be anywhere
/// across the cone), whatever the zone's decision. The rule of
/// WalkerTruth::Source::SEEN and of hfr_avoidability's "knew".
bool echoNearPerson(const ZoneReport& zone, const Pose2& robot_pose, const sim::HumanState& person);

/// WalkerTruth::Source::MATCHED*: of @p tracks (odom, whose origin is
/// @p odom_origin in the world; the tracker's, @p ahead_s [s] before
/// @p humans, and moved on by as much at their own velocity, as the
/// controller moves its tracker's), those within NEAR_PERSON_M of some
/// person's body rim, each corrected from the nearest such person by
/// @p source (MATCHED: not at all). Any other source returns @p tracks as
/// they are.
std::vector<control::WalkerTrack> matchedTracks(const std::vector<control::WalkerTrack>& tracks,
                                                WalkerTruth::Source source,
                                                const std::vector<sim::HumanState>& humans,
                                                const Pose2& odom_origin, double ahead_s);

/// Runs @p scenario to its end (goal or duration) with @p params. The goal is
/// given in odom (the start pose). Detection counts compare every zone's
/// decision with the ground truth; latency is absent (no transport).
/// @param single  if not null: also scores the single-sensor detectors
/// @throws std::invalid_argument on invalid params or scenario.
sim::RunResult runInProcess(const sim::Scenario& scenario, const PipelineParams& params,
                            const FrameObserver& observer = {}, SingleSensorDetection* single = nullptr);

}  // namespace hfr::pipeline
