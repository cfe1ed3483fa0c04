/// @file apf_controller.h
/// Baseline for the benchmark: a plain artificial potential field (Khatib
/// 1986) on the same perception and drive as the VPF. Every echo is an
/// obstacle (humans are not treated differently), there is no rotational
/// term, no governor, no stuck escape and no GNRON.
///
/// Field (base_link, per zone echo at clearance rho from the robot's rim):
///  - attraction: F_att = k_att (x_goal - x), its magnitude capped at
///    max_attraction_m_s (Khatib's velocity-limited form);
///  - repulsion: F_rep = k_rep (1/rho - 1/rho_0) / rho^2, pointing away from
///    the echo, for rho < rho_0 (the influence distance), else 0.
/// The sum is a velocity [m/s] turned into (v, omega) exactly as the VPF does
/// (drive along it when it points ahead, turn toward it, same limits).
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/control/vpf_controller.h"
#include "human_friendly_robot/control/vpf_params.h"

#include <optional>
#include <string>
#include <vector>

namespace hfr::control {

/// Parameters of the APF baseline.
struct ApfParams
{
  double attraction_gain_1_s = 1.0;     ///< k_att [1/s]
  double max_attraction_m_s = 1.0;      ///< cap on |F_att| [m/s] (2 V_mr, like eq. 7 far from the goal)
  double repulsion_gain_m3_s = 0.05;    ///< k_rep [m^3/s]
  double influence_m = 1.0;             ///< rho_0: repulsion acts below this clearance [m]
  double min_distance_m = 0.02;         ///< rho is clamped below at this [m] (finite at contact)
  double goal_tolerance_m = 0.10;       ///< goal reached when d_goal <= this [m]
  double max_input_age_s = 0.3;         ///< older odometry or perception stops the robot [s]
  LimitParams limits;                   ///< same speed, acceleration and heading-gain limits as the VPF

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// |F_rep| of one echo at clearance @p rho_m [m]: k_rep (1/rho - 1/rho_0) / rho^2
/// for rho < rho_0, else 0 [m/s]. rho is clamped below at min_distance_m.
double apfRepulsiveSpeed(const ApfParams& params, double rho_m);

/// The APF baseline controller. Not thread-safe; one instance per robot.
class ApfController
{
public:
  /// @throws std::invalid_argument listing every problem of params.validate()
  ///         or an invalid robot drive
  ApfController(const ApfParams& params, const RobotConfig& robot);

  /// One control step (same contract as VpfController::step): command and
  /// status; terms.v_a, terms.v_rep and terms.v_sum carry F_att, sum F_rep and
  /// their sum [m/s]. Stale, untrusted or invalid input stops the robot.
  VpfOutput step(const RobotState& state, const std::optional<Vec2>& goal_odom, const Perception& perception,
                 double now_s);

  /// Forgets the ramp history.
  void reset();

  const ApfParams& params() const { return params_; }

private:
  VpfOutput stop(VpfOutput out, NavStatus status, StopReason reason, double now_s);

  ApfParams params_;
  RobotConfig robot_;
  bool has_prev_ = false;
  double prev_time_s_ = 0.0;
  double prev_v_m_s_ = 0.0;
  double prev_omega_rad_s_ = 0.0;
};

}  // namespace hfr::control
