/// @file mass_function.h
/// Basic probability assignments (BPA, paper section II) over the per-zone frame
/// of discernment Theta = {human, object, free}.
///
/// Focal sets are 3-bit masks, so a mass function is a fixed array of 8 doubles
/// indexed by the mask: no allocation, cheap to copy, and set intersection in
/// Dempster's rule is a bitwise AND.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace hfr::evidence {

/// A subset of Theta as a bitmask (bit 0 human, bit 1 object, bit 2 free).
using FocalSet = uint8_t;

constexpr FocalSet EMPTY = 0;                    ///< the empty set (conflict)
constexpr FocalSet HUMAN = 1;                    ///< {human}
constexpr FocalSet OBJECT = 2;                   ///< {object}: occupied by something that is not a human
constexpr FocalSet FREE = 4;                     ///< {free}: nothing there
constexpr FocalSet OCCUPIED = HUMAN | OBJECT;    ///< {human, object}: what a sonar echo says
constexpr FocalSet NOT_HUMAN = OBJECT | FREE;    ///< {object, free}: what a silent PIR says
constexpr FocalSet THETA = HUMAN | OBJECT | FREE;///< the whole frame: ignorance

/// Number of subsets of Theta (2^3), i.e. the size of a mass array.
constexpr std::size_t NUM_SETS = 8;

/// Masses must sum to 1 within this tolerance to be accepted by
/// MassFunction::create (inputs within it are renormalised exactly).
constexpr double MASS_SUM_TOLERANCE = 1e-6;

/// Masses indexed by FocalSet; element 0 is the mass of the empty set.
using Masses = std::array<double, NUM_SETS>;

/// Why MassFunction::create rejected its input.
enum class MassStatus : uint8_t
{
  OK = 0,  ///< a valid, normalised BPA
  NOT_FINITE,         ///< a mass is NaN or infinite
  NEGATIVE_MASS,      ///< a mass is below -MASS_SUM_TOLERANCE
  MASS_ON_EMPTY_SET,  ///< m(empty) > tolerance: not a normalised BPA
  SUM_NOT_ONE,        ///< |sum - 1| > tolerance
};

namespace detail {
struct MassAccess;
}  // namespace detail

/// One readable sentence for @p status (never empty).
const char* toString(MassStatus status);

/// Number of elements of @p set (0..3).
constexpr int cardinality(FocalSet set)
{
  return ((set & HUMAN) ? 1 : 0) + ((set & OBJECT) ? 1 : 0) + ((set & FREE) ? 1 : 0);
}

/// A normalised mass function (BPA) m: 2^Theta -> [0, 1], m(empty) = 0,
/// sum of masses = 1. The invariant holds for every constructed object: the
/// only ways in are the vacuous default, categorical(), create() (validated)
/// and the combination/discounting functions of combination.h.
class MassFunction
{
public:
  /// The vacuous mass function m(Theta) = 1 (total ignorance); it is the
  /// identity of Dempster's rule.
  MassFunction() { m_[THETA] = 1.0; }

  /// Total ignorance, m(Theta) = 1.
  static MassFunction vacuous() { return MassFunction(); }

  /// All mass on @p set: m(set) = 1. @p set is masked to Theta; EMPTY gives
  /// the vacuous mass function (all mass on the empty set is not a BPA).
  static MassFunction categorical(FocalSet set);

  /// m(set) = @p mass, m(Theta) = 1 - mass: a simple support function, the
  /// shape every sensor model of this package produces. @p mass is clamped to
  /// [0, 1]; NaN gives the vacuous mass function. @p set EMPTY or THETA gives
  /// the vacuous mass function.
  static MassFunction simpleSupport(FocalSet set, double mass);

  /// Validating construction from raw masses (indexed by FocalSet).
  /// Accepts masses that are finite, >= -MASS_SUM_TOLERANCE, with
  /// m(empty) <= tolerance and |sum - 1| <= tolerance; tiny negatives are set
  /// to 0 and the result is renormalised to sum exactly 1.
  /// @param[out] status  why the input was rejected (OK on success); may be null
  /// @return the mass function, or std::nullopt with *status set
  static std::optional<MassFunction> create(const Masses& masses, MassStatus* status = nullptr);

  /// Checks raw masses against the rules of create() without building anything.
  static MassStatus check(const Masses& masses);

  /// m(A) [0, 1]; masked to Theta, m(EMPTY) is 0.
  double mass(FocalSet set) const { return m_[set & THETA]; }

  /// All masses, indexed by FocalSet (element 0 is always 0).
  const Masses& masses() const { return m_; }

  /// Bel(A) = sum of m(B) over non-empty B subset of A [0, 1]. Bel(EMPTY) = 0.
  double belief(FocalSet set) const;

  /// Pl(A) = sum of m(B) over B intersecting A [0, 1]. Pl(EMPTY) = 0.
  double plausibility(FocalSet set) const;

  /// Commonality Q(A) = sum of m(B) over B superset of A [0, 1]; Q(EMPTY) = 1.
  double commonality(FocalSet set) const;

  /// Pignistic probability BetP(A) = sum over B of m(B) |A ∩ B| / |B| [0, 1]
  /// (Smets): each focal set's mass shared equally among its elements. This is
  /// the "probability of a human" of the paper's step 4. BetP(EMPTY) = 0.
  double pignistic(FocalSet set) const;

  /// True when m(Theta) = 1 within @p tolerance.
  bool isVacuous(double tolerance = MASS_SUM_TOLERANCE) const;

private:
  friend struct detail::MassAccess;
  explicit MassFunction(const Masses& m) : m_(m) {}

  Masses m_{};
};

namespace detail {

/// Internal door for the combination rules and sensor models of this library,
/// which build masses that are normalised by construction; skipping create()'s
/// checks keeps the 8-zone cycle within its time budget. Not for callers.
struct MassAccess
{
  /// @p m must already satisfy the MassFunction invariant.
  static MassFunction make(const Masses& m) { return MassFunction(m); }
};

}  // namespace detail

}  // namespace hfr::evidence
