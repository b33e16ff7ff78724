#pragma once
/// @file computations.h
/// The computation kinds a case can name, each implemented here in C++, and the dispatch
/// from a case to its kind. docs/validation.md lists each kind's attributes.
///
/// Muscle (muscle_computations.cpp): thelen_curves, millard_curves, activation_rates,
/// activation_step, digitized_curve, static_equilibrium, sinusoidal_stretch.
/// Skeleton (skeleton_computations.cpp): moment_arms.
/// Simulation (simulation_computations.cpp): forward_simulation, convergence.
/// Control (control_computations.cpp): opspace_identities.
/// Posture (posture_computations.cpp): reach_effort_minimum.
/// Task response (task_response_computations.cpp): task_error_response.
/// Whole body (whole_body_computations.cpp): whole_body_control.

#include <string>
#include <vector>

#include "validate/case_result.h"

namespace myospace::validate {

/// One computation kind: its word in case files and a one-line description.
struct ComputationKindInfo {
  const char* name;
  const char* description;
};

/// Every kind, in documentation order.
std::vector<ComputationKindInfo> listComputationKinds();

/// Runs the case's computation. `root` is the repository root (paths in the case resolve
/// against it).
/// @throws InputError for an unknown kind, bad attributes or bad reference files (naming
///   the file and line); SimulationError when a numerical solve fails.
ComputationResult runComputation(const ValidationCase& c, const std::string& root);

}  // namespace myospace::validate
