#pragma once
/// @file arm26_model.h
/// The OpenSim arm26 model without wrap objects, built as a native Model from the geometry
/// OpenSim 4.6 exported to ../shared/ (arm26_bodies_joints.csv, arm26_muscles_and_paths.csv),
/// and the reference moment-arm table (opensim46_arm26_*moment_arms.csv). The CSVs are
/// parsed at run time; no data is copied into the repository. Used by the moment_arms
/// validation case and by the skeleton tests.
///
/// arm26's joints are OpenSim CustomJoints whose rotation1 axis (in the parent frame)
/// carries the coordinate, with constant-zero rotation2/3 and translations. They can be
/// built as a native custom joint with that axis, or as a pin joint whose parent and child
/// frames are both rotated so that their z axis is the given axis (same kinematics:
/// R_PC = R z(q) R^T is the rotation by q about R z).

#include <string>
#include <vector>

#include "model/model.h"

namespace myospace::validate {

/// How arm26's one-axis custom joints are represented (see the file comment).
enum class Arm26JointStyle { Custom, RotatedPin };

/// The arm26 model without wrapping. Muscles are Thelen2003 with the file's parameters
/// (elastic tendon), paths straight through the file's points.
/// @throws InputError naming the file (and line) for a missing file, column or bad value.
Model buildArm26NoWrapModel(const std::string& bodies_joints_csv, const std::string& muscles_csv,
                            Arm26JointStyle style);

/// Euler X-Y-Z angles (model.h convention) of a rotation whose z axis is `axis` (unit).
Vec3 orientationWithZAxis(const Vec3& axis);

/// One row of opensim46_arm26_*moment_arms.csv.
struct Arm26Reference {
  double shoulder_deg = 0, elbow_deg = 0;  ///< deg (the file's unit)
  std::string muscle;
  double length = 0;               ///< m
  double moment_arm_elbow = 0;     ///< m, -dl/dq_elbow
  double moment_arm_shoulder = 0;  ///< m, -dl/dq_shoulder
};
/// @throws InputError naming file:line for a missing column or a bad number.
std::vector<Arm26Reference> readArm26Reference(const std::string& path);

}  // namespace myospace::validate
