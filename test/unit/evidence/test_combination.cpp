// Dempster's rule (paper eq. 1), Yager's rule and Shafer discounting: worked
// examples and algebraic properties over many random mass functions.
#include "human_friendly_robot/evidence/combination.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace hfr::evidence {
namespace {

constexpr double EXACT = 1e-12;     // a handful of exact products and one division
constexpr double PROPERTY = 1e-9;   // chains of combinations of random masses
constexpr unsigned SEED = 20240603; // fixed: every run tests the same masses
constexpr int RANDOM_CASES = 2000;

MassFunction make(std::initializer_list<std::pair<FocalSet, double>> entries)
{
  Masses m{};
  for (const auto& e : entries) m[e.first] = e.second;
  return *MassFunction::create(m);
}

/// A random BPA: 1-4 random non-empty focal sets with random weights.
MassFunction randomMass(std::mt19937& rng)
{
  std::uniform_int_distribution<int> count(1, 4);
  std::uniform_int_distribution<int> set(1, 7);
  std::uniform_real_distribution<double> weight(0.01, 1.0);
  Masses m{};
  double sum = 0.0;
  for (int i = count(rng); i > 0; --i)
  {
    const double w = weight(rng);
    m[set(rng)] += w;
    sum += w;
  }
  for (double& v : m) v /= sum;
  return *MassFunction::create(m);
}

void expectSameMasses(const MassFunction& a, const MassFunction& b, double tolerance)
{
  for (FocalSet s = 0; s < NUM_SETS; ++s) EXPECT_NEAR(a.mass(s), b.mass(s), tolerance) << "set " << int(s);
}

double sum(const MassFunction& m)
{
  double s = 0.0;
  for (double v : m.masses()) s += v;
  return s;
}

// Worked example (eq. 1). Sonar-like source m1: m1(H) = 0.6, m1(HO) = 0.3,
// m1(Theta) = 0.1; PIR-like source m2: m2(OF) = 0.5, m2(Theta) = 0.5.
// Products m1(A) m2(B) -> A ∩ B:
//   H  x OF    = 0.30 -> empty (conflict)
//   H  x Theta = 0.30 -> H
//   HO x OF    = 0.15 -> O
//   HO x Theta = 0.15 -> HO
//   Th x OF    = 0.05 -> OF
//   Th x Theta = 0.05 -> Theta
// K = 0.30, 1 - K = 0.70, so m(H) = 3/7, m(O) = 1.5/7, m(HO) = 1.5/7,
// m(OF) = 0.5/7, m(Theta) = 0.5/7 (sum 7/7).
// BetP(H) = 3/7 + (1.5/7)/2 + (0.5/7)/3 = 0.559524.
TEST(Unit, DempsterTwoSourceHandExample)
{
  const MassFunction m1 = make({{HUMAN, 0.6}, {OCCUPIED, 0.3}, {THETA, 0.1}});
  const MassFunction m2 = make({{NOT_HUMAN, 0.5}, {THETA, 0.5}});
  const Combination c = combineDempster(m1, m2);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c.conflict, 0.3, EXACT);
  EXPECT_NEAR(c.mass.mass(HUMAN), 3.0 / 7.0, EXACT);
  EXPECT_NEAR(c.mass.mass(OBJECT), 1.5 / 7.0, EXACT);
  EXPECT_NEAR(c.mass.mass(OCCUPIED), 1.5 / 7.0, EXACT);
  EXPECT_NEAR(c.mass.mass(NOT_HUMAN), 0.5 / 7.0, EXACT);
  EXPECT_NEAR(c.mass.mass(THETA), 0.5 / 7.0, EXACT);
  EXPECT_NEAR(c.mass.mass(FREE), 0.0, EXACT);
  EXPECT_NEAR(c.mass.pignistic(HUMAN), 3.0 / 7.0 + 0.75 / 7.0 + 0.5 / 21.0, EXACT);
  EXPECT_NEAR(c.mass.belief(HUMAN), 3.0 / 7.0, EXACT);
  EXPECT_NEAR(c.mass.plausibility(HUMAN), 5.0 / 7.0, EXACT);  // H + HO + Theta
}

