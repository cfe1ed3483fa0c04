/// @file limit_params.h
/// The robot's speed and acceleration limits as the controllers use them: a
/// header of its own so that the walker prediction, which vpf_params.h
/// includes, shares them instead of mirroring them. validate() is defined in
/// vpf_params.cpp with the other parameter checks.
#pragma once

#include <string>
#include <vector>

namespace hfr::control {

/// Velocity and acceleration limits and the mapping of V_sum to (v, omega).
struct LimitParams
{
  double max_speed_m_s = 0.5;            ///< V_mr (eq. 4, 7) and the cap on v [m/s]
  /// Beyond the paper: when V_sum points more than 120 deg away from the
  /// heading (a person walking at the robot from ahead), back away along it
  /// at up to this speed [m/s] while turning the rear toward it, instead of
  /// first turning on the spot. 0 (the default) = the paper's forward-only
  /// conversion. Capped by the governor for what lies behind, >= 0. On the
  /// 500-scenario suite 0.5 m/s gave 51 human contacts in 35 runs against 60
  /// in 39: within the spread of nearby settings (about +-10), so it stays off.
  double max_reverse_speed_m_s = 0.0;
  /// Beyond the paper: when V_sum points behind (more than 90 deg off the
  /// heading) and the shorter turn toward it would sweep the heading through
  /// the bearing of the nearest person in A0, turn the long way round instead
  /// of turning the robot's front across that person.
  bool turn_away_from_human = false;
  double max_accel_m_s2 = 1.0;           ///< |dv/dt| while speeding up [m/s^2] (a_mry of eq. 4)
  double max_decel_m_s2 = 1.0;           ///< |dv/dt| while slowing down [m/s^2]
  double max_angular_speed_rad_s = 1.5;  ///< |omega| cap [rad/s]
  double max_angular_accel_rad_s2 = 4.0; ///< |d omega/dt| [rad/s^2]
  double heading_gain_1_s = 2.0;         ///< omega = gain * heading error of V_sum [1/s]
  /// dt assumed for the acceleration limit on the first step and after a time
  /// reset, from the measured velocity [s] (the fusion period).
  double nominal_period_s = 0.05;
  /// A gap between steps longer than this restarts the ramp from the measured
  /// velocity, as does time going backwards [s].
  double max_step_gap_s = 0.5;

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

}  // namespace hfr::control
