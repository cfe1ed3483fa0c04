/// @file walker_prediction.h
/// Beyond the paper: where the people around the robot are walking, and a
/// command that is still clear of them a moment from now.
///
/// The VPF reacts to where a person is, not where they are going: a robot
/// that stops or backs away along a walker's path is caught by anyone
/// faster than itself, and the scripted walkers of the benchmark do not step
/// aside (scripts/contact_analysis: every contact is a person walking into a
/// robot that is nearly stopped). WalkerTracker follows the HUMAN echoes
/// off wall lines (by default also those fusion did not see arrive) in
/// odom, as body centres. An echo says only that the body is at its range
/// somewhere across the sonar's cone (fusion puts it on the axis), so a
/// track is updated with the point of that arc nearest to its prediction
/// and an echo in the neighbouring cone continues the same track. Each
/// frame the track is refitted to its last few seconds of ranges as a walk
/// at constant velocity, with the range a cone measures of a body partly
/// beyond its edge: how the range curves and how it grows at the edges tell
/// the velocity across the line of sight. The fit is robust, so an echo of
/// a wall or a neighbour taken for the person barely moves it, and a walk
/// the ranges do not fit is not believed. chooseCommand() predicts the
/// robot (its ramps included) and each walker (constant velocity, or a
/// path when one is given) over a short horizon and, when the controller's
/// command would come too close, takes the nearest command that keeps clear
/// (the one that keeps most clearance when none does).
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/control/limit_params.h"

#include <limits>
#include <string>
#include <vector>

