/// @file schutte1993_family.cpp
/// The Schutte (1993) family (schutte1993.h): OpenSim 4.6's Schutte1993Muscle_Deprecated,
/// tabulated SIMM-spline curves and its own damped closed-form fibre velocity, velocities
/// normalised by l_M^o / time_scale. It computes its whole contraction and its equilibrium
/// itself (OpenSim's computeActuation and computeIsometricForce), has no fibre-length clamp
/// in its contraction and needs activation_law = schutte1993, an elastic tendon and a_min = 0.

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/error.h"
#include "muscle/equilibrium.h"
#include "muscle/families/number_fields.h"
#include "muscle/schutte1993.h"

namespace myospace {
namespace {

using families::NumberField;

std::string n(double v) { return detail::formatNumber(v); }

// the Model's plausible time constants, s (model.cpp)
constexpr double kMinTimeConstant = 1e-4;
constexpr double kMaxTimeConstant = 10.0;

// <schutte1993> attributes (OpenSim property names); its curves are the function children
const std::vector<NumberField<Schutte1993Parameters>> kFields = {
    {"time_scale", &Schutte1993Parameters::time_scale},
    {"activation1", &Schutte1993Parameters::activation1},
    {"activation2", &Schutte1993Parameters::activation2},
    {"damping", &Schutte1993Parameters::damping}};

CurveValue fromFunction(const Function& f, double x) {
  const FunctionValue v = f.calcDerivatives(x);
  return {v.value, v.d1};
}

class SchutteCurves final : public MuscleCurves {
 public:
  explicit SchutteCurves(const Schutte1993Parameters& p) : m_p(p) {}
  // f_L(l~), clamped at 0 as computeActuation
  CurveValue activeForceLength(double x) const override {
    const CurveValue v = fromFunction(m_p.active_force_length, x);
    return v.value < 0 ? CurveValue{0.0, 0.0} : v;
  }
  // calcNonzeroPassiveForce(l~, 0)
  CurveValue passiveForceLength(double x) const override {
    if (m_p.passive_curve_given) return fromFunction(m_p.passive_force_length, x);
    const double e = std::exp(8.0 * (x - 1.0)) / std::exp(4.0);
    return {e, 8.0 * e};
  }
  // calcTendonForce, argument l~_T = l_T / l_T^s, strain l~_T - 1
  CurveValue tendonForceLength(double x) const override {
    const double strain = x - 1.0;
    if (strain < 0.0) return {0.0, 0.0};
    return fromFunction(m_p.tendon_force_length, strain);
  }
  CurveValue forceVelocity(double v, double) const override { return calcSchutte1993ForceVelocity(v); }
  // not used by the contraction (calcOwnElasticTendonContraction); calcFiberVelocity's law
  // for callers that ask the curves directly
  DampedVelocity solveNormFiberVelocity(double a, double fal, double target) const override {
    const double v = calcSchutte1993NormFiberVelocity(m_p.damping, a, a * fal, std::max(target, 0.0));
    return {v, calcSchutte1993ForceVelocity(v).value};
  }
  bool calcOwnElasticTendonContraction(const Musculotendon& muscle, double a, double l, double l_dot,
                                       double fiber_length, ContractionInfo* out) const override {
    *out = calcSchutte1993Contraction(muscle, a, l, l_dot, fiber_length);
    return true;
  }
  // OpenSim's own iteration (computeIsometricForce), static, 0.01 N
  bool calcOwnEquilibrium(const Musculotendon& muscle, double a, double l, EquilibriumResult* out) const override {
    const Schutte1993Isometric iso = calcSchutte1993IsometricForce(muscle, a, l);
    out->fiber_length = iso.fiber_length;
    out->tendon_force = iso.tendon_force;
    out->iterations = iso.iterations;
    out->at_lower_bound = false;
    return true;
  }

 private:
  Schutte1993Parameters m_p;
};

class Schutte1993Family final : public MuscleFamilyDefinition {
 public:
  MuscleFamily family() const override { return MuscleFamily::Schutte1993; }
  std::string title() const override { return "Schutte 1993"; }
  const char* parameterElement() const override { return "schutte1993"; }
  std::vector<std::string> parameterAttributes() const override { return families::attributeNames(kFields); }
  std::vector<std::string> parameterFunctions() const override {
    return {"tendon_force_length", "active_force_length", "passive_force_length"};
  }
  // absent curves: OpenSim's defaults; an absent passive curve: OpenSim's exponential
  void readParameters(const ParameterSource& e, MuscleParameters& p) const override {
    Schutte1993Parameters& sc = p.schutte;
    families::readNumberFields(e, kFields, sc);
    if (e.hasFunction("tendon_force_length")) sc.tendon_force_length = e.function("tendon_force_length");
    if (e.hasFunction("active_force_length")) sc.active_force_length = e.function("active_force_length");
    if (e.hasFunction("passive_force_length")) {
      sc.passive_force_length = e.function("passive_force_length");
      sc.passive_curve_given = true;
    }
  }
  // every number and curve written out (the block is self-contained), for a Schutte muscle
  // and for any muscle with the Schutte activation law (which reads time_scale, activation1, 2)
  void writeParameters(const MuscleParameters& p, ParameterSink& sink) const override {
    if (!(p.family == MuscleFamily::Schutte1993 || p.activation_law == ActivationLaw::Schutte1993)) return;
    const Schutte1993Parameters& sc = p.schutte;
    families::writeNumberFields(sc, kFields, sink);
    sink.function("tendon_force_length", sc.tendon_force_length);
    sink.function("active_force_length", sc.active_force_length);
    if (sc.passive_curve_given) sink.function("passive_force_length", sc.passive_force_length);
  }

