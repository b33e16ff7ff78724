/// @file millard2012_family.cpp
/// The Millard (2012) family (millard2012_curves.h): OpenSim's Millard2012EquilibriumMuscle.
/// With fiber_damping >= kMillardMinimumDamping (OpenSim's default, 0.1) the fibre velocity
/// solves the damped balance (Millard 2013 Eq 8), defined at zero activation; below it,
/// classic Hill: v from the inverse force-velocity curve (Eq 6), which needs a_min >= 0.01.
/// Muscles with equal curve parameters share one curve set (sameCurves()).

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/error.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/families/built_in_curves.h"
#include "muscle/families/number_fields.h"

namespace myospace {
namespace {

using families::NumberField;

std::string n(double v) { return detail::formatNumber(v); }

// <millard> attributes
const std::vector<NumberField<MillardCurveParameters>> kFields = {
    {"active_min_norm_fiber_length", &MillardCurveParameters::active_min_norm_fiber_length},
    {"active_transition_norm_fiber_length", &MillardCurveParameters::active_transition_norm_fiber_length},
    {"active_max_norm_fiber_length", &MillardCurveParameters::active_max_norm_fiber_length},
    {"active_shallow_ascending_slope", &MillardCurveParameters::active_shallow_ascending_slope},
    {"active_minimum_value", &MillardCurveParameters::active_minimum_value},
    {"passive_strain_at_zero_force", &MillardCurveParameters::passive_strain_at_zero_force},
    {"passive_strain_at_one_norm_force", &MillardCurveParameters::passive_strain_at_one_norm_force},
    {"passive_stiffness_at_low_force", &MillardCurveParameters::passive_stiffness_at_low_force},
    {"passive_stiffness_at_one_norm_force", &MillardCurveParameters::passive_stiffness_at_one_norm_force},
    {"passive_curviness", &MillardCurveParameters::passive_curviness},
    {"fv_concentric_slope_at_vmax", &MillardCurveParameters::fv_concentric_slope_at_vmax},
    {"fv_concentric_slope_near_vmax", &MillardCurveParameters::fv_concentric_slope_near_vmax},
    {"fv_isometric_slope", &MillardCurveParameters::fv_isometric_slope},
    {"fv_eccentric_slope_at_vmax", &MillardCurveParameters::fv_eccentric_slope_at_vmax},
    {"fv_eccentric_slope_near_vmax", &MillardCurveParameters::fv_eccentric_slope_near_vmax},
    {"fv_max_eccentric_force", &MillardCurveParameters::fv_max_eccentric_force},
    {"fv_concentric_curviness", &MillardCurveParameters::fv_concentric_curviness},
    {"fv_eccentric_curviness", &MillardCurveParameters::fv_eccentric_curviness},
    {"tendon_strain_at_one_norm_force", &MillardCurveParameters::tendon_strain_at_one_norm_force},
    {"tendon_stiffness_at_one_norm_force", &MillardCurveParameters::tendon_stiffness_at_one_norm_force},
    {"tendon_norm_force_at_toe_end", &MillardCurveParameters::tendon_norm_force_at_toe_end},
    {"tendon_curviness", &MillardCurveParameters::tendon_curviness},
    {"fiber_damping", &MillardCurveParameters::fiber_damping}};

double dampingOf(const MuscleParameters& p) {
  return p.millard.fiber_damping >= kMillardMinimumDamping ? p.millard.fiber_damping : 0.0;
}

class MillardCurves final : public MuscleCurves {
 public:
  MillardCurves(const MillardCurveParameters& p, MillardFormulation formulation, double damping)
      : m_curves(p, formulation), m_damping(damping) {}
  CurveValue activeForceLength(double l) const override { return m_curves.getActiveForceLength().calcValueAndSlope(l); }
  CurveValue passiveForceLength(double l) const override { return m_curves.getFiberForceLength().calcValueAndSlope(l); }
  CurveValue tendonForceLength(double l) const override { return m_curves.getTendonForceLength().calcValueAndSlope(l); }
  double activeForceLengthValue(double l) const override { return m_curves.getActiveForceLength().calcValue(l); }
  double passiveForceLengthValue(double l) const override { return m_curves.getFiberForceLength().calcValue(l); }
  double tendonForceLengthValue(double l) const override { return m_curves.getTendonForceLength().calcValue(l); }
  CurveValue forceVelocity(double v, double) const override { return m_curves.getForceVelocity().calcValueAndSlope(v); }
  DampedVelocity solveNormFiberVelocity(double a, double fal, double target) const override {
    // Millard (2013) Eq 8: damped equilibrium, defined at zero activation
    if (m_damping > 0) return solveDampedNormFiberVelocity(m_curves.getForceVelocity(), a * fal, m_damping, target);
    // Millard (2013) Eq 6: invert the force-velocity curve
    const double fv = target / std::max(a * fal, kMinActiveForceLengthScale);
    return {m_curves.getForceVelocityInverse().calcValue(fv), fv};
  }
  const Millard2012Curves& curves() const { return m_curves; }

