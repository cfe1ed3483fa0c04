// Walker prediction: the tracker of HUMAN echoes and the choice of a command
// that stays clear of where the walkers are going.
#include "human_friendly_robot/control/walker_prediction.h"

#include "control_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hfr::control {
namespace {

using test::eightZones;
using test::put;

constexpr double BODY_M = 0.25;  // PredictionParams::body_radius_m's default

/// The HUMAN echo of a person whose body centre is at @p centre (base_link):
/// their nearest surface, seen from the robot's centre.
void seePerson(Perception& p, const Vec2& centre, bool arrived = true)
{
  const Vec2 echo = centre - BODY_M * centre.normalized();
  put(p, ZoneClass::HUMAN, echo.norm(), std::atan2(echo.y(), echo.x()));
  for (ZoneReport& z : p.zones)
    if (z.decision == ZoneClass::HUMAN) z.arrived = arrived;
}

// The defaults: 0.5 m/s, 1.5 rad/s, 1 m/s^2 either way, 4 rad/s^2.
const LimitParams LIMITS;
const double RADIUS_M = test::robot().radius_m;

TEST(PredictionParams, DefaultsAreValidAndBadValuesAreNamed)
{
  EXPECT_TRUE(PredictionParams{}.validate().empty());
  PredictionParams p;
  p.alpha = 0.0;
  p.step_s = 4.0;  // longer than the horizon
  p.speed_samples = 1;
  p.body_radius_m = std::nan("");
  p.standing_range_m = -0.1;
  p.standing_max_fit_cost = -1.0;
  p.standing_fit_window_s = 3.5;  // more than is kept
  p.standing_horizon_s = 5.0;  // longer than the horizon
  p.standing_leave_m = INFINITY;
  p.standing_stop_cost = -1.0;
  p.max_reverse_speed_m_s = -0.1;
  p.reverse_samples = 0;
  EXPECT_EQ(p.validate(), (std::vector<std::string>{
                              "alpha must be in (0, 1]",
                              "body_radius_m must be >= 0 m",
                              "step_s must be in (0, horizon_s]",
                              "speed_samples must be in [2, 50]",
                              "max_reverse_speed_m_s must be in [0, 2] m/s",
                              "reverse_samples must be in [1, 50]",
                              "standing_range_m must be >= 0 m (0 = off)",
                              "standing_max_fit_cost must be >= 0 (squared sigmas per echo)",
                              "standing_fit_window_s must be in (0, 3] s (EchoHistory::KEEP_S)",
                              "standing_horizon_s must be in (0, horizon_s]",
                              "standing_leave_m must be >= 0 m",
                              "standing_stop_cost must be >= 0",
                          }));
}

TEST(PredictionParams, TheFitsValuesAreChecked)
{
  PredictionParams p;
  p.fit_min_s = 4.0;  // longer than the window
  p.range_sigma_m = 0.0;
  p.max_fit_rms_m = std::nan("");
  p.fit_trim_sigma = -1.0;
  p.restart_keep_s = 3.5;  // longer than the window
  p.restart_believed_s = -1.0;
  EXPECT_EQ(p.validate(), (std::vector<std::string>{
                              "fit_min_s must be in [0, fit_window_s]",
                              "range_sigma_m must be > 0 m",
                              "max_fit_rms_m must be > 0 m",
                              "fit_trim_sigma must be >= 0",
                              "restart_keep_s must be in [0, fit_window_s]",
                              "restart_believed_s must be >= 0 s",
                          }));
}

TEST(WalkerTracker, LearnsAWalkersVelocityFromPointEchoes)
{
  // No sonars: every echo is a point. A person walks across in front of a
  // robot standing at the odom origin, 1.5 m ahead, at 0.6 m/s to the left.
  WalkerTracker tracker(PredictionParams{}, {});
  for (int k = 0; k <= 60; ++k)
  {
    const double t = k * test::DT_S;
    Perception p = eightZones(t);
    seePerson(p, Vec2(1.5, -0.9 + 0.6 * t));
    tracker.update(Pose2{}, p, t);
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const WalkerTrack& w = tracker.tracks()[0];
  EXPECT_TRUE(tracker.confident(w));
  // The centre, not the echo: 0.25 m behind it.
  EXPECT_NEAR(w.position_m.x(), 1.5, 0.05);
  EXPECT_NEAR(w.position_m.y(), -0.9 + 0.6 * 3.0, 0.05);
  EXPECT_NEAR(w.velocity_m_s.x(), 0.0, 0.05);
  EXPECT_NEAR(w.velocity_m_s.y(), 0.6, 0.05);
}

TEST(WalkerTracker, FollowsInOdomWhileTheRobotMoves)
{
  // A person standing at odom (3, 0) seen from a robot driving at 0.5 m/s
  // toward them: a standing track, not a walker coming at the robot.
  WalkerTracker tracker(PredictionParams{}, {});
  for (int k = 0; k <= 40; ++k)
  {
    const double t = k * test::DT_S;
    const Pose2 pose{0.5 * t, 0.0, 0.0};
    Perception p = eightZones(t);
    seePerson(p, pose.toLocal(Vec2(3.0, 0.0)));
    tracker.update(pose, p, t);
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_NEAR(tracker.tracks()[0].position_m.x(), 3.0, 1e-6);
  EXPECT_LT(tracker.tracks()[0].velocity_m_s.norm(), 1e-6);
}

TEST(WalkerTracker, WithArrivedOnlyIgnoresWallsAndWhatWasNeverSeenFree)
{
  PredictionParams params;
  params.arrived_only = true;
  WalkerTracker tracker(params, {});
  Perception p = eightZones(0.0);
  seePerson(p, Vec2(1.5, 0.0), /*arrived=*/false);  // fusion never saw that place free: a wall
  tracker.update(Pose2{}, p, 0.0);
  EXPECT_TRUE(tracker.tracks().empty());
  p = eightZones(0.05);
  seePerson(p, Vec2(1.5, 0.0));
  p.zones[0].planar = true;  // on a line with its neighbours
  tracker.update(Pose2{}, p, 0.05);
  EXPECT_TRUE(tracker.tracks().empty());
  p.zones[0].planar = false;
  p.zones[0].decision = ZoneClass::OBJECT;
  tracker.update(Pose2{}, p, 0.1);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(WalkerTracker, ByDefaultTakesEveryHumanEchoOffWallLines)
{
  const PredictionParams params;
  ASSERT_FALSE(params.arrived_only);
  WalkerTracker tracker(params, {});
  Perception p = eightZones(0.0);
  seePerson(p, Vec2(1.5, 0.0), /*arrived=*/false);
  tracker.update(Pose2{}, p, 0.0);
  EXPECT_EQ(tracker.tracks().size(), 1u);
  p = eightZones(0.05);
  seePerson(p, Vec2(1.5, 0.0), /*arrived=*/false);
  p.zones[0].planar = true;  // a wall line still is not a person
  WalkerTracker walls(params, {});
  walls.update(Pose2{}, p, 0.05);
  EXPECT_TRUE(walls.tracks().empty());
}

TEST(WalkerTracker, AnEchoOnASonarAxisIsAnywhereAcrossItsCone)
{
  // alpha 1, beta 0: the track jumps to the measurement, keeps no velocity.
  PredictionParams params;
  params.alpha = 1.0;
  params.beta = 0.0;
  params.gate_m = 2.0;
  params.fit_window_s = 0.0;
  const RobotConfig& robot = test::robot();
  WalkerTracker tracker(params, robot.sonars);
  // Sonar 1 (axis 45 deg) sees someone at 1.3 m from the robot's centre...
  Perception p = eightZones(0.0);
  put(p, ZoneClass::HUMAN, 1.3, PI / 4.0);
  p.zones[1].arrived = true;
  tracker.update(Pose2{}, p, 0.0);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_NEAR(std::atan2(tracker.tracks()[0].position_m.y(), tracker.tracks()[0].position_m.x()), PI / 4.0, 1e-9);
  // ... then sonar 0 (axis 0, +-15 deg) at the same range: they are at its
  // cone's edge nearest to where they were, not on its axis.
  p = eightZones(0.05);
  put(p, ZoneClass::HUMAN, 1.3, 0.0);
  p.zones[0].arrived = true;
  tracker.update(Pose2{}, p, 0.05);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const SonarConfig& s0 = robot.sonars[0];
  const double range = 1.3 - s0.x_m + BODY_M;  // from the sonar to the body's centre
  const double edge = 0.5 * s0.fov_rad + std::asin(BODY_M / range);  // the centre may be beyond the edge
  const Vec2 on_edge = Vec2(s0.x_m, s0.y_m) + range * Vec2(std::cos(edge), std::sin(edge));
  EXPECT_NEAR((tracker.tracks()[0].position_m - on_edge).norm(), 0.0, 1e-9);
}

/// What fusion reports of a body of radius BODY_M centred at @p centre
/// (base_link) when the sonars measure as a cone does: the range to the
/// body's nearest point inside the cone (beyond the edge, on the edge ray),
/// on the sonar's axis, in the zone of that bearing.
Perception coneView(const Vec2& centre, double stamp_s)
{
  Perception p = eightZones(stamp_s);
  for (const SonarConfig& s : test::robot().sonars)
  {
    const Vec2 origin(s.x_m, s.y_m), rel = centre - origin;
    const double dist = rel.norm();
    const double delta = std::fabs(angleDiff(std::atan2(rel.y(), rel.x()), s.yaw_rad)) - 0.5 * s.fov_rad;
    double range = dist - BODY_M;
    if (delta > 0.0)
    {
      const double side = dist * std::sin(delta);
      if (side >= BODY_M) continue;  // the body is outside the cone
      range = dist * std::cos(delta) - std::sqrt(BODY_M * BODY_M - side * side);
    }
    const Vec2 echo = origin + range * Vec2(std::cos(s.yaw_rad), std::sin(s.yaw_rad));
    put(p, ZoneClass::HUMAN, echo.norm(), std::atan2(echo.y(), echo.x()));
  }
  for (ZoneReport& z : p.zones) z.arrived = z.decision == ZoneClass::HUMAN;
  return p;
}

/// A tracker with @p params that saw coneView() of a body at @p centre(k, t)
/// every frame k, at t = k DT_S, from t = 0 to @p last_s.
template <class Path>
WalkerTracker follow(const PredictionParams& params, Path centre, double last_s)
{
  WalkerTracker tracker(params, test::robot().sonars);
  for (int k = 0; k * test::DT_S <= last_s + 1e-9; ++k)
  {
    const double t = k * test::DT_S;
    tracker.update(Pose2{}, coneView(centre(k, t), t), t);
  }
  return tracker;
}

TEST(WalkerTracker, AWindowFitFindsTheVelocityAcrossTheLineOfSight)
{
  // A person walks across in front of the robot, 1.5 m ahead, at 0.6 m/s:
  // the echo stays on one sonar's axis, then jumps to the next one's. The
  // jumps are the same person (the track continues) and tell the velocity.
  auto track = [](double fit_window_s) {
    PredictionParams params;
    params.fit_window_s = fit_window_s;
    const WalkerTracker tracker = follow(params, [](int, double t) { return Vec2(1.5, -1.2 + 0.6 * t); }, 4.0);
    EXPECT_EQ(tracker.tracks().size(), 1u);
    EXPECT_EQ(tracker.tracks().empty() ? -1.0 : tracker.tracks()[0].first_s, 0.0);
    return tracker.tracks().empty() ? Vec2(INFINITY, INFINITY) : tracker.tracks()[0].velocity_m_s;
  };
  const Vec2 filtered = track(0.0), fitted = track(3.0);
  const Vec2 truth(0.0, 0.6);
  EXPECT_LT((fitted - truth).norm(), 0.01) << fitted.transpose();
  EXPECT_LT((fitted - truth).norm(), (filtered - truth).norm()) << filtered.transpose();
}

TEST(WalkerTracker, AYoungTrackKnowsTheVelocityAcrossFromHowTheRangesChange)
{
  // Someone walks across 1.6 m ahead at 0.8 m/s, first in sonar 7's cone,
  // then across its edge into sonar 0's. After 1 s the echo has moved from
  // one axis to the other once; how the range grew at the edge and curved
  // inside the cones tells where the body is and how fast it walks across.
  const Vec2 start(1.6, -0.9), velocity(0.0, 0.8);
  const double end_s = 1.0;
  const WalkerTracker tracker =
      follow(PredictionParams{}, [&](int, double t) -> Vec2 { return start + t * velocity; }, end_s);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const WalkerTrack& w = tracker.tracks()[0];
  EXPECT_TRUE(tracker.confident(w)) << w.fit_rms_m;
  EXPECT_LT((w.velocity_m_s - velocity).norm(), 0.05) << w.velocity_m_s.transpose();
  EXPECT_LT((w.position_m - (start + end_s * velocity)).norm(), 0.05) << w.position_m.transpose();
  EXPECT_LT(w.fit_rms_m, 0.005);
}

TEST(WalkerTracker, ATrackTheFitDoesNotExplainIsNotBelieved)
{
  // Ranges that jump by 0.2 m every frame in one cone: within the gate, so
  // one track, but no single body walking at constant velocity.
  auto track = [](double max_fit_rms_m) {
    PredictionParams params;
    params.max_fit_rms_m = max_fit_rms_m;
    params.fit_trim_sigma = 0.0;  // the gate alone
    const WalkerTracker tracker = follow(params, [](int k, double) { return Vec2(1.6 + 0.2 * (k % 2), 0.0); }, 1.5);
    EXPECT_EQ(tracker.tracks().size(), 1u);
    return tracker.tracks().empty() ? WalkerTrack{} : tracker.tracks()[0];
  };
  const WalkerTrack jumping = track(PredictionParams{}.max_fit_rms_m);
  EXPECT_GT(jumping.fit_rms_m, 0.05);
  EXPECT_FALSE(WalkerTracker(PredictionParams{}, test::robot().sonars).confident(jumping));
  PredictionParams lax;
  lax.max_fit_rms_m = 1.0;
  EXPECT_TRUE(WalkerTracker(lax, test::robot().sonars).confident(track(lax.max_fit_rms_m)));
}

TEST(WalkerTracker, AnEchoOfSomethingElseLeavesTheTrack)
{
  // The young track's walk, but every fourth frame the cone that sees the
  // person reports something 0.25 m nearer (within the gate): a wall beside
  // them, a neighbour. Fitted by least squares, the walk is not believed;
  // fitted robustly (fit_trim_sigma), it is, and well estimated.
  const Vec2 start(1.6, -0.9), velocity(0.0, 0.8);
  const double end_s = 1.5;
  auto track = [&](double fit_trim_sigma) {
    PredictionParams params;
    params.fit_trim_sigma = fit_trim_sigma;
    WalkerTracker tracker(params, test::robot().sonars);
    for (int k = 0; k * test::DT_S <= end_s + 1e-9; ++k)
    {
      const double t = k * test::DT_S;
      Perception p = coneView(start + t * velocity, t);
      if (k % 4 == 3)
        for (ZoneReport& z : p.zones)
          if (z.decision == ZoneClass::HUMAN) z.range_m -= 0.25;
      tracker.update(Pose2{}, p, t);
    }
    EXPECT_EQ(tracker.tracks().size(), 1u);
    return std::make_pair(tracker, tracker.tracks().empty() ? WalkerTrack{} : tracker.tracks()[0]);
  };
  const auto [kept_all, all] = track(0.0);
  EXPECT_FALSE(kept_all.confident(all)) << all.fit_rms_m;
  const auto [trimmed, w] = track(PredictionParams{}.fit_trim_sigma);
  EXPECT_TRUE(trimmed.confident(w)) << w.fit_rms_m;
  EXPECT_LT((w.velocity_m_s - velocity).norm(), 0.05) << w.velocity_m_s.transpose();
  EXPECT_LT((w.position_m - (start + end_s * velocity)).norm(), 0.05) << w.position_m.transpose();
  EXPECT_LT(w.fit_rms_m, 0.01);
}

TEST(WalkerTracker, AfterATurnABelievedTrackRestartsFromItsLastEchoes)
{
  // Someone walks across 1.5 m ahead at 0.6 m/s for 3 s, then turns back.
  // 1.5 s later the 3 s fit, across both walks, makes them stand (and is
  // not believed); with restart_keep_s the track dropped the ranges before
  // its last 1 s when it stopped fitting and walks the new way, at 0.42 m/s
  // (that 1 s began before the turn).
  const double turn_s = 3.0, end_s = 4.5;
  auto centre = [&](int, double t) {
    return Vec2(1.5, -0.9 + 0.6 * std::min(t, turn_s) - 0.6 * std::max(0.0, t - turn_s));
  };
  const Vec2 back(0.0, -1.0);
  auto track = [&](double restart_keep_s, double restart_believed_s) {
    PredictionParams params;
    params.restart_keep_s = restart_keep_s;
    params.restart_believed_s = restart_believed_s;
    const WalkerTracker tracker = follow(params, centre, end_s);
    EXPECT_EQ(tracker.tracks().size(), 1u);
    const WalkerTrack w = tracker.tracks().empty() ? WalkerTrack{} : tracker.tracks()[0];
    return std::make_pair(tracker.confident(w) && w.velocity_m_s.dot(back) > 0.3, w);
  };
  const auto [kept, w_kept] = track(0.0, 1.0);
  EXPECT_FALSE(kept) << w_kept.velocity_m_s.transpose() << ", rms " << w_kept.fit_rms_m;
  const auto [restarted, w] = track(1.0, 1.0);
  EXPECT_TRUE(restarted) << w.velocity_m_s.transpose() << ", rms " << w.fit_rms_m;
  EXPECT_TRUE(w.was_believed);
  // Believed for less than restart_believed_s (here: never long enough), it is not restarted.
  const auto [brief, w_brief] = track(1.0, 10.0);
  EXPECT_FALSE(brief) << w_brief.velocity_m_s.transpose() << ", rms " << w_brief.fit_rms_m;
  EXPECT_FALSE(w_brief.was_believed);
}

TEST(WalkerTracker, DropsUnseenTracksAndClearsWhenTimeGoesBack)
{
  WalkerTracker tracker(PredictionParams{}, {});
  Perception p = eightZones(0.0);
  seePerson(p, Vec2(1.5, 0.0));
  tracker.update(Pose2{}, p, 1.0);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  tracker.update(Pose2{}, eightZones(1.4), 1.4);  // unseen for 0.4 s <= coast_s 0.5 s
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update(Pose2{}, eightZones(1.6), 1.6);
  EXPECT_TRUE(tracker.tracks().empty());
  tracker.update(Pose2{}, p, 2.0);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  tracker.update(Pose2{}, eightZones(0.5), 0.5);  // a replay
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(PredictClearance, RampsTheRobotAndMovesTheWalkers)
{
  PredictionParams params;  // 3 s horizon in 0.1 s steps
  PredictionScene scene;
  scene.walker_positions = {Vec2(2.0, 0.0)};
  scene.walker_velocities = {Vec2::Zero()};
  // From rest to 0.5 m/s at 1 m/s^2: 0.1 * (0.1 + 0.2 + 0.3 + 0.4 + 26 * 0.5) = 1.4 m in 3 s.
  PredictedClearance c = predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.5, 0.0, scene);
  EXPECT_NEAR(c.walkers_m, 2.0 - 1.4 - 0.2 - BODY_M, 1e-9);
  EXPECT_TRUE(std::isinf(c.statics_m));
  // Standing, with the walker coming at 1 m/s: they walk into the robot.
  scene.walker_velocities = {Vec2(-1.0, 0.0)};
  c = predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.0, 0.0, scene);
  EXPECT_NEAR(c.walkers_m, -0.2 - BODY_M, 1e-9);
}

TEST(PredictClearance, AWalkerWithAPathFollowsItNotItsVelocity)
{
  PredictionParams params;  // 3 s horizon in 0.1 s steps
  PredictionScene scene;
  // Coming at the standing robot at 1 m/s from 2 m, but their path stops
  // 1.0 m short of its centre after 1 s and then holds (beyond its end).
  scene.walker_positions = {Vec2(2.0, 0.0)};
  scene.walker_velocities = {Vec2(-1.0, 0.0)};
  scene.walker_paths = {{}};
  for (int k = 1; k <= 10; ++k) scene.walker_paths[0].push_back(Vec2(2.0 - 0.1 * k, 0.0));
  const PredictedClearance c = predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.0, 0.0, scene);
  EXPECT_NEAR(c.walkers_m, 1.0 - 0.2 - BODY_M, 1e-9);
  // An empty path is constant velocity: they walk into the robot.
  scene.walker_paths = {{}};
  EXPECT_NEAR(predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.0, 0.0, scene).walkers_m, -0.2 - BODY_M, 1e-9);
}

TEST(ChooseCommand, KeepsAClearCommandAndReplacesOneIntoAWalkersPath)
{
  const PredictionParams params;
  PredictionScene scene;
  // Someone 1.5 m ahead and 1.5 m to the right, walking left at 1 m/s: they
  // cross the robot's path when it gets there at 0.5 m/s.
  scene.walker_positions = {Vec2(1.5, -1.5)};
  scene.walker_velocities = {Vec2(0.0, 1.0)};
  const DodgeChoice d = chooseCommand(params, LIMITS, RADIUS_M, 0.5, 0.0, 0.5, 0.0, 0.5, scene);
  EXPECT_TRUE(d.changed);
  EXPECT_GE(d.clearance_m, params.min_clearance_m);
  EXPECT_LE(d.v_m_s, 0.5);
  // Walking away from the robot's path instead: nothing to change.
  scene.walker_velocities = {Vec2(0.0, -1.0)};
  const DodgeChoice keep = chooseCommand(params, LIMITS, RADIUS_M, 0.5, 0.0, 0.5, 0.0, 0.5, scene);
  EXPECT_FALSE(keep.changed);
  EXPECT_EQ(keep.v_m_s, 0.5);
  EXPECT_EQ(keep.omega_rad_s, 0.0);
}

TEST(ChooseCommand, BacksAwayFromAWalkerHeadOnOnlyWhenAllowed)
{
  // Someone 0.9 m ahead walking at the robot at 0.8 m/s, walls 0.45 m to
  // either side: no forward arc keeps 0.35 m from them, backing away does.
  PredictionParams params;
  PredictionScene scene;
  scene.walker_positions = {Vec2(0.9, 0.0)};
  scene.walker_velocities = {Vec2(-0.8, 0.0)};
  for (int k = -10; k <= 10; ++k)
    for (const double side : {-0.45, 0.45}) scene.statics.push_back(Vec2(0.1 * k, side));
  const DodgeChoice forward = chooseCommand(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.3, 0.0, 0.5, scene);
  EXPECT_GE(forward.v_m_s, 0.0);
  EXPECT_LT(forward.clearance_m, params.min_clearance_m);
  params.max_reverse_speed_m_s = 0.6;
  const DodgeChoice back = chooseCommand(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.3, 0.0, 0.5, scene);
  EXPECT_TRUE(back.changed);
  EXPECT_LT(back.v_m_s, 0.0);
  EXPECT_GE(back.v_m_s, -0.6);
  EXPECT_GT(back.clearance_m, forward.clearance_m);
}

TEST(PredictClearance, AStandingBodyCountsOverItsOwnHorizonAndCanBeLeft)
{
  const PredictionParams params;  // 3 s horizon; a standing body's 1 s
  PredictionScene scene;
  scene.standing = {Vec2(2.0, 0.0)};
  // From rest to 0.5 m/s: 0.1 * (0.1 + 0.2 + 0.3 + 0.4 + 6 * 0.5) = 0.4 m in its 1 s (1.4 m in 3 s).
  EXPECT_NEAR(predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.5, 0.0, scene).walkers_m,
              2.0 - 0.4 - 0.2 - BODY_M, 1e-9);
  // 0.15 m from one already: standing there or backing away is clear of it
  // (it may come standing_leave_m nearer), driving at it is not.
  scene.standing = {Vec2(0.6, 0.0)};
  EXPECT_GE(predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.0, 0.0, scene).walkers_m, params.min_clearance_m);
  EXPECT_GE(predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, -0.3, 0.0, scene).walkers_m,
            params.min_clearance_m);
  EXPECT_LT(predictClearance(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.2, 0.0, scene).walkers_m, params.min_clearance_m);
}

