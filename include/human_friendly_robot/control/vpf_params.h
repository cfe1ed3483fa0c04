/// @file vpf_params.h
/// Every parameter of the VPF controller in one plain struct. In-class defaults
/// are the single source of defaults and equal the paper's constants where the
/// paper gives one (g_rad 0.4 m, gains 0.5 / 0.7 / 0.5, r_h 0.4 m, r_0 0.30 m).
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/control/human_zone.h"
#include "human_friendly_robot/control/limit_params.h"
#include "human_friendly_robot/control/safety_governor.h"
#include "human_friendly_robot/control/stuck_detector.h"
#include "human_friendly_robot/control/vpf_terms.h"
#include "human_friendly_robot/control/walker_prediction.h"

#include <string>
#include <vector>

namespace hfr::control {

/// GNRON (Ge & Cui 2000, beyond the paper): the obstacle terms are scaled by
/// (d_goal / influence_m)^exponent inside influence_m of the goal, so a goal
/// next to a wall stays reachable. The human terms are never scaled.
struct GnronParams
{
  bool enabled = true;         ///< false: the paper's unscaled repulsion
  double influence_m = 1.0;    ///< scaling starts this close to the goal [m]
  double exponent = 2.0;       ///< n of Ge & Cui [-], > 0

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// Beyond the paper: a person who has stood still since the robot first saw
/// them is an object to the sonars and invisible to the PIRs. While no zone is
/// decided HUMAN, an echo ahead that is small (its neighbouring echo zones,
/// ranges stepping by at most range_step_m, number at most max_zones: a
/// person or a post, not a wall) is margin_m nearer, for the whole controller:
/// the robot keeps a wider berth from what may be a person. A zone HUMAN only
/// through fusion's still-person memory counts as an object here (see
/// VpfParams::still_person_margin_m; both margins then apply). Off during a
/// stuck escape, whose boundary following needs true clearances.
struct CompactObjectParams
{
  double margin_m = 0.0;          ///< how much nearer [m], >= 0; 0 = off
  int max_zones = 2;              ///< largest cluster that counts as small, >= 1
  double half_angle_rad = 0.8;    ///< "ahead": |echo bearing| <= this [rad], in (0, pi]
  /// How much nearer a small echo beside is [m], >= 0; 0 = off. Smaller than
  /// margin_m: pushed from the side as hard as from ahead, the robot swerved
  /// into whoever stood or walked on its other side.
  double side_margin_m = 0.0;
  /// "beside": half_angle_rad < |echo bearing| <= this [rad], in (0, pi],
  /// >= half_angle_rad while side_margin_m > 0; 1.6 takes in the side sonars.
  double side_half_angle_rad = 1.6;
  double range_step_m = 0.6;      ///< neighbouring echoes further apart than this [m] are separate things, > 0
  /// V_rot goes round a small thing (at most max_zones echo zones, not
  /// decided HUMAN) by where its recent echoes put it in its cone
  /// (control::EchoHistory), not by the echo's bearing, which is its sonar's axis.
  bool side_from_echoes = false;

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// Beyond the paper: in a corridor the robot follows a person who walks
/// ahead of it toward its goal instead of going round them (PredictionParams::
/// enabled: the person is a walker track). V_rephuman and V_roth, which push
/// it into the walls and turn it on the spot when there is no room to pass,
/// give way to the obstacle terms, and its speed is held to the person's plus
/// gain_1_s times how much farther than gap_m they are.
struct FollowParams
{
  bool enabled = false;            ///< false: the human terms go round everyone in A0
  /// A corridor: the nearest echoes to the left and to the right (zones with
  /// bearings within +-45 deg of +-90 deg, distances across the heading)
  /// are together at most this far apart [m], > 0.
  double max_width_m = 3.5;
  double half_angle_rad = 0.6;     ///< "ahead": the walker's bearing within this [rad], in (0, pi/2]
  double max_range_m = 2.0;        ///< the walker's body at most this far from the robot's rim [m], > 0
  double min_speed_m_s = 0.05;     ///< walking away from the robot at least this fast [m/s], >= 0
  double gap_m = 1.0;              ///< rim to the walker's body kept [m], >= 0
  double gain_1_s = 1.0;           ///< speed per metre beyond gap_m [1/s], > 0

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// The whole controller configuration.
struct VpfParams
{
  FieldParams field;            ///< eq. 6-11 gains and the obstacle zone A1
  HumanZoneParams human_zone;   ///< eq. 2-5 model inputs and the human zone A0
  LimitParams limits;           ///< speed and acceleration limits
  GovernorParams governor;      ///< speed and separation (beyond the paper)
  StuckParams stuck;            ///< stuck / oscillation detection and escape (beyond the paper)
  GnronParams gnron;            ///< repulsion scaled down near the goal (beyond the paper)
  CompactObjectParams compact_object;  ///< a wider berth from small things ahead and beside (beyond the paper)
  PredictionParams prediction;  ///< walkers' paths predicted, commands kept clear of them (beyond the paper)
  FollowParams follow;          ///< in a corridor, follow a person walking ahead (beyond the paper)
  /// The paper's human priority. false is the benchmark baseline "VPF without
  /// human priority": every zone decided HUMAN is treated as OBJECT, so there
  /// is no human zone A0, no human terms (all repulsion uses the obstacle gain),
  /// no human-specific governor cap or attraction shaping and no walker
  /// prediction (it follows HUMAN echoes).
  bool human_priority = true;
  /// A zone HUMAN only through fusion's still-person memory
  /// (ZoneReport::still_person) is an OBJECT this much nearer than its echo
  /// [m], for the whole controller (eq. 11 and the governor): the robot keeps
  /// a wider berth than from a wall, but the human terms, made for a person
  /// who may walk at it, do not push it into walls and corners round someone
  /// who stands. Negative: a HUMAN zone like any other. Must be finite.
  double still_person_margin_m = 0.25;
  /// Goal reached when d_goal (eq. 6) is at most this [m]. Not the paper's
  /// g_rad, which shapes eq. 7: stopping 0.4 m short of every goal is not useful.
  double goal_tolerance_m = 0.10;
  /// Once reached, the goal counts as reached until d_goal exceeds
  /// goal_tolerance_m + this (being pushed away re-activates it) [m].
  double goal_reacquire_m = 0.10;
  /// Odometry or perception older (or newer) than this relative to the step's
  /// time stops the robot with STALE_INPUT [s].
  double max_input_age_s = 0.3;

  /// Every problem with the values that needs no robot; empty when valid.
  std::vector<std::string> validate() const;

  /// validate() plus the checks against the robot: the speed limit within the
  /// drive's wheel-speed limit, and the configured human zone A0 not smaller than
  /// the eq. 3-5 worst case for this robot (the message gives both radii).
  std::vector<std::string> validate(const RobotConfig& robot) const;

  /// The eq. 3-5 worst case for @p robot with these limits.
  HumanZoneModel humanZoneModel(const RobotConfig& robot) const;
};

}  // namespace hfr::control
