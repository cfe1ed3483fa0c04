// Ray casting and distances against analytic values; sonar cones in a world.
#include "human_friendly_robot/sim/sensor_models.h"
#include "human_friendly_robot/sim/shapes.h"
#include "human_friendly_robot/sim/world.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

using namespace hfr;
using namespace hfr::sim;

namespace {

constexpr double EXACT_M = 1e-9;
constexpr double FAN_M = 1e-6;

Scenario emptyWorld(double w, double h)
{
  Scenario s;
  s.name = "t";
  s.world_size_m = Vec2(w, h);
  s.robot_start = Pose2{1.0, 1.0, 0.0};
  s.goal_m = Vec2(w - 1.0, 1.0);
  return s;
}

SonarConfig axisSonar(double max_range = 3.0)
{
  SonarConfig s;
  s.frame_id = "s";
  s.fov_rad = 0.5236;
  s.min_range_m = 0.05;
  s.max_range_m = max_range;
  return s;
}

}  // namespace

TEST(RayCast, CircleHeadOnAndOffsetMatchGeometry)
{
  const Circle c{Vec2(5.0, 0.0), 1.0};
  Vec2 n;
  EXPECT_NEAR(rayCircle(Vec2(0, 0), Vec2(1, 0), c, &n), 4.0, EXACT_M);
  EXPECT_NEAR(n.x(), -1.0, EXACT_M);
  // Offset by 0.6: the chord enters at 5 - sqrt(1 - 0.36) = 4.2.
  EXPECT_NEAR(rayCircle(Vec2(0, 0.6), Vec2(1, 0), c), 4.2, EXACT_M);
  EXPECT_EQ(rayCircle(Vec2(0, 1.5), Vec2(1, 0), c), NO_HIT);
  EXPECT_EQ(rayCircle(Vec2(0, 0), Vec2(-1, 0), c), NO_HIT) << "behind the origin";
  EXPECT_NEAR(rayCircle(Vec2(5.2, 0), Vec2(1, 0), c), 0.0, EXACT_M) << "origin inside";
}

TEST(RayCast, SegmentAndBoxMatchGeometry)
{
  Vec2 n;
  // A wall x = 3 seen at 30 deg from the x axis: 3 / cos(30 deg).
  const Vec2 dir(std::cos(PI / 6), std::sin(PI / 6));
  EXPECT_NEAR(raySegment(Vec2(0, 0), dir, Vec2(3, -5), Vec2(3, 5), &n), 3.0 / std::cos(PI / 6), EXACT_M);
  EXPECT_NEAR(n.x(), -1.0, EXACT_M);
  EXPECT_NEAR(incidenceRad(dir, n), PI / 6, EXACT_M);
  EXPECT_EQ(raySegment(Vec2(0, 0), Vec2(1, 0), Vec2(3, 1), Vec2(3, 5)), NO_HIT) << "misses the end";
  EXPECT_EQ(raySegment(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(2, 0)), NO_HIT) << "parallel";

  const Box b{Vec2(4, 0), Vec2(2, 1), PI / 4};  // diamond-ish, corner towards the origin
  // Corner nearest the origin along x: centre minus the half diagonal of the rotated box.
  const double t = rayBox(Vec2(0, 0), Vec2(1, 0), b, &n);
  const auto k = b.corners();
  double expect = NO_HIT;
  for (int i = 0; i < 4; ++i) expect = std::min(expect, raySegment(Vec2(0, 0), Vec2(1, 0), k[i], k[(i + 1) % 4]));
  EXPECT_NEAR(t, expect, EXACT_M);
  EXPECT_LT(t, 4.0);
  EXPECT_NEAR(rayBox(Vec2(4, 0), Vec2(1, 0), b), 0.0, EXACT_M) << "origin inside";
}

TEST(Distance, SignedDistancesAndWayOut)
{
  Vec2 away;
  const Box b{Vec2(0, 0), Vec2(2, 1), 0.0};
  EXPECT_NEAR(signedDistance(Vec2(3, 0), b, &away), 2.0, EXACT_M);
  EXPECT_NEAR(away.x(), 1.0, EXACT_M);
  EXPECT_NEAR(signedDistance(Vec2(0.9, 0.1), b, &away), -0.1, EXACT_M) << "inside, nearest face x = 1";
  EXPECT_NEAR(away.x(), 1.0, EXACT_M);
  EXPECT_NEAR(signedDistance(Vec2(2, 1.5), b), std::hypot(1.0, 1.0), EXACT_M) << "corner region";
  EXPECT_NEAR(signedDistance(Vec2(0, 3), Circle{Vec2(0, 0), 1.0}), 2.0, EXACT_M);
  EXPECT_NEAR(signedDistance(Vec2(1, 2), Segment{Vec2(0, 0), Vec2(2, 0)}), 2.0, EXACT_M);
  EXPECT_NEAR(signedDistance(Vec2(3, 0), Segment{Vec2(0, 0), Vec2(2, 0)}), 1.0, EXACT_M);
}

