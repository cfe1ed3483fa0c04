/// @file perception.h
/// The contract between fusion (producer) and the controller (consumer): what
/// the robot believes is around it at one sensor frame, in base_link.
/// Fusion fills it once per complete sensor frame; the VPF core reads only this,
/// so the in-process runner and the nodelets pass the same value.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

namespace hfr {

/// Decision for one zone.
enum class ZoneClass : uint8_t
{
  FREE = 0,     ///< sonar evidence that nothing is there
  OBJECT = 1,   ///< occupied, not believed to be a human
  HUMAN = 2,    ///< probability of a human above the decision threshold
  UNKNOWN = 3,  ///< too little evidence (or stale/invalid sensors): treat with caution
};

/// What fusion concluded about one zone.
struct ZoneReport
{
  double bearing_min_rad = 0.0;   ///< zone's angular extent in base_link [rad], counter-clockwise
  double bearing_max_rad = 0.0;   ///< from bearing_min_rad to bearing_max_rad
  double range_min_m = 0.0;       ///< zone's radial extent from the base_link origin [m]
  double range_max_m = 0.0;
  double range_m = std::numeric_limits<double>::infinity();  ///< nearest echo in the zone [m]; +inf = none
  double bearing_rad = 0.0;       ///< bearing of that echo in base_link [rad]
  double p_human = 0.0;           ///< pignistic probability of "human" [0, 1]
  double belief_human = 0.0;      ///< Bel({human})
  double plausibility_human = 0.0;///< Pl({human})
  double conflict = 0.0;          ///< Dempster conflict K of this frame's combination [0, 1]
  ZoneClass decision = ZoneClass::UNKNOWN;
  /// HUMAN because the echo is where a person stopped (fusion's still-person
  /// memory), not because of this frame's evidence.
  bool still_person = false;
  /// The echo lies on one straight line with its two neighbours' (fusion's
  /// PirModelParams::planar_tolerance_m test): a wall, whatever the decision.
  bool planar = false;
  /// Where the echo is was seen free before (fusion's still-person memory,
  /// TemporalParams::track_still_people): something that came there, not a wall.
  bool arrived = false;
};

/// Range and bearing of the nearest thing of one kind, in base_link.
struct Nearest
{
  bool valid = false;             ///< false: nothing of this kind detected
  double range_m = std::numeric_limits<double>::infinity();  ///< from the base_link origin [m]
  double bearing_rad = 0.0;       ///< [rad], 0 = straight ahead, counter-clockwise positive
};

/// One frame of fused perception.
struct Perception
{
  double stamp_s = 0.0;           ///< time of the sensor frame it was computed from [s]
  uint32_t sensor_seq = 0;        ///< sequence number of that sensor frame
  bool trusted = false;           ///< false when sensors were stale or invalid: stop
  std::vector<ZoneReport> zones;  ///< one per configured zone
  Nearest nearest_human;          ///< nearest zone decided HUMAN
  Nearest nearest_obstacle;       ///< nearest zone decided OBJECT (or UNKNOWN with an echo)
};

}  // namespace hfr
