#include "human_friendly_robot/evidence/mass_function.h"

#include <cmath>

namespace hfr::evidence {

const char* toString(MassStatus status)
{
  switch (status)
  {
    case MassStatus::OK: return "valid mass function";
    case MassStatus::NOT_FINITE: return "a mass is NaN or infinite";
    case MassStatus::NEGATIVE_MASS: return "a mass is negative";
    case MassStatus::MASS_ON_EMPTY_SET: return "the empty set carries mass (not a normalised BPA)";
    case MassStatus::SUM_NOT_ONE: return "the masses do not sum to 1";
  }
  return "unknown mass status";
}

MassFunction MassFunction::categorical(FocalSet set)
{
  set &= THETA;
  MassFunction m;
  if (set == EMPTY) return m;
  m.m_[THETA] = 0.0;
  m.m_[set] = 1.0;
  return m;
}

MassFunction MassFunction::simpleSupport(FocalSet set, double mass)
{
  set &= THETA;
  MassFunction m;
  // NaN fails both comparisons below and so falls through to the vacuous result.
  if (set == EMPTY || set == THETA || !(mass > 0.0)) return m;
  const double s = mass < 1.0 ? mass : 1.0;
  m.m_[set] = s;
  m.m_[THETA] = 1.0 - s;
  return m;
}

MassStatus MassFunction::check(const Masses& masses)
{
  double sum = 0.0;
  for (double v : masses)
  {
    if (!std::isfinite(v)) return MassStatus::NOT_FINITE;
    if (v < -MASS_SUM_TOLERANCE) return MassStatus::NEGATIVE_MASS;
    sum += v;
  }
  if (masses[EMPTY] > MASS_SUM_TOLERANCE) return MassStatus::MASS_ON_EMPTY_SET;
  if (std::fabs(sum - 1.0) > MASS_SUM_TOLERANCE) return MassStatus::SUM_NOT_ONE;
  return MassStatus::OK;
}

std::optional<MassFunction> MassFunction::create(const Masses& masses, MassStatus* status)
{
  const MassStatus s = check(masses);
  if (status) *status = s;
  if (s != MassStatus::OK) return std::nullopt;

  // Within tolerance: clip the rounding noise and renormalise so that the
  // invariant (sum exactly 1, m(empty) = 0) holds for everything downstream.
  Masses m{};
  double sum = 0.0;
  for (std::size_t a = 1; a < NUM_SETS; ++a)
  {
    m[a] = masses[a] > 0.0 ? masses[a] : 0.0;
    sum += m[a];
  }
  for (double& v : m) v /= sum;
  return MassFunction(m);
}

double MassFunction::belief(FocalSet set) const
{
  set &= THETA;
  double bel = 0.0;
  for (FocalSet b = 1; b < NUM_SETS; ++b)
    if ((b & set) == b) bel += m_[b];
  return bel;
}

double MassFunction::plausibility(FocalSet set) const
{
  set &= THETA;
  double pl = 0.0;
  for (FocalSet b = 1; b < NUM_SETS; ++b)
    if (b & set) pl += m_[b];
  return pl;
}

double MassFunction::commonality(FocalSet set) const
{
  set &= THETA;
  double q = 0.0;
  for (FocalSet b = 0; b < NUM_SETS; ++b)
    if ((b & set) == set) q += m_[b];
  return q;
}

double MassFunction::pignistic(FocalSet set) const
{
  set &= THETA;
  double p = 0.0;
  for (FocalSet b = 1; b < NUM_SETS; ++b)
  {
    const int shared = cardinality(static_cast<FocalSet>(b & set));
    if (!shared) continue;
    // m * shared / |b| with the division only where it is not exact: x / 2
    // and x * 0.5 are the same double, and so are x / 1 and x.
    const double x = m_[b] * shared;
    const int card = cardinality(b);
    p += card == 1 ? x : (card == 2 ? x * 0.5 : x / card);
  }
  return p;
}

bool MassFunction::isVacuous(double tolerance) const
{
  return std::fabs(m_[THETA] - 1.0) <= tolerance;
}

}  // namespace hfr::evidence
