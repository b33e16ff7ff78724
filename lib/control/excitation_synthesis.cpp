#include "control/excitation_synthesis.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace myospace {
namespace {

// Thelen (2003) activation time-constant scaling tau_a (c + k a), tau_d / (c + k a).
constexpr double kThelenC = 0.5;
constexpr double kThelenK = 1.5;
// Absolute tolerance on u or a (dimensionless, both in [0, 1]): a few ulp of 1.
constexpr double kRootTolerance = 4e-16;

// Brent's method for a root of f in [lo, hi], f(lo) and f(hi) of opposite signs (or
// zero). Terminates within ~60 iterations at the bracket's resolution.
template <class F>
double findRoot(const F& f, double lo, double hi) {
  double a = lo, b = hi, fa = f(a), fb = f(b);
  if (fa == 0) return a;
  if (fb == 0) return b;
  MYO_DEMAND((fa < 0) != (fb < 0), "findRoot: the bracket does not change sign");
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb < 0) == (fc < 0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2 * 2.2e-16 * std::abs(b) + 0.5 * kRootTolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0) return b;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // inverse quadratic interpolation (secant when only two points are distinct)
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2 * m * s;
        q = 1 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2 * m * qa * (qa - r) - (b - a) * (r - 1));
        q = (qa - 1) * (r - 1) * (s - 1);
      }
      if (p > 0)
        q = -q;
      else
        p = -p;
      if (2 * p < std::min(3 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

double paperRisingTimeConstant(const ActivationModel& dyn, double u) {
  if (dyn.law == ActivationLaw::Schutte1993)  // T / (activation1 u + activation2), s (ActivationModel::of)
    return 1.0 / (u / dyn.activation_time_constant + (1.0 - u) / dyn.deactivation_time_constant);
  return (dyn.activation_time_constant - dyn.deactivation_time_constant) * u +
         dyn.deactivation_time_constant;  // Eq 5, u >= a
}

// laws whose time constant depends on u only (not on a): exponential over a period
bool constantTimeConstant(ActivationLaw law) {
  return law == ActivationLaw::Paper2005 || law == ActivationLaw::Schutte1993;
}

void demandValid(const ActivationModel& dyn) {
  MYO_DEMAND(dyn.activation_time_constant > 0 && dyn.deactivation_time_constant > 0,
             "activation time constants must be > 0");
  MYO_DEMAND(dyn.minimum_activation >= 0 && dyn.minimum_activation < 1,
             "minimum activation must be in [0, 1)");
}

// the plant's clamp of u and a (lib/muscle/activation_dynamics.h)
double clampToRange(const ActivationModel& dyn, double value) {
  return std::clamp(value, dyn.minimum_activation, 1.0);
}

}  // namespace

ActivationModel ActivationModel::of(const MuscleParameters& parameters) {
  if (parameters.activation_law == ActivationLaw::Schutte1993) {
    // tau(u) = T / (activation1 u + activation2) = 1 / (u / tau_a + (1 - u) / tau_d) with
    // tau_a = T / (activation1 + activation2) (u = 1) and tau_d = T / activation2 (u = 0);
    // infinite (activation frozen) where the rate constants are 0
    const Schutte1993Parameters& s = parameters.schutte;
    return {parameters.activation_law, s.time_scale / (s.activation1 + s.activation2),
            s.time_scale / s.activation2, parameters.minimum_activation};
  }
  return {parameters.activation_law, parameters.activation_time_constant,
          parameters.deactivation_time_constant, parameters.minimum_activation};
}

double calcActivationRate(const ActivationModel& dyn, double excitation, double activation) {
  demandValid(dyn);
  const double u = clampToRange(dyn, excitation), a = clampToRange(dyn, activation);
  double tau = 0;
  switch (dyn.law) {
    case ActivationLaw::Paper2005:  // Eq 5
    case ActivationLaw::Schutte1993:  // OpenSim Schutte1993Muscle_Deprecated (ActivationModel::of)
      tau = u >= a ? paperRisingTimeConstant(dyn, u) : dyn.deactivation_time_constant;
      break;
    case ActivationLaw::Thelen2003:  // Thelen (2003) Eq 1-2
      tau = u > a ? dyn.activation_time_constant * (kThelenC + kThelenK * a)
                  : dyn.deactivation_time_constant / (kThelenC + kThelenK * a);
      break;
  }
  return (u - a) / tau;  // Eq 4
}

double calcActivationAfter(const ActivationModel& dyn, double excitation, double activation,
                           double period) {
  demandValid(dyn);
  const double u = clampToRange(dyn, excitation), a0 = clampToRange(dyn, activation);
  MYO_DEMAND(period >= 0, "calcActivationAfter: period must be >= 0");
  if (u == a0 || period == 0) return a0;
  const bool rising = u > a0;
  if (constantTimeConstant(dyn.law)) {
    // constant tau over the period: exponential approach to u
    const double tau = rising ? paperRisingTimeConstant(dyn, u) : dyn.deactivation_time_constant;
    return u + (a0 - u) * std::exp(-period / tau);
  }
  // Thelen: solve time(a0 -> a1) = period for a1 between a0 and u (exponentiated forms)
  const double c = kThelenC, k = kThelenK;
  if (rising) {
    const double rate = 1.0 / (c + k * u);
    auto phi = [&](double a1) {
      return (u - a0) -
             (u - a1) * std::exp((period / dyn.activation_time_constant + k * (a1 - a0)) * rate);
    };
    return findRoot(phi, a0, u);
  }
  const double growth = std::exp((c + k * u) * period / dyn.deactivation_time_constant);
  auto phi = [&](double a1) { return (a0 - u) * (c + k * a1) - (a1 - u) * (c + k * a0) * growth; };
  return findRoot(phi, u, a0);
}

ExcitationResult calcExcitation(const ActivationModel& dyn, double activation,
                                double desired_activation, double period) {
  demandValid(dyn);
  MYO_DEMAND(period > 0, "calcExcitation: period must be > 0");
  MYO_DEMAND(activation >= 0 && activation <= 1 && desired_activation >= 0 && desired_activation <= 1,
             "calcExcitation: activations must be in [0, 1]");
  const double a0 = clampToRange(dyn, activation), a_d = desired_activation;
  const double u_min = dyn.minimum_activation;
  if (a_d == a0) return {a0, false};
  if (a_d < u_min) return {u_min, true};
  const bool rising = a_d > a0;
  const double c = kThelenC, k = kThelenK;

  if (constantTimeConstant(dyn.law)) {
    if (!rising) {
      // closed form on the tau_d branch
      const double E = std::exp(-period / dyn.deactivation_time_constant);
      const double u = (a_d - a0 * E) / (1 - E);
      if (u < u_min) return {u_min, true};
      return {u, false};
    }
    // a(T; u) - a_d rises with u on [a_d, 1]
    auto h = [&](double u) { return calcActivationAfter(dyn, u, a0, period) - a_d; };
    if (h(1.0) < 0) return {1.0, true};
    return {findRoot(h, a_d, 1.0), false};
  }

  if (rising) {
    // psi(u) > 0 exactly when a_d is reached in less than the period
    const double C = period / dyn.activation_time_constant + k * (a_d - a0);
    auto psi = [&](double u) { return (u - a_d) * std::exp(C / (c + k * u)) - (u - a0); };
    if (psi(1.0) < 0) return {1.0, true};
    return {findRoot(psi, a_d, 1.0), false};
  }
  // falling: psi_d(u) < 0 exactly when reaching a_d takes longer than the period
  auto psi_d = [&](double u) {
    return (a_d - u) * (c + k * a0) * std::exp((c + k * u) * period / dyn.deactivation_time_constant) -
           (a0 - u) * (c + k * a_d);
  };
  if (psi_d(u_min) < 0) return {u_min, true};
  return {findRoot(psi_d, u_min, a_d), false};
}

int calcExcitations(const std::vector<ActivationModel>& dynamics, const VectorX& activation,
                    const VectorX& desired_activation, double period, VectorX& excitation) {
  const int r = static_cast<int>(dynamics.size());
  MYO_DEMAND(activation.size() == r && desired_activation.size() == r,
             "calcExcitations: sizes differ");
  if (excitation.size() != r) excitation.resize(r);
  int saturated = 0;
  for (int i = 0; i < r; ++i) {
    const ExcitationResult result =
        calcExcitation(dynamics[i], activation(i), desired_activation(i), period);
    excitation(i) = result.excitation;
    saturated += result.saturated ? 1 : 0;
  }
  return saturated;
}

}  // namespace myospace