  void validate(const MuscleParameters& p, const ParameterReport& r) const override {
    // Schutte (1993) (OpenSim Schutte1993Muscle_Deprecated): calcFiberVelocity divides by
    // damping, the rates by time_scale; activation1 = activation2 = 0 freezes activation
    // (Arnold2010's patellar ligaments), as in OpenSim
    const Schutte1993Parameters& sc = p.schutte;
    r.requirePositive("schutte1993 time_scale", sc.time_scale, " s");
    if (sc.time_scale > 0 && (sc.time_scale < kMinTimeConstant || sc.time_scale > kMaxTimeConstant))
      r.fail("schutte1993 time_scale = " + n(sc.time_scale) + " s: implausible (outside [1e-4, 10] s)");
    r.requireNonNegative("schutte1993 activation1", sc.activation1, "");
    r.requireNonNegative("schutte1993 activation2", sc.activation2, "");
    r.requirePositive("schutte1993 damping", sc.damping, "");
    // the curves' knots: the right-hand side stays finite for any finite state (the splines
    // extrapolate linearly); |x|, |y| <= 1e6 bounds them (OpenSim's own curves reach 345)
    const std::pair<const char*, const Function*> curves[] = {{"tendon_force_length", &sc.tendon_force_length},
                                                              {"active_force_length", &sc.active_force_length},
                                                              {"passive_force_length", &sc.passive_force_length}};
    for (const auto& [curve, f] : curves) {
      std::vector<double> values = f->x();
      values.insert(values.end(), f->y().begin(), f->y().end());
      values.insert(values.end(), f->coefficients().begin(), f->coefficients().end());
      for (double v : values)
        if (!(std::abs(v) <= 1e6))
          r.fail(std::string("schutte1993 ") + curve + ": value " + n(v) + "; its knots and coefficients must lie in [-1e6, 1e6]");
    }
    if (p.family == MuscleFamily::Schutte1993 && p.activation_law != ActivationLaw::Schutte1993)
      r.fail("family = schutte1993 needs activation_law = schutte1993 (OpenSim's class has only that law)");
    if (p.family == MuscleFamily::Schutte1993 && p.tendon != TendonModel::Elastic)
      r.fail("family = schutte1993 needs tendon = elastic (OpenSim's class always has a compliant tendon)");
    if (p.family == MuscleFamily::Schutte1993 && p.minimum_activation != 0)
      r.fail("minimum_activation = " + n(p.minimum_activation) +
                     "; family = schutte1993 has none (OpenSim's class does not bound activation): give 0");
  }

  bool invertsForceVelocity(const MuscleParameters&) const override {
    return false;  // damped (calcFiberVelocity is defined at zero activation)
  }
  double fiberDamping(const MuscleParameters& p) const override { return p.schutte.damping; }
  // l_M^o / T, m/s
  double maxFiberVelocity(const MuscleParameters& p) const override {
    return p.optimal_fiber_length / p.schutte.time_scale;
  }
  // OpenSim's class has no fibre-length clamp; its contraction (schutte1993.cpp) never
  // applies one. The floor the equilibrium and stiff-tendon computations use is the muscle
  // width l_M^o sin(alpha_o) (computeIsometricForce's).
  double minimumFiberLengthFloor(const MuscleParameters& p) const override {
    return p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  }
  // the tabulated curve's strain at f_T = 1 (OpenSim's default curve: 0.033), by bisection on
  // the rising part of the curve, [0, 1]; the Thelen value when the curve stays below 1 there
  double tendonStrainAtOneNormForce(const MuscleParameters& p) const override {
    double lo = 0.0, hi = 1.0;
    if (!(p.schutte.tendon_force_length.calcValue(hi) >= 1.0)) return p.thelen.tendon_strain_at_max_force;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (p.schutte.tendon_force_length.calcValue(mid) < 1.0 ? lo : hi) = mid;
    }
    return hi;
  }
  std::string describe(const MuscleParameters& p, std::string (*n)(double)) const override {
    const Schutte1993Parameters& s = p.schutte;
    return "  (time_scale " + n(s.time_scale) + " s, activation1 " + n(s.activation1) + ", activation2 " +
           n(s.activation2) + ", damping " + n(s.damping) +
           (s.passive_curve_given ? "" : ", exponential passive force") + ")";
  }

  std::shared_ptr<const MuscleCurves> makeCurves(const MuscleParameters& p) const override {
    MYO_DEMAND(p.schutte.time_scale > 0 && p.schutte.damping > 0,
               "Schutte1993 time_scale and damping not checked by the Model");
    return std::make_shared<const SchutteCurves>(p.schutte);
  }
};

}  // namespace

std::unique_ptr<const MuscleFamilyDefinition> makeSchutte1993Family() {
  return std::make_unique<const Schutte1993Family>();
}

}  // namespace myospace
