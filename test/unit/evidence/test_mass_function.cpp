// Mass functions over {human, object, free}: validated construction and the
// measures read from them (Bel, Pl, Q, BetP).
#include "human_friendly_robot/evidence/mass_function.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hfr::evidence {
namespace {

constexpr double EXACT = 1e-12;  // values that are sums of a few exact products

Masses handExample()
{
  // m(H) = 0.5, m({H, O}) = 0.3, m(Theta) = 0.2
  Masses m{};
  m[HUMAN] = 0.5;
  m[OCCUPIED] = 0.3;
  m[THETA] = 0.2;
  return m;
}

TEST(Unit, MassFunctionDefaultIsVacuous)
{
  const MassFunction m;
  EXPECT_NEAR(m.mass(THETA), 1.0, EXACT);
  EXPECT_TRUE(m.isVacuous());
  EXPECT_NEAR(m.belief(HUMAN), 0.0, EXACT);
  EXPECT_NEAR(m.plausibility(HUMAN), 1.0, EXACT);
  EXPECT_NEAR(m.pignistic(HUMAN), 1.0 / 3.0, EXACT);
}

TEST(Unit, MassFunctionCreateAcceptsValidMasses)
{
  MassStatus status = MassStatus::NOT_FINITE;
  const auto m = MassFunction::create(handExample(), &status);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(status, MassStatus::OK);
  EXPECT_NEAR(m->mass(HUMAN), 0.5, EXACT);
  EXPECT_NEAR(m->mass(OCCUPIED), 0.3, EXACT);
  EXPECT_NEAR(m->mass(THETA), 0.2, EXACT);
}

TEST(Unit, MassFunctionCreateRejectsEachKindOfBadInput)
{
  Masses nan_mass = handExample();
  nan_mass[FREE] = std::numeric_limits<double>::quiet_NaN();
  Masses inf_mass = handExample();
  inf_mass[FREE] = std::numeric_limits<double>::infinity();
  Masses negative = handExample();
  negative[HUMAN] = 0.8;
  negative[FREE] = -0.3;
  Masses on_empty = handExample();
  on_empty[HUMAN] = 0.4;
  on_empty[EMPTY] = 0.1;
  Masses short_sum = handExample();
  short_sum[THETA] = 0.1;

  const std::pair<Masses, MassStatus> cases[] = {
      {nan_mass, MassStatus::NOT_FINITE},      {inf_mass, MassStatus::NOT_FINITE},
      {negative, MassStatus::NEGATIVE_MASS},   {on_empty, MassStatus::MASS_ON_EMPTY_SET},
      {short_sum, MassStatus::SUM_NOT_ONE},
  };
  for (const auto& c : cases)
  {
    MassStatus status = MassStatus::OK;
    EXPECT_FALSE(MassFunction::create(c.first, &status).has_value());
    EXPECT_EQ(status, c.second) << toString(status);
    EXPECT_EQ(MassFunction::check(c.first), c.second);
    EXPECT_GT(std::string(toString(status)).size(), 0u);
  }
}

TEST(Unit, MassFunctionCreateRenormalisesWithinTolerance)
{
  Masses m = handExample();
  m[THETA] += 0.5 * MASS_SUM_TOLERANCE;  // rounding noise from a file or a wire
  m[FREE] = -0.1 * MASS_SUM_TOLERANCE;
  const auto f = MassFunction::create(m);
  ASSERT_TRUE(f.has_value());
  double sum = 0.0;
  for (double v : f->masses()) sum += v;
  EXPECT_NEAR(sum, 1.0, EXACT);
  EXPECT_NEAR(f->mass(FREE), 0.0, EXACT);
}

TEST(Unit, MassFunctionBeliefPlausibilityPignisticByHand)
{
  const MassFunction m = *MassFunction::create(handExample());
  // Bel(H) = m(H) = 0.5; Pl(H) = m(H) + m(HO) + m(Theta) = 1.0
  EXPECT_NEAR(m.belief(HUMAN), 0.5, EXACT);
  EXPECT_NEAR(m.plausibility(HUMAN), 1.0, EXACT);
  // BetP(H) = 0.5 + 0.3 / 2 + 0.2 / 3 = 0.716667
  EXPECT_NEAR(m.pignistic(HUMAN), 0.5 + 0.15 + 0.2 / 3.0, EXACT);
  // BetP(O) = 0.3 / 2 + 0.2 / 3; BetP(F) = 0.2 / 3
  EXPECT_NEAR(m.pignistic(OBJECT), 0.15 + 0.2 / 3.0, EXACT);
  EXPECT_NEAR(m.pignistic(FREE), 0.2 / 3.0, EXACT);
  // Bel({H, O}) = 0.8; Pl(F) = m(Theta) = 0.2; Q(O) = m(HO) + m(Theta) = 0.5
  EXPECT_NEAR(m.belief(OCCUPIED), 0.8, EXACT);
  EXPECT_NEAR(m.plausibility(FREE), 0.2, EXACT);
  EXPECT_NEAR(m.commonality(OBJECT), 0.5, EXACT);
  // Edges: the empty set and the whole frame.
  EXPECT_NEAR(m.belief(EMPTY), 0.0, EXACT);
  EXPECT_NEAR(m.plausibility(EMPTY), 0.0, EXACT);
  EXPECT_NEAR(m.pignistic(EMPTY), 0.0, EXACT);
  EXPECT_NEAR(m.commonality(EMPTY), 1.0, EXACT);
  EXPECT_NEAR(m.belief(THETA), 1.0, EXACT);
  EXPECT_NEAR(m.pignistic(THETA), 1.0, EXACT);
}

TEST(Unit, MassFunctionSimpleSupportClampsAndRejectsNaN)
{
  const MassFunction s = MassFunction::simpleSupport(OCCUPIED, 0.76);
  EXPECT_NEAR(s.mass(OCCUPIED), 0.76, EXACT);
  EXPECT_NEAR(s.mass(THETA), 0.24, EXACT);
  EXPECT_TRUE(MassFunction::simpleSupport(HUMAN, std::numeric_limits<double>::quiet_NaN()).isVacuous());
  EXPECT_TRUE(MassFunction::simpleSupport(HUMAN, -1.0).isVacuous());
  EXPECT_TRUE(MassFunction::simpleSupport(EMPTY, 0.5).isVacuous());
  EXPECT_NEAR(MassFunction::simpleSupport(FREE, 7.0).mass(FREE), 1.0, EXACT);
}

TEST(Unit, MassFunctionCategoricalPutsAllMassOnOneSet)
{
  const MassFunction h = MassFunction::categorical(HUMAN);
  EXPECT_NEAR(h.mass(HUMAN), 1.0, EXACT);
  EXPECT_NEAR(h.belief(HUMAN), 1.0, EXACT);
  EXPECT_NEAR(h.plausibility(FREE), 0.0, EXACT);
  EXPECT_TRUE(MassFunction::categorical(EMPTY).isVacuous());
}

TEST(Unit, MassFunctionCardinalityCountsElements)
{
  EXPECT_EQ(cardinality(EMPTY), 0);
  EXPECT_EQ(cardinality(HUMAN), 1);
  EXPECT_EQ(cardinality(NOT_HUMAN), 2);
  EXPECT_EQ(cardinality(THETA), 3);
}

}  // namespace
}  // namespace hfr::evidence