// Same sources with Yager: no division, K = 0.3 goes to Theta:
// m(H) = 0.30, m(O) = 0.15, m(HO) = 0.15, m(OF) = 0.05, m(Theta) = 0.05 + 0.30.
TEST(Unit, YagerMovesConflictToIgnorance)
{
  const MassFunction m1 = make({{HUMAN, 0.6}, {OCCUPIED, 0.3}, {THETA, 0.1}});
  const MassFunction m2 = make({{NOT_HUMAN, 0.5}, {THETA, 0.5}});
  const Combination c = combineYager(m1, m2);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c.conflict, 0.3, EXACT);
  EXPECT_NEAR(c.mass.mass(HUMAN), 0.30, EXACT);
  EXPECT_NEAR(c.mass.mass(OBJECT), 0.15, EXACT);
  EXPECT_NEAR(c.mass.mass(OCCUPIED), 0.15, EXACT);
  EXPECT_NEAR(c.mass.mass(NOT_HUMAN), 0.05, EXACT);
  EXPECT_NEAR(c.mass.mass(THETA), 0.35, EXACT);
  expectSameMasses(combine(m1, m2, CombinationRule::YAGER).mass, c.mass, EXACT);
}

// Zadeh's example with A = human, B = object, C = free:
// m1(A) = 0.99, m1(B) = 0.01; m2(C) = 0.99, m2(B) = 0.01.
// Only B x B = 0.0001 survives; K = 0.9999; Dempster gives m(B) = 1, a
// certainty that neither source believed (the counter-intuitive result).
// Yager gives m(B) = 0.0001, m(Theta) = 0.9999.
TEST(Unit, DempsterZadehExample)
{
  const MassFunction m1 = make({{HUMAN, 0.99}, {OBJECT, 0.01}});
  const MassFunction m2 = make({{FREE, 0.99}, {OBJECT, 0.01}});
  const Combination d = combineDempster(m1, m2);
  ASSERT_TRUE(d.ok());
  EXPECT_NEAR(d.conflict, 0.9999, EXACT);
  EXPECT_NEAR(d.mass.mass(OBJECT), 1.0, EXACT);
  const Combination y = combineYager(m1, m2);
  EXPECT_NEAR(y.mass.mass(OBJECT), 0.0001, EXACT);
  EXPECT_NEAR(y.mass.mass(THETA), 0.9999, EXACT);
}

// m1 = categorical human, m2 = categorical free: every product is empty,
// K = 1, 1 / (1 - K) is undefined. Dempster reports TOTAL_CONFLICT with a
// vacuous (non-NaN) mass; Yager gives ignorance and is OK.
TEST(Unit, DempsterTotalConflictIsReportedNotNaN)
{
  const Combination c = combineDempster(MassFunction::categorical(HUMAN), MassFunction::categorical(FREE));
  EXPECT_EQ(c.status, CombinationStatus::TOTAL_CONFLICT);
  EXPECT_FALSE(c.ok());
  EXPECT_NEAR(c.conflict, 1.0, EXACT);
  EXPECT_TRUE(c.mass.isVacuous());
  for (double v : c.mass.masses()) EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(std::string(toString(c.status)).size(), 0u);

  const Combination y = combineYager(MassFunction::categorical(HUMAN), MassFunction::categorical(FREE));
  EXPECT_TRUE(y.ok());
  EXPECT_NEAR(y.conflict, 1.0, EXACT);
  EXPECT_TRUE(y.mass.isVacuous());
}

TEST(Unit, DempsterManySourcesTotalConflictIsReported)
{
  const MassFunction sources[] = {MassFunction::simpleSupport(HUMAN, 0.5), MassFunction::categorical(HUMAN),
                                  MassFunction::categorical(FREE)};
  const Combination c = combine(sources, 3, CombinationRule::DEMPSTER);
  EXPECT_EQ(c.status, CombinationStatus::TOTAL_CONFLICT);
  EXPECT_TRUE(c.mass.isVacuous());
}

TEST(Unit, CombineWithoutSourcesIsReportedIdentity)
{
  const Combination c = combine(nullptr, 0, CombinationRule::DEMPSTER);
  EXPECT_EQ(c.status, CombinationStatus::NO_SOURCES);
  EXPECT_TRUE(c.mass.isVacuous());
  EXPECT_NEAR(c.conflict, 0.0, EXACT);
}

