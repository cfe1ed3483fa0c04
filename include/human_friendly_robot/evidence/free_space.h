/// @file free_space.h
/// Where the sonars have lately seen free space, in odom: a coarse grid of
/// "last seen free" stamps. Fusion's still-person memory asks it whether an
/// echo is something that arrived (a person who walked there: the place was
/// free before) or something that was always there (a wall).
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/sensor_model.h"

#include <vector>

namespace hfr::evidence {

class FreeSpaceMemory
{
public:
  /// A square grid of @p cell_m cells over odom within @p half_size_m of its
  /// centre (beyond it nothing is remembered), for @p sonars. The grid starts
  /// around the odom origin and starts afresh around the robot when the robot
  /// is more than half_size_m / 2 from its centre. The band @p
  /// occupied_depth_m [m] behind an echo is occupied, and a cell occupied
  /// within @p occupied_hold_s [s] is not marked free. All > 0.
  FreeSpaceMemory(double cell_m, double half_size_m, double occupied_depth_m, double occupied_hold_s,
                  const std::vector<SonarConfig>& sonars);

  /// Records the readings (one per sonar) taken at @p stamp_s [s] with
  /// base_link at @p odom_pose, of every other sonar in turn: the cells of a
  /// cone nearer than its echo (its whole range without one) are free, those
  /// just behind an echo occupied. Faulted readings record nothing.
  void mark(const Pose2& odom_pose, const std::vector<SonarReading>& readings, double stamp_s);

  /// When the cell holding @p p_odom was last seen free [s]; -inf if never or
  /// outside the grid.
  double lastFree(const Vec2& p_odom) const;

  /// Forgets everything.
  void clear();

private:
  /// One sonar's cone as rays of samples a cell apart; every ray samples the
  /// same ranges, so a reading's band is one index range for all of them.
  struct Cone
  {
    std::vector<double> ranges_m;  ///< from the sonar, nearest first [m]
    std::size_t n_rays = 0;
    /// The samples in base_link, ray after ray, each at ranges_m [m]
    /// (coordinates apart, so that a ray's cells are computed in one vector loop).
    std::vector<double> x_m, y_m;
  };

  /// Row-major index of the cell holding @p p_odom, -1 outside the grid.
  int cellIndex(const Vec2& p_odom) const;

  double cell_m_;
  double half_size_m_;
  double occupied_depth_m_;
  double occupied_hold_s_;
  int side_;                                  ///< cells per row
  Vec2 center_ = Vec2::Zero();                ///< odom position of the grid's centre [m]
  double margin_m_ = 0.0;                     ///< a cell's half diagonal [m]
  unsigned parity_ = 0;                       ///< which half of the sonars the last mark() recorded
  std::vector<Cone> cones_;                   ///< per sonar
  double reach_m_ = 0.0;                      ///< the farthest sample from base_link's origin [m]
  std::vector<int> cells_;                    ///< scratch: one ray's cells
  std::vector<double> free_s_;                ///< last seen free [s], -inf = never
  std::vector<double> occupied_s_;            ///< last echo in the cell [s], -inf = never
};

}  // namespace hfr::evidence
