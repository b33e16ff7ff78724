/// @file computations.cpp
/// Dispatch from a case's computation kind to its implementation.

#include "validate/computations.h"

#include "common/error.h"
#include "common/math.h"
#include "validate/computation_kinds.h"

namespace myospace::validate {

std::vector<ComputationKindInfo> listComputationKinds() {
  return {
      {"thelen_curves", "Thelen 2003 curves (f_L, f_PE, f_T, inverse f_V) at tabulated points"},
      {"millard_curves", "Millard 2012 default curves and slopes at tabulated points"},
      {"activation_rates", "activation rate da/dt at tabulated (a, u) points"},
      {"activation_step", "activation step responses, CVODE against closed forms"},
      {"digitized_curve", "a model curve at digitised experimental points (report)"},
      {"static_equilibrium", "single-muscle static fibre-tendon equilibria"},
      {"sinusoidal_stretch", "single muscle under a sinusoidal path length, CVODE"},
      {"moment_arms", "arm26 lengths and moment arms over elbow and shoulder angles"},
      {"moment_arm_sweep", "a model's lengths and moment arms over one-coordinate sweeps (muscle, coordinate, value rows)"},
      {"forward_simulation", "a scenario run against a reference trajectory"},
      {"convergence", "global error of a scenario run against integrator tolerance"},
      {"opspace_identities", "operational-space identities (Eq 20-27) against Simbody's forward dynamics"},
      {"reach_effort_minimum", "settled reaching postures against the effort minimum of the self-motion manifold (Fig 5, 7)"},
      {"task_error_response", "closed-loop task error in ideal-torque mode against e'' + K_v e' + K_x e = 0 (Eq 30, 38)"},
      {"whole_body_control", "muscle-driven whole-body control: task errors, balance, push recovery, activation bounds (Fig 9, 10)"},
  };
}

ComputationResult runComputation(const ValidationCase& c, const std::string& root) {
  const std::string& kind = c.kind;
  if (kind == "thelen_curves") return computeThelenCurves(c);
  if (kind == "millard_curves") return computeMillardCurves(c);
  if (kind == "activation_rates") return computeActivationRates(c);
  if (kind == "activation_step") return computeActivationStep(c);
  if (kind == "digitized_curve") return computeDigitizedCurve(c);
  if (kind == "static_equilibrium") return computeStaticEquilibrium(c);
  if (kind == "sinusoidal_stretch") return computeSinusoidalStretch(c);
  if (kind == "moment_arms") return computeMomentArms(c, root);
  if (kind == "moment_arm_sweep") return computeMomentArmSweep(c, root);
  if (kind == "forward_simulation") return computeForwardSimulation(c, root);
  if (kind == "convergence") return computeConvergence(c, root);
  if (kind == "opspace_identities") return computeOpspaceIdentities(c, root);
  if (kind == "reach_effort_minimum") return computeReachEffortMinimum(c, root);
  if (kind == "task_error_response") return computeTaskErrorResponse(c, root);
  if (kind == "whole_body_control") return computeWholeBodyControl(c, root);
  std::string kinds;
  for (const ComputationKindInfo& k : listComputationKinds()) kinds += (kinds.empty() ? "" : ", ") + std::string(k.name);
  c.computation.fail("kind = \"" + kind + "\" is not a computation kind; kinds: " + kinds);
}

std::string requireReferenceFile(const ValidationCase& c) {
  if (c.reference.file.empty())
    throw InputError(c.reference.where, "<reference>", "kind \"" + c.kind + "\" needs a reference file (attribute \"file\")");
  return c.reference.resolved_file;
}

MuscleParameters readCaseMuscle(const ValidationCase& c, MuscleFamily family, TendonModel tendon) {
  if (!c.muscle) c.computation.fail("kind \"" + c.kind + "\" needs a <muscle> child element");
  const Attributes& m = *c.muscle;
  m.allow({"max_isometric_force", "optimal_fiber_length", "tendon_slack_length", "pennation_angle",
           "max_contraction_velocity"});
  MuscleParameters p;
  p.family = family;
  p.tendon = tendon;
  auto positive = [&](const char* name, double default_value) {
    const double value = m.number(name, default_value);
    if (!(value > 0)) m.fail(std::string(name) + " = " + detail::formatNumber(value) + "; must be > 0");
    return value;
  };
  p.max_isometric_force = positive("max_isometric_force", p.max_isometric_force);
  p.optimal_fiber_length = positive("optimal_fiber_length", p.optimal_fiber_length);
  p.tendon_slack_length = positive("tendon_slack_length", p.tendon_slack_length);
  p.max_contraction_velocity = positive("max_contraction_velocity", p.max_contraction_velocity);
  p.pennation_angle_at_optimal = m.number("pennation_angle", 0.0);
  if (p.pennation_angle_at_optimal < 0 || p.pennation_angle_at_optimal >= kPi / 2)
    m.fail("pennation_angle = " + detail::formatNumber(p.pennation_angle_at_optimal) + " rad; must be in [0, pi/2)");
  return p;
}

}  // namespace myospace::validate
