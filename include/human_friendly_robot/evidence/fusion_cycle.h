/// @file fusion_cycle.h
/// The per-frame fusion cycle of paper section II (steps 1-7) over all zones,
/// with the temporal extension of TemporalMode, producing hfr::Perception.
#pragma once

#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/free_space.h"
#include "human_friendly_robot/evidence/fusion_params.h"
#include "human_friendly_robot/evidence/mass_function.h"
#include "human_friendly_robot/evidence/motion_cue.h"
#include "human_friendly_robot/evidence/sensor_frame.h"
#include "human_friendly_robot/evidence/sensor_model.h"

#include <array>
#include <cstdint>
#include <optional>
#include <limits>
#include <string>
#include <vector>

namespace hfr::evidence {

/// Everything fusion knows about one zone at one frame (the nodelet publishes
/// these masses in human_zones; the controller only needs the ZoneReport).
struct ZoneEvidence
{
  /// This frame's sensors combined (paper step 3). Vacuous when nothing valid
  /// saw the zone or the sensors were in total conflict.
  MassFunction frame_mass;
  /// What the decision used: frame_mass in PER_FRAME mode, the discounted
  /// memory combined with this frame in DISCOUNTED_MEMORY mode.
  MassFunction mass;
  double frame_conflict = 0.0;   ///< K among this frame's sensors [0, 1] (ZoneReport::conflict)
  double memory_conflict = 0.0;  ///< K between the carried memory and this frame [0, 1]; 0 in PER_FRAME
  bool trusted = false;          ///< false: a sensor type lost all its valid sensors here, or total conflict
  bool total_conflict = false;   ///< this frame's sensors contradicted each other completely (K = 1)
  bool stationary_hold = false;  ///< silent PIRs were ignored: a person who stopped is assumed still here
  bool moving_echo = false;      ///< an echo in the zone lies where earlier beams saw free space (MotionCue)
  uint8_t sonar_sources = 0;     ///< valid sonars whose cone meets the zone
  uint8_t pir_sources = 0;       ///< valid PIRs whose view meets the zone
};

/// What fuse() could and could not use from a frame.
struct FrameDiagnostics
{
  bool valid = false;              ///< false: the frame was rejected whole; every zone UNKNOWN, memory untouched
  bool bad_stamp = false;          ///< stamp_s NaN or infinite
  bool wrong_sonar_count = false;  ///< sonar_range_m or a non-empty sonar_valid has the wrong length
  bool wrong_pir_count = false;    ///< pir_triggered or a non-empty pir_valid has the wrong length
  bool memory_reset = false;       ///< the stamp went backwards: the temporal memory was cleared
  bool odom_jump = false;          ///< odometry jumped: the still-person memory (odom positions) was cleared
  uint32_t sonar_fault_mask = 0;   ///< bit i set: sonar i gave no usable reading
  uint32_t pir_fault_mask = 0;     ///< bit j set: PIR j was flagged invalid
  int untrusted_zones = 0;         ///< zones decided UNKNOWN for lack of trustworthy input
  int total_conflict_zones = 0;    ///< zones whose sensors were in total conflict

  /// One sentence per problem (empty when the frame was fully usable), for
  /// the nodelet's diagnostics.
  std::vector<std::string> describe() const;
};

/// The result of one fusion cycle.
struct FusionOutput
{
  Perception perception;            ///< the controller's input (one ZoneReport per zone)
  std::vector<ZoneEvidence> zones;  ///< masses and flags per zone, same order
  FrameDiagnostics diagnostics;
};

/// Sensors that can see one zone, with their precomputed footprints.
struct ZoneSensors
{
  std::vector<SonarFootprint> sonars;  ///< only footprints with coverage > 0
  std::vector<PirFootprint> pirs;      ///< only footprints with coverage > 0
};

/// The fusion core: owns the zone geometry, the sensor footprints and (in
/// DISCOUNTED_MEMORY mode) the per-zone memory. One instance per robot; not
/// thread safe (call fuse() from one thread). No allocation per frame once
/// the output has been sized by a first call.
class FusionCycle
{
public:
  /// @throws std::invalid_argument listing every entry of problems() when
  ///         the params or the robot config are invalid.
  FusionCycle(FusionParams params, RobotConfig robot);

  /// Every problem with @p params, @p robot and their combination (e.g. a zone
  /// that no sonar or no PIR can see); empty when a FusionCycle can be built.
  static std::vector<std::string> problems(const FusionParams& params, const RobotConfig& robot);

