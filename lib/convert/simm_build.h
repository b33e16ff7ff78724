#pragma once
/// @file simm_build.h
/// Turns what SIMM joint and muscle files say (simm_files.h) into a native ModelData:
/// SI units and radians, custom joints whose spatial transforms reproduce SIMM's joint
/// transforms exactly, coordinates and coupler constraints for gencoords, stations for
/// markers, Thelen (2003) muscles with their paths. The rules, and what is not carried
/// over, are in docs/convert-simm.md; everything not carried over is an InputError, or a
/// warning in the report with ConvertOptions::lenient.
///
/// Joint transforms. SIMM's transform of a joint (child frame into parent frame) is the
/// product, in `order`, of T(tx, ty, tz) (translation along the axes of the frame reached
/// so far) and R(axisK, rK) (rotation about axisK as carried by the rotations before it).
/// A native custom joint is X_PF * T(p) * R1 R2 R3 * X_CM^-1 (OpenSim's SpatialTransform:
/// translations along F's axes, then body-fixed rotations). The converter writes SIMM's
/// sequence (identity constants dropped) as: constants before the first dof that varies
/// -> X_PF (frame_in_parent); constants after the last one -> X_CM^-1 (frame_in_child);
/// the varying part must then be translations followed by rotations (constants inside it
/// become constant axes). That covers `t` first in `order`, and `t` anywhere when its
/// components and everything on one side of it are constant. A translation that varies,
/// or a constant one, between rotations that vary cannot be written so: error. A joint
/// whose SIMM direction runs against the tree from ground is inverted exactly (elements
/// in reverse order about negated axes).

#include <string>

#include "convert/convert.h"
#include "convert/simm_files.h"
#include "model/model.h"

namespace myospace {

/// Segments whose mass is 0 get this mass (kg), and a central inertia of
/// kSimmPlaceholderInertia (kg m^2) about each axis, since native bodies need mass > 0
/// (reported): negligible next to the model's real segments.
constexpr double kSimmPlaceholderMass = 1e-5;
constexpr double kSimmPlaceholderInertia = 1e-7;
/// In a purely kinematic model (every segment of mass 0: BothLegs, mocap) there is no
/// mass scale to be negligible against, and tiny placeholders would make the dynamics
/// needlessly stiff (muscle forces on 1e-5 kg); each segment then gets 1 kg and 0.01 kg m^2
/// (radius of gyration 0.1 m), reported as a warning: such a model's simulated motion
/// shows the conversion works, not how the body moves.
constexpr double kSimmKinematicPlaceholderMass = 1.0;
constexpr double kSimmKinematicPlaceholderInertia = 0.01;

/// Builds the native model. `muscles` may be null (no muscle file).
/// @throws InputError naming file:line (strict), see file comment.
ModelData buildSimmModel(const SimmJointFile& joints, const SimmMuscleFile* muscles, const ConvertOptions& options,
                         ConversionReport& report);

}  // namespace myospace
