/// @file echo_history.h
/// Where in its sonar's cone a small thing lies. A zone's echo bearing is
/// its sonar's axis, so a person who stands 0.4 m left of the robot's line
/// looks dead ahead, and V_rot's side for a goal behind them is a coin toss.
/// The side shows over time. Say the robot turns left by 17 deg and the
/// thing stays in the front cone. Had it stood right of the line, it would
/// have left the cone after 1 deg. This keeps the last seconds of echoes in
/// odom and fits one standing body to those near a given echo, with each
/// cone's edges (docs/benchmark.md, "Twenty-fifth round").
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/common/robot_config.h"

#include <limits>
#include <vector>

namespace hfr::control {

class EchoHistory
{
public:
  /// @param sonars  zone i is sonar i's cone (fusion's placement: an echo on its axis)
  explicit EchoHistory(std::vector<SonarConfig> sonars) : sonars_(std::move(sonars)) {}

  /// Every zone's echo of @p perception, seen from @p pose (odom) at @p now_s.
  /// Echoes older than KEEP_S, or from the future (time went back), are dropped.
  void record(const Pose2& pose, const Perception& perception, double now_s);
  void reset() { echoes_.clear(); }

  /// The bearing in base_link, at @p pose, of the body whose echo lies at
  /// @p echo_base_m (base_link, as a zone reports it): the standing body of
  /// BODY_RADIUS_M that best explains the recorded echoes within CLUSTER_M of
  /// it. The echo's own bearing when neither side of it explains them
  /// better than the other by TIE_COST.
  double bearing(const Pose2& pose, const Vec2& echo_base_m) const { return fit(pose, echo_base_m).bearing_rad; }

  /// bearing()'s fit, and how well it explains the echoes.
  struct Fit
  {
    double bearing_rad = 0.0;  ///< as bearing() [rad]
    /// The best candidate's cost per recorded echo, in squared sigmas, at
    /// most MISS_COST: near 0 for one standing body; high for a wall the
    /// robot drove along seen in two cones, whose ranges no one disc gives.
    double cost_per_echo = 0.0;
    std::size_t echoes = 0;  ///< recorded echoes within CLUSTER_M
  };
  /// Of the echoes recorded at @p since_s or later only.
  Fit fit(const Pose2& pose, const Vec2& echo_base_m,
          double since_s = -std::numeric_limits<double>::infinity()) const;

  static constexpr double KEEP_S = 3.0;         ///< how long an echo is kept [s]
  static constexpr double BODY_RADIUS_M = 0.25;  ///< a person's (control::PredictionParams::body_radius_m)
  static constexpr double CLUSTER_M = 0.6;       ///< echoes this near the given one are the same thing [m]
  static constexpr double SIGMA_M = 0.05;        ///< range noise, with the body not being a disc [m]
  static constexpr double TIE_COST = 2.0;        ///< in squared sigmas
  /// An echo the body could not have given (outside that cone) costs this,
  /// as does a range miss beyond 3 sigma: one stray echo does not decide.
  static constexpr double MISS_COST = 9.0;

  /// How many echoes are kept (for tests).
  std::size_t size() const { return echoes_.size(); }

private:
  struct Echo
  {
    double t_s;
    Vec2 sonar_m;     ///< the sonar, in odom
    double yaw_rad;   ///< its axis, in odom
    double half_rad;  ///< half its beam
    double range_m;   ///< from the sonar
    Vec2 point_m;     ///< on the axis, in odom
  };
  std::vector<SonarConfig> sonars_;
  std::vector<Echo> echoes_;
  mutable std::vector<const Echo*> cluster_;  ///< bearing()'s echoes near the given one (scratch)
};

}  // namespace hfr::control
