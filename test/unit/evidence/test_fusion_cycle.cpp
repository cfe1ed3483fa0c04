// The 8-zone fusion cycle: sensible Perception, bad input, and the temporal
// mode's required behaviours (stationary person, heat source).
#include "human_friendly_robot/evidence/fusion_cycle.h"

#include "human_friendly_robot/evidence/combination.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace hfr::evidence {
namespace {

constexpr double EXACT = 1e-12;
constexpr double GEOMETRY = 1e-9;   // ranges and bearings from sin/cos of the layout
constexpr double PROPERTY = 1e-9;
constexpr double PERIOD_S = 0.05;   // the paper's fusion period
constexpr double INF = std::numeric_limits<double>::infinity();
constexpr unsigned SEED = 77;

/// All sonars without echo, all PIRs silent: an empty room.
SensorFrame emptyFrame(double t_s, uint32_t seq = 0)
{
  SensorFrame f;
  f.stamp_s = t_s;
  f.seq = seq;
  f.sonar_range_m.assign(8, INF);
  f.pir_triggered.assign(4, false);
  return f;
}

FusionParams withMode(TemporalMode mode)
{
  FusionParams p;
  p.temporal.mode = mode;
  return p;
}

bool finiteMasses(const MassFunction& m)
{
  double sum = 0.0;
  for (double v : m.masses())
  {
    if (!std::isfinite(v) || v < 0.0) return false;
    sum += v;
  }
  return std::fabs(sum - 1.0) < PROPERTY;
}

// A moving person 0.8 m in front of sonar 2 (left, at (0, 0.2)): 1.0 m from
// the origin at bearing +90 deg, PIR 1 (left) triggered. A box 1.5 m in front
// of sonar 6 (right): 1.7 m at -90 deg, PIR 3 silent.
SensorFrame personLeftBoxRight(double t_s)
{
  SensorFrame f = emptyFrame(t_s);
  f.sonar_range_m[2] = 0.8;
  f.pir_triggered[1] = true;
  f.sonar_range_m[6] = 1.5;
  return f;
}

void expectPersonLeftBoxRight(const FusionOutput& out)
{
  const Perception& p = out.perception;
  ASSERT_TRUE(out.diagnostics.valid);
  EXPECT_TRUE(p.trusted);
  ASSERT_EQ(p.zones.size(), 8u);
  EXPECT_EQ(p.zones[2].decision, ZoneClass::HUMAN);
  EXPECT_EQ(p.zones[6].decision, ZoneClass::OBJECT);
  for (int z : {0, 1, 3, 4, 5, 7}) EXPECT_EQ(p.zones[z].decision, ZoneClass::FREE) << "zone " << z;

  ASSERT_TRUE(p.nearest_human.valid);
  EXPECT_NEAR(p.nearest_human.range_m, 1.0, GEOMETRY);
  EXPECT_NEAR(p.nearest_human.bearing_rad, PI / 2.0, GEOMETRY);
  ASSERT_TRUE(p.nearest_obstacle.valid);
  EXPECT_NEAR(p.nearest_obstacle.range_m, 1.7, GEOMETRY);
  EXPECT_NEAR(p.nearest_obstacle.bearing_rad, -PI / 2.0, GEOMETRY);

  EXPECT_NEAR(p.zones[2].range_m, 1.0, GEOMETRY);
  EXPECT_NEAR(p.zones[6].range_m, 1.7, GEOMETRY);
  EXPECT_EQ(p.zones[0].range_m, INF);
  EXPECT_GE(p.zones[2].p_human, FusionParams{}.decision.human_threshold);
  EXPECT_LE(p.zones[2].belief_human, p.zones[2].p_human);
  EXPECT_LE(p.zones[2].p_human, p.zones[2].plausibility_human);
}

TEST(Unit, FusionCycleGivesSensiblePerceptionPerFrame)
{
  FusionCycle cycle(withMode(TemporalMode::PER_FRAME), RobotConfig::reference());
  const FusionOutput out = cycle.fuse(personLeftBoxRight(0.0));
  expectPersonLeftBoxRight(out);
  // Zone geometry is copied into every report.
  const ZoneGeometry z4 = referenceZones()[4];
  EXPECT_NEAR(out.perception.zones[4].bearing_min_rad, z4.bearing_min_rad, EXACT);
  EXPECT_NEAR(out.perception.zones[4].range_max_m, z4.range_max_m, EXACT);
}

TEST(Unit, FusionCycleGivesSensiblePerceptionWithMemory)
{
  FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  FusionOutput out;
  for (int k = 0; k < 20; ++k) cycle.fuse(personLeftBoxRight(k * PERIOD_S), out);
  expectPersonLeftBoxRight(out);
  EXPECT_EQ(out.perception.stamp_s, 19 * PERIOD_S);
}

// Per-frame value against the models: zone 2 combines one sonar echo
// (m(HO) = 0.76) and PIR 1 triggered (m(H) = 0.72 * coverage c). Products:
// H x HO -> H, H x Theta -> H, Theta x HO -> HO, Theta x Theta -> Theta,
// K = 0, so m(H) = 0.72 c, m(HO) = (1 - 0.72 c) 0.76, m(Theta) = (1 - 0.72 c) 0.24.
TEST(Unit, FusionCycleMassesMatchHandCombination)
{
  FusionCycle cycle(withMode(TemporalMode::PER_FRAME), RobotConfig::reference());
  const FusionOutput out = cycle.fuse(personLeftBoxRight(0.0));
  const double c = cycle.zoneSensors(2).pirs.at(0).coverage;
  const MassFunction& m = out.zones[2].mass;
  EXPECT_NEAR(m.mass(HUMAN), 0.72 * c, EXACT);
  EXPECT_NEAR(m.mass(OCCUPIED), (1.0 - 0.72 * c) * 0.76, EXACT);
  EXPECT_NEAR(m.mass(THETA), (1.0 - 0.72 * c) * 0.24, EXACT);
  EXPECT_NEAR(out.perception.zones[2].conflict, 0.0, EXACT);
  EXPECT_NEAR(out.perception.zones[2].p_human, 0.72 * c + (1.0 - 0.72 * c) * (0.38 + 0.08), EXACT);
}

TEST(Unit, FusionCycleTriggeredPirIsAttributedToTheZoneWithTheEcho)
{
  // PIR 1 sees zones 1, 2 and 3; only zone 2 has an echo, so zones 1 and 3
  // stay free instead of conflicting with their sonars.
  FusionCycle cycle(withMode(TemporalMode::PER_FRAME), RobotConfig::reference());
  const FusionOutput out = cycle.fuse(personLeftBoxRight(0.0));
  EXPECT_NEAR(out.perception.zones[1].conflict, 0.0, EXACT);
  EXPECT_NEAR(out.perception.zones[3].conflict, 0.0, EXACT);

  FusionParams no_attribution = withMode(TemporalMode::PER_FRAME);
  no_attribution.pir.attribute_to_echo_zones = false;
  FusionCycle plain(no_attribution, RobotConfig::reference());
  const FusionOutput o2 = plain.fuse(personLeftBoxRight(0.0));
  EXPECT_GT(o2.perception.zones[1].conflict, 0.0);
  EXPECT_NE(o2.perception.zones[1].decision, ZoneClass::HUMAN);
}

TEST(Unit, FusionCycleRejectsMalformedFramesWithoutCrashing)
{
  FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  SensorFrame nan_stamp = emptyFrame(std::nan(""));
  SensorFrame short_sonar = emptyFrame(0.0);
  short_sonar.sonar_range_m.pop_back();
  SensorFrame long_pir = emptyFrame(0.0);
  long_pir.pir_triggered.push_back(true);
  SensorFrame bad_flags = emptyFrame(0.0);
  bad_flags.sonar_valid.assign(3, 1);
  SensorFrame empty_everything;
  for (const SensorFrame& f : {nan_stamp, short_sonar, long_pir, bad_flags, empty_everything})
  {
    const FusionOutput out = cycle.fuse(f);
    EXPECT_FALSE(out.diagnostics.valid);
    EXPECT_FALSE(out.perception.trusted);
    EXPECT_FALSE(out.diagnostics.describe().empty());
    ASSERT_EQ(out.perception.zones.size(), 8u);
    for (const ZoneReport& z : out.perception.zones)
    {
      EXPECT_EQ(z.decision, ZoneClass::UNKNOWN);
      EXPECT_NEAR(z.p_human, 1.0 / 3.0, EXACT);  // ignorance, not a number made up
    }
    EXPECT_FALSE(out.perception.nearest_human.valid);
  }
  EXPECT_TRUE(cycle.fuse(nan_stamp).diagnostics.bad_stamp);
  EXPECT_TRUE(cycle.fuse(short_sonar).diagnostics.wrong_sonar_count);
  EXPECT_TRUE(cycle.fuse(long_pir).diagnostics.wrong_pir_count);
  EXPECT_TRUE(cycle.fuse(bad_flags).diagnostics.wrong_sonar_count);
}

TEST(Unit, FusionCycleMarkBlindReportsEveryZoneUnknown)
{
  FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  FusionOutput out = cycle.fuse(personLeftBoxRight(0.0));
  ASSERT_TRUE(out.perception.nearest_human.valid);
  cycle.markBlind(2.5, 41, out);  // e.g. the nodelet's stale-sensor timer
  EXPECT_EQ(out.perception.stamp_s, 2.5);
  EXPECT_EQ(out.perception.sensor_seq, 41u);
  EXPECT_FALSE(out.perception.trusted);
  EXPECT_FALSE(out.diagnostics.valid);
  EXPECT_FALSE(out.perception.nearest_human.valid);
  EXPECT_FALSE(out.perception.nearest_obstacle.valid);
  ASSERT_EQ(out.perception.zones.size(), 8u);
  for (const ZoneReport& z : out.perception.zones)
  {
    EXPECT_EQ(z.decision, ZoneClass::UNKNOWN);
    EXPECT_NEAR(z.p_human, 1.0 / 3.0, EXACT);
    EXPECT_GT(z.range_max_m, z.range_min_m);
  }
  // Nothing is broken: the next good frame fuses normally.
  EXPECT_EQ(cycle.fuse(personLeftBoxRight(2.55)).perception.zones[2].decision, ZoneClass::HUMAN);
}

TEST(Unit, FusionCycleFaultedSonarMakesItsZoneUnknownAndUntrusted)
{
  FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  for (double bad : {std::nan(""), -0.4, -INF})
  {
    cycle.reset();
    SensorFrame f = emptyFrame(0.0);
    f.sonar_range_m[3] = bad;
    const FusionOutput out = cycle.fuse(f);
    EXPECT_TRUE(out.diagnostics.valid);
    EXPECT_EQ(out.diagnostics.sonar_fault_mask, 1u << 3);
    EXPECT_EQ(out.perception.zones[3].decision, ZoneClass::UNKNOWN);
    EXPECT_FALSE(out.zones[3].trusted);
    EXPECT_EQ(out.diagnostics.untrusted_zones, 1);
    EXPECT_FALSE(out.perception.trusted);
    EXPECT_EQ(out.perception.zones[2].decision, ZoneClass::FREE);  // the others are unaffected
    EXPECT_TRUE(finiteMasses(out.zones[3].mass));
  }
  // The MCU's own invalid flag counts the same.
  SensorFrame flagged = emptyFrame(1.0);
  flagged.sonar_valid.assign(8, 1);
  flagged.sonar_valid[5] = 0;
  const FusionOutput out = cycle.fuse(flagged);
  EXPECT_EQ(out.perception.zones[5].decision, ZoneClass::UNKNOWN);
  EXPECT_FALSE(out.perception.trusted);
}

TEST(Unit, FusionCycleFaultedPirBlindsOnlyZonesNoOtherPirSees)
{
  FusionParams params;
  params.max_untrusted_zones = 1;  // tolerate one blind zone
  FusionCycle cycle(params, RobotConfig::reference());
  SensorFrame f = emptyFrame(0.0);
  f.pir_valid.assign(4, 1);
  f.pir_valid[1] = 0;  // PIR 1 sees zones 1, 2, 3; zones 1 and 3 are also seen by PIRs 0 and 2
  const FusionOutput out = cycle.fuse(f);
  EXPECT_EQ(out.diagnostics.pir_fault_mask, 1u << 1);
  EXPECT_EQ(out.perception.zones[2].decision, ZoneClass::UNKNOWN);
  EXPECT_EQ(out.perception.zones[1].decision, ZoneClass::FREE);
  EXPECT_EQ(out.perception.zones[3].decision, ZoneClass::FREE);
  EXPECT_EQ(out.diagnostics.untrusted_zones, 1);
  EXPECT_TRUE(out.perception.trusted);
}

// A person walks in front of sonar 0 (PIR 0 triggered) and then stands
// still: PIR 0 goes silent while sonar 0 still sees them at the same range.
TEST(Unit, FusionCycleStationaryPersonDecaysToUnknownNotObject)
{
  FusionParams params;
  params.temporal.stationary_hold_s = 20.0;
  FusionCycle cycle(params, RobotConfig::reference());
  double t = 0.0;
  FusionOutput out;
  for (int k = 0; k < 20; ++k, t += PERIOD_S)
  {
    SensorFrame f = emptyFrame(t);
    f.sonar_range_m[0] = 0.8;
    f.pir_triggered[0] = true;
    cycle.fuse(f, out);
  }
  ASSERT_EQ(out.perception.zones[0].decision, ZoneClass::HUMAN);

  double last_p = out.perception.zones[0].p_human;
  for (int k = 0; k < 200; ++k, t += PERIOD_S)  // 10 s standing still
  {
    SensorFrame f = emptyFrame(t);
    f.sonar_range_m[0] = 0.8 + 0.02 * std::sin(k * 0.3);  // breathing, shifting weight
    cycle.fuse(f, out);
    const ZoneReport& z = out.perception.zones[0];
    EXPECT_NE(z.decision, ZoneClass::OBJECT) << "frame " << k;
    EXPECT_NE(z.decision, ZoneClass::FREE) << "frame " << k;
    EXPECT_LE(z.p_human, last_p + PROPERTY);  // fades, never jumps
    last_p = z.p_human;
    EXPECT_TRUE(out.zones[0].stationary_hold);
  }
  const ZoneReport& z = out.perception.zones[0];
  EXPECT_EQ(z.decision, ZoneClass::UNKNOWN);  // decayed toward unknown
  EXPECT_GT(z.plausibility_human, 0.9);       // a human is still fully plausible
  EXPECT_LT(out.zones[0].mass.belief(NOT_HUMAN), params.decision.not_human_threshold);
  ASSERT_TRUE(out.perception.nearest_obstacle.valid);  // UNKNOWN with an echo: kept clear of
  EXPECT_NEAR(out.perception.nearest_obstacle.range_m, z.range_m, EXACT);
}

TEST(Unit, FusionCyclePaperModeFlipsStationaryPersonToObject)
{
  // The paper's memoryless cycle: the contrast the temporal mode exists for.
  FusionCycle cycle(withMode(TemporalMode::PER_FRAME), RobotConfig::reference());
  SensorFrame moving = emptyFrame(0.0);
  moving.sonar_range_m[0] = 0.8;
  moving.pir_triggered[0] = true;
  EXPECT_EQ(cycle.fuse(moving).perception.zones[0].decision, ZoneClass::HUMAN);
  SensorFrame still = emptyFrame(PERIOD_S);
  still.sonar_range_m[0] = 0.8;
  EXPECT_EQ(cycle.fuse(still).perception.zones[0].decision, ZoneClass::OBJECT);
}

TEST(Unit, FusionCycleHoldEndsWhenTheEchoLeavesOrTimesOut)
{
  FusionParams params;
  params.temporal.stationary_hold_s = 2.0;
  FusionCycle cycle(params, RobotConfig::reference());
  double t = 0.0;
  FusionOutput out;
  auto run = [&](int frames, double range_m, bool pir) {
    for (int k = 0; k < frames; ++k, t += PERIOD_S)
    {
      SensorFrame f = emptyFrame(t);
      f.sonar_range_m[0] = range_m;
      f.pir_triggered[0] = pir;
      cycle.fuse(f, out);
    }
  };
  run(20, 0.8, true);
  run(100, 0.8, false);  // 5 s still: the 2 s hold has expired, silence counts again
  EXPECT_FALSE(out.zones[0].stationary_hold);
  EXPECT_EQ(out.perception.zones[0].decision, ZoneClass::OBJECT);

  cycle.reset();
  run(20, 0.8, true);
  run(1, 1.6, false);  // the echo jumped 0.8 m: not the same person
  EXPECT_FALSE(out.zones[0].stationary_hold);
  run(40, INF, false);  // gone: the memory fades to free within 2 s
  EXPECT_EQ(out.perception.zones[0].decision, ZoneClass::FREE);
  EXPECT_FALSE(out.perception.nearest_human.valid);
}

// A person ahead whose echo is lost for a few frames (a dropout, or the body
// between two beams; the PIR silent, as PIRs miss) while the zone stays
// HUMAN: with echo_hold_s the zone reports the last echo, moved into the
// robot's current pose, until the hold runs out; without it the zone has no
// echo and the nearest human is put at the zone's inner edge.
TEST(Unit, FusionCycleHumanZoneKeepsItsLastEchoBriefly)
{
  // Hold, frames it must report the last echo (the zone is HUMAN for two).
  for (const auto& [hold_s, frames_held] : {std::pair{0.0, 0}, std::pair{0.05, 1}, std::pair{0.12, 2}})
  {
    FusionParams params;
    params.temporal.echo_hold_s = hold_s;
    FusionCycle cycle(params, RobotConfig::reference());
    FusionOutput out;
    double t = 0.0, x = 0.0;
    auto frame = [&](double range_m) {
      SensorFrame f = emptyFrame(t);
      f.stamp_s = t;
      f.odom_valid = true;
      f.odom_pose.x_m = x;
      f.sonar_range_m[0] = range_m;
      f.pir_triggered[0] = std::isfinite(range_m);
      cycle.fuse(f, out);
    };
    // Driving at 0.4 m/s toward a person standing at x = 1.0; sonar 0 sits 0.2 m ahead of base_link.
    for (int k = 0; k < 20; ++k, t += PERIOD_S, x += 0.02) frame(1.0 - 0.2 - x);
    ASSERT_EQ(out.perception.zones[0].decision, ZoneClass::HUMAN);
    const double last_echo_s = t - PERIOD_S;
    int held = 0, expired = 0;
    for (int k = 0; k < 5; ++k, t += PERIOD_S, x += 0.02)
    {
      frame(INF);
      const ZoneReport& z = out.perception.zones[0];
      if (z.decision != ZoneClass::HUMAN) break;  // the evidence itself let go
      SCOPED_TRACE("hold " + std::to_string(hold_s) + " s, frame " + std::to_string(k));
      if (t - last_echo_s <= hold_s + 1e-9)
      {
        ++held;
        EXPECT_NEAR(z.range_m, 1.0 - x, 1e-9);  // where the person is, seen from here
        EXPECT_NEAR(z.bearing_rad, 0.0, 1e-9);
        EXPECT_NEAR(out.perception.nearest_human.range_m, z.range_m, 1e-9);
      }
      else
      {
        ++expired;
        EXPECT_EQ(z.range_m, INF);
        EXPECT_NEAR(out.perception.nearest_human.range_m, z.range_min_m, 1e-9);
      }
    }
    EXPECT_EQ(held, frames_held) << "hold " << hold_s << " s";
    EXPECT_EQ(held + expired, 2) << "hold " << hold_s << " s";
  }
}

/// Sonar @p s's range in a 3 m corridor (walls y = +-1.5 m, the robot at the
/// origin facing along it) with a person (0.25 m radius) at @p person_m, over
/// 61 rays across the cone; +inf beyond its range.
double corridorRange(const SonarConfig& s, const Vec2& person_m)
{
  double best = INF;
  for (int k = 0; k <= 60; ++k)
  {
    const double a = s.yaw_rad + s.fov_rad * (k / 60.0 - 0.5);
    const Vec2 o(s.x_m, s.y_m), d(std::cos(a), std::sin(a));
    if (std::fabs(d.y()) > 1e-9) best = std::min(best, ((d.y() > 0.0 ? 1.5 : -1.5) - o.y()) / d.y());
    const Vec2 oc = person_m - o;
    const double along = oc.dot(d), h2 = oc.squaredNorm() - along * along;
    if (along > 0.0 && h2 <= 0.0625) best = std::min(best, along - std::sqrt(0.0625 - h2));
  }
  return best <= s.max_range_m ? best : INF;
}

/// Runs @p frames frames of a person walking down that corridor at the robot
/// at 0.5 m/s from @p start_x_m, the front PIR firing while they are within
/// its 3 m; true when the walls ahead-left and ahead-right (zones 1 and 7)
/// end up HUMAN. Zone 0 (the person) must be HUMAN.
bool corridorWallsHuman(const FusionParams& params, double start_x_m, int frames)
{
  const RobotConfig robot = RobotConfig::reference();
  FusionCycle cycle(params, robot);
  FusionOutput out;
  for (int k = 0; k < frames; ++k)
  {
    SensorFrame f = emptyFrame(k * PERIOD_S);
    const Vec2 person(start_x_m - 0.5 * k * PERIOD_S, 0.0);
    for (std::size_t i = 0; i < robot.sonars.size(); ++i) f.sonar_range_m[i] = corridorRange(robot.sonars[i], person);
    f.pir_triggered[0] = person.x() - 0.25 <= 3.0;
    cycle.fuse(f, out);
  }
  EXPECT_TRUE(std::isfinite(out.perception.zones[1].range_m));  // the walls are seen ahead-left and -right
  EXPECT_TRUE(std::isfinite(out.perception.zones[7].range_m));
  EXPECT_EQ(out.perception.zones[0].decision, ZoneClass::HUMAN);
  const bool left = out.perception.zones[1].decision == ZoneClass::HUMAN;
  const bool right = out.perception.zones[7].decision == ZoneClass::HUMAN;
  EXPECT_EQ(left, right);
  return left && right;
}

// A person 2.8 m ahead in a 3 m corridor triggers the front PIR, whose
// 100 deg view also holds the walls at +-45 deg. With planar_tolerance_m
// the walls (three neighbouring echoes one straight wall explains) get none
// of the PIR's evidence: only the person's zone is HUMAN. Without it the
// walls ahead-left and ahead-right are HUMAN too.
TEST(Unit, FusionCycleWallsBesideAPersonAreNotHuman)
{
  FusionParams params;
  EXPECT_TRUE(corridorWallsHuman(params, 3.0, 20));  // what the option is for
  params.pir.planar_tolerance_m = 0.05;
  EXPECT_FALSE(corridorWallsHuman(params, 3.0, 20));
}

// The same corridor, the person walking in from beyond the sonars' and the
// PIR's 3 m: with new_echo_margin_s the walls, seen long before the PIR
// began to fire, get none of its evidence; the person's echo, which began
// with it, does.
TEST(Unit, FusionCyclePirEvidenceGoesToTheEchoThatCameWithIt)
{
  FusionParams params;
  EXPECT_TRUE(corridorWallsHuman(params, 4.5, 80));
  params.pir.new_echo_margin_s = 1.0;
  EXPECT_FALSE(corridorWallsHuman(params, 4.5, 80));
}

/// A person ahead-left (zone 1, 1.5 m) whom only the left PIR sees for 2 s,
/// then the front PIR too, whose view also holds a box ahead-right (zone 7,
/// 1.0 m, one echo: no wall test can explain it). Both echoes are older than
/// the front PIR's firing. Returns zone 7's decision at the end; zone 1 must
/// be HUMAN.
ZoneClass boxBesideAKnownPerson(const FusionParams& params)
{
  FusionCycle cycle(params, RobotConfig::reference());
  FusionOutput out;
  for (int k = 0; k < 80; ++k)  // 4 s
  {
    SensorFrame f = emptyFrame(k * PERIOD_S);
    f.sonar_range_m[1] = 1.5;
    f.sonar_range_m[7] = 1.0;
    f.pir_triggered[1] = true;
    f.pir_triggered[0] = k >= 40;
    cycle.fuse(f, out);
    if (k == 39)
    {
      EXPECT_EQ(out.perception.zones[7].decision, ZoneClass::OBJECT);
    }
  }
  EXPECT_EQ(out.perception.zones[1].decision, ZoneClass::HUMAN);
  return out.perception.zones[7].decision;
}

// With explain_by_known_human the person the left PIR already found explains
// the front PIR's firing: the box beside them stays an object. Without it the
// box gets the front PIR's evidence and becomes HUMAN (the new-echo rule
// alone cannot help: neither echo came with the firing).
TEST(Unit, FusionCycleAKnownPersonExplainsAPirFiring)
{
  FusionParams params;
  params.pir.new_echo_margin_s = 0.5;
  EXPECT_EQ(boxBesideAKnownPerson(params), ZoneClass::HUMAN);  // what the option is for
  params.pir.explain_by_known_human = true;
  EXPECT_EQ(boxBesideAKnownPerson(params), ZoneClass::OBJECT);
}

// A second person who walks into the front PIR's view while it already sees
// the first one still gets its evidence: their echo began after the firing
// did, which the new-echo rule counts as new.
TEST(Unit, FusionCycleAKnownPersonDoesNotHideASecondOne)
{
  FusionParams params;
  params.pir.new_echo_margin_s = 0.5;
  params.pir.explain_by_known_human = true;
  FusionCycle cycle(params, RobotConfig::reference());
  FusionOutput out;
  for (int k = 0; k < 80; ++k)  // 4 s
  {
    SensorFrame f = emptyFrame(k * PERIOD_S);
    f.sonar_range_m[1] = 1.5;                     // the first person, ahead-left
    if (k >= 40) f.sonar_range_m[7] = 2.0;        // a second one walks in ahead-right
    f.pir_triggered[0] = true;
    cycle.fuse(f, out);
  }
  EXPECT_EQ(out.perception.zones[1].decision, ZoneClass::HUMAN);
  EXPECT_EQ(out.perception.zones[7].decision, ZoneClass::HUMAN);
}

// A heat source in front of PIR 0: it fires every frame while sonar 0 sees
// the zone free. The contradiction must never become a confident human.
TEST(Unit, FusionCycleHeatSourceIsNeverAConfidentHuman)
{
  for (TemporalMode mode : {TemporalMode::DISCOUNTED_MEMORY, TemporalMode::PER_FRAME})
  {
    for (CombinationRule rule : {CombinationRule::DEMPSTER, CombinationRule::YAGER})
    {
      FusionParams params = withMode(mode);
      params.rule = rule;
      FusionCycle cycle(params, RobotConfig::reference());
      FusionOutput out;
      for (int k = 0; k < 400; ++k)  // 20 s
      {
        SensorFrame f = emptyFrame(k * PERIOD_S);
        f.pir_triggered[0] = true;
        cycle.fuse(f, out);
        const ZoneReport& z = out.perception.zones[0];
        EXPECT_NE(z.decision, ZoneClass::HUMAN) << toString(mode) << " " << toString(rule) << " frame " << k;
        EXPECT_GE(z.conflict, params.decision.conflict_threshold);  // the conflict is reported
      }
      EXPECT_FALSE(out.perception.nearest_human.valid);
      if (mode == TemporalMode::DISCOUNTED_MEMORY)
      {
        // Repeated contradiction does not pile up: the memory stays near ignorance.
        EXPECT_LT(out.perception.zones[0].belief_human, params.decision.human_threshold);
        EXPECT_LT(out.perception.zones[0].p_human, params.decision.human_threshold);
      }
    }
  }
}

TEST(Unit, FusionCycleMemoryBridgesMissedPirFrames)
{
  // The paper's PIR misses ~10 %: every tenth frame is silent.
  for (TemporalMode mode : {TemporalMode::DISCOUNTED_MEMORY, TemporalMode::PER_FRAME})
  {
    FusionCycle cycle(withMode(mode), RobotConfig::reference());
    int human_frames = 0;
    for (int k = 0; k < 100; ++k)
    {
      SensorFrame f = emptyFrame(k * PERIOD_S);
      f.sonar_range_m[0] = 1.0;
      f.pir_triggered[0] = (k % 10) != 9;
      human_frames += cycle.fuse(f).perception.zones[0].decision == ZoneClass::HUMAN ? 1 : 0;
    }
    if (mode == TemporalMode::DISCOUNTED_MEMORY)
    {
      EXPECT_EQ(human_frames, 100);
    }
    else
    {
      EXPECT_EQ(human_frames, 90);  // the paper's cycle drops the person on every miss
    }
  }
}

TEST(Unit, FusionCycleDetectsPersonArrivingInFrontOfAKnownObject)
{
  FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  FusionOutput out;
  int k = 0;
  for (; k < 100; ++k)  // 5 s of a wall at 1.2 m in zone 2
  {
    SensorFrame f = emptyFrame(k * PERIOD_S);
    f.sonar_range_m[2] = 1.0;
    cycle.fuse(f, out);
  }
  ASSERT_EQ(out.perception.zones[2].decision, ZoneClass::OBJECT);
  int frames_to_human = 0;
  for (; frames_to_human < 10; ++frames_to_human, ++k)
  {
    SensorFrame f = emptyFrame(k * PERIOD_S);
    f.sonar_range_m[2] = 0.7;
    f.pir_triggered[1] = true;
    cycle.fuse(f, out);
    if (out.perception.zones[2].decision == ZoneClass::HUMAN) break;
  }
  EXPECT_LE(frames_to_human, 2);  // within 0.15 s
}

TEST(Unit, FusionCycleStampGoingBackwardsResetsMemory)
{
  FusionCycle cycle(FusionParams{}, RobotConfig::reference());
  for (int k = 0; k < 10; ++k) cycle.fuse(emptyFrame(10.0 + k * PERIOD_S));
  const FusionOutput out = cycle.fuse(emptyFrame(1.0));
  EXPECT_TRUE(out.diagnostics.valid);
  EXPECT_TRUE(out.diagnostics.memory_reset);
  EXPECT_FALSE(out.diagnostics.describe().empty());
  EXPECT_TRUE(out.perception.trusted);
}

// Two PIRs at the origin seeing everything, with categorical evidence: one
// triggered (m(H) = 1), one silent (m({O, F}) = 1): H ∩ {O, F} = empty, K = 1.
TEST(Unit, FusionCycleTotalConflictIsReportedAndUntrusted)
{
  RobotConfig robot = RobotConfig::reference();
  robot.pirs.resize(2);
  for (PirConfig& p : robot.pirs)
  {
    p.x_m = p.y_m = 0.0;
    p.fov_rad = 2.0 * PI;
    p.max_range_m = 10.0;
  }
  FusionParams params;
  params.pir.reliability = 1.0;
  params.pir.triggered_human_mass = 1.0;
  params.pir.silent_not_human_mass = 1.0;
  FusionCycle cycle(params, robot);
  SensorFrame f = emptyFrame(0.0);
  f.pir_triggered = {true, false};
  const FusionOutput out = cycle.fuse(f);
  ASSERT_TRUE(out.diagnostics.valid);
  EXPECT_EQ(out.diagnostics.total_conflict_zones, 8);
  EXPECT_FALSE(out.perception.trusted);
  for (std::size_t z = 0; z < 8; ++z)
  {
    EXPECT_TRUE(out.zones[z].total_conflict);
    EXPECT_NEAR(out.zones[z].frame_conflict, 1.0, EXACT);
    EXPECT_EQ(out.perception.zones[z].decision, ZoneClass::UNKNOWN);
    EXPECT_TRUE(finiteMasses(out.zones[z].mass));
    EXPECT_TRUE(std::isfinite(out.perception.zones[z].p_human));
  }
}

TEST(Unit, FusionCycleSurvivesRandomGarbageFrames)
{
  std::mt19937 rng(SEED);
  std::uniform_real_distribution<double> range(-1.0, 4.0);
  std::uniform_int_distribution<int> pick(0, 9);
  for (CombinationRule rule : {CombinationRule::DEMPSTER, CombinationRule::YAGER})
  {
    FusionParams params;
    params.rule = rule;
    FusionCycle cycle(params, RobotConfig::reference());
    double t = 0.0;
    FusionOutput out;
    for (int k = 0; k < 2000; ++k)
    {
      SensorFrame f = emptyFrame(t);
      for (double& r : f.sonar_range_m)
      {
        const int c = pick(rng);
        r = c == 0 ? std::nan("") : (c == 1 ? INF : range(rng));
      }
      for (std::size_t j = 0; j < 4; ++j) f.pir_triggered[j] = pick(rng) < 3;
      t += pick(rng) == 0 ? -0.3 : 0.01 * pick(rng);  // jitter, repeats and steps back
      cycle.fuse(f, out);
      ASSERT_TRUE(out.diagnostics.valid);
      for (std::size_t z = 0; z < 8; ++z)
      {
        ASSERT_TRUE(finiteMasses(out.zones[z].mass)) << "frame " << k << " zone " << z;
        ASSERT_TRUE(finiteMasses(out.zones[z].frame_mass));
        const ZoneReport& r = out.perception.zones[z];
        ASSERT_GE(r.p_human, 0.0);
        ASSERT_LE(r.p_human, 1.0 + PROPERTY);
        ASSERT_GE(r.conflict, 0.0);
        ASSERT_LE(r.conflict, 1.0);
        if (r.decision == ZoneClass::HUMAN)
        {
          ASSERT_TRUE(out.perception.nearest_human.valid);
        }
      }
      if (out.perception.nearest_human.valid)
      {
        ASSERT_TRUE(std::isfinite(out.perception.nearest_human.range_m));
      }
    }
  }
}

}  // namespace
}  // namespace hfr::evidence
