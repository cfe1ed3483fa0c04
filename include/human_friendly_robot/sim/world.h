/// @file world.h
/// The simulated world: static obstacles, boundary walls, heat sources and the
/// humans walking their paths. World frame as in scenario.h (origin lower-left,
/// x right, y up) [m].
#pragma once

#include "human_friendly_robot/sim/scenario.h"

#include <vector>

namespace hfr::sim {

/// What a ray hit first.
enum class HitKind
{
  NONE,      ///< nothing within the range asked for
  WALL,      ///< a boundary wall
  OBSTACLE,  ///< a static obstacle
  HUMAN,     ///< a human body
};

/// The nearest hit of a ray.
struct RayHit
{
  double distance_m = NO_HIT;   ///< from the ray origin [m]; NO_HIT when kind is NONE
  Vec2 normal = Vec2::Zero();   ///< unit surface normal at the hit, facing the ray origin
  HitKind kind = HitKind::NONE;
  int index = -1;               ///< obstacle, wall (0..3: bottom, right, top, left) or human index
};

/// Ground-truth state of one human.
struct HumanState
{
  Vec2 position_m = Vec2::Zero();    ///< body centre [m]
  Vec2 velocity_m_s = Vec2::Zero();  ///< over the last step [m/s]
  double heading_rad = 0.0;          ///< walking direction (kept while standing) [rad]
  double radius_m = 0.25;            ///< body radius [m]
  bool standing = true;              ///< pausing, at the end of its path, or speed 0
};

/// Static geometry and humans. Index convention for "static things" (contacts,
/// clearances): 0 .. obstacles().size()-1 are the obstacles, then the four walls.
class World
{
public:
  /// @param scenario must be valid (Scenario::validate() empty)
  explicit World(const Scenario& scenario, const HumanModelParams& human_model = HumanModelParams());

  /// World rectangle [0, w] x [0, h] [m].
  const Vec2& size() const { return size_m_; }
  const std::vector<ObstacleSpec>& obstacles() const { return obstacles_; }
  const std::vector<HeatSourceSpec>& heatSources() const { return heat_sources_; }
  const std::vector<HumanState>& humans() const { return humans_; }

  /// Number of static things: obstacles plus 4 walls.
  int staticCount() const { return static_cast<int>(obstacles_.size()) + 4; }

  /// Moves every human by @p dt_s [s]. Scripted humans follow their path
  /// blindly; reactive ones add social forces from the robot (a disc at
  /// @p robot_m of @p robot_radius_m), the other humans, obstacles and walls,
  /// and cannot enter static obstacles.
  void stepHumans(double dt_s, const Vec2& robot_m, double robot_radius_m);

  /// Nearest hit along a ray from @p origin_m in unit direction @p dir, up to
  /// @p max_range_m [m]. Origins inside a box, a circle or a human hit at 0.
  /// @param include_humans false: static geometry only (line of sight)
  RayHit castRay(const Vec2& origin_m, const Vec2& dir, double max_range_m, bool include_humans) const;

  /// True when no static obstacle or wall cuts the straight line from @p from_m
  /// to within @p stop_short_m of @p to_m [m].
  bool lineOfSight(const Vec2& from_m, const Vec2& to_m, double stop_short_m = 0.0) const;

  /// Surface distance from @p p_m to static thing @p i [m] (negative inside a
  /// box or circle, and beyond a wall). @param away if not null: unit direction
  /// from that surface towards p.
  double staticDistance(int i, const Vec2& p_m, Vec2* away = nullptr) const;

  /// Pushes a disc at @p center_m of @p radius_m out of every static obstacle
  /// and wall (a few passes for corners). @return true if it moved.
  bool resolveStatic(Vec2& center_m, double radius_m) const;

  /// Human index @p i's body as a circle.
  Circle humanBody(size_t i) const { return Circle{humans_[i].position_m, humans_[i].radius_m}; }

private:
  struct Edge
  {
    Vec2 a, e, n;  // start, direction (b - a), unit normal
    HitKind kind;
    int index;
  };
  struct Walker
  {
    HumanSpec spec;
    std::vector<Vec2> path;  // start, waypoints...
    size_t target = 1;       // index into path; path.size() = done
    double pause_left_s = 0.0;
  };

  void stepScripted(Walker& w, HumanState& h, double dt_s);
  void stepReactive(size_t i, double dt_s, const Vec2& robot_m, double robot_radius_m);
  void arrive(Walker& w);

  Vec2 size_m_;
  std::vector<ObstacleSpec> obstacles_;
  std::vector<HeatSourceSpec> heat_sources_;
  HumanModelParams human_model_;
  std::vector<Edge> edges_;      // walls, box edges, segments
  std::vector<int> circle_ids_;  // obstacles that are circles
  std::vector<int> box_ids_;     // obstacles that are boxes (inside check)
  std::vector<Walker> walkers_;
  std::vector<HumanState> humans_;
};

}  // namespace hfr::sim