 private:
  Millard2012Curves m_curves;
  double m_damping;
};

class Millard2012Family final : public MuscleFamilyDefinition {
 public:
  MuscleFamily family() const override { return MuscleFamily::Millard2012; }
  std::string title() const override { return "Millard 2012"; }
  const char* parameterElement() const override { return "millard"; }
  std::vector<std::string> parameterAttributes() const override { return families::attributeNames(kFields); }
  void readParameters(const ParameterSource& e, MuscleParameters& p) const override {
    families::readNumberFields(e, kFields, p.millard);
  }
  void writeParameters(const MuscleParameters& p, ParameterSink& sink) const override {
    families::writeChangedNumberFields(p.millard, kFields, sink);
  }

  void validate(const MuscleParameters& p, const ParameterReport& r) const override {
    // Millard (2012) curves (OpenSim curve classes' property checks)
    const MillardCurveParameters& m = p.millard;
    // curve preconditions as in OpenSim's SmoothSegmentedFunctionFactory
    r.requireNonNegative("millard active_min_norm_fiber_length", m.active_min_norm_fiber_length, "");
    r.requireGreater("millard active_transition_norm_fiber_length", m.active_transition_norm_fiber_length,
                   m.active_min_norm_fiber_length, "active_min_norm_fiber_length");
    if (!(m.active_transition_norm_fiber_length < 1))
      r.fail("millard active_transition_norm_fiber_length = " + n(m.active_transition_norm_fiber_length) +
                     "; must be < 1");
    r.requireGreater("millard active_max_norm_fiber_length", m.active_max_norm_fiber_length, 1.0, "1");
    r.requireNonNegative("millard active_shallow_ascending_slope", m.active_shallow_ascending_slope, "");
    if (!(m.active_shallow_ascending_slope < 1.0 / (1.0 - m.active_transition_norm_fiber_length)))
      r.fail("millard active_shallow_ascending_slope = " + n(m.active_shallow_ascending_slope) +
                     "; must be < 1 / (1 - active_transition_norm_fiber_length) = " +
                     n(1.0 / (1.0 - m.active_transition_norm_fiber_length)));
    r.requireInRange("millard active_minimum_value", m.active_minimum_value, 0.0, 1.0, false, "", "[0, 1)");
    r.requireFinite("millard passive_strain_at_zero_force", m.passive_strain_at_zero_force);
    r.requireGreater("millard passive_strain_at_one_norm_force", m.passive_strain_at_one_norm_force,
                   m.passive_strain_at_zero_force, "passive_strain_at_zero_force");
    const double passive_span = m.passive_strain_at_one_norm_force - m.passive_strain_at_zero_force;
    r.requireGreater("millard passive_stiffness_at_one_norm_force", m.passive_stiffness_at_one_norm_force,
                   1.0 / passive_span, "1 / (strain_at_one_norm_force - strain_at_zero_force)");
    r.requireNonNegative("millard passive_stiffness_at_low_force", m.passive_stiffness_at_low_force, "");
    if (!(m.passive_stiffness_at_low_force < m.passive_stiffness_at_one_norm_force))
      r.fail("millard passive_stiffness_at_low_force = " + n(m.passive_stiffness_at_low_force) +
                     "; must be < passive_stiffness_at_one_norm_force = " + n(m.passive_stiffness_at_one_norm_force));
    r.requireUnitInterval("millard passive_curviness", m.passive_curviness);
    r.requireNonNegative("millard fv_concentric_slope_at_vmax", m.fv_concentric_slope_at_vmax, "");
    r.requireGreater("millard fv_concentric_slope_near_vmax", m.fv_concentric_slope_near_vmax,
                   m.fv_concentric_slope_at_vmax, "fv_concentric_slope_at_vmax");
    if (!(m.fv_concentric_slope_near_vmax < 1))
      r.fail("millard fv_concentric_slope_near_vmax = " + n(m.fv_concentric_slope_near_vmax) + "; must be < 1");
    r.requireGreater("millard fv_isometric_slope", m.fv_isometric_slope, 1.0, "1");
    r.requireGreater("millard fv_max_eccentric_force", m.fv_max_eccentric_force, 1.0, "1");
    r.requireNonNegative("millard fv_eccentric_slope_at_vmax", m.fv_eccentric_slope_at_vmax, "");
    r.requireGreater("millard fv_eccentric_slope_near_vmax", m.fv_eccentric_slope_near_vmax,
                   m.fv_eccentric_slope_at_vmax, "fv_eccentric_slope_at_vmax");
    if (!(m.fv_eccentric_slope_near_vmax < m.fv_max_eccentric_force - 1))
      r.fail("millard fv_eccentric_slope_near_vmax = " + n(m.fv_eccentric_slope_near_vmax) +
                     "; must be < fv_max_eccentric_force - 1 = " + n(m.fv_max_eccentric_force - 1));
    r.requireUnitInterval("millard fv_concentric_curviness", m.fv_concentric_curviness);
    r.requireUnitInterval("millard fv_eccentric_curviness", m.fv_eccentric_curviness);
    r.requirePositive("millard tendon_strain_at_one_norm_force", m.tendon_strain_at_one_norm_force, "");
    r.requireGreater("millard tendon_stiffness_at_one_norm_force", m.tendon_stiffness_at_one_norm_force,
                   1.0 / m.tendon_strain_at_one_norm_force, "1 / tendon_strain_at_one_norm_force");
    r.requireOpenUnitInterval("millard tendon_norm_force_at_toe_end", m.tendon_norm_force_at_toe_end);
    r.requireUnitInterval("millard tendon_curviness", m.tendon_curviness);
    r.requireNonNegative("millard fiber_damping", m.fiber_damping, "");
  }

