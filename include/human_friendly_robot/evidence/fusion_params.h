/// @file fusion_params.h
/// Every tunable of the fusion core in one plain struct. The in-class defaults
/// are the single source of defaults (config/*.yaml only overrides them); the
/// ROS side and the YAML loader fill the struct and call validate().
#pragma once

#include "human_friendly_robot/evidence/combination.h"
#include "human_friendly_robot/evidence/motion_cue.h"
#include "human_friendly_robot/evidence/sensor_model.h"
#include "human_friendly_robot/evidence/zone.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hfr::evidence {

/// How evidence is carried from one sensor frame to the next.
enum class TemporalMode : uint8_t
{
  /// The paper's cycle: every frame starts from ignorance (step 6 resets the
  /// BPA) and decides on that frame's sensors alone. A person who stops
  /// moving silences the PIR and at once turns into "object"; one missed PIR
  /// frame (paper: ~10 %) flickers the decision.
  PER_FRAME = 0,
  /// The default. Each zone keeps its fused mass function; at every frame it
  /// is discounted toward ignorance with reliability alpha = exp(-dt / tau)
  /// and combined with the new frame's evidence (itself discounted by
  /// 1 - K / DecisionParams::conflict_threshold, so contradictory frames count
  /// less and an undecidable one not at all). Old evidence therefore fades within
  /// a few tau instead of vanishing at once, a missed PIR frame does not
  /// flicker, and a human who stops moving in front of the sonar keeps being
  /// treated with caution (see TemporalParams::stationary_hold_s) instead of
  /// flipping to a confident "object".
  DISCOUNTED_MEMORY = 1,
};

/// Parses "per_frame" / "discounted_memory"; false (and @p mode unchanged) otherwise.
bool parseTemporalMode(const std::string& text, TemporalMode& mode);
/// "per_frame" / "discounted_memory".
const char* toString(TemporalMode mode);
/// Parses "dempster" / "yager"; false (and @p rule unchanged) otherwise.
bool parseCombinationRule(const std::string& text, CombinationRule& rule);
/// "dempster" / "yager".
const char* toString(CombinationRule rule);

/// Settings of the temporal mode.
struct TemporalParams
{
  /// Default DISCOUNTED_MEMORY: the paper's memoryless cycle fails the
  /// stationary-person case (a safety case) and flickers on PIR misses.
  TemporalMode mode = TemporalMode::DISCOUNTED_MEMORY;
  /// tau: carried evidence keeps reliability exp(-dt / tau) after dt [s], > 0.
  /// 1 s bridges a few missed PIR frames (0.05 s each) and lets a departed
  /// person's evidence fade within about 2 s.
  double memory_time_constant_s = 1.0;
  /// After a zone was last decided HUMAN with an echo, silent PIRs are ignored
  /// for that zone (a still person is invisible to a PIR) for up to this long
  /// [s], as long as the zone's nearest echo stays within
  /// hold_range_tolerance_m of where the person was. The zone then decays to
  /// UNKNOWN, not OBJECT. 0 disables the hold. >= 0.
  double stationary_hold_s = 30.0;
  /// How far the held echo may move between frames and still be the same
  /// person [m], > 0 (a person shifting weight moves ~0.1 m).
  double hold_range_tolerance_m = 0.3;
  /// Still-person memory, in odom (needs SensorFrame::odom_valid; the zone
  /// hold above loses a person as soon as the robot's own motion carries them
  /// into another zone or range). A zone decided HUMAN whose echo "arrived"
  /// (every point where it could be, a little behind the echo, was seen free
  /// within still_person_seen_free_s) leaves an anchor: that echo's arc. While
  /// stationary_hold_s has not passed since the last such decision, a zone
  /// whose echo arrived and comes within still_person_radius_m of an anchor
  /// ignores its silent PIRs and is decided HUMAN with
  /// ZoneReport::still_person set, although its sensors only say "occupied".
  /// "Arrived" keeps walls out: a PIR's evidence also reaches the walls in its
  /// view, but a wall's place was never seen free. Off by default;
  /// config/fusion.yaml turns it on (measured there and in docs/benchmark.md).
  bool track_still_people = false;
  /// An echo arc this close to an anchor's is the same still person [m], > 0:
  /// the body's near surface shifts by up to a radius (0.25 m) as the robot
  /// goes round them.
  double still_person_radius_m = 0.5;
  /// An anchor within still_person_release_range_m [m] (> 0) of the robot
  /// that no echo meets for still_person_release_frames consecutive frames
  /// (>= 1) is dropped: the person left. Within 1.5 m every body meets one of
  /// the reference robot's cones (30 deg wide, 45 deg apart); 10 frames
  /// (0.5 s) outlast echoes missed now and then.
  double still_person_release_range_m = 1.5;
  int still_person_release_frames = 10;
  /// How recently a place must have been seen free for an echo there to have
  /// arrived [s], > 0; also how long an echo keeps its cells from being
  /// marked free by a later beam without echo (a lost echo is no proof that
  /// a wall went away). 30 s, as long as stationary_hold_s.
  double still_person_seen_free_s = 30.0;
  /// A zone decided HUMAN whose sonars give no echo in this frame reports its
  /// last echo (range and bearing; kept in odom, so seen from the robot's
  /// current pose, when the frames carry odometry) if that is at most this
  /// old [s]: a lost echo, or a body between two sonars' beams, is still
  /// about where it was, not at the zone's inner edge where the controller
  /// must place an echo-less human (0 m away: a violent swerve). Zones of
  /// other decisions report what they see (holding objects changed how the
  /// robot leaves a U trap). 0 = off, >= 0.
  double echo_hold_s = 0.0;
};

