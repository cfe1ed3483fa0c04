/// @file sensor_model.h
/// Sensor models: how one sonar reading or one PIR flag becomes a mass function
/// over one zone's frame {human, object, free} (paper steps 1 and 2).
///
/// The geometry (which part of which zone a sensor can see) does not change
/// at run time, so it is computed once into footprints; the per-frame work is
/// then a few multiplications per sensor and zone.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/mass_function.h"
#include "human_friendly_robot/evidence/zone.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hfr::evidence {

/// Masses and reliability of the sonar model. A sonar cannot tell a person
/// from a thing, so an echo only supports {human, object}.
struct SonarModelParams
{
  /// m({human, object}) for a zone that contains the echo, before discounting [0, 1].
  double occupied_mass = 0.8;
  /// m({free}) for a zone the beam crossed completely, before discounting and
  /// before scaling by the share of the zone the cone sweeps (footprint
  /// coverage): a 30 deg beam clears only part of a 45 deg zone [0, 1].
  double free_mass = 0.9;
  /// Shafer reliability alpha of a working sonar (specular reflection and
  /// cross-talk make some echoes wrong) [0, 1].
  double reliability = 0.95;
  /// An echo this close outside a zone's radial extent still counts as inside [m], >= 0.
  double range_tolerance_m = 0.05;

  /// Every problem, one sentence each starting with @p prefix; empty when valid.
  std::vector<std::string> validate(const std::string& prefix) const;
};

/// Masses and reliability of the PIR model. A PIR senses moving warm bodies:
/// it misses people (paper: ~10 % of experiments) and people who stand still,
/// and fires on heat sources, so its evidence is deliberately weaker than the
/// sonar's.
struct PirModelParams
{
  /// m({human}) for a zone fully inside the field of view of a triggered PIR,
  /// before discounting; scaled by the share of the zone the PIR sees [0, 1].
  double triggered_human_mass = 0.8;
  /// m({object, free}) for a zone fully inside the view of a silent PIR, before
  /// discounting; weak because silence also means "a person standing still" [0, 1].
  double silent_not_human_mass = 0.3;
  /// Shafer reliability alpha of a working PIR; the paper's PIR failed in about
  /// 10 % of its experiments, hence 0.9 [0, 1].
  double reliability = 0.9;
  /// True: a triggered PIR whose view contains at least one zone with a sonar
  /// echo puts its human evidence only on the zones with an echo (the warm
  /// body must be where something reflects sound; this is what Dempster's rule
  /// concludes on the joint frame of all zones). A PIR with no echo in view
  /// (a heat source, or a person in a sonar gap) still supports every zone it
  /// sees, where it then conflicts with the sonars' "free".
  bool attribute_to_echo_zones = true;
  /// True: when none of those echoes moved (MotionCue), the k echo zones in
  /// view share the evidence (coverage / k each): the warm body is in one of
  /// them, not in each. False (the default; measured with
  /// MotionCueParams::enabled): each gets all of it.
  bool share_among_echo_zones = false;
  /// > 0: when one straight wall explains the echoes of a zone and of its two
  /// neighbours (each echo the nearest hit of that wall within its sonar's
  /// cone, to within this [m]; wall normals tried 5 deg apart), the three
  /// zones get no evidence from a triggered PIR whose view also holds an
  /// echo zone no wall explains: the warm mover is not the wall beside it.
  /// 0 (the default) = off; config/fusion.yaml ships 0.05 with the two
  /// rules below. Measured in docs/benchmark.md ("Fourth round", "Fifth
  /// round"): alone, head_on_corridor 1 -> 20 of 20 seeds but the paper's
  /// scenario 16 -> 10 (its wall is a box whose end only two sonars see).
  double planar_tolerance_m = 0.0;
  /// > 0: a triggered PIR's evidence goes only to the echo zones in its view
  /// whose echo began at most this long before the PIR started firing (a
  /// walker enters the sonars' and the PIRs' 3 m together; a wall was there
  /// long before), when there is such a zone [s]. An echo "begins" when it
  /// appears or jumps by more than 0.2 m between frames; a firing begins
  /// after 0.5 s of silence. 0 (the default) = off; config/fusion.yaml
  /// ships 0.5. Measured in docs/benchmark.md ("Fourth round", "Fifth
  /// round"): alone, with 2-3 s, the paper's scenario 16 -> 19 of 20 but
  /// more contacts on suite 99.
  double new_echo_margin_s = 0.0;
  /// True: a triggered PIR whose view holds an echo zone decided HUMAN at
  /// the last frame gives its evidence only to those zones and to new echoes
  /// (new_echo_margin_s, which must then be > 0: a second person walking in
  /// gets it so): the person already known explains the firing, the wall
  /// beside them does not. false (the default) = off; config/fusion.yaml
  /// ships true. Measured in docs/benchmark.md ("Fifth round").
  bool explain_by_known_human = false;

