// Zone geometry and the sonar / PIR sensor models: readings to masses, cones
// and fields of view against zones.
#include "human_friendly_robot/evidence/sensor_model.h"

#include "human_friendly_robot/common/robot_config.h"
#include "human_friendly_robot/evidence/fusion_cycle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfr::evidence {
namespace {

constexpr double EXACT = 1e-12;
constexpr double SAMPLED = 0.01;      // footprints are sampled on a grid (about 1 %)
constexpr double GRID_M = 0.021;      // one radial sampling step of a cone footprint (2 cm) plus rounding
constexpr double DEG = PI / 180.0;
constexpr double INF = std::numeric_limits<double>::infinity();

SonarConfig sonarAtOrigin(double fov_rad, double min_m, double max_m)
{
  SonarConfig s;
  s.frame_id = "sonar_test";
  s.fov_rad = fov_rad;
  s.min_range_m = min_m;
  s.max_range_m = max_m;
  return s;
}

ZoneGeometry sector(double from_deg, double to_deg, double r_min, double r_max)
{
  ZoneGeometry z;
  z.bearing_min_rad = from_deg * DEG;
  z.bearing_max_rad = to_deg * DEG;
  z.range_min_m = r_min;
  z.range_max_m = r_max;
  return z;
}

TEST(Unit, ZoneBehindRobotCrossesTheSeam)
{
  const std::vector<ZoneGeometry> zones = referenceZones();
  ASSERT_EQ(zones.size(), 8u);
  const ZoneGeometry& back = zones[4];
  EXPECT_NEAR(back.widthRad(), PI / 4.0, EXACT);
  EXPECT_NEAR(std::fabs(back.centerRad()), PI, EXACT);
  EXPECT_TRUE(back.containsBearing(PI));
  EXPECT_TRUE(back.containsBearing(-PI));
  EXPECT_TRUE(back.containsBearing(3.0));
  EXPECT_TRUE(back.containsBearing(-3.0));
  EXPECT_FALSE(back.containsBearing(0.0));
  EXPECT_FALSE(back.containsBearing(std::nan("")));
  EXPECT_TRUE(back.contains(Vec2(-1.0, 0.1)));
  EXPECT_FALSE(back.contains(Vec2(-0.1, 0.0)));  // inside the body
  EXPECT_FALSE(back.contains(Vec2(-4.0, 0.0)));  // beyond the sensors
}

TEST(Unit, ReferenceZonesTileTheCircle)
{
  const std::vector<ZoneGeometry> zones = referenceZones();
  for (int deg = -180; deg < 180; ++deg)
  {
    int containing = 0;
    for (const ZoneGeometry& z : zones) containing += z.containsBearing(deg * DEG + 0.25 * DEG) ? 1 : 0;
    EXPECT_EQ(containing, 1) << "bearing " << deg;
  }
  for (std::size_t i = 0; i < zones.size(); ++i)
  {
    EXPECT_NEAR(angleDiff(zones[i].centerRad(), i * PI / 4.0), 0.0, EXACT);
    EXPECT_TRUE(zones[i].validate("z.").empty());
  }
}

TEST(Unit, ZoneValidateNamesEveryProblem)
{
  ZoneGeometry bad = sector(0.0, 45.0, 1.0, 0.5);
  bad.bearing_min_rad = 4.0;
  EXPECT_EQ(bad.validate("zones[3].").size(), 2u);
  EXPECT_EQ(bad.validate("zones[3].")[0].rfind("zones[3].", 0), 0u);
  ZoneGeometry nan_zone = sector(0.0, 45.0, 0.2, 1.0);
  nan_zone.range_max_m = std::nan("");
  EXPECT_EQ(nan_zone.validate("").size(), 1u);
}

TEST(Unit, SonarReadingsAreClassifiedByRep117)
{
  const SonarConfig s = RobotConfig::reference().sonars[0];  // 0.05 - 3 m
  EXPECT_EQ(classifySonar(std::nan(""), true, s).kind, SonarReadingKind::FAULT);
  EXPECT_EQ(classifySonar(-0.5, true, s).kind, SonarReadingKind::FAULT);
  EXPECT_EQ(classifySonar(-INF, true, s).kind, SonarReadingKind::FAULT);
  EXPECT_EQ(classifySonar(1.0, false, s).kind, SonarReadingKind::FAULT);
  EXPECT_EQ(classifySonar(INF, true, s).kind, SonarReadingKind::NO_ECHO);
  EXPECT_EQ(classifySonar(3.0, true, s).kind, SonarReadingKind::NO_ECHO);
  const SonarReading near = classifySonar(0.01, true, s);
  EXPECT_EQ(near.kind, SonarReadingKind::ECHO);
  EXPECT_NEAR(near.range_m, 0.05, EXACT);  // too close to measure is still an echo, at min range
  EXPECT_NEAR(classifySonar(1.25, true, s).range_m, 1.25, EXACT);
}

TEST(Unit, EchoPointLiesOnTheSonarAxis)
{
  const RobotConfig robot = RobotConfig::reference();
  const Vec2 p = echoPoint(robot.sonars[2], 1.0);  // left sonar at (0, 0.2), facing +y
  EXPECT_NEAR(p.x(), 0.0, EXACT);
  EXPECT_NEAR(p.y(), 1.2, EXACT);
}

// A sonar at the origin with a 30 deg cone over [0, 3] m, against a 45 deg
// sector over [0, 3] m centred on its axis: the cone sweeps 30/45 of the
// sector, from 0 to 3 m.
TEST(Unit, SonarFootprintMatchesHandGeometry)
{
  const SonarConfig s = sonarAtOrigin(30.0 * DEG, 0.0, 3.0);
  const SonarFootprint f = sonarFootprint(s, 0, sector(-22.5, 22.5, 0.0, 3.0));
  EXPECT_NEAR(f.coverage, 30.0 / 45.0, SAMPLED);
  EXPECT_NEAR(f.near_m, 0.0, GRID_M);
  EXPECT_NEAR(f.far_m, 3.0, GRID_M);
  // A sector beside the cone is not touched.
  EXPECT_NEAR(sonarFootprint(s, 0, sector(22.5, 67.5, 0.0, 3.0)).coverage, 0.0, EXACT);
  // A ring from 1 to 2 m: the cone is inside it from 1 to 2 m and sweeps 30/45 of it.
  const SonarFootprint ring = sonarFootprint(s, 0, sector(-22.5, 22.5, 1.0, 2.0));
  EXPECT_NEAR(ring.near_m, 1.0, GRID_M);
  EXPECT_NEAR(ring.far_m, 2.0, GRID_M);
  EXPECT_NEAR(ring.coverage, 30.0 / 45.0, SAMPLED);
}

// One sampling of the cone for many zones gives each zone what sampling for
// it alone gives, to the bit.
TEST(Unit, SonarFootprintsOfManyZonesEqualOneByOne)
{
  const RobotConfig robot = RobotConfig::reference();
  const std::vector<ZoneGeometry> zones = referenceZones();
  for (std::size_t i = 0; i < robot.sonars.size(); ++i)
  {
    const std::vector<SonarFootprint> all = sonarFootprints(robot.sonars[i], static_cast<int>(i), zones);
    ASSERT_EQ(all.size(), zones.size());
    for (std::size_t z = 0; z < zones.size(); ++z)
    {
      const SonarFootprint one = sonarFootprint(robot.sonars[i], static_cast<int>(i), zones[z]);
      EXPECT_EQ(all[z].sonar, static_cast<int>(i));
      EXPECT_EQ(all[z].coverage, one.coverage) << "sonar " << i << " zone " << z;
      EXPECT_EQ(all[z].near_m, one.near_m);
      EXPECT_EQ(all[z].far_m, one.far_m);
    }
  }
}

// Reference robot: sonar i sits on the rim at i * 45 deg and its whole cone
// lies in zone i. Cone area 0.5 * (pi/6) * (3^2 - 0.05^2) = 2.3555 m^2 over the
// zone's 0.5 * (pi/4) * (3.2^2 - 0.2^2) = 4.0055 m^2 gives coverage 0.588.
TEST(Unit, ReferenceSonarsEachSeeExactlyTheirZone)
{
  const FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  const double cone_m2 = 0.5 * (PI / 6.0) * (3.0 * 3.0 - 0.05 * 0.05);
  const double zone_m2 = 0.5 * (PI / 4.0) * (3.2 * 3.2 - 0.2 * 0.2);
  for (std::size_t z = 0; z < 8; ++z)
  {
    const ZoneSensors& s = cycle.zoneSensors(z);
    ASSERT_EQ(s.sonars.size(), 1u) << "zone " << z;
    EXPECT_EQ(s.sonars[0].sonar, static_cast<int>(z));
    EXPECT_NEAR(s.sonars[0].coverage, cone_m2 / zone_m2, SAMPLED);
    // Even zones face one PIR, odd zones lie between two.
    EXPECT_EQ(s.pirs.size(), z % 2 == 0 ? 1u : 2u) << "zone " << z;
  }
}

// A PIR at the origin, 100 deg wide, facing 0: it sees bearings -50..50 deg,
// so all of zone 0 (-22.5..22.5) and 27.5 of the 45 deg of zone 1 (22.5..67.5).
TEST(Unit, PirFootprintMatchesHandGeometry)
{
  PirConfig p;
  p.frame_id = "pir_test";
  p.fov_rad = 100.0 * DEG;
  p.max_range_m = 10.0;
  EXPECT_NEAR(pirFootprint(p, 0, sector(-22.5, 22.5, 0.2, 3.2)).coverage, 1.0, SAMPLED);
  EXPECT_NEAR(pirFootprint(p, 0, sector(22.5, 67.5, 0.2, 3.2)).coverage, 27.5 / 45.0, SAMPLED);
  EXPECT_NEAR(pirFootprint(p, 0, sector(157.5, -157.5, 0.2, 3.2)).coverage, 0.0, EXACT);
  // Range limit: with 1.7 m of range, only the annulus 0.2-1.7 of 0.2-3.2 m is
  // seen, (1.7^2 - 0.2^2) / (3.2^2 - 0.2^2) = 2.85 / 10.2 of the area.
  p.max_range_m = 1.7;
  EXPECT_NEAR(pirFootprint(p, 0, sector(-22.5, 22.5, 0.2, 3.2)).coverage, 2.85 / 10.2, SAMPLED);
}

// pirFootprint() decides most samples without atan2; the coverage must be
// the same double as with the angle test for every sample (the 64 x 64 polar
// grid of sensor_model.cpp), edges through sample points included.
double pirCoverageByAngle(const PirConfig& pir, const ZoneGeometry& zone)
{
  constexpr int SAMPLES = 64;
  const double d_b = zone.widthRad() / SAMPLES, d_r = (zone.range_max_m - zone.range_min_m) / SAMPLES;
  double seen = 0.0, total = 0.0;
  for (int i = 0; i < SAMPLES; ++i)
  {
    const double b = zone.bearing_min_rad + (i + 0.5) * d_b;
    const Vec2 dir(std::cos(b), std::sin(b));
    for (int j = 0; j < SAMPLES; ++j)
    {
      const double r = zone.range_min_m + (j + 0.5) * d_r;
      const Vec2 rel = r * dir - Vec2(pir.x_m, pir.y_m);
      total += r;
      if (rel.norm() <= pir.max_range_m &&
          std::fabs(angleDiff(std::atan2(rel.y(), rel.x()), pir.yaw_rad)) <= 0.5 * pir.fov_rad)
        seen += r;
    }
  }
  return total > 0.0 ? std::min(1.0, seen / total) : 0.0;
}

TEST(Unit, PirFootprintEqualsTheAngleTestAtEverySample)
{
  const double edge_on_sample_rad = (22.5 - 0.5 * 45.0 / 64.0) * DEG;  // zone 0's first sample bearing
  const double fovs_rad[] = {100.0 * DEG, 30.0 * DEG, 2.0 * edge_on_sample_rad, 0.5 * DEG, 359.0 * DEG, 2.0 * PI};
  const double yaws_rad[] = {0.0, 0.5 * PI, -0.75 * PI, PI, 0.3};
  const Vec2 origins[] = {Vec2(0.0, 0.0), Vec2(0.2, 0.0), Vec2(-0.14, 0.14)};
  int compared = 0;
  for (const double fov : fovs_rad)
    for (const double yaw : yaws_rad)
      for (const Vec2& o : origins)
        for (const ZoneGeometry& zone : referenceZones())
        {
          PirConfig p;
          p.frame_id = "pir_test";
          p.fov_rad = fov;
          p.yaw_rad = yaw;
          p.x_m = o.x();
          p.y_m = o.y();
          p.max_range_m = 3.0;
          EXPECT_EQ(pirFootprint(p, 0, zone).coverage, pirCoverageByAngle(p, zone))
              << "fov " << fov << " yaw " << yaw << " at " << o.transpose();
          ++compared;
        }
  EXPECT_EQ(compared, 6 * 5 * 3 * REFERENCE_ZONE_COUNT);
}

TEST(Unit, SonarMassFollowsTheReadingAgainstTheZone)
{
  const SonarModelParams params;  // occupied 0.8, free 0.9, reliability 0.95
  const SonarConfig s = sonarAtOrigin(30.0 * DEG, 0.05, 3.0);
  SonarFootprint f;
  f.sonar = 0;
  f.near_m = 1.0;
  f.far_m = 2.0;
  f.coverage = 0.5;
  // Echo in the zone: m({H, O}) = 0.95 * 0.8 = 0.76.
  const MassFunction in = sonarMass(classifySonar(1.5, true, s), f, params);
  EXPECT_NEAR(in.mass(OCCUPIED), 0.76, EXACT);
  EXPECT_NEAR(in.mass(THETA), 0.24, EXACT);
  // Echo within the tolerance outside the bounds still counts as inside.
  EXPECT_NEAR(sonarMass(classifySonar(2.04, true, s), f, params).mass(OCCUPIED), 0.76, EXACT);
  // Echo beyond the zone: the beam crossed it: m(F) = 0.95 * 0.9 * 0.5 = 0.4275.
  EXPECT_NEAR(sonarMass(classifySonar(2.5, true, s), f, params).mass(FREE), 0.4275, EXACT);
  // No echo at all: the same free evidence.
  EXPECT_NEAR(sonarMass(classifySonar(INF, true, s), f, params).mass(FREE), 0.4275, EXACT);
  // Echo before the zone: the zone is in its shadow, nothing is known.
  EXPECT_TRUE(sonarMass(classifySonar(0.5, true, s), f, params).isVacuous());
  // A fault says nothing.
  EXPECT_TRUE(sonarMass(classifySonar(std::nan(""), true, s), f, params).isVacuous());
  EXPECT_TRUE(echoInFootprint(classifySonar(1.5, true, s), f, params));
  EXPECT_FALSE(echoInFootprint(classifySonar(2.5, true, s), f, params));
}

// Two rings in front of a rim sonar: an echo in the near ring leaves the far
// ring unknown; an echo in the far ring means the near ring was crossed (free).
TEST(Unit, SonarShadowLeavesZonesBeyondTheEchoUnknown)
{
  const SonarConfig s = RobotConfig::reference().sonars[0];  // at (0.2, 0), facing 0
  const ZoneGeometry near_ring = sector(-22.5, 22.5, 0.2, 1.2);
  const ZoneGeometry far_ring = sector(-22.5, 22.5, 1.2, 3.2);
  const SonarFootprint fn = sonarFootprint(s, 0, near_ring);
  const SonarFootprint ff = sonarFootprint(s, 0, far_ring);
  const SonarModelParams params;

  const SonarReading echo_near = classifySonar(0.5, true, s);  // 0.7 m from the origin
  EXPECT_NEAR(sonarMass(echo_near, fn, params).mass(OCCUPIED), 0.76, EXACT);
  EXPECT_TRUE(sonarMass(echo_near, ff, params).isVacuous());

  const SonarReading echo_far = classifySonar(2.0, true, s);  // 2.2 m from the origin
  EXPECT_GT(sonarMass(echo_far, fn, params).mass(FREE), 0.0);
  EXPECT_NEAR(sonarMass(echo_far, ff, params).mass(OCCUPIED), 0.76, EXACT);
}

TEST(Unit, PirMassSupportsHumanWhenTriggeredAndWeaklyNotHumanWhenSilent)
{
  const PirModelParams params;  // triggered 0.8, silent 0.3, reliability 0.9
  // Triggered, zone fully in view: m(H) = 0.9 * 0.8 = 0.72.
  EXPECT_NEAR(pirMass(true, 1.0, params).mass(HUMAN), 0.72, EXACT);
  // Half in view: 0.36.
  EXPECT_NEAR(pirMass(true, 0.5, params).mass(HUMAN), 0.36, EXACT);
  // Silent: m({O, F}) = 0.9 * 0.3 = 0.27, the rest ignorance.
  const MassFunction silent = pirMass(false, 1.0, params);
  EXPECT_NEAR(silent.mass(NOT_HUMAN), 0.27, EXACT);
  EXPECT_NEAR(silent.mass(THETA), 0.73, EXACT);
  // Broken coverage only weakens: NaN -> vacuous, above 1 -> 1.
  EXPECT_TRUE(pirMass(true, std::nan(""), params).isVacuous());
  EXPECT_NEAR(pirMass(true, 3.0, params).mass(HUMAN), 0.72, EXACT);
}

TEST(Unit, SensorModelParamsValidateNamesEachField)
{
  SonarModelParams s;
  s.occupied_mass = 1.5;
  s.reliability = std::nan("");
  s.range_tolerance_m = -1.0;
  EXPECT_EQ(s.validate("sonar.").size(), 3u);
  PirModelParams p;
  p.silent_not_human_mass = -0.1;
  const std::vector<std::string> e = p.validate("pir.");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("pir.silent_not_human_mass"), std::string::npos);
}

}  // namespace
}  // namespace hfr::evidence
