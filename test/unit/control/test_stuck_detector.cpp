// Stuck and oscillation detection (Koren & Borenstein 1991 failures).
#include "human_friendly_robot/control/stuck_detector.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hfr::control;

namespace {

constexpr double DT_S = 0.05;  // the fusion period

}  // namespace

TEST(StuckDetector, NoProgressIsDetectedAfterTheWindow)
{
  StuckParams p;
  StuckDetector d(p);
  d.reset(0.0, 3.0);
  double t = 0.0;
  for (; t < p.progress_window_s - DT_S; t += DT_S) ASSERT_EQ(d.update(t, 3.0 - 0.01 * t, 0.0), StuckKind::NONE);
  StuckKind k = StuckKind::NONE;
  for (int i = 0; i < 5 && k == StuckKind::NONE; ++i, t += DT_S) k = d.update(t, 3.0, 0.0);
  EXPECT_EQ(k, StuckKind::NO_PROGRESS);
}

TEST(StuckDetector, SteadyProgressIsNotStuck)
{
  StuckDetector d{StuckParams()};
  d.reset(0.0, 5.0);
  for (double t = 0.0; t < 30.0; t += DT_S) ASSERT_EQ(d.update(t, 5.0 - 0.05 * t, 0.0), StuckKind::NONE) << t;
}

TEST(StuckDetector, FastTurnFlipsAreOscillation)
{
  StuckDetector d{StuckParams()};
  d.reset(0.0, 5.0);
  StuckKind k = StuckKind::NONE;
  double t = 0.0;
  int steps = 0;
  // direction flips every 0.5 s: the 6th flip (at 3.0 s) is inside the 4 s window
  for (; t < 4.0 && k == StuckKind::NONE; t += DT_S, ++steps)
    k = d.update(t, 5.0 - 0.05 * t, ((steps / 10) % 2 == 0) ? 0.5 : -0.5);
  EXPECT_EQ(k, StuckKind::OSCILLATION);
  EXPECT_NEAR(t, 3.05, 1e-6);
}

TEST(StuckDetector, SlowOrTinyTurnsAreNotOscillation)
{
  StuckDetector d{StuckParams()};
  d.reset(0.0, 5.0);
  int steps = 0;
  // flips every 1 s: at most 4-5 in a 4 s window
  for (double t = 0.0; t < 20.0; t += DT_S, ++steps)
    ASSERT_EQ(d.update(t, 5.0 - 0.05 * t, ((steps / 20) % 2 == 0) ? 0.5 : -0.5), StuckKind::NONE) << t;
  d.reset(0.0, 5.0);
  steps = 0;
  // fast flips below oscillation_min_omega_rad_s have no direction
  for (double t = 0.0; t < 10.0; t += DT_S, ++steps)
    ASSERT_EQ(d.update(t, 5.0 - 0.05 * t, (steps % 2 == 0) ? 0.1 : -0.1), StuckKind::NONE) << t;
}

TEST(StuckDetector, DisabledAndTimeResets)
{
  StuckParams off;
  off.enabled = false;
  StuckDetector d(off);
  d.reset(0.0, 1.0);
  EXPECT_EQ(d.update(100.0, 1.0, 0.0), StuckKind::NONE);

  StuckDetector r{StuckParams()};
  r.reset(0.0, 1.0);
  EXPECT_EQ(r.update(7.9, 1.0, 0.0), StuckKind::NONE);
  // time going backwards restarts the window
  EXPECT_EQ(r.update(1.0, 1.0, 0.0), StuckKind::NONE);
  EXPECT_EQ(r.update(8.5, 1.0, 0.0), StuckKind::NONE);
  EXPECT_EQ(r.update(9.1, 1.0, 0.0), StuckKind::NO_PROGRESS);
}

TEST(StuckDetector, ParamsValidateEveryProblem)
{
  EXPECT_TRUE(StuckParams().validate().empty());
  StuckParams p;
  p.oscillation_flips = 1;
  p.progress_window_s = 0.0;
  p.max_escapes = -1;
  p.follow_jump_m = std::nan("");
  EXPECT_EQ(p.validate().size(), 4u);
}
