/// @file boundary_follower.h
/// The motion of the stuck escape (beyond the paper): follow one obstacle's
/// boundary, Bug-style (Lumelsky & Stepanov 1987), at a set clearance.
///
/// The followed boundary is a point kept in odom, not the nearest echo of
/// each frame: round the end of a wall the nearest echo jumps to whatever
/// lies beyond (in a U trap, the room's wall 1 m further on) or vanishes
/// between two sonar beams, and a follower that takes each frame's nearest
/// echo leaves the trap's wall and goes round the room instead. Each frame
/// the point moves only nearer to the robot, to the nearest echo that
/// continues the same boundary (within follow_jump_m of it) or that is
/// nearer than the following distance (a wall ahead, an inner corner); with
/// no such echo it stays where it was, so the robot keeps turning round it.
#pragma once

#include "human_friendly_robot/common/geometry.h"
#include "human_friendly_robot/common/perception.h"
#include "human_friendly_robot/control/stuck_detector.h"

namespace hfr::control {

class BoundaryFollower
{
public:
  /// @param params  follow_clearance_m, follow_jump_m and escape_speed_m_s are used;
  ///                not validated here (VpfParams::validate() does that)
  /// @param robot_radius_m  clearances are measured from the robot's rim [m]
  BoundaryFollower(const StuckParams& params, double robot_radius_m)
    : params_(params), robot_radius_m_(robot_radius_m)
  {
  }

  /// Forgets the followed boundary (a new escape starts afresh).
  void reset() { has_point_ = false; }

  /// One frame of following.
  /// @param pose        base_link in odom
  /// @param perception  echoes of zones that are not FREE or HUMAN are
  ///                    boundary candidates (people are not followed)
  /// @param side        +1: the boundary stays on the right (the robot turns
  ///                    counter-clockwise away from it); -1: on the left
  /// @param fallback_local  direction taken as "toward the boundary" while
  ///                    no boundary was ever seen (base_link)
  /// @return escape velocity in base_link [m/s], escape_speed_m_s long:
  ///         along the boundary, steered toward or away from it so that the
  ///         clearance stays near follow_clearance_m
  Vec2 velocity(const Pose2& pose, const Perception& perception, int side, const Vec2& fallback_local);

  /// True once a boundary point is held.
  bool following() const { return has_point_; }
  /// The followed point in odom [m] (meaningful while following()).
  const Vec2& pointOdom() const { return point_odom_; }

private:
  /// Moves point_odom_ to this frame's continuation of the boundary, if any.
  void track(const Pose2& pose, const Perception& perception);

  StuckParams params_;
  double robot_radius_m_;
  bool has_point_ = false;
  Vec2 point_odom_ = Vec2::Zero();
};

}  // namespace hfr::control
