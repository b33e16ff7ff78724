#include "muscle/contraction_dynamics.h"

#include <algorithm>
#include <cmath>

namespace myospace {

namespace {

// normalised fibre velocities this small are rounding (curve values at knots are exact only
// to ~1e-30): they count as "not lengthening" in the minimum-length clamp
constexpr double kRoundingVelocity = 1e-12;

// f(v~) = a f_L f_V(v~) + beta v~ - target along the linear extension x -> y0 + s (x - x0)
double solveLinearPiece(double afl, double beta, double target, double x0, double y0, double s) {
  return x0 + (target - afl * y0 - beta * x0) / (afl * s + beta);
}

}  // namespace

DampedVelocity solveDampedNormFiberVelocity(const QuinticBezierCurve& fv, double afl, double beta,
                                            double target) {
  // residual g(v~) = a f_L f_V(v~) + beta v~ - target is strictly increasing (beta > 0)
  const int n = fv.getNumSegments();
  const QuinticBezierSegment& first = fv.getSegment(0);
  const QuinticBezierSegment& last = fv.getSegment(n - 1);
  auto residualAtKnot = [&](double x, double y) { return afl * y + beta * x - target; };
  // below -v_max or above +v_max: the curve is linear there, solve directly
  if (residualAtKnot(first.getXBegin(), first.getYBegin()) >= 0) {
    const double v = solveLinearPiece(afl, beta, target, first.getXBegin(), first.getYBegin(),
                                      fv.getLeftSlope());
    return {v, first.getYBegin() + fv.getLeftSlope() * (v - first.getXBegin())};
  }
  if (residualAtKnot(last.getXEnd(), last.getYEnd()) <= 0) {
    const double v = solveLinearPiece(afl, beta, target, last.getXEnd(), last.getYEnd(),
                                      fv.getRightSlope());
    return {v, last.getYEnd() + fv.getRightSlope() * (v - last.getXEnd())};
  }
  // the segment where the residual changes sign
  int i = 0;
  double g_end = residualAtKnot(first.getXEnd(), first.getYEnd());
  while (g_end < 0 && i + 1 < n) {
    ++i;
    g_end = residualAtKnot(fv.getSegment(i).getXEnd(), fv.getSegment(i).getYEnd());
  }
  const QuinticBezierSegment& s = fv.getSegment(i);
  if (g_end == 0) return {s.getXEnd(), s.getYEnd()};  // exactly at a knot (e.g. isometric)
  const double g_begin = residualAtKnot(s.getXBegin(), s.getYBegin());
  // Newton in the segment parameter u, safeguarded by the bracket [lo, hi]
  double lo = 0, hi = 1;
  double u = g_end > g_begin ? -g_begin / (g_end - g_begin) : 0.5;
  const double tol = 1e-15 * (1.0 + std::abs(target));
  for (int it = 0; it < 60; ++it) {
    const double g = afl * s.calcY(u) + beta * s.calcX(u) - target;
    if (std::abs(g) <= tol) break;
    (g < 0 ? lo : hi) = u;
    const double dg = afl * s.calcDyDu(u) + beta * s.calcDxDu(u);
    double next = dg > 0 ? u - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - u) <= 1e-16;
    u = next;
    if (done) break;
  }
  return {s.calcX(u), s.calcY(u)};
}

ContractionInfo calcElasticTendonContraction(const Musculotendon& muscle, double activation,
                                             double musculotendon_length,
                                             double musculotendon_speed, double fiber_length) {
  const MuscleCurves& curves = muscle.getCurves();
  ContractionInfo own;  // a family's own contraction (Schutte1993: OpenSim's computeActuation)
  if (curves.calcOwnElasticTendonContraction(muscle, activation, musculotendon_length, musculotendon_speed,
                                             fiber_length, &own))
    return own;
  const MuscleParameters& p = muscle.getParameters();
  const double f_iso = p.max_isometric_force;
  ContractionInfo out;
  // activation and fibre length as they produce force
  const double a = muscle.getActivationDynamics().clampActivation(activation);
  const FixedWidthPennation& pennation_model = muscle.getPennation();
  const double l_m = pennation_model.clampFiberLength(fiber_length);
  const Pennation pen = pennation_model.calcPennation(l_m);  // paper Eq 6, constant width
  out.activation = a;
  out.fiber_length = l_m;
  out.norm_fiber_length = l_m / p.optimal_fiber_length;
  out.pennation_angle = pen.angle;
  out.cos_pennation = pen.cos;
  // tendon length from the path: l_T = l - l_M cos(alpha) (paper Eq 6)
  out.tendon_length = musculotendon_length - l_m * pen.cos;
  out.tendon_strain = out.tendon_length / p.tendon_slack_length - 1.0;
  // force multipliers
  const double fal = muscle.calcActiveForceLengthValue(out.norm_fiber_length);
  const double fpe = muscle.calcPassiveForceLengthValue(out.norm_fiber_length);
  const double fse = muscle.calcTendonForceLengthValue(out.tendon_strain + 1.0);
  out.active_force_length = fal;
  out.passive_force_length = fpe;
  // fibre velocity from the force balance f_T = (f_A + f_P) cos(alpha) (paper Eq 7-8)
  const double target = fse / pen.cos - fpe;  // normalised active (+ damping) force
  const double beta = muscle.getFiberDamping();
  // damped (Millard 2013 Eq 8) or inverted (Thelen 2003 Eq 6-7, Millard 2013 Eq 6), per family
  const DampedVelocity solution = curves.solveNormFiberVelocity(a, fal, target);
  double v_norm = solution.norm_fiber_velocity, fv = solution.force_velocity;
  // fibre at its minimum length and shortening: held there (OpenSim's clamp)
  out.fiber_clamped = fiber_length <= muscle.getMinimumFiberLength() && v_norm <= kRoundingVelocity;
  if (out.fiber_clamped) {
    v_norm = 0;
    fv = 1;
  }
  out.norm_fiber_velocity = v_norm;
  out.fiber_velocity = v_norm * muscle.getMaxFiberVelocity();
  out.force_velocity = fv;
  // d(l_M cos(alpha))/dt = v_M / cos(alpha) at constant width
  out.tendon_velocity = musculotendon_speed - out.fiber_velocity / pen.cos;
  // forces
  out.tendon_force = f_iso * fse;
  out.norm_tendon_force = fse;
  out.saturation_force = f_iso * fal * fv;
  out.force_activation_gain = out.saturation_force * pen.cos;  // paper Eq 11
  if (!out.fiber_clamped) {
    out.active_fiber_force = a * out.saturation_force;
    out.passive_fiber_force = f_iso * fpe;
    out.damping_force = f_iso * beta * v_norm;
    out.fiber_force = out.active_fiber_force + out.passive_fiber_force + out.damping_force;
    out.fiber_force_along_tendon = out.fiber_force * pen.cos;  // paper Eq 7
  }
  out.passive_force_along_tendon = (out.passive_fiber_force + out.damping_force) * pen.cos;  // Eq 14
  return out;
}

}  // namespace myospace
