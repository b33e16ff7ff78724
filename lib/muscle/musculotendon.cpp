#include "muscle/musculotendon.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {

namespace {

std::string element(const std::string& name) { return "<muscle name=\"" + name + "\">"; }

[[noreturn]] void fail(const std::string& name, const std::string& message) {
  throw InputError(SourceLocation{}, element(name), message);
}

// the Thelen parameters, checked for what the closed forms need (defaults for other families)
ThelenCurveParameters checkedThelen(const MuscleParameters& p, const std::string& name) {
  if (p.family != MuscleFamily::Thelen2003) return ThelenCurveParameters{};
  const ThelenCurveParameters& t = p.thelen;
  const double threshold = t.fv_linear_extrapolation_threshold;
  if (!(t.max_lengthening_force > 1))
    fail(name, "thelen max_lengthening_force = " + detail::formatNumber(t.max_lengthening_force) +
                   "; must be > 1");
  if (!(threshold < 1 && threshold * t.max_lengthening_force > 1))
    fail(name, "thelen fv_linear_extrapolation_threshold = " + detail::formatNumber(threshold) +
                   "; must be in (1 / max_lengthening_force, 1) = (" +
                   detail::formatNumber(1 / t.max_lengthening_force) +
                   ", 1) (at 1 the eccentric force-velocity branch is singular)");
  if (p.tendon == TendonModel::Elastic && !(p.minimum_activation >= 0.01))
    fail(name, "minimum_activation = " + detail::formatNumber(p.minimum_activation) +
                   "; an elastic-tendon Thelen2003 muscle needs >= 0.01 (OpenSim's rule: its "
                   "fibre velocity is singular at zero activation)");
  return t;
}

double minimumFiberLengthFloor(const MuscleParameters& p) {
  if (p.family == MuscleFamily::Millard2012)
    return p.millard.active_min_norm_fiber_length * p.optimal_fiber_length;
  if (p.family == MuscleFamily::DeGrooteFregly2016)
    return DeGrooteFregly2016Curves::kMinNormFiberLength * p.optimal_fiber_length;
  // Thelen2003: as OpenSim 4.6 (MuscleFixedWidthPennationModel): h / sin(alpha_max), which
  // is 0 for an unpennated muscle; 1 % of l_M^o only when alpha_max <= SimTK::SignificantReal.
  // An unpennated fibre may shorten to l_M = 0, where the Thelen curves are finite
  // (f_L = exp(-1 / gamma), f_PE = 0) and the clamp holds it.
  const double kSignificantReal = std::pow(2.220446049250313e-16, 0.875);  // SimTK: eps^(7/8)
  return p.max_pennation_angle > kSignificantReal ? 0.0 : 0.01 * p.optimal_fiber_length;
}

// the De Groote parameters, checked (defaults for other families)
DeGrooteFreglyCurveParameters checkedDeGroote(const MuscleParameters& p, const std::string& name) {
  if (p.family != MuscleFamily::DeGrooteFregly2016) return DeGrooteFreglyCurveParameters{};
  const DeGrooteFreglyCurveParameters& d = p.degroote;
  if (!(d.active_force_width_scale >= 1))
    fail(name, "degroote active_force_width_scale = " + detail::formatNumber(d.active_force_width_scale) +
                   "; must be >= 1");
  if (!(d.passive_fiber_strain_at_one_norm_force > 0))
    fail(name, "degroote passive_fiber_strain_at_one_norm_force = " +
                   detail::formatNumber(d.passive_fiber_strain_at_one_norm_force) + "; must be > 0");
  if (!(d.tendon_strain_at_one_norm_force > 0))
    fail(name, "degroote tendon_strain_at_one_norm_force = " +
                   detail::formatNumber(d.tendon_strain_at_one_norm_force) + "; must be > 0");
  if (!(d.fiber_damping >= 0))
    fail(name, "degroote fiber_damping = " + detail::formatNumber(d.fiber_damping) + "; must be >= 0");
  if (p.tendon == TendonModel::Elastic && d.fiber_damping == 0 && !(p.minimum_activation >= 0.01))
    fail(name, "minimum_activation = " + detail::formatNumber(p.minimum_activation) +
                   "; an elastic-tendon DeGrooteFregly2016 muscle without fibre damping needs >= 0.01 "
                   "(its fibre velocity is singular at zero activation)");
  return d;
}

}  // namespace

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
      m_thelen(checkedThelen(p, m_name)),
      m_degroote(checkedDeGroote(p, m_name)),
      m_max_fiber_velocity(p.max_contraction_velocity * p.optimal_fiber_length) {
  switch (p.family) {
    case MuscleFamily::Thelen2003:
      break;
    case MuscleFamily::Millard2012: {
      m_millard_formulation = selectMillardFormulation(p);
      if (m_millard_formulation == MillardFormulation::ClassicHill && !(p.minimum_activation >= 0.01))
        fail(m_name, "minimum_activation = " + detail::formatNumber(p.minimum_activation) +
                         "; an elastic-tendon Millard2012 muscle without fibre damping (fiber_damping "
                         "= " + detail::formatNumber(p.millard.fiber_damping) +
                         " < 0.001) needs >= 0.01 (OpenSim's rule)");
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
  }
}

CurveValue Musculotendon::calcActiveForceLength(double l) const {
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getActiveForceLength().calcValueAndSlope(l);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcActiveForceLength(l);
  return m_thelen.calcActiveForceLength(l);
}

CurveValue Musculotendon::calcPassiveForceLength(double l) const {
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getFiberForceLength().calcValueAndSlope(l);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcPassiveForceLength(l);
  return m_thelen.calcPassiveForceLength(l);
}

CurveValue Musculotendon::calcTendonForceLength(double l) const {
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
  if (m_p.family == MuscleFamily::Millard2012) return m_millard->getForceVelocity().calcValueAndSlope(v);
  if (m_p.family == MuscleFamily::DeGrooteFregly2016) return m_degroote.calcForceVelocity(v);
  return m_thelen.calcForceVelocity(v, activation);
}

}  // namespace myospace
