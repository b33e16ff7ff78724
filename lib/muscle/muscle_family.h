#pragma once
/// @file muscle_family.h
/// The muscle-family seam: everything that differs between muscle families (Thelen 2003,
/// Millard 2012, De Groote-Fregly 2016, Schutte 1993, and any family added later) sits
/// behind the two interfaces here, and the rest of the library asks them instead of testing
/// which family a muscle is.
///
/// - MuscleFamilyDefinition: one per family, registered by its XML word. It owns the word,
///   the model file's parameter element (read and written back through ParameterSource /
///   ParameterSink, which io implements on its XML element wrapper, so that lib/muscle
///   needs no io), the parameter checks (validate(), which the Model calls with a
///   ParameterReport that names file and line), the traits (fibre-velocity inversion,
///   damping, velocity normaliser, fibre-length floor) and a factory for the curves.
/// - MuscleCurves: one per muscle (shareable between equal muscles), built once and then
///   only read: f_L, f_PE, f_T with their slopes, f_V, and the elastic-tendon fibre-velocity
///   solve; a family may also take over the whole contraction (Schutte 1993 does).
///
/// Adding a family: one new file lib/muscle/families/<name>_family.cpp that defines both and a
/// make<Name>Family() function, and one line X(make<Name>Family) in families/registry.cpp.
/// Code outside the library (tests, plug-ins) registers with registerMuscleFamily() instead.
/// docs/muscle-families.md walks through it.
///
/// Cost: the right-hand side makes one virtual call per curve evaluation and no allocation
/// or lookup: a Musculotendon finds its definition and builds its curves once.

#include <memory>
#include <string>
#include <vector>

#include "common/function.h"
#include "muscle/curve_value.h"
#include "muscle/muscle_parameters.h"