TEST(ChooseCommand, GoesRoundAStandingBodyRatherThanWaitForIt)
{
  // The robot stands 0.36 m from something ahead-left, nearer than the
  // berth; its command drives past it. Standing still keeps what it has,
  // but waiting does not make a standing body go away.
  PredictionParams params;
  params.min_clearance_m = 0.5;  // config/vpf.yaml's
  PredictionScene scene;
  scene.standing = {Vec2(0.4, 0.7)};
  const DodgeChoice d = chooseCommand(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.5, 0.0, 0.5, scene);
  EXPECT_TRUE(d.changed);
  EXPECT_GE(d.clearance_m, params.min_clearance_m);
  EXPECT_GT(d.v_m_s, 0.0);
  EXPECT_LT(d.omega_rad_s, 0.0);  // away from it
  params.standing_stop_cost = 0.0;
  const DodgeChoice wait = chooseCommand(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.5, 0.0, 0.5, scene);
  EXPECT_EQ(wait.v_m_s, 0.0);
  EXPECT_EQ(wait.omega_rad_s, 0.0);
}

TEST(ChooseCommand, StaysWithinTheCapAndClearOfStaticEchoes)
{
  const PredictionParams params;
  PredictionScene scene;
  scene.walker_positions = {Vec2(1.5, -1.5)};
  scene.walker_velocities = {Vec2(0.0, 1.0)};
  const DodgeChoice capped = chooseCommand(params, LIMITS, RADIUS_M, 0.5, 0.0, 0.5, 0.0, 0.2, scene);
  EXPECT_LE(capped.v_m_s, 0.2 + 1e-12);
  // Walls all round but behind the robot's start: no candidate is clear of
  // them, so the command stays as it was (the governor deals with walls).
  for (int k = 0; k < 16; ++k)
    scene.statics.push_back(0.3 * Vec2(std::cos(k * PI / 8.0), std::sin(k * PI / 8.0)));
  const DodgeChoice boxed = chooseCommand(params, LIMITS, RADIUS_M, 0.0, 0.0, 0.5, 0.0, 0.5, scene);
  EXPECT_FALSE(boxed.changed);
  EXPECT_EQ(boxed.v_m_s, 0.5);
}

}  // namespace
}  // namespace hfr::control
