#include "human_friendly_robot/evidence/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::evidence {

namespace {

bool unitInterval(double v) { return std::isfinite(v) && v >= 0.0 && v <= 1.0; }

void checkUnit(double v, const std::string& name, std::vector<std::string>& e)
{
  if (!unitInterval(v)) e.push_back(name + " must be in [0, 1]");
}

/// Clamps to [0, 1]; NaN -> 0 so that a broken coverage can only weaken evidence.
double clampUnit(double v) { return v > 0.0 ? std::min(v, 1.0) : 0.0; }

// Sampling resolution of the footprints: fine enough that coverage is within
// about 1 % of the exact area ratio, coarse enough to build 8 x 12 footprints
// in a few milliseconds at start-up.
constexpr int CONE_RAYS = 31;
constexpr double CONE_STEP_M = 0.02;
constexpr int ZONE_BEARING_SAMPLES = 64;
constexpr int ZONE_RANGE_SAMPLES = 64;

}  // namespace

std::vector<std::string> SonarModelParams::validate(const std::string& prefix) const
{
  std::vector<std::string> e;
  checkUnit(occupied_mass, prefix + "occupied_mass", e);
  checkUnit(free_mass, prefix + "free_mass", e);
  checkUnit(reliability, prefix + "reliability", e);
  if (!(std::isfinite(range_tolerance_m) && range_tolerance_m >= 0.0))
    e.push_back(prefix + "range_tolerance_m must be finite and >= 0");
  return e;
}

std::vector<std::string> PirModelParams::validate(const std::string& prefix) const
{
  std::vector<std::string> e;
  checkUnit(triggered_human_mass, prefix + "triggered_human_mass", e);
  checkUnit(silent_not_human_mass, prefix + "silent_not_human_mass", e);
  checkUnit(reliability, prefix + "reliability", e);
  if (!(std::isfinite(planar_tolerance_m) && planar_tolerance_m >= 0.0))
    e.push_back(prefix + "planar_tolerance_m must be finite and >= 0 m");
  if (!(std::isfinite(new_echo_margin_s) && new_echo_margin_s >= 0.0))
    e.push_back(prefix + "new_echo_margin_s must be finite and >= 0 s");
  if (explain_by_known_human && !(new_echo_margin_s > 0.0))
    e.push_back(prefix + "explain_by_known_human needs new_echo_margin_s > 0 s (else a second person in the view of a "
                         "PIR that already sees one never gets its evidence)");
  return e;
}

SonarReading classifySonar(double range_m, bool valid, const SonarConfig& sonar)
{
  SonarReading r;
  if (!valid || std::isnan(range_m) || range_m < 0.0)
  {
    r.kind = SonarReadingKind::FAULT;  // includes -inf
    r.range_m = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  if (range_m >= sonar.max_range_m)  // includes +inf (REP 117: no echo)
  {
    r.kind = SonarReadingKind::NO_ECHO;
    r.range_m = std::numeric_limits<double>::infinity();
    return r;
  }
  r.kind = SonarReadingKind::ECHO;
  r.range_m = std::max(range_m, sonar.min_range_m);  // too close to measure is still close
  return r;
}

Vec2 echoPoint(const SonarConfig& sonar, double range_m)
{
  return Vec2(sonar.x_m + range_m * std::cos(sonar.yaw_rad), sonar.y_m + range_m * std::sin(sonar.yaw_rad));
}

SonarFootprint sonarFootprint(const SonarConfig& sonar, int sonar_index, const ZoneGeometry& zone)
{
  return sonarFootprints(sonar, sonar_index, {zone}).front();
}

std::vector<SonarFootprint> sonarFootprints(const SonarConfig& sonar, int sonar_index,
                                            const std::vector<ZoneGeometry>& zones)
{
  struct Sample
  {
    double d_m;        ///< from the sonar
    double range_m;    ///< from the base_link origin (what ZoneGeometry::contains() measures)
    double bearing_rad;
  };
  const double d_theta = sonar.fov_rad / CONE_RAYS;
  const int steps = std::max(1, static_cast<int>(std::ceil((sonar.max_range_m - sonar.min_range_m) / CONE_STEP_M)));
  const double d_r = (sonar.max_range_m - sonar.min_range_m) / steps;
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(CONE_RAYS * steps));
  for (int k = 0; k < CONE_RAYS; ++k)
  {
    const double theta = sonar.yaw_rad - 0.5 * sonar.fov_rad + (k + 0.5) * d_theta;
    const Vec2 dir(std::cos(theta), std::sin(theta));
    for (int s = 0; s < steps; ++s)
    {
      const double d = sonar.min_range_m + (s + 0.5) * d_r;  // midpoint sample
      const Vec2 p(sonar.x_m + d * dir.x(), sonar.y_m + d * dir.y());
      samples.push_back({d, p.norm(), std::atan2(p.y(), p.x())});
    }
  }
  std::vector<SonarFootprint> out;
  out.reserve(zones.size());
  for (const ZoneGeometry& zone : zones)
  {
    SonarFootprint f;
    f.sonar = sonar_index;
    double near = std::numeric_limits<double>::infinity();
    double far = 0.0;
    double swept_m2 = 0.0;
    for (const Sample& smp : samples)
    {
      if (!zone.contains(smp.range_m, smp.bearing_rad)) continue;
      near = std::min(near, smp.d_m - 0.5 * d_r);
      far = std::max(far, smp.d_m + 0.5 * d_r);
      swept_m2 += smp.d_m * d_theta * d_r;  // polar area element around the sonar
    }
    if (swept_m2 > 0.0)
    {
      f.near_m = near;
      f.far_m = far;
      f.coverage = clampUnit(swept_m2 / zone.areaM2());
    }
    out.push_back(f);
  }
  return out;
}

