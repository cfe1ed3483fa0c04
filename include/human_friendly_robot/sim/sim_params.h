/// @file sim_params.h
/// Plain parameter structs of the simulator's models. In-class defaults are the
/// single source of truth; each struct's validate() returns every problem as
/// "<key>: <reason>" (key names as in the scenario's optional `sensors:` and
/// `driver:` blocks, see scenario.h).
#pragma once

#include "human_friendly_robot/common/wire.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hfr::sim {

/// Sonar model (scenario key `sensors.sonar`). Geometry (pose, beam width,
/// min/max range) comes from RobotConfig::sonars.
struct SonarModelParams
{
  int rays_per_beam = 7;                  ///< rays spread evenly across the beam width, >= 1 (1 = axis only)
  double noise_sigma_m = 0.01;            ///< Gaussian range noise [m], >= 0
  double dropout_probability = 0.01;      ///< per reading, a lost measurement, [0, 1]
  /// what a dropout reports: NO_ECHO or FAULT (`no_echo` | `fault`)
  SonarStatus dropout_status = SonarStatus::NO_ECHO;
  bool specular_miss = false;             ///< a hard surface hit at grazing incidence returns no echo
  double specular_max_incidence_rad = 1.22;  ///< incidence beyond this is lost when specular_miss [rad], (0, pi/2]
  /// firing period [s], a multiple of the sensor frame period; frames in between repeat the last reading
  double period_s = 0.05;

  std::vector<std::string> validate() const;
};

/// PIR model (scenario key `sensors.pir`). Geometry (pose, field of view,
/// range) comes from RobotConfig::pirs.
struct PirModelParams
{
  /// per frame, a moving warm body in view triggers (paper: ~10 % misses), [0, 1]
  double detection_probability = 0.9;
  double motion_threshold_m_s = 0.1;      ///< a body slower than this is invisible [m/s], >= 0
  /// true: speed relative to the moving sensor; false: ground speed of the body
  bool relative_motion = false;
  double heat_trigger_probability = 0.3;  ///< per frame and heat source in view, a false trigger, [0, 1]
  double spurious_probability = 0.0;      ///< per frame, a trigger from nothing at all, [0, 1]
  /// output stays triggered this long after the last trigger [s], >= 0 (0 = frame by frame)
  double hold_s = 0.0;
  bool line_of_sight = true;              ///< static obstacles and walls hide bodies and heat sources
  /// after start, PIRs report nothing and the MCU sets mcu::PIR_WARMUP [s], >= 0
  double warmup_s = 0.0;

  std::vector<std::string> validate() const;
};

/// Encoders and wheel-ground contact (scenario key `sensors.encoders`).
struct EncoderParams
{
  /// Gaussian noise on each reported tick count [ticks], >= 0 (not accumulated)
  double noise_ticks = 0.0;
  /// per tick, the ground moves (1 + N(0, sigma)) x the wheel rim, >= 0 (odometry drift)
  double wheel_slip_sigma = 0.0;
  double speed_noise_rad_s = 0.0;         ///< Gaussian noise on the reported wheel speeds [rad/s], >= 0

  std::vector<std::string> validate() const;
};

/// Motor driver model (scenario key `driver`). Limits come from RobotConfig::drive.
struct DriverParams
{
  /// first-order lag of the wheel speed towards the command [s], >= 0 (0 = none; the acceleration limit always applies)
  double lag_time_constant_s = 0.0;
  int default_timeout_ms = 250;           ///< used when a command's timeout_ms <= 0 [ms], > 0

  std::vector<std::string> validate() const;
};

/// Walking model of reactive humans (social force, Helbing & Molnar 1995).
struct HumanModelParams
{
  double relaxation_time_s = 0.5;         ///< tau: time to reach the desired velocity [s], > 0
  double robot_strength_m_s2 = 3.0;       ///< A of the robot's repulsion [m/s^2], >= 0
  double human_strength_m_s2 = 2.0;       ///< A of another human's repulsion [m/s^2], >= 0
  double obstacle_strength_m_s2 = 3.0;    ///< A of an obstacle's or wall's repulsion [m/s^2], >= 0
  double range_m = 0.3;                   ///< B: decay length of every repulsion [m], > 0
  double anisotropy = 0.3;                ///< lambda: weight of things behind the walker, [0, 1]
  double max_speed_factor = 1.3;          ///< speed cap as a multiple of the human's speed, >= 1
  double waypoint_tolerance_m = 0.15;     ///< a reactive walker has arrived this close to a waypoint [m], > 0

  std::vector<std::string> validate() const;
};

/// The simulator's clock and bookkeeping. Periods are whole microseconds so
/// that frames fall exactly on ticks for any run length.
struct SimParams
{
  int64_t tick_us = 5000;                 ///< physics step [us], > 0
  int64_t sensor_period_us = 50000;       ///< McuFrame period [us] (paper: 0.05 s), a multiple of tick_us
  int64_t motor_state_period_us = 20000;  ///< MotorState period [us] (>= 50 Hz), a multiple of tick_us
  double contact_margin_m = 1e-3;         ///< surfaces closer than this touch [m], > 0
  double contact_release_m = 0.01;        ///< a contact ends when the gap exceeds this [m], > contact_margin_m
  double stall_speed_m_s = 0.02;          ///< slower than this (before the goal) counts as stalled [m/s], >= 0
  double near_human_m = 0.45;             ///< surface gap for time_within_0_45m_of_human_s [m], > 0
  /// A human contact is the robot's (RunMetrics::human_contacts_by_robot) when,
  /// as it began, its wheels drove it toward the person faster than this
  /// [m/s], >= 0: more than the creep of a robot braking or turning on the spot.
  double approach_speed_m_s = 0.1;
  int64_t trajectory_period_us = 50000;   ///< trajectory sample period (renderer trail) [us], a multiple of tick_us

  std::vector<std::string> validate() const;
};

/// Wire name of a SonarStatus for dropout_status ("no_echo", "fault", "ok").
const char* toString(SonarStatus status);

}  // namespace hfr::sim