  /// One cycle (paper steps 1-6) on @p frame, written into @p out (reused to
  /// avoid allocation). Bad input never throws: a malformed frame gives
  /// diagnostics.valid = false, every zone UNKNOWN and perception.trusted =
  /// false; a faulted sensor makes the zones it leaves blind UNKNOWN and
  /// untrusted. Decision per zone, on the fused mass m:
  /// untrusted -> UNKNOWN; else BetP(human) >= human_threshold and
  /// K < conflict_threshold -> HUMAN; else K >= conflict_threshold -> UNKNOWN;
  /// else Bel({human, object}) >= occupied_threshold -> OBJECT if
  /// Bel({object, free}) >= not_human_threshold, UNKNOWN otherwise;
  /// else Bel({free}) >= free_threshold -> FREE; else UNKNOWN. With
  /// TemporalParams::track_still_people, a trusted, unconflicted zone that is
  /// not FREE and whose echo arrived at a still person's anchor is HUMAN with
  /// ZoneReport::still_person set.
  /// ZoneReport::range_m / bearing_rad are this frame's nearest echo in the
  /// zone (from the base_link origin, on the sonar's axis; +inf = none).
  /// nearest_human is the nearest HUMAN zone, nearest_obstacle the nearest
  /// OBJECT zone or UNKNOWN zone with an echo; a zone decided without an echo
  /// is placed at its inner radius and centre bearing (the nearest it could
  /// be). perception.trusted is false when more than
  /// FusionParams::max_untrusted_zones zones are untrusted. The memory is
  /// discounted over the time since the last valid frame (a gap simply fades
  /// it); a stamp earlier than the last one clears it (diagnostics.memory_reset).
  void fuse(const SensorFrame& frame, FusionOutput& out);

  /// Convenience form of fuse(frame, out).
  FusionOutput fuse(const SensorFrame& frame);

  /// Fills @p out with what to publish when no usable frame arrives (stale
  /// sensors): every zone UNKNOWN with vacuous masses, no nearest human or
  /// obstacle, perception.trusted = false, diagnostics.valid = false. The
  /// memory is untouched. @p stamp_s [s] and @p seq are copied into the Perception.
  void markBlind(double stamp_s, uint32_t seq, FusionOutput& out) const;

  /// Forgets the temporal memory (every zone back to ignorance) and the last stamp.
  void reset();

  /// The validated parameters this cycle runs with.
  const FusionParams& params() const { return params_; }
  /// The validated robot layout (sensor poses in base_link) this cycle runs with.
  const RobotConfig& robot() const { return robot_; }
  /// Sensors and footprints of zone @p zone (must be < params().zones.size()).
  const ZoneSensors& zoneSensors(std::size_t zone) const { return zone_sensors_[zone]; }

private:
  /// problems(), keeping the footprints it builds in @p sensors (empty when
  /// the params or the robot are invalid).
  static std::vector<std::string> problems(const FusionParams& params, const RobotConfig& robot,
                                           std::vector<ZoneSensors>& sensors);

  /// What a zone carries from frame to frame (DISCOUNTED_MEMORY mode).
  struct ZoneMemory
  {
    MassFunction mass;             ///< fused mass after the last valid frame
    bool hold = false;             ///< a human was last seen here with an echo
    double hold_range_m = 0.0;     ///< where (range from base_link) that echo was [m]
    double last_human_s = 0.0;     ///< stamp of the last HUMAN decision [s]
    bool moved = false;            ///< the zone's echo moved within MotionCueParams::hold_s
    double moved_range_m = 0.0;    ///< where that echo last was (range from base_link) [m]
    double moved_s = 0.0;          ///< when [s]
    bool has_echo = false;         ///< echo_point_m holds the zone's last echo
    bool echo_in_odom = false;     ///< echo_point_m is in odom (else base_link)
    Vec2 echo_point_m = Vec2::Zero();  ///< the last echo (TemporalParams::echo_hold_s) [m]
    double echo_s = 0.0;           ///< when [s]
    double last_range_m = std::numeric_limits<double>::infinity();  ///< the zone's echo last frame [m]
    double echo_since_s = 0.0;     ///< when the zone's current echo began [s]
    bool was_human = false;        ///< decided HUMAN, with an echo, last frame (PirModelParams::explain_by_known_human)
  };

  /// Where an echo may have come from: points across its beam's arc, in odom [m].
  static constexpr int ARC_POINTS = 5;
  using EchoArc = std::array<Vec2, ARC_POINTS>;

  /// Where a person was last decided HUMAN (TemporalParams::track_still_people).
  struct StillAnchor
  {
    EchoArc arc;                ///< the zone's nearest echo then
    double last_human_s = 0.0;  ///< last HUMAN decision from evidence near here [s]
    int unmatched_frames = 0;   ///< consecutive frames without an echo at it, near the robot
    bool matched = false;       ///< an echo of this frame is at it
  };

