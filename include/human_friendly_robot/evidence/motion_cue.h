/// @file motion_cue.h
/// Which sonar echoes come from something that moved: the cue that tells a
/// triggered PIR which of the echoes in its 100 deg view is the warm mover.
///
/// The sonar cones of the last half second are kept in the odom frame (the
/// frame carries the robot's odometry pose). An echo at range r means the
/// cone is free up to r and something lies on the arc at r. The echo is
/// MOVING when every point of its arc lay inside earlier cones that were free
/// there (in most of the earlier frames that saw it): that place was empty
/// and now reflects. A static reflector can never
/// pass this test (an earlier cone that contained it measured it or
/// something nearer), whatever the robot did meanwhile; a person walking
/// towards the robot, or whom the robot approaches, passes it within a few
/// frames. A person seen only sideways may not pass: the cue then simply
/// does not help.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/sensor_model.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hfr::evidence {

/// Settings of the motion cue.
struct MotionCueParams
{
  /// False (the default): no motion cue; a triggered PIR supports every echo
  /// zone in view (PirModelParams::attribute_to_echo_zones). Measured on the
  /// 500-scenario suite (docs/benchmark.md): detection precision 0.49 -> 0.51
  /// (recall 0.69 -> 0.67), 0.68 with PirModelParams::share_among_echo_zones
  /// (recall 0.61); runs with a human contact 39 -> 40 (47 with sharing).
  /// The cue is sound but rarely fires while the robot turns (an arc point
  /// must lie in earlier cones), and the controller does not gain from it
  /// yet: opt-in.
  bool enabled = false;
  /// Cones older than this are forgotten [s], > 0. Closing at 0.3 m/s, a
  /// person clears free_margin_m within about 0.35 s.
  double history_s = 0.5;
  /// Frames of history kept at most (the ring's size; 10 frames = 0.5 s at
  /// the MCU's 20 Hz), in [1, 1000].
  int max_history_frames = 10;
  /// An earlier cone counts as free at a point only this much short of its
  /// echo [m], >= 0: range noise and odometry drift must not make a wall
  /// look seen-through.
  double free_margin_m = 0.06;
  /// Points tested across an echo's arc (the reflector may be anywhere on
  /// it): odd (the axis and pairs either side), in [1, 63].
  int arc_samples = 5;
  /// Earlier frames that must have seen a point free, >= 1; they must also
  /// outnumber the earlier frames whose cones contained the point and did not
  /// see it free, so that dropouts (no echo from a wall) are outvoted.
  int min_free_cones = 2;
  /// A zone whose echo moved stays "moving" this long [s] (>= 0) while its
  /// nearest echo stays within hold_range_tolerance_m [m] (> 0) of the last
  /// moving one: the test only passes in frames where the person closed in
  /// enough, and a PIR must not hand its evidence back to the walls between.
  double hold_s = 1.0;
  double hold_range_tolerance_m = 0.3;
  /// True: an echo is also MOVING when, over the last frames (at least 3,
  /// while the sonar turned by at most 0.01 rad per frame and its range did
  /// not jump), its range closed by 0.08 m more than the sonar itself moved:
  /// no static reflector comes nearer faster than the sensor moves toward
  /// it (plus what the small turn can bring into view). It works while the
  /// robot drives straight at someone, where the arc test above needs
  /// earlier cones to have covered the echo's place. Off by default;
  /// measured in docs/benchmark.md ("Fourth round").
  bool approach = false;

  /// Every problem, one sentence each starting with @p prefix; empty when valid.
  std::vector<std::string> validate(const std::string& prefix) const;
};

/// Keeps the cone history and classifies the current echoes on demand. One
/// per FusionCycle; no allocation per frame after construction.
class MotionCue
{
public:
  MotionCue(const MotionCueParams& params, const std::vector<SonarConfig>& sonars);

  /// Records this frame's @p readings (one per sonar) taken at @p stamp_s [s]
  /// with base_link at @p odom_pose; moving() then classifies them. @p
  /// odom_valid false (no odometry) clears the history: nothing is MOVING.
  void update(double stamp_s, bool odom_valid, const Pose2& odom_pose, const std::vector<SonarReading>& readings);

  /// True when sonar @p i's echo of the last update() lies where earlier
  /// cones saw free space (computed on first use, then cached).
  bool moving(std::size_t i);

  /// Forgets the history (a restarted or replayed source).
  void clear();

private:
  struct Cone
  {
    Vec2 origin;            ///< sonar position in odom [m]
    Vec2 dir;               ///< unit axis in odom
    double free_m = 0.0;    ///< free up to here along any ray of the cone [m] (echo range - margin, or max range)
    bool valid = false;     ///< false: fault
    bool echo = false;      ///< the reading was an echo
    double range_m = 0.0;   ///< its range [m]
  };

  /// The approach test (MotionCueParams::approach) for sonar @p i.
  bool approaching(std::size_t i) const;

  bool seenFree(const Vec2& p_odom) const;

  MotionCueParams params_;
  std::vector<SonarConfig> sonars_;
  std::vector<double> cos2_half_fov_;  // per sonar
  std::vector<Cone> cones_;            // ring: slot * n_sonars + i
  std::vector<double> stamps_;         // per slot; NaN = empty
  std::size_t current_slot_ = 0;
  bool current_valid_ = false;
  std::vector<uint8_t> state_;         // per sonar: 0 not computed, 1 still, 2 moving
};

}  // namespace hfr::evidence
