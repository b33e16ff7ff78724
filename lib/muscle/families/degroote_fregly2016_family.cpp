/// @file degroote_fregly2016_family.cpp
/// The De Groote et al. (2016) family (degroote_fregly2016_curves.h): OpenSim's
/// DeGrooteFregly2016Muscle. With fiber_damping > 0 the fibre velocity solves the damped
/// balance by a bracketed Newton iteration on the closed-form f_V; with fiber_damping = 0 it
/// is the closed-form inverse f_V^-1 (OpenSim's explicit mode), which needs a_min >= 0.01
/// (our rule, as for the other undamped models). OpenSim's De Groote muscle uses the
/// normalised tendon force as its state; here, as for every family, the state is l_M.

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "muscle/families/built_in_curves.h"
#include "muscle/families/number_fields.h"

namespace myospace {
namespace {

using families::NumberField;

std::string n(double v) { return detail::formatNumber(v); }

// <degroote> attributes
const std::vector<NumberField<DeGrooteFreglyCurveParameters>> kFields = {
    {"active_force_width_scale", &DeGrooteFreglyCurveParameters::active_force_width_scale},
    {"passive_fiber_strain_at_one_norm_force", &DeGrooteFreglyCurveParameters::passive_fiber_strain_at_one_norm_force},
    {"tendon_strain_at_one_norm_force", &DeGrooteFreglyCurveParameters::tendon_strain_at_one_norm_force},
    {"fiber_damping", &DeGrooteFreglyCurveParameters::fiber_damping}};

// De Groote damped velocity: a f_L f_V(v~) + beta v~ = target with the closed-form f_V, by a
// Newton iteration safeguarded by a bracket that is widened until it holds the root
DampedVelocity solveDampedVelocity(const DeGrooteFregly2016Curves& curves, double afl, double beta, double target) {
  auto residual = [&](double v, double* slope) {
    const CurveValue fv = curves.calcForceVelocity(v);
    *slope = afl * fv.slope + beta;
    return afl * fv.value + beta * v - target;
  };
  double slope;
  double lo = -1, hi = 1;
  for (int k = 0; k < 200 && residual(lo, &slope) > 0; ++k) lo *= 2;
  for (int k = 0; k < 200 && residual(hi, &slope) < 0; ++k) hi *= 2;
  double v = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const double g = residual(v, &slope);
    if (g == 0) break;
    (g < 0 ? lo : hi) = v;
    double next = slope > 0 ? v - g / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - v) <= 1e-15 * (1 + std::abs(v));
    v = next;
    if (done) break;
  }
  return {v, curves.calcForceVelocity(v).value};
}

class DeGrooteCurves final : public MuscleCurves {
 public:
  explicit DeGrooteCurves(const DeGrooteFreglyCurveParameters& p) : m_curves(p), m_damping(p.fiber_damping) {}
  CurveValue activeForceLength(double l) const override { return m_curves.calcActiveForceLength(l); }
  CurveValue passiveForceLength(double l) const override { return m_curves.calcPassiveForceLength(l); }
  CurveValue tendonForceLength(double l) const override { return m_curves.calcTendonForceLength(l); }
  CurveValue forceVelocity(double v, double) const override { return m_curves.calcForceVelocity(v); }
  DampedVelocity solveNormFiberVelocity(double a, double fal, double target) const override {
    if (m_damping > 0) return solveDampedVelocity(m_curves, a * fal, m_damping, target);
    const double fv = target / std::max(a * fal, kMinActiveForceLengthScale);
    return {m_curves.calcForceVelocityInverse(fv).value, fv};
  }
  const DeGrooteFregly2016Curves& curves() const { return m_curves; }

 private:
  DeGrooteFregly2016Curves m_curves;
  double m_damping;
};

class DeGrooteFregly2016Family final : public MuscleFamilyDefinition {
 public:
  MuscleFamily family() const override { return MuscleFamily::DeGrooteFregly2016; }
  std::string title() const override { return "De Groote 2016"; }
  const char* parameterElement() const override { return "degroote"; }
  std::vector<std::string> parameterAttributes() const override { return families::attributeNames(kFields); }
  void readParameters(const ParameterSource& e, MuscleParameters& p) const override {
    families::readNumberFields(e, kFields, p.degroote);
  }
  void writeParameters(const MuscleParameters& p, ParameterSink& sink) const override {
    families::writeChangedNumberFields(p.degroote, kFields, sink);
  }

  void validate(const MuscleParameters& p, const ParameterReport& r) const override {
    // De Groote et al. (2016) curves (OpenSim DeGrooteFregly2016Muscle property checks)
    const DeGrooteFreglyCurveParameters& g = p.degroote;
    r.requireFinite("degroote active_force_width_scale", g.active_force_width_scale);
    if (!(g.active_force_width_scale >= 1))
      r.fail("degroote active_force_width_scale = " + n(g.active_force_width_scale) + "; must be >= 1");
    r.requirePositive("degroote passive_fiber_strain_at_one_norm_force", g.passive_fiber_strain_at_one_norm_force, "");
    r.requirePositive("degroote tendon_strain_at_one_norm_force", g.tendon_strain_at_one_norm_force, "");
    r.requireNonNegative("degroote fiber_damping", g.fiber_damping, "");
  }

  bool invertsForceVelocity(const MuscleParameters& p) const override { return p.degroote.fiber_damping == 0; }
  std::string undampedClause(const MuscleParameters&) const override { return " with fiber_damping = 0"; }
  std::string dampingRemedy(const MuscleParameters&) const override { return " (or give fiber_damping > 0)"; }
  double fiberDamping(const MuscleParameters& p) const override { return p.degroote.fiber_damping; }
  // max(h / sin(alpha_max), 0.2 l_M^o): the curves' lower domain end
  double minimumFiberLengthFloor(const MuscleParameters& p) const override {
    return DeGrooteFregly2016Curves::kMinNormFiberLength * p.optimal_fiber_length;
  }
  double tendonStrainAtOneNormForce(const MuscleParameters& p) const override {
    return p.degroote.tendon_strain_at_one_norm_force;
  }

  std::shared_ptr<const MuscleCurves> makeCurves(const MuscleParameters& p) const override {
    const DeGrooteFreglyCurveParameters& d = p.degroote;
    MYO_DEMAND(d.active_force_width_scale >= 1 && d.passive_fiber_strain_at_one_norm_force > 0 &&
                   d.tendon_strain_at_one_norm_force > 0 && d.fiber_damping >= 0,
               "De Groote curve parameters not checked by the Model");
    return std::make_shared<const DeGrooteCurves>(d);
  }
};

}  // namespace

const DeGrooteFregly2016Curves& deGrooteFregly2016CurvesOf(const MuscleCurves& curves) {
  const DeGrooteCurves* c = dynamic_cast<const DeGrooteCurves*>(&curves);
  MYO_DEMAND(c != nullptr, "deGrooteFregly2016CurvesOf: not a De Groote-Fregly 2016 muscle");
  return c->curves();
}

std::unique_ptr<const MuscleFamilyDefinition> makeDeGrooteFregly2016Family() {
  return std::make_unique<const DeGrooteFregly2016Family>();
}

}  // namespace myospace