namespace hfr::control {

struct PredictionParams
{
  bool enabled = false;            ///< off: the controller's command as it is
  // Tracking.
  double merge_m = 0.5;            ///< HUMAN echoes this close together are one person (averaged) [m], > 0
  double gate_m = 0.6;             ///< an echo this close to a track's prediction continues it [m], > 0
  double alpha = 0.5;              ///< position gain of the alpha-beta filter, in (0, 1]
  double beta = 0.1;               ///< velocity gain, in [0, 1]
  double coast_s = 0.5;            ///< a track unseen this long is dropped [s], > 0
  double min_track_age_s = 1.0;    ///< a younger track is predicted standing [s], >= 0
  double max_speed_m_s = 2.0;      ///< velocity estimates are clamped to this [m/s], > 0
  /// > 0: each frame a track is refitted, as a walk at constant velocity, to
  /// the ranges its sonars measured over this last while [s], once it has
  /// fit_min_s of them. 0: the alpha-beta filter alone.
  double fit_window_s = 3.0;
  double fit_min_s = 0.5;          ///< a track is refitted once it is this old [s], in [0, fit_window_s]
  /// The fit's range residual taken as one standard deviation [m], > 0:
  /// the sonars' noise and the body not being the disc the fit assumes.
  double range_sigma_m = 0.03;
  /// A fitted track whose ranges the fit misses by more than this (RMS of
  /// the residuals, in range_sigma_m's scale) [m] is not believed, > 0: it
  /// is not one body walking at constant velocity (a wall's echo sliding as
  /// the robot moves, two people taken as one, someone turning). With the
  /// fit, false tracks cost contacts (docs/benchmark.md, "Fifteenth round").
  double max_fit_rms_m = 0.021;
  /// > 0: the fit is robust (a Cauchy loss of this scale, in standard
  /// deviations: range_sigma_m, a merged point's 0.2 m), and its residual
  /// (max_fit_rms_m) is taken over the echoes it misses by at most this,
  /// which must be at least half of them; 0: least squares over every echo.
  /// Taking every HUMAN echo (arrived_only false), a track then keeps its
  /// person when a wall or a neighbour lends it an echo (docs/benchmark.md,
  /// "Sixteenth round").
  double fit_trim_sigma = 2.0;
  /// true: tracks start and continue only from HUMAN echoes that arrived
  /// where the sonars had seen free space (fusion's still-person memory);
  /// false: from every HUMAN echo off a wall line. Those come in more of a
  /// person's frames, and walls' too: a quarter of the moving tracks are
  /// more than 1 m from everyone, but dropping those changes no count
  /// (docs/benchmark.md, "Fourteenth round", "Sixteenth round").
  bool arrived_only = false;
  /// > 0: when a track that was believed for restart_believed_s without a
  /// break stops fitting, its ranges older than this are dropped [s], in
  /// [0, fit_window_s]: the person turned or stopped, and the window's fit
  /// at constant velocity, robust as it is, can keep the walk before the
  /// turn and take the echoes after it for outliers. 0: the window as it is.
  double restart_keep_s = 0.0;
  /// A track believed this long without a break is a person's [s], >= 0:
  /// wall echoes sliding as the robot moves are believed at times too, but
  /// briefly, and restarting them revived them as walkers.
  double restart_believed_s = 1.0;
  /// A person's body is taken as a disc this wide behind their nearest echo
  /// [m], >= 0: its centre moves as they walk, the echo also as the robot
  /// moves round them.
  double body_radius_m = 0.25;
  // Prediction and choice.
  double min_walker_speed_m_s = 0.2;  ///< slower tracks are left to the VPF [m/s], >= 0
  /// Only walkers whose body is within this of the robot's rim now are
  /// dodged [m], > 0 (the default inf: all; in YAML, which takes finite
  /// values only, anything beyond the sonars' 3 m); those further away are
  /// left to the VPF, which goes round people ahead from 2.2 m. Dodging
  /// people still 2 m away on a young track's estimate set the robot wrong
  /// for their next pass (docs/benchmark.md, "Sixteenth round",
  /// "Eighteenth round").
  double dodge_range_m = std::numeric_limits<double>::infinity();
  double horizon_s = 3.0;          ///< how far ahead [s], > 0
  double step_s = 0.1;             ///< prediction step [s], in (0, horizon_s]
  double min_clearance_m = 0.35;   ///< rim to a walker's body, over the horizon [m], >= 0
  double min_static_clearance_m = 0.1;  ///< rim to any other echo, for a replacement command [m], >= 0
  int speed_samples = 5;           ///< candidate speeds from 0 to the limit, >= 2
  int turn_samples = 9;            ///< candidate yaw rates across the limits (odd keeps 0), >= 2
  /// A replacement command may back away at up to this speed [m/s], in [0, 2]
  /// (0: forward only, like the VPF; the wheels' limit and the governor's cap
  /// for what lies behind still apply). From 0.5-1 s before a contact many
  /// escapes exist only backwards (hfr_avoidability, "Eleventh round" of
  /// docs/benchmark.md).
  double max_reverse_speed_m_s = 0.0;
  int reverse_samples = 2;         ///< candidate reverse speeds, evenly to the limit, in [1, 50]
  /// > 0: small things (VpfController: compact_object/max_zones echo zones
  /// at most, not a walker's, not HUMAN nor a still person, see
  /// standing_max_fit_cost) whose echo is within this of the robot's rim
  /// [m] are standing bodies, kept min_clearance_m from as walkers are.
  /// Sonar and PIR cannot tell a person who never moved from a pillar, and
  /// the VPF passes both at 0.3-0.45 m (docs/benchmark.md, "Twenty-seventh
  /// round", "Twenty-eighth round"). 0: off.
  double standing_range_m = 0.0;
  /// Not a standing body when the standing disc that best explains its
  /// recorded echoes of the last standing_fit_window_s (EchoHistory::fit())
  /// misses them by more than this per echo [squared sigmas], >= 0 (9, the
  /// most an echo can miss by, keeps every one): a wall the robot drives
  /// along, seen in two cones, gives ranges no one disc gives as the robot
  /// moves, and its berth pushed the robot off the wall toward people
  /// (seen in one cone only, a wall fits a disc over a short drive).
  double standing_max_fit_cost = 2.0;
  /// The fit's echoes are of this last part of EchoHistory::KEEP_S [s],
  /// in (0, KEEP_S]: a person who paused 1 s is standing by then.
  double standing_fit_window_s = 1.0;
  /// A standing body's clearance counts over this first part of the horizon
  /// only [s], in (0, horizon_s]: a constant command held for the whole
  /// horizon circles back, and none would pass one that is already near.
  double standing_horizon_s = 1.0;
  /// Within min_clearance_m of a standing body already, a command may come
  /// this much nearer to it [m], >= 0: it can leave between two of them.
  double standing_leave_m = 0.02;
  /// A replacement command that stands still costs this much more while a
  /// standing body is kept clear of, >= 0 (the cost's unit: the whole speed
  /// or turn range): waiting does not move a standing body away.
  double standing_stop_cost = 1.5;