// The vacuous mass m(Theta) = 1 intersects every A into A with weight 1: the
// identity of Dempster's rule (and of Yager's, K = 0).
TEST(Unit, VacuousMassIsIdentity)
{
  std::mt19937 rng(SEED);
  for (int i = 0; i < RANDOM_CASES; ++i)
  {
    const MassFunction m = randomMass(rng);
    const Combination d = combineDempster(m, MassFunction::vacuous());
    ASSERT_TRUE(d.ok());
    EXPECT_NEAR(d.conflict, 0.0, EXACT);
    expectSameMasses(d.mass, m, EXACT);
    expectSameMasses(combineYager(MassFunction::vacuous(), m).mass, m, EXACT);
  }
}

// Discounting m(H) = 0.6, m(HO) = 0.3, m(Theta) = 0.1 by alpha:
// alpha = 1 keeps m; alpha = 0 gives the vacuous mass; alpha = 0.5 gives
// m(H) = 0.3, m(HO) = 0.15, m(Theta) = 0.05 + 0.5 = 0.55.
TEST(Unit, DiscountingByOneZeroAndHalf)
{
  const MassFunction m = make({{HUMAN, 0.6}, {OCCUPIED, 0.3}, {THETA, 0.1}});
  expectSameMasses(discount(m, 1.0), m, EXACT);
  EXPECT_TRUE(discount(m, 0.0).isVacuous(EXACT));
  const MassFunction h = discount(m, 0.5);
  EXPECT_NEAR(h.mass(HUMAN), 0.30, EXACT);
  EXPECT_NEAR(h.mass(OCCUPIED), 0.15, EXACT);
  EXPECT_NEAR(h.mass(THETA), 0.55, EXACT);
}

TEST(Unit, DiscountingClampsBadReliability)
{
  const MassFunction m = make({{HUMAN, 0.6}, {THETA, 0.4}});
  EXPECT_TRUE(discount(m, std::nan("")).isVacuous(EXACT));  // a broken number trusts nothing
  EXPECT_TRUE(discount(m, -3.0).isVacuous(EXACT));
  expectSameMasses(discount(m, 2.0), m, EXACT);
}

TEST(Unit, DempsterIsCommutativeOverRandomMasses)
{
  std::mt19937 rng(SEED);
  for (int i = 0; i < RANDOM_CASES; ++i)
  {
    const MassFunction a = randomMass(rng), b = randomMass(rng);
    const Combination ab = combineDempster(a, b), ba = combineDempster(b, a);
    EXPECT_EQ(ab.status, ba.status);
    EXPECT_NEAR(ab.conflict, ba.conflict, PROPERTY);
    expectSameMasses(ab.mass, ba.mass, PROPERTY);
    expectSameMasses(combineYager(a, b).mass, combineYager(b, a).mass, PROPERTY);
  }
}

TEST(Unit, DempsterIsAssociativeOverRandomMasses)
{
  std::mt19937 rng(SEED + 1);
  int checked = 0;
  for (int i = 0; i < RANDOM_CASES; ++i)
  {
    const MassFunction a = randomMass(rng), b = randomMass(rng), c = randomMass(rng);
    const Combination ab = combineDempster(a, b), bc = combineDempster(b, c);
    if (!ab.ok() || !bc.ok()) continue;  // a total conflict on the way has no result to compare
    const Combination left = combineDempster(ab.mass, c), right = combineDempster(a, bc.mass);
    if (!left.ok() || !right.ok())
    {
      EXPECT_EQ(left.status, right.status);  // total conflict is found whichever way round
      continue;
    }
    ++checked;
    expectSameMasses(left.mass, right.mass, PROPERTY);
    const MassFunction all[] = {a, b, c};
    const Combination n = combine(all, 3, CombinationRule::DEMPSTER);
    ASSERT_TRUE(n.ok());
    expectSameMasses(n.mass, left.mass, PROPERTY);
    // Total conflict of the chain: 1 - (1 - K_ab)(1 - K_(ab)c).
    EXPECT_NEAR(n.conflict, 1.0 - (1.0 - ab.conflict) * (1.0 - left.conflict), PROPERTY);
  }
  EXPECT_GT(checked, RANDOM_CASES / 2);  // the property was really exercised
}

