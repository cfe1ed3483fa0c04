/// @file combination.h
/// Combination rules for mass functions: Dempster's rule (paper eq. 1), Yager's
/// rule as an option, and Shafer discounting by a source's reliability.
#pragma once

#include "human_friendly_robot/evidence/mass_function.h"

#include <cstddef>
#include <cstdint>

namespace hfr::evidence {

/// Conflict K at or above 1 - TOTAL_CONFLICT_EPSILON counts as total conflict:
/// Dempster's normalisation 1 / (1 - K) is then undefined (or numerically
/// meaningless), so the rule reports it instead of dividing.
constexpr double TOTAL_CONFLICT_EPSILON = 1e-12;

/// How conflicting mass (the product mass that lands on the empty set) is treated.
enum class CombinationRule : uint8_t
{
  /// Paper eq. (1): the conflict K is removed and the rest renormalised by
  /// 1 / (1 - K). Commutative and associative; counter-intuitive under high
  /// conflict (Zadeh's example).
  DEMPSTER = 0,
  /// Yager (1987): the conflict K is moved to Theta (ignorance) and nothing is
  /// renormalised. Commutative, not associative; never fails at K = 1.
  YAGER = 1,
};

/// Outcome of a combination.
enum class CombinationStatus : uint8_t
{
  OK = 0,  ///< combined; mass is the result
  /// Dempster's rule with K = 1 (within TOTAL_CONFLICT_EPSILON): the sources
  /// contradict each other completely. The result is the vacuous mass function
  /// (no conclusion) and must not be read as evidence.
  TOTAL_CONFLICT,
  /// combine() was given no sources; the result is the vacuous mass function
  /// (the identity), K = 0.
  NO_SOURCES,
};

/// One readable sentence for @p status (never empty).
const char* toString(CombinationStatus status);

/// The result of combining sources.
struct Combination
{
  MassFunction mass;                                ///< combined BPA; vacuous whenever status is not OK
  double conflict = 0.0;                            ///< K: mass of the empty set before normalisation [0, 1]
  CombinationStatus status = CombinationStatus::OK; ///< OK, or why mass carries no evidence

  /// True when mass is a real combination result.
  bool ok() const { return status == CombinationStatus::OK; }
};

/// Dempster's rule for two sources, paper eq. (1):
/// m(C) = sum_{A ∩ B = C} m_A(A) m_B(B) / (1 - K), K = sum_{A ∩ B = ∅} m_A(A) m_B(B).
/// At total conflict returns the vacuous mass, K = 1 and TOTAL_CONFLICT.
Combination combineDempster(const MassFunction& a, const MassFunction& b);

/// Yager's rule for two sources: like eq. (1) without the division, the
/// conflict K added to m(Theta). Always OK (K = 1 gives the vacuous mass).
Combination combineYager(const MassFunction& a, const MassFunction& b);

/// Two sources with the chosen @p rule.
Combination combine(const MassFunction& a, const MassFunction& b, CombinationRule rule);

/// Any number of sources (@p count may be 0: NO_SOURCES, vacuous result).
/// All sources are first combined by the unnormalised conjunctive rule and the
/// accumulated conflict is handled once at the end, so that K is the total
/// conflict among all sources (1 - prod(1 - K_i) of a pairwise chain). For
/// Dempster this equals combining pairwise in any order (associativity); for
/// Yager it is the n-source Yager rule, which is order independent, unlike a
/// pairwise chain.
/// @param sources pointer to @p count mass functions (may be null when count is 0)
Combination combine(const MassFunction* sources, std::size_t count, CombinationRule rule);

/// Unnormalised conjunctive combination (Smets' TBM rule): the conflict stays
/// on the empty set. Used internally by the rules above and exposed for tests.
/// Inputs are raw mass arrays (index = FocalSet); the output sums to the
/// product of the input sums.
Masses conjunctive(const Masses& a, const Masses& b);

/// Shafer discounting by reliability alpha of the source:
/// m^alpha(A) = alpha m(A) for A != Theta, m^alpha(Theta) = alpha m(Theta) + 1 - alpha.
/// alpha = 1 keeps @p m, alpha = 0 gives the vacuous mass (source ignored).
/// @p reliability is clamped to [0, 1]; NaN is treated as 0 (an untrustworthy
/// number makes the source untrustworthy, never a NaN mass).
MassFunction discount(const MassFunction& m, double reliability);

}  // namespace hfr::evidence
