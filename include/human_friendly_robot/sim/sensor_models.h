/// @file sensor_models.h
/// Simulated sonars (cone ray-cast) and PIRs (warm moving bodies and heat
/// sources in the field of view). Mounting, beam width and ranges come from
/// the RobotConfig that the stack uses; noise and failure behaviour from
/// SonarModelParams / PirModelParams. Each model owns a generator seeded once.
#pragma once

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/common/wire.h"
#include "human_friendly_robot/sim/sim_params.h"
#include "human_friendly_robot/sim/world.h"

#include <cstdint>
#include <random>
#include <vector>

namespace hfr::sim {

/// Noise-free result of one sonar's ray fan.
struct SonarTruth
{
  double range_m = NO_HIT;      ///< nearest echo from the sensor [m]; NO_HIT if none within max range
  HitKind kind = HitKind::NONE; ///< what returned it
  int index = -1;               ///< which obstacle / wall / human
};

/// All sonars of the robot.
class SonarModel
{
public:
  SonarModel(const std::vector<SonarConfig>& sonars, const SonarModelParams& params, uint32_t seed);

  /// Noise-free nearest echo of sonar @p i with the robot at @p robot (world):
  /// rays_per_beam rays across the beam width, nearest hit; with specular_miss
  /// a ray whose nearest hard surface (obstacle or wall) is hit beyond
  /// specular_max_incidence_rad returns nothing (humans scatter, never specular).
  SonarTruth truth(const World& world, const Pose2& robot, size_t i) const;

  /// Fires every sonar: writes one range [m] and status per sonar into the
  /// vectors (resized). OK: nearest echo + N(0, noise_sigma_m), clamped to
  /// [min_range_m, max_range_m] (closer than min_range_m reads min_range_m).
  /// NO_ECHO (nothing within max_range_m, or a dropout): range = max_range_m.
  /// FAULT (dropout with dropout_status fault): range = 0.
  void measure(const World& world, const Pose2& robot, std::vector<float>& range_m, std::vector<SonarStatus>& status);

  const std::vector<SonarConfig>& sonars() const { return sonars_; }

private:
  std::vector<SonarConfig> sonars_;
  SonarModelParams params_;
  std::vector<std::vector<double>> ray_offsets_rad_;  // per sonar, relative to the axis
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

/// Motion of the robot needed by PIRs (relative motion) [world frame].
struct RobotMotion
{
  Vec2 velocity_m_s = Vec2::Zero();  ///< body velocity [m/s]
  double yaw_rate_rad_s = 0.0;       ///< [rad/s]
};

/// All PIRs of the robot.
class PirModel
{
public:
  PirModel(const std::vector<PirConfig>& pirs, const PirModelParams& params, uint32_t seed);

  /// True when the disc (@p center_m, @p radius_m) is seen by PIR @p i: some of
  /// it within max_range_m, its angular extent overlapping the field of view
  /// and (line_of_sight) not hidden behind static geometry. No randomness.
  bool inView(const World& world, const Pose2& robot, size_t i, const Vec2& center_m, double radius_m) const;

  /// True when PIR @p i has a warm body in view that moves faster than
  /// motion_threshold_m_s (ground speed, or relative to the sensor).
  bool movingHumanInView(const World& world, const Pose2& robot, const RobotMotion& motion, size_t i) const;

  /// One frame at time @p now_s [s]: per PIR, moving humans in view (any number)
  /// fire with detection_probability, each heat source in view with
  /// heat_trigger_probability, and anything with spurious_probability; the
  /// output holds for hold_s after the last trigger. During warmup_s: all false.
  void measure(const World& world, const Pose2& robot, const RobotMotion& motion, double now_s,
               std::vector<bool>& triggered);

  /// True while the PIRs warm up at @p now_s [s].
  bool warmingUp(double now_s) const { return now_s < params_.warmup_s; }

  const std::vector<PirConfig>& pirs() const { return pirs_; }

private:
  std::vector<PirConfig> pirs_;
  PirModelParams params_;
  std::vector<double> last_trigger_s_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace hfr::sim