TEST(Unit, CombinationResultsSumToOneOverRandomMasses)
{
  std::mt19937 rng(SEED + 2);
  for (int i = 0; i < RANDOM_CASES; ++i)
  {
    const MassFunction a = randomMass(rng), b = randomMass(rng);
    for (CombinationRule rule : {CombinationRule::DEMPSTER, CombinationRule::YAGER})
    {
      const Combination c = combine(a, b, rule);
      EXPECT_NEAR(sum(c.mass), 1.0, PROPERTY);
      EXPECT_NEAR(c.mass.mass(EMPTY), 0.0, EXACT);
      EXPECT_GE(c.conflict, 0.0);
      EXPECT_LE(c.conflict, 1.0);
      for (double v : c.mass.masses()) EXPECT_GE(v, 0.0);
    }
    const MassFunction d = discount(a, std::uniform_real_distribution<double>(0.0, 1.0)(rng));
    EXPECT_NEAR(sum(d), 1.0, PROPERTY);
  }
}

TEST(Unit, BeliefBelowPignisticBelowPlausibilityOverRandomMasses)
{
  std::mt19937 rng(SEED + 3);
  for (int i = 0; i < RANDOM_CASES; ++i)
  {
    const MassFunction m = randomMass(rng);
    for (FocalSet s = 1; s < NUM_SETS; ++s)
    {
      EXPECT_LE(m.belief(s), m.pignistic(s) + PROPERTY);
      EXPECT_LE(m.pignistic(s), m.plausibility(s) + PROPERTY);
      // Duality: Pl(A) = 1 - Bel(not A).
      EXPECT_NEAR(m.plausibility(s), 1.0 - m.belief(static_cast<FocalSet>(THETA & ~s)), PROPERTY);
    }
    EXPECT_NEAR(m.pignistic(HUMAN) + m.pignistic(OBJECT) + m.pignistic(FREE), 1.0, PROPERTY);
  }
}

TEST(Unit, ConjunctiveKeepsConflictOnEmptySet)
{
  // m1(H) = 0.6, m1(Theta) = 0.4; m2(F) = 0.5, m2(Theta) = 0.5:
  // empty = 0.6 * 0.5 = 0.3; H = 0.3; F = 0.2; Theta = 0.2.
  const Masses raw =
      conjunctive(make({{HUMAN, 0.6}, {THETA, 0.4}}).masses(), make({{FREE, 0.5}, {THETA, 0.5}}).masses());
  EXPECT_NEAR(raw[EMPTY], 0.3, EXACT);
  EXPECT_NEAR(raw[HUMAN], 0.3, EXACT);
  EXPECT_NEAR(raw[FREE], 0.2, EXACT);
  EXPECT_NEAR(raw[THETA], 0.2, EXACT);
}


TEST(Unit, ConjunctiveEqualsTheTextbookSumToTheBit)
{
  // conjunctive() has a path for simple support functions and an unrolled
  // one; both must give exactly eq. (1)'s sums taken in the order (i, j)
  // over the non-zero masses, so that fusion's results do not depend on them.
  auto reference = [](const Masses& a, const Masses& b) {
    Masses out{};
    for (FocalSet i = 0; i < NUM_SETS; ++i)
      for (FocalSet j = 0; j < NUM_SETS; ++j)
        if (a[i] != 0.0 && b[j] != 0.0) out[i & j] += a[i] * b[j];
    return out;
  };
  std::mt19937 rng(SEED);
  std::uniform_int_distribution<int> set(1, 6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 0; n < RANDOM_CASES; ++n)
  {
    Masses raw = randomMass(rng).masses();
    raw = conjunctive(raw, randomMass(rng).masses());  // some conflict on the empty set, as in a chain
    const MassFunction simple = MassFunction::simpleSupport(static_cast<FocalSet>(set(rng)), unit(rng));
    const MassFunction general = randomMass(rng), vacuous;
    for (const MassFunction* b : {&simple, &general, &vacuous})
    {
      const Masses got = conjunctive(raw, b->masses()), want = reference(raw, b->masses());
      for (FocalSet s = 0; s < NUM_SETS; ++s) ASSERT_EQ(got[s], want[s]) << "case " << n << ", set " << int(s);
    }
  }
}

}  // namespace
}  // namespace hfr::evidence