TEST(World, RayHitsNearestOfWallsObstaclesAndHumans)
{
  Scenario s = emptyWorld(10.0, 6.0);
  ObstacleSpec c;
  c.type = ObstacleType::CIRCLE;
  c.circle = Circle{Vec2(6.0, 3.0), 0.5};
  s.obstacles.push_back(c);
  HumanSpec h;
  h.start_m = Vec2(4.0, 3.0);
  h.radius_m = 0.25;
  s.humans.push_back(h);
  const World w(s);
  RayHit hit = w.castRay(Vec2(1, 3), Vec2(1, 0), 20.0, true);
  EXPECT_EQ(hit.kind, HitKind::HUMAN);
  EXPECT_NEAR(hit.distance_m, 2.75, EXACT_M);
  hit = w.castRay(Vec2(1, 3), Vec2(1, 0), 20.0, false);
  EXPECT_EQ(hit.kind, HitKind::OBSTACLE);
  EXPECT_NEAR(hit.distance_m, 4.5, EXACT_M);
  hit = w.castRay(Vec2(1, 3), Vec2(-1, 0), 20.0, true);
  EXPECT_EQ(hit.kind, HitKind::WALL);
  EXPECT_EQ(hit.index, 3) << "left wall";
  EXPECT_NEAR(hit.distance_m, 1.0, EXACT_M);
  EXPECT_EQ(w.castRay(Vec2(1, 3), Vec2(-1, 0), 0.5, true).kind, HitKind::NONE) << "beyond the range asked for";
  EXPECT_FALSE(w.lineOfSight(Vec2(1, 3), Vec2(9, 3)));
  EXPECT_TRUE(w.lineOfSight(Vec2(1, 1), Vec2(9, 1)));
}

TEST(Sonar, ConeFindsNearestPointAcrossTheBeam)
{
  // A thin post 2 m ahead and 0.4 m to the side: outside the axis ray, inside
  // the 30 deg beam (half width atan(0.4 / 2) = 11.3 deg < 15 deg).
  Scenario s = emptyWorld(10.0, 10.0);
  ObstacleSpec post;
  post.type = ObstacleType::CIRCLE;
  post.circle = Circle{Vec2(3.0, 5.4), 0.05};
  s.obstacles.push_back(post);
  const World w(s);
  SonarModelParams p;
  p.rays_per_beam = 31;
  const SonarModel sonar({axisSonar()}, p, 1);
  const SonarTruth t = sonar.truth(w, Pose2{1.0, 5.0, 0.0}, 0);
  ASSERT_EQ(t.kind, HitKind::OBSTACLE);
  const double analytic = std::hypot(2.0, 0.4) - 0.05;
  EXPECT_NEAR(t.range_m, analytic, 0.01) << "a ray fan approximates the nearest point";
  EXPECT_GE(t.range_m, analytic - FAN_M);
  // A single axis ray misses it.
  SonarModelParams axis_only;
  axis_only.rays_per_beam = 1;
  EXPECT_EQ(SonarModel({axisSonar()}, axis_only, 1).truth(w, Pose2{1.0, 5.0, 0.0}, 0).kind, HitKind::NONE);
}

TEST(Sonar, RangesStatusesAndNoiseFreeReading)
{
  Scenario s = emptyWorld(4.0, 4.0);
  const World w(s);
  SonarModelParams p;
  p.noise_sigma_m = 0.0;
  p.dropout_probability = 0.0;
  SonarModel sonar({axisSonar(3.0)}, p, 1);
  std::vector<float> r;
  std::vector<SonarStatus> st;
  // Facing the right wall from x = 2: 2 m ahead, the beam edges a bit further.
  sonar.measure(w, Pose2{2.0, 2.0, 0.0}, r, st);
  ASSERT_EQ(st[0], SonarStatus::OK);
  EXPECT_NEAR(r[0], 2.0, 1e-6);
  // From x = 0.5 facing right: the wall is 3.5 m away, beyond max range.
  sonar.measure(w, Pose2{0.5, 2.0, 0.0}, r, st);
  EXPECT_EQ(st[0], SonarStatus::NO_ECHO);
  EXPECT_NEAR(r[0], 3.0, 1e-6);
  // 2 cm from the wall: below min range reads min range.
  sonar.measure(w, Pose2{3.98, 2.0, 0.0}, r, st);
  EXPECT_EQ(st[0], SonarStatus::OK);
  EXPECT_NEAR(r[0], 0.05, 1e-6);
}

TEST(Sonar, SpecularMissAtGrazingIncidence)
{
  Scenario s = emptyWorld(20.0, 4.0);
  const World w(s);
  SonarModelParams p;
  p.noise_sigma_m = 0.0;
  p.dropout_probability = 0.0;
  p.rays_per_beam = 1;
  p.specular_miss = true;
  p.specular_max_incidence_rad = 1.2;
  SonarModel sonar({axisSonar(3.0)}, p, 1);
  // Looking at the bottom wall from 0.5 m at 10 deg from the wall: incidence 80 deg.
  const double grazing = -10.0 * PI / 180.0;
  EXPECT_EQ(sonar.truth(w, Pose2{5.0, 0.5, grazing}, 0).kind, HitKind::NONE);
  // 45 deg incidence is returned.
  EXPECT_EQ(sonar.truth(w, Pose2{5.0, 0.5, -PI / 4}, 0).kind, HitKind::WALL);
  p.specular_miss = false;
  EXPECT_EQ(SonarModel({axisSonar(3.0)}, p, 1).truth(w, Pose2{5.0, 0.5, grazing}, 0).kind, HitKind::WALL);
}
