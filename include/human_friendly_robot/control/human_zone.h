/// @file human_zone.h
/// The worst-case human-zone model of the paper, section III, eq. (2)-(5).
///
/// Situation: a human and the robot move head-on toward each other along X.
/// When the human enters the human zone A0, the robot sidesteps in Y. It must
/// move its body clear of the human's active area (eq. 3-4) before the gap
/// that closes along X during that time has used up the zone (eq. 5).
///
/// Derivation as implemented (symbols of the paper):
///  - t_a = V_mr / a_mry: time to reach the maximum speed V_mr in Y from rest.
///  - Eq. (4), solved for the avoidance time dt_1: the Y displacement
///    V_mr (dt_1 - t_a) + a_mry t_a^2 / 2 must reach r + rho_h, where r is the
///    robot radius and rho_h = r_h (eq. 2) the radius of the human's active
///    area; so dt_1 = t_a + (r + r_h - a_mry t_a^2 / 2) / V_mr, or
///    sqrt(2 (r + r_h) / a_mry) when the sidestep ends before t_a. A reaction
///    time t_r (latency before the sidestep starts) is added to dt_1.
///  - delta_hx = v_h dt_1: the human's travel along X during the avoidance.
///  - delta_mrx1 = V_mr t_r + V_mr^2 / (2 a_mry): the robot's travel along X:
///    full speed during t_r, then its X velocity brakes to zero at a_mry while
///    the Y velocity builds up (the paper's independent-axes idealisation).
///  - Eq. (5): r_0 >= delta_hx + delta_mrx1.
///
/// Assumptions that reproduce the paper's r_0 = 0.30 m (the paper states the
/// result, not its inputs): V_mr = 0.5 m/s and a_mry = 1.0 m/s^2 (this
/// package's default controller limits, within the reference drive's
/// 0.6 m/s and 1.0 m/s^2), r = 0.20 m (reference robot), r_h = 0.4 m (eq. 2),
/// no reaction time (t_r = 0), and a human who creeps toward the robot at
/// v_h = 0.12 m/s. Then t_a = 0.5 s, dt_1 = 1.45 s, delta_hx = 0.174 m,
/// delta_mrx1 = 0.125 m and r_0 = 0.299 m, i.e. the paper's 30 cm.
/// The human's speed is the sensitive input: at a walking 1.0 m/s the same
/// model gives 1.575 m, at ISO 13855's 1.6 m/s 2.445 m. The paper's zone only
/// protects a nearly standing person; the speed-and-separation governor
/// (safety_governor.h) is what keeps faster people safe.
#pragma once

#include "human_friendly_robot/control/zone_shape.h"

#include <string>
#include <vector>

namespace hfr::control {

/// Inputs of the human-zone model that are not robot limits, and the configured zone A0.
struct HumanZoneParams
{
  double human_active_radius_m = 0.4;   ///< r_h, eq. 2 (rho_h in eq. 3) [m]
  /// v_h: the human's approach speed along X in the model [m/s]. 0.12 m/s is the
  /// value that reproduces the paper's 0.30 m (see the file comment), not a
  /// walking speed; the governor covers walking and ISO 13855 speeds.
  double human_speed_m_s = 0.12;
  double reaction_time_s = 0.0;         ///< t_r: delay before the sidestep starts [s] (the paper: none)
  /// A0: the configured human zone. radius_m is r_0 (clearance beyond the
  /// robot's rim); it must be >= the model's worst case for the configured robot.
  ZoneShape zone{0.30, PI};

  /// Every problem with the values (not the comparison with the worst case,
  /// which needs the robot: see VpfParams::validate(const RobotConfig&)).
  std::vector<std::string> validate() const;
};

/// The model's intermediate values and result, for tests, diagnostics and logs.
struct HumanZoneModel
{
  double accel_time_s = 0.0;        ///< t_a = V_mr / a_mry [s]
  double sidestep_m = 0.0;          ///< r + r_h: Y displacement the sidestep needs (eq. 3-4) [m]
  double avoidance_time_s = 0.0;    ///< dt_1: reaction time plus sidestep time from eq. 4 [s]
  double human_travel_m = 0.0;      ///< delta_hx (eq. 5) [m]
  double robot_travel_m = 0.0;      ///< delta_mrx1 (eq. 5) [m]
  double radius_m = 0.0;            ///< worst-case r_0 = delta_hx + delta_mrx1 (eq. 5) [m]
};

/// Evaluates eq. (3)-(5) for a robot.
/// @param params          human parameters (r_h, v_h, t_r)
/// @param robot_radius_m  r [m]
/// @param max_speed_m_s   V_mr, the controller's speed limit [m/s]
/// @param max_accel_m_s2  a_mry, the controller's acceleration limit [m/s^2]
/// @return the model; every field is NaN when an input is non-finite or a
///         speed, acceleration or radius is not positive.
HumanZoneModel computeHumanZone(const HumanZoneParams& params, double robot_radius_m, double max_speed_m_s,
                                double max_accel_m_s2);

}  // namespace hfr::control