namespace myospace {

class Musculotendon;
struct ContractionInfo;
struct EquilibriumResult;

/// a f_L below this is treated as this where a family divides by it to invert f_V (Thelen,
/// classic Millard, undamped De Groote): it only matters when f_L underflows at absurd fibre
/// lengths, and keeps the velocity finite there.
constexpr double kMinActiveForceLengthScale = 1e-12;

/// Result of an elastic-tendon fibre-velocity solve.
struct DampedVelocity {
  double norm_fiber_velocity = 0;  ///< v~
  double force_velocity = 1;       ///< f_V(v~)
};

/// The constitutive curves of one muscle, as its family defines them (file doc). Arguments:
/// l~ = l_M / l_M^o, l~_T = l_T / l_T^s, v~ the fibre velocity normalised by
/// MuscleFamilyDefinition::maxFiberVelocity() (lengthening > 0).
class MuscleCurves {
 public:
  virtual ~MuscleCurves() = default;
  /// f_L(l~), active force-length multiplier, and its slope.
  virtual CurveValue activeForceLength(double norm_fiber_length) const = 0;
  /// f_PE(l~), passive fibre force-length multiplier, and its slope.
  virtual CurveValue passiveForceLength(double norm_fiber_length) const = 0;
  /// f_T(l~_T), tendon force-length multiplier, and its slope.
  virtual CurveValue tendonForceLength(double norm_tendon_length) const = 0;
  /// Values only (the right-hand side's fast path); by default the value of the above.
  virtual double activeForceLengthValue(double l) const { return activeForceLength(l).value; }
  virtual double passiveForceLengthValue(double l) const { return passiveForceLength(l).value; }
  virtual double tendonForceLengthValue(double l) const { return tendonForceLength(l).value; }
  /// f_V(v~) and its slope at activation a (only Thelen's depends on a).
  virtual CurveValue forceVelocity(double norm_fiber_velocity, double activation) const = 0;
  /// Elastic tendon: the v~ (and f_V) that balances a f_L f_V(v~) + beta v~ = target, with
  /// target = f_T / cos(alpha) - f_PE and beta the family's damping (0: invert f_V, which
  /// the Model allows only with a_min >= kMinimumActivationWithoutDamping).
  /// @param activation a, clamped. @param active_force_length f_L(l~).
  virtual DampedVelocity solveNormFiberVelocity(double activation, double active_force_length,
                                                double target) const = 0;
  /// A family whose elastic-tendon contraction is not the generic Hill balance of
  /// contraction_dynamics.h computes it here and returns true (Schutte 1993: OpenSim's own
  /// computeActuation); the default returns false and the generic code runs.
  virtual bool calcOwnElasticTendonContraction(const Musculotendon& /*muscle*/, double /*activation*/,
                                               double /*musculotendon_length*/, double /*musculotendon_speed*/,
                                               double /*fiber_length*/, ContractionInfo* /*out*/) const {
    return false;
  }
  /// Likewise for the equilibrium fibre length (equilibrium.h).
  virtual bool calcOwnEquilibrium(const Musculotendon& /*muscle*/, double /*activation*/,
                                  double /*musculotendon_length*/, EquilibriumResult* /*out*/) const {
    return false;
  }
};

/// A family's parameter element in the model file, as io reads it: one element (its tag is
/// MuscleFamilyDefinition::parameterElement()) with number attributes and function children.
class ParameterSource {
 public:
  virtual ~ParameterSource() = default;
  virtual bool has(const char* attribute) const = 0;
  /// The attribute as a number; throws InputError (file, line, element, value) if it is not one.
  virtual double number(const char* attribute) const = 0;
  virtual bool hasFunction(const char* child) const = 0;
  /// The function in child element `child` (docs/model-format.md's function elements).
  virtual Function function(const char* child) const = 0;
  /// Throws InputError naming this element's file and line.
  [[noreturn]] virtual void fail(const std::string& message) const = 0;
};

/// Where a family writes its parameter element back: io opens the element at the first
/// call (none: no element is written). Numbers first, then functions.
class ParameterSink {
 public:
  virtual ~ParameterSink() = default;
  virtual void number(const char* attribute, double value) = 0;
  virtual void function(const char* child, const Function& f) = 0;
};

/// Where a family's parameter checks report (the Model implements fail() with the muscle's
/// file, line and element). The helpers word their messages as every other Model check.
class ParameterReport {
 public:
  virtual ~ParameterReport() = default;
  [[noreturn]] virtual void fail(const std::string& message) const = 0;

  void requireFinite(const std::string& field, double v, const char* unit = "") const;
  void requirePositive(const std::string& field, double v, const char* unit = "") const;
  void requireNonNegative(const std::string& field, double v, const char* unit = "") const;
  /// lo <= v < hi, or lo <= v <= hi when hi_inclusive; range_text e.g. "[0, 1)".
  void requireInRange(const std::string& field, double v, double lo, double hi, bool hi_inclusive,
                      const char* unit, const std::string& range_text) const;
  /// v > bound, bound_text naming it.
  void requireGreater(const std::string& field, double v, double bound, const std::string& bound_text) const;
  void requireUnitInterval(const std::string& field, double v) const;      ///< [0, 1]
  void requireOpenUnitInterval(const std::string& field, double v) const;  ///< (0, 1)
};

/// One muscle family (file doc). Immutable; registered once, used from any thread after.
class MuscleFamilyDefinition {
 public:
  virtual ~MuscleFamilyDefinition() = default;

  /// Its XML word (MuscleParameters::family).
  virtual MuscleFamily family() const = 0;
  /// Its name in reports, e.g. "Thelen 2003".
  virtual std::string title() const = 0;