/// Thresholds of the decision (paper step 5). Belief of a set A is Bel(A).
struct DecisionParams
{
  /// HUMAN when the pignistic probability BetP({human}) reaches this (the
  /// paper's "setting value") [0, 1]...
  double human_threshold = 0.6;
  /// ...and this frame's conflict K stays below this [0, 1]: a triggered PIR
  /// against a sonar that sees the zone free (a heat source) is a
  /// contradiction, decided UNKNOWN, never HUMAN.
  double conflict_threshold = 0.3;
  /// Occupied when Bel({human, object}) reaches this [0, 1]...
  double occupied_threshold = 0.5;
  /// ...and OBJECT (rather than UNKNOWN) only if Bel({object, free}) reaches
  /// this: positive evidence that it is not a human [0, 1].
  double not_human_threshold = 0.2;
  /// FREE when Bel({free}) reaches this [0, 1]; anything else is UNKNOWN.
  double free_threshold = 0.5;
};

/// Parameters of the fusion core (paper section II and the temporal extension).
struct FusionParams
{
  /// The zones, in base_link; ZoneReport i of every Perception is zone i.
  /// Default: referenceZones() (8 x 45 deg, 0.2-3.2 m), matching
  /// RobotConfig::reference().
  std::vector<ZoneGeometry> zones = referenceZones();
  /// Rule for combining the sensors of a frame and the memory with a frame.
  CombinationRule rule = CombinationRule::DEMPSTER;
  SonarModelParams sonar;    ///< sonar model (masses, reliability)
  PirModelParams pir;        ///< PIR model (masses, reliability, attribution)
  DecisionParams decision;   ///< thresholds of paper step 5
  TemporalParams temporal;   ///< memory between frames (default mode and why: see TemporalMode)
  /// Which echo in a triggered PIR's view is the warm mover (MotionCue): when
  /// one of them is MOVING, the PIR's human evidence goes to the zones with
  /// moving echoes only; otherwise to every echo zone in view.
  MotionCueParams motion;
  /// Perception::trusted stays true with at most this many untrusted zones
  /// (faulted sensors, total conflict). Default 0: any blind zone stops the robot.
  int max_untrusted_zones = 0;

  /// Every problem with the values, one readable sentence each naming the
  /// field; empty when valid. Does not check against a RobotConfig (see
  /// FusionCycle::problems for that).
  std::vector<std::string> validate() const;
};

}  // namespace hfr::evidence
