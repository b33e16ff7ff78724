#pragma once
/// @file computation_kinds.h
/// Internal to validation/src/validate: the function behind each computation kind (computations.h).

#include <string>

#include "muscle/muscle_parameters.h"
#include "validate/case_result.h"

namespace myospace::validate {

ComputationResult computeThelenCurves(const ValidationCase& c);
ComputationResult computeMillardCurves(const ValidationCase& c);
ComputationResult computeActivationRates(const ValidationCase& c);
ComputationResult computeActivationStep(const ValidationCase& c);
ComputationResult computeDigitizedCurve(const ValidationCase& c);
ComputationResult computeStaticEquilibrium(const ValidationCase& c);
ComputationResult computeSinusoidalStretch(const ValidationCase& c);
ComputationResult computeMomentArms(const ValidationCase& c, const std::string& root);
ComputationResult computeMomentArmSweep(const ValidationCase& c, const std::string& root);
ComputationResult computeForwardSimulation(const ValidationCase& c, const std::string& root);
ComputationResult computeConvergence(const ValidationCase& c, const std::string& root);
ComputationResult computeOpspaceIdentities(const ValidationCase& c, const std::string& root);
ComputationResult computeReachEffortMinimum(const ValidationCase& c, const std::string& root);
ComputationResult computeTaskErrorResponse(const ValidationCase& c, const std::string& root);
ComputationResult computeWholeBodyControl(const ValidationCase& c, const std::string& root);

/// The case's <muscle> element as parameters of `family` with `tendon` (OpenSim defaults
/// for everything it does not give). Attributes: max_isometric_force (N),
/// optimal_fiber_length (m), tendon_slack_length (m), pennation_angle (rad),
/// max_contraction_velocity (l_M^o/s). @throws InputError if the case has none.
MuscleParameters readCaseMuscle(const ValidationCase& c, MuscleFamily family, TendonModel tendon);

/// The reference file of a case, which the kind requires. @throws InputError naming the
/// <reference> line when the case gives none.
std::string requireReferenceFile(const ValidationCase& c);

}  // namespace myospace::validate