bool echoInFootprint(const SonarReading& reading, const SonarFootprint& footprint, const SonarModelParams& params)
{
  return reading.kind == SonarReadingKind::ECHO && footprint.coverage > 0.0 &&
         reading.range_m >= footprint.near_m - params.range_tolerance_m &&
         reading.range_m <= footprint.far_m + params.range_tolerance_m;
}

MassFunction sonarMass(const SonarReading& reading, const SonarFootprint& footprint, const SonarModelParams& params)
{
  if (reading.kind == SonarReadingKind::FAULT || !(footprint.coverage > 0.0)) return MassFunction::vacuous();
  const double alpha = params.reliability;  // Shafer discount of the sonar
  if (reading.kind == SonarReadingKind::ECHO && reading.range_m < footprint.near_m - params.range_tolerance_m)
    return MassFunction::vacuous();  // the echo hides the zone: beyond the echo nothing is known
  if (echoInFootprint(reading, footprint, params))
    return MassFunction::simpleSupport(OCCUPIED, alpha * params.occupied_mass);
  // The beam crossed the zone (echo further out, or none): the swept share is free.
  return MassFunction::simpleSupport(FREE, alpha * params.free_mass * clampUnit(footprint.coverage));
}

PirFootprint pirFootprint(const PirConfig& pir, int pir_index, const ZoneGeometry& zone)
{
  PirFootprint f;
  f.pir = pir_index;
  const double width = zone.widthRad();
  const double d_b = width / ZONE_BEARING_SAMPLES;
  const double d_r = (zone.range_max_m - zone.range_min_m) / ZONE_RANGE_SAMPLES;
  const Vec2 origin(pir.x_m, pir.y_m);
  // The field-of-view test without atan2 for samples clearly inside or
  // outside (1e-6 rad beyond rounding); those near an edge, and every sample
  // of a view too narrow or too wide for the bounds, take the exact test.
  const double half_rad = 0.5 * pir.fov_rad;
  const bool fast = half_rad > 0.01 && half_rad < PI - 0.01;
  const double cos_inside = fast ? std::cos(half_rad - 1e-6) : 2.0;    // never "clearly inside"
  const double cos_outside = fast ? std::cos(half_rad + 1e-6) : -2.0;  // never "clearly outside"
  const Vec2 axis(std::cos(pir.yaw_rad), std::sin(pir.yaw_rad));
  double seen = 0.0, total = 0.0;
  for (int i = 0; i < ZONE_BEARING_SAMPLES; ++i)
  {
    const double b = zone.bearing_min_rad + (i + 0.5) * d_b;
    const Vec2 dir(std::cos(b), std::sin(b));
    for (int j = 0; j < ZONE_RANGE_SAMPLES; ++j)
    {
      const double r = zone.range_min_m + (j + 0.5) * d_r;
      const Vec2 rel = r * dir - origin;  // sample seen from the PIR
      const double w = r;                 // polar area element weight
      total += w;
      const double d = rel.norm();
      if (d > pir.max_range_m) continue;
      const double along = rel.dot(axis);  // d cos(angle from the axis)
      if (d > 0.0 && along >= d * cos_inside) seen += w;
      else if ((d == 0.0 || along > d * cos_outside) &&
               std::fabs(angleDiff(std::atan2(rel.y(), rel.x()), pir.yaw_rad)) <= half_rad)
        seen += w;
    }
  }
  f.coverage = total > 0.0 ? clampUnit(seen / total) : 0.0;
  return f;
}

MassFunction pirMass(bool triggered, double coverage, const PirModelParams& params)
{
  const double c = clampUnit(coverage);
  const double alpha = params.reliability;  // Shafer discount of the PIR
  if (triggered) return MassFunction::simpleSupport(HUMAN, alpha * params.triggered_human_mass * c);
  return MassFunction::simpleSupport(NOT_HUMAN, alpha * params.silent_not_human_mass * c);
}

}  // namespace hfr::evidence