  /// Every problem, one sentence each starting with @p prefix; empty when valid.
  std::vector<std::string> validate(const std::string& prefix) const;
};

/// What one sonar measurement means.
enum class SonarReadingKind : uint8_t
{
  FAULT = 0,  ///< NaN, negative, -inf, or flagged invalid: no evidence, the sonar is untrusted
  NO_ECHO,    ///< +inf or >= max_range_m: the beam crossed its whole range
  ECHO,       ///< something reflected at range_m
};

/// A classified sonar measurement.
struct SonarReading
{
  SonarReadingKind kind = SonarReadingKind::FAULT;  ///< what the reading means
  /// Distance from the sonar along its axis [m], in [min_range_m, max_range_m)
  /// for ECHO; +inf for NO_ECHO; NaN for FAULT.
  double range_m = 0.0;
};

/// Classifies a raw reading (REP 117 conventions). Readings in
/// [0, min_range_m) are echoes at min_range_m: something is too close to
/// measure, which must not be mistaken for "free".
/// @param range_m  measured distance from the sonar [m]; +inf = no echo, NaN = fault
/// @param valid    the MCU's status flag for this reading (false = fault)
SonarReading classifySonar(double range_m, bool valid, const SonarConfig& sonar);

/// The echo point on the sonar's axis, in base_link [m]. The true reflector
/// can be anywhere on the cone's arc at that range; the axis is the best single estimate.
Vec2 echoPoint(const SonarConfig& sonar, double range_m);

/// How one sonar's cone meets one zone (precomputed).
struct SonarFootprint
{
  int sonar = -1;          ///< index into RobotConfig::sonars
  double near_m = 0.0;     ///< smallest distance from the sonar at which the cone is inside the zone [m]
  double far_m = 0.0;      ///< largest such distance [m]
  double coverage = 0.0;   ///< share of the zone's area swept by the cone over its range [0, 1]
};

/// Footprint of @p sonar on @p zone, computed by sampling the cone (31 rays,
/// 2 cm steps over [min_range_m, max_range_m]). A cone that misses the zone
/// gives coverage 0 (and near_m = far_m = 0).
SonarFootprint sonarFootprint(const SonarConfig& sonar, int sonar_index, const ZoneGeometry& zone);

/// sonarFootprint() on each of @p zones, the cone sampled once for all
/// (the samples' range and bearing are most of the cost).
std::vector<SonarFootprint> sonarFootprints(const SonarConfig& sonar, int sonar_index,
                                            const std::vector<ZoneGeometry>& zones);

/// Sonar evidence about one zone, already discounted by params.reliability:
/// - FAULT: vacuous (callers also mark the sonar untrusted);
/// - ECHO with range_m in [near_m - tol, far_m + tol]: m({human, object}) = occupied_mass;
/// - ECHO with range_m < near_m - tol: vacuous (the zone is in the echo's shadow);
/// - ECHO beyond far_m + tol, or NO_ECHO: m({free}) = free_mass * coverage.
/// A footprint with coverage 0 gives the vacuous mass function.
MassFunction sonarMass(const SonarReading& reading, const SonarFootprint& footprint,
                       const SonarModelParams& params);

/// True when @p reading is an echo that falls inside the footprint (with the tolerance).
bool echoInFootprint(const SonarReading& reading, const SonarFootprint& footprint,
                     const SonarModelParams& params);

/// How one PIR's field of view meets one zone (precomputed).
struct PirFootprint
{
  int pir = -1;            ///< index into RobotConfig::pirs
  double coverage = 0.0;   ///< share of the zone's area inside the field of view and range [0, 1]
};

/// Footprint of @p pir on @p zone, computed by sampling the zone on a polar
/// grid (area weighted) against the PIR's field of view and range from its
/// own position.
PirFootprint pirFootprint(const PirConfig& pir, int pir_index, const ZoneGeometry& zone);

/// PIR evidence about one zone, already discounted by params.reliability:
/// triggered -> m({human}) = triggered_human_mass * coverage; silent ->
/// m({object, free}) = silent_not_human_mass * coverage. Coverage outside
/// [0, 1] is clamped; NaN gives the vacuous mass function.
MassFunction pirMass(bool triggered, double coverage, const PirModelParams& params);

}  // namespace hfr::evidence