  /// Every problem with the values; empty when valid.
  std::vector<std::string> validate() const;
};

/// One person followed in odom.
struct WalkerTrack
{
  Vec2 position_m = Vec2::Zero();    ///< their body's centre, filtered, in odom [m]
  Vec2 velocity_m_s = Vec2::Zero();  ///< in odom [m/s]
  double first_s = 0.0;              ///< first seen [s]
  double last_s = 0.0;               ///< last updated by an echo [s]
  /// RMS of the last fit's scaled residuals (with fit_trim_sigma over the
  /// echoes it explains; without, its weak speed prior included) times
  /// PredictionParams::range_sigma_m [m]; +inf before the first fit.
  double fit_rms_m = std::numeric_limits<double>::infinity();
  /// Where they will be, in odom, at step_s, 2 step_s, ... ahead
  /// (PredictionParams) when something knows better than constant velocity
  /// (hfr_run --walker-truth=future); beyond its end, at its last point.
  /// Empty: constant velocity, as the tracker predicts.
  std::vector<Vec2> path_m = {};
  /// Since when it has been believed without a break [s]; +inf while it is
  /// not. Kept only with PredictionParams::restart_keep_s > 0 (+inf without).
  double believed_since_s = std::numeric_limits<double>::infinity();
  /// It was believed for PredictionParams::restart_believed_s without a
  /// break (with restart_keep_s > 0; false without).
  bool was_believed = false;
};

class WalkerTracker
{
public:
  /// @param sonars  an echo on one of their axes (fusion's placement) is
  ///                taken as anywhere across that sonar's cone
  WalkerTracker(const PredictionParams& params, const std::vector<SonarConfig>& sonars)
    : params_(params), sonars_(sonars)
  {
  }

  /// Forgets every track.
  void reset()
  {
    tracks_.clear();
    history_.clear();
  }

  /// One frame: the echoes of @p perception's HUMAN zones (base_link, at
  /// @p pose in odom) taken at @p now_s [s]. Time going backwards clears.
  void update(const Pose2& pose, const Perception& perception, double now_s);

  const std::vector<WalkerTrack>& tracks() const { return tracks_; }
  /// Time of the last update() [s]: the tracks are where they were then.
  double stampS() const { return last_s_; }

  /// A track old enough for its velocity to be believed and, with the fit,
  /// fitted well enough.
  bool confident(const WalkerTrack& t) const
  {
    return t.last_s - t.first_s >= params_.min_track_age_s &&
           (params_.fit_window_s <= 0.0 || t.fit_rms_m <= params_.max_fit_rms_m);
  }

private:
  /// Where a person's body centre may be, in odom: the arc of radius
  /// radius_m round the sonar at centre_m across yaw_rad +- half_rad; the
  /// point point_m when half_rad is 0.
  struct Echo
  {
    Vec2 point_m = Vec2::Zero();   ///< behind the echo on the sonar's axis (fusion's placement)
    Vec2 centre_m = Vec2::Zero();
    double radius_m = 0.0;
    double yaw_rad = 0.0;
    double half_rad = 0.0;
    double cone_half_rad = 0.0;  ///< the sonar's own half width [rad]
    double cos_cone_half = 1.0;  ///< its cosine: inside the cone without an angle
    double sin_cone_half = 0.0;  ///< its sine
    Vec2 axis = Vec2::UnitX();   ///< the sonar's axis in odom (unit)
    int count = 1;       ///< echoes merged into point_m
  };
  /// @p z's echo in odom (@p pose); false when it has none or lies on no sonar's axis.
  bool makeEcho(const Pose2& pose, const ZoneReport& z, Echo& e) const;
  /// The range the sonar of @p e measures of a body centred at @p q [m], and its gradient.
  double modelRange(const Echo& e, const Vec2& q, Vec2* grad) const;
  /// Drops the echoes of @p history older than @p keep_s before @p now_s, never the last one.
  static void dropOlderThan(std::vector<std::pair<double, Echo>>& history, double now_s, double keep_s);
  /// The point of @p e nearest to @p q.
  static Vec2 nearestOn(const Echo& e, const Vec2& q);
  /// Smallest distance from the arc of the last of @p history, moved by
  /// @p shift_m, to @p e; +inf when that echo was a point.
  static double arcGap(const std::vector<std::pair<double, Echo>>& history, const Echo& e, const Vec2& shift_m);
  /// Cost of a walk through @p p_m (at @p now_s) at @p v_m_s against
  /// @p history: the scaled residuals' Cauchy loss (fit_trim_sigma; 0: their
  /// squares) plus the speed prior; with @p jtj / @p jtr, the (reweighted)
  /// Gauss-Newton normal equations of (p, v).
  double fitCost(const std::vector<std::pair<double, Echo>>& history, double now_s, const Vec2& p_m,
                 const Vec2& v_m_s, Eigen::Matrix4d* jtj, Eigen::Vector4d* jtr) const;
  /// @p e's residual for a body centred at @p q, in standard deviations
  /// (a point's: its distance), with a range's gradient in @p grad.
  double residual(const Echo& e, const Vec2& q, Vec2* grad) const;
  /// Levenberg-Marquardt on fitCost() from (@p p_m, @p v_m_s), left at the
  /// best found; returns its cost.
  double descend(const std::vector<std::pair<double, Echo>>& history, double now_s, Vec2& p_m, Vec2& v_m_s) const;
  /// After refit(): keeps @p track's belief record and, when a track that
  /// was believed stops fitting, drops @p history but for its last
  /// restart_keep_s and refits it.
  void restartAfterTurn(WalkerTrack& track, std::vector<std::pair<double, Echo>>& history, double now_s) const;
  /// Refits @p track to @p history (fit_window_s).
  void refit(WalkerTrack& track, const std::vector<std::pair<double, Echo>>& history, double now_s) const;