  bool invertsForceVelocity(const MuscleParameters& p) const override {
    return Musculotendon::selectMillardFormulation(p) == MillardFormulation::ClassicHill;
  }
  std::string undampedClause(const MuscleParameters& p) const override {
    return " with fiber_damping = " + n(p.millard.fiber_damping) + " (below " + n(kMillardMinimumDamping) +
           ": classic Hill)";
  }
  std::string dampingRemedy(const MuscleParameters&) const override {
    return " (or give fiber_damping >= " + n(kMillardMinimumDamping) + ")";
  }
  double fiberDamping(const MuscleParameters& p) const override { return dampingOf(p); }
  // max(h / sin(alpha_max), min_norm_active_fiber_length l_M^o)
  double minimumFiberLengthFloor(const MuscleParameters& p) const override {
    return p.millard.active_min_norm_fiber_length * p.optimal_fiber_length;
  }
  double tendonStrainAtOneNormForce(const MuscleParameters& p) const override {
    return p.millard.tendon_strain_at_one_norm_force;
  }

  std::shared_ptr<const MuscleCurves> makeCurves(const MuscleParameters& p) const override {
    return std::make_shared<const MillardCurves>(p.millard, Musculotendon::selectMillardFormulation(p), dampingOf(p));
  }
  // the same formulation and bit-identical curve parameters
  bool sameCurves(const MuscleParameters& a, const MuscleParameters& b) const override {
    return Musculotendon::selectMillardFormulation(a) == Musculotendon::selectMillardFormulation(b) &&
           dampingOf(a) == dampingOf(b) &&
           std::memcmp(&a.millard, &b.millard, sizeof(MillardCurveParameters)) == 0;
  }
};

}  // namespace

const Millard2012Curves& millard2012CurvesOf(const MuscleCurves& curves) {
  const MillardCurves* c = dynamic_cast<const MillardCurves*>(&curves);
  MYO_DEMAND(c != nullptr, "millard2012CurvesOf: not a Millard 2012 muscle");
  return c->curves();
}

std::unique_ptr<const MuscleFamilyDefinition> makeMillard2012Family() {
  return std::make_unique<const Millard2012Family>();
}

}  // namespace myospace
