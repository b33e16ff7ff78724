#include "muscle/musculotendon.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "muscle/schutte1993.h"

namespace myospace {

namespace {

// the Thelen parameters (defaults for other families); the Model has checked them
ThelenCurveParameters checkedThelen(const MuscleParameters& p) {
  if (p.family != MuscleFamily::Thelen2003) return ThelenCurveParameters{};
  const ThelenCurveParameters& t = p.thelen;
  // the eccentric force-velocity branch is extended linearly above threshold * Flen > 1
  MYO_DEMAND(t.max_lengthening_force > 1 && t.fv_linear_extrapolation_threshold < 1 &&
                 t.fv_linear_extrapolation_threshold * t.max_lengthening_force > 1,
             "Thelen force-velocity extrapolation parameters not checked by the Model");
  return t;
}

double minimumFiberLengthFloor(const MuscleParameters& p) {
  if (p.family == MuscleFamily::Millard2012)
    return p.millard.active_min_norm_fiber_length * p.optimal_fiber_length;
  if (p.family == MuscleFamily::DeGrooteFregly2016)
    return DeGrooteFregly2016Curves::kMinNormFiberLength * p.optimal_fiber_length;
  // Schutte1993: OpenSim's class has no fibre-length clamp; its contraction
  // (schutte1993.cpp) never applies one. The floor the equilibrium and stiff-tendon
  // computations use is the muscle width l_M^o sin(alpha_o) (computeIsometricForce's).
  if (p.family == MuscleFamily::Schutte1993)
    return p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  // Thelen2003: as OpenSim 4.6 (MuscleFixedWidthPennationModel): h / sin(alpha_max), which
  // is 0 for an unpennated muscle; 1 % of l_M^o only when alpha_max <= SimTK::SignificantReal.
  // An unpennated fibre may shorten to l_M = 0, where the Thelen curves are finite
  // (f_L = exp(-1 / gamma), f_PE = 0) and the clamp holds it.
  const double kSignificantReal = std::pow(2.220446049250313e-16, 0.875);  // SimTK: eps^(7/8)
  return p.max_pennation_angle > kSignificantReal ? 0.0 : 0.01 * p.optimal_fiber_length;
}

// the De Groote parameters (defaults for other families); the Model has checked them
DeGrooteFreglyCurveParameters checkedDeGroote(const MuscleParameters& p) {
  if (p.family != MuscleFamily::DeGrooteFregly2016) return DeGrooteFreglyCurveParameters{};
  const DeGrooteFreglyCurveParameters& d = p.degroote;
  MYO_DEMAND(d.active_force_width_scale >= 1 && d.passive_fiber_strain_at_one_norm_force > 0 &&
                 d.tendon_strain_at_one_norm_force > 0 && d.fiber_damping >= 0,
             "De Groote curve parameters not checked by the Model");
  return d;
}

}  // namespace

bool invertsForceVelocity(const MuscleParameters& p) {
  if (p.tendon != TendonModel::Elastic) return false;  // a stiff tendon gives v from l(q)
  switch (p.family) {
    case MuscleFamily::Thelen2003:
      return true;
    case MuscleFamily::Millard2012:
      return Musculotendon::selectMillardFormulation(p) == MillardFormulation::ClassicHill;
    case MuscleFamily::DeGrooteFregly2016:
      return p.degroote.fiber_damping == 0;
    case MuscleFamily::Schutte1993:
      return false;  // damped (calcFiberVelocity is defined at zero activation)
  }
  return true;
}

MillardFormulation Musculotendon::selectMillardFormulation(const MuscleParameters& p) {
  if (p.tendon == TendonModel::Elastic && p.millard.fiber_damping < kMillardMinimumDamping)
    return MillardFormulation::ClassicHill;
  return MillardFormulation::Damped;
}

Musculotendon::Musculotendon(const MuscleParameters& p, std::string name,
                             std::shared_ptr<const Millard2012Curves> shared_millard_curves)
    : m_p(p),
      m_name(std::move(name)),
      m_activation(p),
      m_pennation(p.optimal_fiber_length, p.pennation_angle_at_optimal, p.max_pennation_angle,
                  minimumFiberLengthFloor(p)),
      m_thelen(checkedThelen(p)),
      m_degroote(checkedDeGroote(p)),
      m_max_fiber_velocity(p.family == MuscleFamily::Schutte1993
                               ? p.optimal_fiber_length / p.schutte.time_scale  // l_M^o / T, m/s
                               : p.max_contraction_velocity * p.optimal_fiber_length) {
  MYO_DEMAND(!invertsForceVelocity(p) || p.minimum_activation >= kMinimumActivationWithoutDamping,
             "minimum activation below the fibre-velocity inversion's need, not checked by the Model");
  switch (p.family) {
    case MuscleFamily::Thelen2003:
      break;
    case MuscleFamily::Millard2012: {
      m_millard_formulation = selectMillardFormulation(p);
      m_damping = p.millard.fiber_damping >= kMillardMinimumDamping ? p.millard.fiber_damping : 0.0;
      if (shared_millard_curves) {
        MYO_DEMAND(shared_millard_curves->getFormulation() == m_millard_formulation,
                   "shared Millard curves were built for another formulation");
        m_millard = std::move(shared_millard_curves);
      } else {
        m_millard = std::make_shared<const Millard2012Curves>(p.millard, m_millard_formulation);
      }
      break;
    }
    case MuscleFamily::DeGrooteFregly2016:
      m_damping = p.degroote.fiber_damping;
      break;
    case MuscleFamily::Schutte1993:
      MYO_DEMAND(p.schutte.time_scale > 0 && p.schutte.damping > 0,
                 "Schutte1993 time_scale and damping not checked by the Model");
      m_damping = p.schutte.damping;
      break;
  }
}

namespace {

CurveValue fromFunction(const Function& f, double x) {
  const FunctionValue v = f.calcDerivatives(x);
  return {v.value, v.d1};
}

}  // namespace

CurveValue Musculotendon::calcSchutteCurve(int which, double x) const {
  const Schutte1993Parameters& s = m_p.schutte;
  switch (which) {
    case 0: {  // active: f_L(l~), clamped at 0 as computeActuation
      const CurveValue v = fromFunction(s.active_force_length, x);
      return v.value < 0 ? CurveValue{0.0, 0.0} : v;
    }
    case 1: {  // passive: calcNonzeroPassiveForce(l~, 0)
      if (s.passive_curve_given) return fromFunction(s.passive_force_length, x);
      const double e = std::exp(8.0 * (x - 1.0)) / std::exp(4.0);
      return {e, 8.0 * e};
    }
    default: {  // tendon: calcTendonForce, argument l~_T = l_T / l_T^s, strain l~_T - 1
      const double strain = x - 1.0;
      if (strain < 0.0) return {0.0, 0.0};
      return fromFunction(s.tendon_force_length, strain);
    }
  }
}

CurveValue Musculotendon::calcActiveForceLength(double l) const {
  if (m_p.family == MuscleFamily::Schutte1993) return calcSchutteCurve(0, l);
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getActiveForceLength().calcValueAndSlope(l);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcActiveForceLength(l);
  return m_thelen.calcActiveForceLength(l);
}

CurveValue Musculotendon::calcPassiveForceLength(double l) const {
  if (m_p.family == MuscleFamily::Schutte1993) return calcSchutteCurve(1, l);
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getFiberForceLength().calcValueAndSlope(l);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcPassiveForceLength(l);
  return m_thelen.calcPassiveForceLength(l);
}

CurveValue Musculotendon::calcTendonForceLength(double l) const {
  if (m_p.family == MuscleFamily::Schutte1993) return calcSchutteCurve(2, l);
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getTendonForceLength().calcValueAndSlope(l);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcTendonForceLength(l);
  return m_thelen.calcTendonForceLength(l);
}

double Musculotendon::calcActiveForceLengthValue(double l) const {
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getActiveForceLength().calcValue(l);
  return calcActiveForceLength(l).value;
}

double Musculotendon::calcPassiveForceLengthValue(double l) const {
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getFiberForceLength().calcValue(l);
  return calcPassiveForceLength(l).value;
}

double Musculotendon::calcTendonForceLengthValue(double l) const {
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getTendonForceLength().calcValue(l);
  return calcTendonForceLength(l).value;
}

CurveValue Musculotendon::calcForceVelocity(double v, double activation) const {
  if (m_p.family == MuscleFamily::Schutte1993) return calcSchutte1993ForceVelocity(v);
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getForceVelocity().calcValueAndSlope(v);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcForceVelocity(v);
  return m_thelen.calcForceVelocity(v, activation);
}

}  // namespace myospace