  // ---- the model file's parameter element ----
  /// Tag of its parameter element inside <muscle> (e.g. "thelen"); nullptr: none.
  virtual const char* parameterElement() const { return nullptr; }
  /// The element's attributes and function children (others are refused by the reader).
  virtual std::vector<std::string> parameterAttributes() const { return {}; }
  virtual std::vector<std::string> parameterFunctions() const { return {}; }
  /// Reads the element into p (called whenever the element is present, whatever p.family;
  /// p.family is already read). Families outside the library store p.family_parameters.
  virtual void readParameters(const ParameterSource& /*element*/, MuscleParameters& /*p*/) const {}
  /// Writes what the reader needs to rebuild p (usually the values that differ from the defaults).
  virtual void writeParameters(const MuscleParameters& /*p*/, ParameterSink& /*sink*/) const {}

  /// The family's parameter checks. Called for every muscle whatever its family (a muscle
  /// may carry any family's element; the built-in ones check theirs always), in registration
  /// order, after the common checks; report.fail() at the first error.
  virtual void validate(const MuscleParameters& p, const ParameterReport& report) const = 0;

  // ---- traits (p.family is this family) ----
  /// Elastic tendon: whether the fibre velocity inverts f_V (singular at a = 0: the Model then
  /// demands a_min >= kMinimumActivationWithoutDamping). Not asked for a stiff tendon.
  virtual bool invertsForceVelocity(const MuscleParameters& p) const = 0;
  /// Words for the Model's a_min message: which setting inverts (" with fiber_damping = 0")
  /// and how to avoid it (" (or give fiber_damping > 0)"); "" when always.
  virtual std::string undampedClause(const MuscleParameters& /*p*/) const { return ""; }
  virtual std::string dampingRemedy(const MuscleParameters& /*p*/) const { return ""; }
  /// Normalised fibre damping beta used (0: none).
  virtual double fiberDamping(const MuscleParameters& /*p*/) const { return 0.0; }
  /// The velocity normaliser, m/s (v~ = v_M / this): v_max l_M^o unless overridden.
  virtual double maxFiberVelocity(const MuscleParameters& p) const;
  /// The fibre-length floor, m, that the pennation model combines with h / sin(alpha_max)
  /// (FixedWidthPennation's minimum_fiber_length argument).
  virtual double minimumFiberLengthFloor(const MuscleParameters& p) const = 0;
  /// Tendon strain at f_T = 1 (the plant's tendon-stiffness scale).
  virtual double tendonStrainAtOneNormForce(const MuscleParameters& p) const = 0;
  /// Extra words for `myospace inspect` after the muscle line ("" for none), numbers
  /// formatted by `number`.
  virtual std::string describe(const MuscleParameters& /*p*/, std::string (*/*number*/)(double)) const { return ""; }

  // ---- numerics ----
  /// The curves of one muscle with these parameters (p as the Model guarantees them: the
  /// factory may demand, not re-check, what validate() checks).
  virtual std::shared_ptr<const MuscleCurves> makeCurves(const MuscleParameters& p) const = 0;
  /// True when makeCurves(a) may serve a muscle with parameters b (a MuscleSet then builds
  /// one curve set for both); by default false.
  virtual bool sameCurves(const MuscleParameters& /*a*/, const MuscleParameters& /*b*/) const { return false; }
};

/// Adds a family to the registry (code outside the library: tests, plug-ins). Its word and
/// its parameter element's tag must be new (MYO_DEMAND); register before any muscle of it is
/// read or built. Not thread-safe
/// against concurrent registration or lookup.
/// @return the registered definition (owned by the registry, alive until exit).
const MuscleFamilyDefinition& registerMuscleFamily(std::unique_ptr<const MuscleFamilyDefinition> family);

/// The family registered under this word, or nullptr.
const MuscleFamilyDefinition* findMuscleFamily(const std::string& word);

/// The definition of a family; MYO_DEMAND that it is registered (a Model-checked muscle's is).
const MuscleFamilyDefinition& muscleFamilyDefinition(MuscleFamily family);

/// Every registered family: the built-in ones first, then registerMuscleFamily()'s, in order.
std::vector<const MuscleFamilyDefinition*> muscleFamilies();

/// The registered XML words, "thelen2003, millard2012, ..." (for error messages).
std::string muscleFamilyWords();

}  // namespace myospace