  PredictionParams params_;
  std::vector<SonarConfig> sonars_;
  std::vector<WalkerTrack> tracks_;
  /// Per track: (stamp [s], echo) of the last fit_window_s, at least the last one, oldest first.
  std::vector<std::vector<std::pair<double, Echo>>> history_;
  std::vector<Echo> echoes_;        ///< scratch: this frame's echoes, odom
  std::vector<char> echo_used_;     ///< scratch
  std::vector<char> track_done_;    ///< scratch
  std::vector<double> gap_m_;       ///< scratch: [track * echoes + echo] association distance [m]
  double last_s_ = 0.0;
  bool has_last_ = false;
};

/// What chooseCommand() decided.
struct DodgeChoice
{
  double v_m_s = 0.0;
  double omega_rad_s = 0.0;
  bool changed = false;            ///< the controller's command was replaced
  /// Predicted clearance from the walkers of the command returned [m]; +inf without walkers.
  double clearance_m = 0.0;
};

/// Predicted clearances over the horizon [m]; +inf when there is nothing of the kind.
struct PredictedClearance
{
  /// Robot rim to a walker's body; for a standing body, over
  /// standing_horizon_s, its clearance less what standing_leave_m allows
  /// below min_clearance_m (it is clear of it when this is min_clearance_m).
  double walkers_m;
  double statics_m;  ///< robot rim to a static echo
};

/// What the prediction sees, in base_link: walkers' body centres [m] and
/// velocities [m/s], standing bodies' centres [m] (PredictionParams::
/// standing_range_m), and the echoes of everything else (static) [m].
struct PredictionScene
{
  std::vector<Vec2> walker_positions;
  std::vector<Vec2> walker_velocities;
  std::vector<std::vector<Vec2>> walker_paths;  ///< per walker: WalkerTrack::path_m in base_link, or empty
  std::vector<Vec2> standing;
  std::vector<Vec2> statics;  ///< a standing body's echo is one too
};

/// Clearances over the horizon when the robot, now at rest in its own
/// frame with velocity (@p v0_m_s, @p omega0_rad_s), ramps to and holds
/// (@p v_m_s, @p omega_rad_s) within @p limits and every walker keeps its
/// velocity (or follows its path, when it has one). Clearances are from the
/// rim of a robot of @p robot_radius_m [m].
PredictedClearance predictClearance(const PredictionParams& params, const LimitParams& limits,
                                    double robot_radius_m, double v0_m_s, double omega0_rad_s, double v_m_s,
                                    double omega_rad_s, const PredictionScene& scene);

/// Keeps (@p v_m_s, @p omega_rad_s) when its predicted clearance from the
/// walkers is at least min_clearance_m; else the candidate command nearest
/// to it that keeps that from the walkers and min_static_clearance_m from
/// the static echoes, or, when none does, the one that keeps most from the
/// walkers among those clear of the static echoes (none: the command as it
/// is, left to the governor). Candidates drive forward only, at most
/// @p max_forward_m_s (the governor's cap: a dodge it would stop is no dodge).
DodgeChoice chooseCommand(const PredictionParams& params, const LimitParams& limits, double robot_radius_m,
                          double v0_m_s, double omega0_rad_s, double v_m_s, double omega_rad_s,
                          double max_forward_m_s, const PredictionScene& scene);

}  // namespace hfr::control
