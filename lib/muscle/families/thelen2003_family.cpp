/// @file thelen2003_family.cpp
/// The Thelen (2003) family (thelen2003_curves.h): OpenSim's Thelen2003Muscle. Its fibre
/// velocity inverts the force-velocity relation in closed form (Thelen 2003 Eq 6-7 with
/// OpenSim's linear extrapolation), so it needs a_min >= 0.01; its fibre-length floor is
/// OpenSim 4.6's h / sin(alpha_max) alone (musculotendon.h).

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "muscle/families/built_in_curves.h"
#include "muscle/families/number_fields.h"

namespace myospace {
namespace {

using families::NumberField;

// <thelen> attributes
const std::vector<NumberField<ThelenCurveParameters>> kFields = {
    {"tendon_strain_at_max_force", &ThelenCurveParameters::tendon_strain_at_max_force},
    {"fiber_strain_at_max_passive", &ThelenCurveParameters::fiber_strain_at_max_passive},
    {"active_force_length_width", &ThelenCurveParameters::active_force_length_width},
    {"passive_force_length_shape", &ThelenCurveParameters::passive_force_length_shape},
    {"force_velocity_shape", &ThelenCurveParameters::force_velocity_shape},
    {"max_lengthening_force", &ThelenCurveParameters::max_lengthening_force},
    {"fv_linear_extrapolation_threshold", &ThelenCurveParameters::fv_linear_extrapolation_threshold}};

class ThelenCurves final : public MuscleCurves {
 public:
  explicit ThelenCurves(const ThelenCurveParameters& p) : m_curves(p) {}
  CurveValue activeForceLength(double l) const override { return m_curves.calcActiveForceLength(l); }
  CurveValue passiveForceLength(double l) const override { return m_curves.calcPassiveForceLength(l); }
  CurveValue tendonForceLength(double l) const override { return m_curves.calcTendonForceLength(l); }
  CurveValue forceVelocity(double v, double a) const override { return m_curves.calcForceVelocity(v, a); }
  DampedVelocity solveNormFiberVelocity(double a, double fal, double target) const override {
    // Thelen (2003) Eq 6-7: invert the force-velocity relation
    const double fv = target / std::max(a * fal, kMinActiveForceLengthScale);
    return {m_curves.calcNormFiberVelocity(fv, a).value, fv};
  }
  const Thelen2003Curves& curves() const { return m_curves; }

 private:
  Thelen2003Curves m_curves;
};

class Thelen2003Family final : public MuscleFamilyDefinition {
 public:
  MuscleFamily family() const override { return MuscleFamily::Thelen2003; }
  std::string title() const override { return "Thelen 2003"; }
  const char* parameterElement() const override { return "thelen"; }
  std::vector<std::string> parameterAttributes() const override { return families::attributeNames(kFields); }
  void readParameters(const ParameterSource& e, MuscleParameters& p) const override {
    families::readNumberFields(e, kFields, p.thelen);
  }
  void writeParameters(const MuscleParameters& p, ParameterSink& sink) const override {
    families::writeChangedNumberFields(p.thelen, kFields, sink);
  }

  // OpenSim Thelen2003Muscle property checks
  void validate(const MuscleParameters& p, const ParameterReport& r) const override {
    const ThelenCurveParameters& t = p.thelen;
    r.requirePositive("thelen tendon_strain_at_max_force", t.tendon_strain_at_max_force, "");
    r.requirePositive("thelen fiber_strain_at_max_passive", t.fiber_strain_at_max_passive, "");
    r.requirePositive("thelen active_force_length_width", t.active_force_length_width, "");
    r.requirePositive("thelen passive_force_length_shape", t.passive_force_length_shape, "");
    r.requirePositive("thelen force_velocity_shape", t.force_velocity_shape, "");
    r.requireGreater("thelen max_lengthening_force", t.max_lengthening_force, 1.0, "1");
    // the curve is extended linearly above threshold * Flen, which must lie above isometric (1)
    r.requireGreater("thelen fv_linear_extrapolation_threshold", t.fv_linear_extrapolation_threshold,
                     1.0 / t.max_lengthening_force, "1 / max_lengthening_force");
    if (!(t.fv_linear_extrapolation_threshold < 1))
      r.fail("thelen fv_linear_extrapolation_threshold = " + detail::formatNumber(t.fv_linear_extrapolation_threshold) +
             "; must be < 1");
  }

  bool invertsForceVelocity(const MuscleParameters&) const override { return true; }

  // as OpenSim 4.6 (MuscleFixedWidthPennationModel): h / sin(alpha_max), which is 0 for an
  // unpennated muscle; 1 % of l_M^o only when alpha_max <= SimTK::SignificantReal. An
  // unpennated fibre may shorten to l_M = 0, where the Thelen curves are finite
  // (f_L = exp(-1 / gamma), f_PE = 0) and the clamp holds it.
  double minimumFiberLengthFloor(const MuscleParameters& p) const override {
    const double kSignificantReal = std::pow(2.220446049250313e-16, 0.875);  // SimTK: eps^(7/8)
    return p.max_pennation_angle > kSignificantReal ? 0.0 : 0.01 * p.optimal_fiber_length;
  }
  double tendonStrainAtOneNormForce(const MuscleParameters& p) const override {
    return p.thelen.tendon_strain_at_max_force;
  }

  std::shared_ptr<const MuscleCurves> makeCurves(const MuscleParameters& p) const override {
    const ThelenCurveParameters& t = p.thelen;
    // the eccentric force-velocity branch is extended linearly above threshold * Flen > 1
    MYO_DEMAND(t.max_lengthening_force > 1 && t.fv_linear_extrapolation_threshold < 1 &&
                   t.fv_linear_extrapolation_threshold * t.max_lengthening_force > 1,
               "Thelen force-velocity extrapolation parameters not checked by the Model");
    return std::make_shared<const ThelenCurves>(t);
  }
};

}  // namespace

const Thelen2003Curves& thelen2003CurvesOf(const MuscleCurves& curves) {
  const ThelenCurves* c = dynamic_cast<const ThelenCurves*>(&curves);
  MYO_DEMAND(c != nullptr, "thelen2003CurvesOf: not a Thelen 2003 muscle");
  return c->curves();
}

std::unique_ptr<const MuscleFamilyDefinition> makeThelen2003Family() {
  return std::make_unique<const Thelen2003Family>();
}

}  // namespace myospace
