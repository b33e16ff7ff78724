#pragma once
/// @file math.h
/// Small math vocabulary shared by every module.

#include <Eigen/Core>

namespace myospace {

/// A 3-vector (m, rad or N depending on use; the user of the field states it).
using Vec3 = Eigen::Vector3d;
/// Dynamically sized vector and matrix.
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;

constexpr double kPi = 3.14159265358979323846;

}  // namespace myospace