  void rejectFrame(FusionOutput& out) const;
  /// Drops anchors that are too old or that lost their echo near the robot.
  void updateAnchors(const SensorFrame& frame);
  /// The arc of sonar @p sonar's echo at @p range_m, base_link at @p odom_pose
  /// (whose yaw's cos and sin fuse() keeps in odom_cos_ / odom_sin_).
  EchoArc echoArc(int sonar, double range_m, const Pose2& odom_pose) const;
  /// The anchor whose arc comes within still_person_radius_m of @p arc, or nullptr.
  StillAnchor* anchorNear(const EchoArc& arc);
  /// Every point of @p arc was seen free within still_person_seen_free_s
  /// before @p stamp_s: the echo is something that arrived, not a wall.
  bool arrived(const EchoArc& arc, double stamp_s) const;
  /// Smallest distance between points of @p a and @p b [m].
  static double arcDistance(const EchoArc& a, const EchoArc& b);
  /// Moves the anchor near @p arc there, or adds one (replacing the oldest when full).
  void recordAnchor(const EchoArc& arc, double stamp_s);
  /// @param p_human  z.mass.pignistic(HUMAN), already in the zone's report
  ZoneClass decide(const ZoneEvidence& z, double p_human) const;
  /// Records @p report's echo, or gives a HUMAN zone without one its recent
  /// echo (TemporalParams::echo_hold_s).
  void holdEcho(const SensorFrame& frame, ZoneReport& report, ZoneMemory& mem) const;
  /// Extends this frame's zone_moving_[zone] by the zone's recent motion
  /// (MotionCueParams::hold_s) and records it.
  /// Fills zone_planar_ and pir_unplanar_ (PirModelParams::planar_tolerance_m).
  void markPlanar();
  /// Restarts @p mem's echo age when its echo appears or jumps (PirModelParams::new_echo_margin_s).
  static void updateEchoAge(ZoneMemory& mem, double stamp_s, double range_m);
  /// Did @p zone's echo begin no earlier than new_echo_margin_s before @p pir's firing?
  bool newEcho(std::size_t zone, int pir) const;
  void updateMoved(std::size_t zone, double stamp_s, double range_m);
  /// A valid, triggered PIR of @p frame sees @p zone (only then is its motion asked).
  bool triggeredPirSees(std::size_t zone, const SensorFrame& frame) const;

  FusionParams params_;
  RobotConfig robot_;
  std::vector<ZoneSensors> zone_sensors_;
  std::vector<ZoneMemory> memory_;
  MotionCue motion_;
  std::vector<StillAnchor> anchors_;  ///< at most one per zone
  bool has_odom_ = false;             ///< last_odom_ holds the last frame's valid pose
  Pose2 last_odom_;
  std::optional<FreeSpaceMemory> free_space_;  ///< set when track_still_people
  bool has_last_stamp_ = false;
  double last_stamp_s_ = 0.0;

  // Per-frame scratch, sized once in the constructor.
  std::vector<SonarReading> readings_;
  std::vector<uint8_t> pir_ok_;
  std::vector<uint8_t> zone_has_echo_;
  std::vector<int> zone_echo_sonar_;        ///< sonar of the zone's nearest echo, -1 = none
  std::vector<double> zone_echo_range_m_;  ///< that echo's range from the sonar [m]
  std::vector<EchoArc> zone_arc_;          ///< that echo's arc in odom (track_still_people only)
  std::vector<EchoArc> arc_dirs_;          ///< per sonar, the arc's directions in its cone (unit, base_link)
  std::vector<Vec2> sonar_axes_;           ///< per sonar, its axis (unit, base_link)
  double odom_cos_ = 1.0, odom_sin_ = 0.0; ///< this frame's odom yaw (when valid), for echoArc and holdEcho
  std::vector<uint8_t> pir_explained_;
  std::vector<uint8_t> zone_moving_;
  /// Echo zones in each PIR's view decided HUMAN last frame (explain_by_known_human).
  std::vector<int> pir_known_humans_;
  std::vector<int> pir_new_echoes_;     ///< echo zones in each PIR's view that began with or after its firing
  std::vector<double> pir_since_s_;     ///< when each PIR's current firing began [s]
  std::vector<double> pir_last_fired_s_;
  std::vector<uint8_t> zone_planar_;   ///< the zone's echo lies on a line with its neighbours' (a wall)
  std::vector<int> pir_unplanar_;      ///< echo zones in each PIR's view that are not planar
  std::vector<double> planar_cos_, planar_ns_;  ///< per sonar and wall normal (markPlanar)
  std::vector<std::vector<uint8_t>> planar_normals_;  ///< per sonar triple, the normals all three see (markPlanar)
  std::vector<uint8_t> pir_sees_moving_;
  std::vector<MassFunction> sources_;
};

}  // namespace hfr::evidence
