#include "human_friendly_robot/evidence/combination.h"

namespace hfr::evidence {

namespace {

/// Turns an unnormalised conjunctive result (conflict on the empty set) into a
/// normalised BPA by the chosen rule.
Combination finish(const Masses& raw, CombinationRule rule)
{
  Combination c;
  // K of eq. (1). Summing the non-empty masses instead of reading raw[EMPTY]
  // keeps 1 - K accurate when K is close to 1 (no cancellation).
  double non_conflicting = 0.0;
  for (FocalSet s = 1; s < NUM_SETS; ++s) non_conflicting += raw[s];
  c.conflict = raw[EMPTY] > 1.0 ? 1.0 : (raw[EMPTY] < 0.0 ? 0.0 : raw[EMPTY]);

  Masses m{};
  if (rule == CombinationRule::YAGER)
  {
    // Conflict becomes ignorance: m(Theta) += K, no renormalisation.
    for (FocalSet s = 1; s < NUM_SETS; ++s) m[s] = raw[s];
    m[THETA] += raw[EMPTY];
    c.mass = detail::MassAccess::make(m);
    return c;
  }
  if (non_conflicting <= TOTAL_CONFLICT_EPSILON)
  {
    // 1 / (1 - K) would divide by (almost) zero: report instead of inventing a result.
    c.conflict = 1.0;
    c.status = CombinationStatus::TOTAL_CONFLICT;
    return c;  // c.mass is vacuous by construction
  }
  const double scale = 1.0 / non_conflicting;  // 1 / (1 - K), eq. (1)
  for (FocalSet s = 1; s < NUM_SETS; ++s) m[s] = raw[s] * scale;
  c.mass = detail::MassAccess::make(m);
  return c;
}

}  // namespace

const char* toString(CombinationStatus status)
{
  switch (status)
  {
    case CombinationStatus::OK: return "combined";
    case CombinationStatus::TOTAL_CONFLICT: return "total conflict (K = 1): the sources contradict each other";
    case CombinationStatus::NO_SOURCES: return "no sources to combine";
  }
  return "unknown combination status";
}

Masses conjunctive(const Masses& a, const Masses& b)
{
  // Each sum of eq. (1) is taken in the same order (i, then j) on both paths,
  // and a zero mass adds +0 and changes no sum, so the paths agree to the bit.
  Masses out{};
  int n_b = 0;
  FocalSet set = EMPTY;
  for (FocalSet j = 0; j < THETA; ++j)
    if (b[j] != 0.0)
    {
      set = j;
      ++n_b;
    }
  if (n_b <= 1)
  {
    // b is a simple support function (every sensor model's shape): 16 products.
    const double m_set = b[set], m_theta = b[THETA];
    for (FocalSet i = 0; i < NUM_SETS; ++i)
    {
      out[i & set] += a[i] * m_set;  // A_i ∩ B_j = C_k, eq. (1)
      out[i] += a[i] * m_theta;
    }
    return out;
  }
  // All 64 products, unrolled so that the indices are constants and `out`
  // stays in registers: cheaper than skipping the zero masses by branches.
#pragma GCC unroll 8
  for (FocalSet i = 0; i < NUM_SETS; ++i)
  {
    const double ma = a[i];
#pragma GCC unroll 8
    for (FocalSet j = 0; j < NUM_SETS; ++j) out[i & j] += ma * b[j];
  }
  return out;
}

Combination combineDempster(const MassFunction& a, const MassFunction& b)
{
  return finish(conjunctive(a.masses(), b.masses()), CombinationRule::DEMPSTER);
}

Combination combineYager(const MassFunction& a, const MassFunction& b)
{
  return finish(conjunctive(a.masses(), b.masses()), CombinationRule::YAGER);
}

Combination combine(const MassFunction& a, const MassFunction& b, CombinationRule rule)
{
  return finish(conjunctive(a.masses(), b.masses()), rule);
}

Combination combine(const MassFunction* sources, std::size_t count, CombinationRule rule)
{
  if (count == 0 || sources == nullptr)
  {
    Combination c;
    c.status = CombinationStatus::NO_SOURCES;
    return c;
  }
  Masses raw = sources[0].masses();
  for (std::size_t i = 1; i < count; ++i) raw = conjunctive(raw, sources[i].masses());
  return finish(raw, rule);
}

MassFunction discount(const MassFunction& m, double reliability)
{
  // NaN fails the comparison and becomes 0: the safe reading of a broken number.
  const double alpha = reliability > 0.0 ? (reliability < 1.0 ? reliability : 1.0) : 0.0;
  Masses d{};
  for (FocalSet s = 1; s < NUM_SETS; ++s) d[s] = alpha * m.mass(s);
  d[THETA] += 1.0 - alpha;  // the withheld belief goes to ignorance
  return detail::MassAccess::make(d);
}

}  // namespace hfr::evidence
