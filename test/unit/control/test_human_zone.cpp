// Eq. (2)-(5): the worst-case human-zone radius and its validation.
#include "human_friendly_robot/control/human_zone.h"
#include "human_friendly_robot/control/vpf_params.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hfr::control;

namespace {

constexpr double EQ_TOL = 1e-9;     // closed-form values
constexpr double PAPER_TOL = 0.005; // the paper reports "30 cm"

bool contains(const std::vector<std::string>& v, const std::string& needle)
{
  for (const std::string& s : v)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(HumanZone, DefaultsReproduceThePapers30cm)
{
  const HumanZoneModel m = computeHumanZone(HumanZoneParams(), 0.20, 0.5, 1.0);
  EXPECT_NEAR(m.accel_time_s, 0.5, EQ_TOL);      // t_a = 0.5 / 1.0
  EXPECT_NEAR(m.sidestep_m, 0.6, EQ_TOL);        // r + r_h = 0.2 + 0.4
  // eq. 4: 0.5 (dt_1 - 0.5) + 0.5 * 1.0 * 0.5^2 = 0.6  ->  dt_1 = 1.45 s
  EXPECT_NEAR(m.avoidance_time_s, 1.45, EQ_TOL);
  EXPECT_NEAR(m.human_travel_m, 0.174, EQ_TOL);  // 0.12 * 1.45
  EXPECT_NEAR(m.robot_travel_m, 0.125, EQ_TOL);  // 0.5^2 / (2 * 1.0)
  EXPECT_NEAR(m.radius_m, 0.299, EQ_TOL);        // eq. 5
  EXPECT_NEAR(m.radius_m, 0.30, PAPER_TOL);
  EXPECT_NEAR(HumanZoneParams().zone.radius_m, 0.30, EQ_TOL);
  EXPECT_NEAR(HumanZoneParams().human_active_radius_m, 0.4, EQ_TOL);  // eq. 2
}

TEST(HumanZone, ModelTermsFollowTheirInputs)
{
  HumanZoneParams p;
  p.human_speed_m_s = 1.6;  // ISO 13855
  EXPECT_NEAR(computeHumanZone(p, 0.20, 0.5, 1.0).radius_m, 1.6 * 1.45 + 0.125, EQ_TOL);
  p = HumanZoneParams();
  p.reaction_time_s = 0.1;  // dt_1 = 1.55; robot travel 0.5 * 0.1 + 0.125
  const HumanZoneModel m = computeHumanZone(p, 0.20, 0.5, 1.0);
  EXPECT_NEAR(m.avoidance_time_s, 1.55, EQ_TOL);
  EXPECT_NEAR(m.radius_m, 0.12 * 1.55 + 0.175, EQ_TOL);
  // a sidestep that ends before reaching V_mr: dt_1 = sqrt(2 * 0.6 / 0.5)
  const HumanZoneModel slow = computeHumanZone(HumanZoneParams(), 0.20, 5.0, 0.5);
  EXPECT_NEAR(slow.avoidance_time_s, std::sqrt(2.4), EQ_TOL);
}

TEST(HumanZone, InvalidInputsGiveNaN)
{
  EXPECT_TRUE(std::isnan(computeHumanZone(HumanZoneParams(), 0.0, 0.5, 1.0).radius_m));
  EXPECT_TRUE(std::isnan(computeHumanZone(HumanZoneParams(), 0.2, std::nan(""), 1.0).radius_m));
  EXPECT_TRUE(std::isnan(computeHumanZone(HumanZoneParams(), 0.2, 0.5, -1.0).avoidance_time_s));
}

TEST(HumanZone, DefaultsAreValidForTheReferenceRobot)
{
  const std::vector<std::string> problems = VpfParams().validate(hfr::RobotConfig::reference());
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
}

TEST(HumanZone, ZoneSmallerThanWorstCaseIsAnErrorWithBothNumbers)
{
  VpfParams p;
  p.human_zone.zone.radius_m = 0.25;
  const std::vector<std::string> problems = p.validate(hfr::RobotConfig::reference());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(contains(problems, "0.250 m")) << problems.front();
  EXPECT_TRUE(contains(problems, "0.299 m")) << problems.front();
}

TEST(HumanZone, FasterRobotNeedsALargerZone)
{
  VpfParams p;
  p.limits.max_speed_m_s = 0.6;  // t_a 0.6, dt_1 1.3, r_0 = 0.12 * 1.3 + 0.18 = 0.336
  EXPECT_NEAR(p.humanZoneModel(hfr::RobotConfig::reference()).radius_m, 0.336, EQ_TOL);
  EXPECT_TRUE(contains(p.validate(hfr::RobotConfig::reference()), "0.336 m"));
  p.human_zone.zone.radius_m = 0.34;
  EXPECT_TRUE(p.validate(hfr::RobotConfig::reference()).empty());
  // and a speed beyond the drive's 0.6 m/s is refused
  p.limits.max_speed_m_s = 0.7;
  p.human_zone.zone.radius_m = 1.0;
  EXPECT_TRUE(contains(p.validate(hfr::RobotConfig::reference()), "wheel-speed limit"));
}

TEST(HumanZone, ParamsValidateEveryProblem)
{
  HumanZoneParams p;
  p.human_active_radius_m = 0.0;
  p.human_speed_m_s = -1.0;
  p.reaction_time_s = std::nan("");
  p.zone.radius_m = -0.1;
  EXPECT_EQ(p.validate().size(), 4u);
}
