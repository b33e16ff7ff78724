/// @file mass_matrix_check.cpp
/// Is the mass matrix A(q) positive definite, and if not, which bodies are to blame.
///
/// Massless bodies (mass 0, inertia 0) are allowed wherever A stays positive definite,
/// as in OpenSim: an intermediate body of a chain of joints that together form one
/// anatomical joint, with a body of mass further out that takes up every freedom of the
/// chain. Simbody builds such systems without complaint; its forward dynamics (the
/// articulated-body recursion) inverts D = H^T P H per mobilizer, which is 0 for a
/// massless body at the end of a chain (non-finite accelerations) and rank deficient
/// (meaningless accelerations, often finite) when a massless body's freedom is taken up
/// by no body of mass, e.g. two collinear pins with the massless body between them.
/// A is positive definite exactly when every D is, so A decides.
///
/// The test scales A to unit diagonal, D^-1/2 A D^-1/2, so that coordinates of any units
/// compare, and takes A as singular when its smallest eigenvalue is at most
/// kMassMatrixSingularityTolerance (or a diagonal entry is 0). The eigenvectors of the
/// small eigenvalues are the motions with no kinetic energy; the bodies they move (with
/// every body of mass and inertia still) are the massless bodies responsible.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.h"
#include "skeleton/skeleton_impl.h"

namespace myospace {

namespace {

// A body "moves" under a unit zero-energy motion when its |omega| + |v| (rad/s + m/s,
// body origin) exceeds this fraction of the largest over all bodies.
constexpr double kMovingBodyFraction = 1e-6;
// A coordinate takes part in a zero-energy motion (scaled to largest component 1) when
// its component exceeds this.
constexpr double kMovingCoordinateFraction = 1e-6;
// At most this many bodies (coordinates) are named in a message.
constexpr size_t kMaxNamedBodies = 8;
constexpr size_t kMaxNamedCoordinates = 12;

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

bool hasInertia(const Body& b) { return !b.inertia_moments.isZero(0) || !b.inertia_products.isZero(0); }

}  // namespace

std::optional<MassMatrixSingularity> Skeleton::findMassMatrixSingularity() const {
  const Impl& impl = *m_impl;
  const Model& model = impl.model;
  const ModelData& data = model.data();
  const int n = impl.num_u;
  if (n == 0) return std::nullopt;
  MatrixX A;
  calcMassMatrix(A);
  if (!A.allFinite()) return std::nullopt;  // a non-finite state, not a mass question

  // unit-diagonal scaling; a zero (or negative) diagonal entry is a singular direction
  VectorX scale(n);
  std::vector<VectorX> motions;  // zero-energy motions in u, largest component 1
  for (int i = 0; i < n; ++i) {
    const double d = A(i, i);
    scale[i] = d > 0 ? 1.0 / std::sqrt(d) : 0.0;
    if (!(d > 0)) motions.push_back(VectorX::Unit(n, i));
  }
  const MatrixX scaled = scale.asDiagonal() * A * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<MatrixX> eigen(scaled);
  const double smallest = motions.empty() ? eigen.eigenvalues()[0] : 0.0;
  if (motions.empty() && smallest > kMassMatrixSingularityTolerance) return std::nullopt;
  for (int k = 0; k < n; ++k) {
    if (eigen.eigenvalues()[k] > kMassMatrixSingularityTolerance) break;  // ascending
    VectorX u = scale.asDiagonal() * eigen.eigenvectors().col(k);
    const double largest = u.cwiseAbs().maxCoeff();
    if (!(largest > 0)) continue;  // a zero-diagonal direction, already listed
    motions.push_back(u / largest);
  }

  // bodies and coordinates the motions move
  const int num_bodies = static_cast<int>(data.bodies.size());
  std::vector<bool> moving_body(static_cast<size_t>(num_bodies) + 1, false);
  std::vector<bool> moving_coordinate(static_cast<size_t>(model.numCoordinates()), false);
  const SimTK::State& state = impl.realize(SimTK::Stage::Position);
  SimTK::Vector u_simbody(n);
  SimTK::Vector_<SimTK::SpatialVec> velocities;
  for (const VectorX& u : motions) {
    for (int i = 0; i < n; ++i) u_simbody[i] = u[i];
    impl.matter.multiplyBySystemJacobian(state, u_simbody, velocities);
    std::vector<double> measure(static_cast<size_t>(num_bodies) + 1, 0.0);
    double largest = 0;
    for (int b = 1; b <= num_bodies; ++b) {
      const SimTK::SpatialVec& V = velocities[impl.body_mobods[static_cast<size_t>(b)]];
      measure[static_cast<size_t>(b)] = V[0].norm() + V[1].norm();
      largest = std::max(largest, measure[static_cast<size_t>(b)]);
    }
    for (int b = 1; b <= num_bodies; ++b) {
      const Body& body = data.bodies[static_cast<size_t>(b) - 1];
      // a body of mass and inertia never moves in a zero-energy motion (only round-off)
      const bool candidate = body.mass == 0 || !hasInertia(body);
      if (candidate && largest > 0 && measure[static_cast<size_t>(b)] > kMovingBodyFraction * largest)
        moving_body[static_cast<size_t>(b)] = true;
    }
    for (int c = 0; c < model.numCoordinates(); ++c)
      if (std::fabs(u[impl.coordinates[static_cast<size_t>(c)].u_index]) > kMovingCoordinateFraction)
        moving_coordinate[static_cast<size_t>(c)] = true;
  }

  MassMatrixSingularity result;
  result.smallest_scaled_eigenvalue = smallest;
  for (int joint : model.jointTopologicalOrder()) {
    const int b = model.findBodyIndex(data.joints[static_cast<size_t>(joint)].child_body);
    if (b > 0 && moving_body[static_cast<size_t>(b)]) result.bodies.push_back(b);
  }
  for (int c = 0; c < model.numCoordinates(); ++c)
    if (moving_coordinate[static_cast<size_t>(c)]) result.coordinates.push_back(c);

  // which bodies have a body of mass in their subtree (themselves excluded)
  std::vector<bool> massive_descendant(static_cast<size_t>(num_bodies) + 1, false);
  for (int b = 1; b <= num_bodies; ++b) {
    if (!(data.bodies[static_cast<size_t>(b) - 1].mass > 0)) continue;
    // mark every ancestor
    std::string current = data.bodies[static_cast<size_t>(b) - 1].name;
    for (int steps = 0; steps <= num_bodies; ++steps) {
      const int j = model.findJointOfBody(current);
      if (j < 0) break;
      current = data.joints[static_cast<size_t>(j)].parent_body;
      const int parent = model.findBodyIndex(current);
      if (parent <= 0) break;
      massive_descendant[static_cast<size_t>(parent)] = true;
    }
  }

  std::string coordinates;
  for (size_t k = 0; k < result.coordinates.size() && k < kMaxNamedCoordinates; ++k)
    coordinates += (k ? ", " : "") + model.coordinateNames()[static_cast<size_t>(result.coordinates[k])];
  if (result.coordinates.size() > kMaxNamedCoordinates)
    coordinates += " and " + std::to_string(result.coordinates.size() - kMaxNamedCoordinates) + " more";
  std::string& text = result.description;
  const bool all_massless =
      std::all_of(data.bodies.begin(), data.bodies.end(), [](const Body& b) { return b.mass == 0; });
  if (all_massless) text = "every body is massless: ";
  if (result.bodies.empty()) {
    text += "coordinates " + coordinates +
            " can change without moving any body (at this pose a joint's coordinates are dependent: e.g. "
            "custom-joint functions of zero slope, or Euler angles at gimbal lock)";
    return result;
  }
  text += "coordinates " + coordinates + " can move ";
  text += result.bodies.size() == 1 ? "body " : "bodies ";
  for (size_t k = 0; k < result.bodies.size() && k < kMaxNamedBodies; ++k)
    text += (k ? ", " : "") + quoted(data.bodies[static_cast<size_t>(result.bodies[k]) - 1].name);
  if (result.bodies.size() > kMaxNamedBodies)
    text += " and " + std::to_string(result.bodies.size() - kMaxNamedBodies) + " more";
  if (all_massless) {
    text += " with no kinetic energy (the model has no inertia at all); give the bodies their masses and "
            "inertias";
    return result;
  }
  text += " while every body with mass stays still (no kinetic energy)";
  for (size_t k = 0; k < result.bodies.size() && k < kMaxNamedBodies; ++k) {
    const int b = result.bodies[k];
    const Body& body = data.bodies[static_cast<size_t>(b) - 1];
    const Joint& joint = data.joints[static_cast<size_t>(model.findJointOfBody(body.name))];
    const std::string where = std::string(jointKindName(joint.kind)) + " joint " + quoted(joint.name) +
                              (body.source.line > 0 ? ", line " + std::to_string(body.source.line) : "");
    text += "; ";
    if (body.mass > 0) {
      text += "body " + quoted(body.name) + " has mass but no inertia and spins about its centre of mass";
    } else if (!massive_descendant[static_cast<size_t>(b)]) {
      text += "massless body " + quoted(body.name) + " (" + where + ") has no body with mass further out: a "
              "massless body at the end of a chain must be welded to its parent (or be given mass)";
    } else {
      text += "massless body " + quoted(body.name) + " (" + where +
              ") has freedom that no body with mass further out takes up";
    }
  }
  return result;
}

InputError massMatrixInputError(const Model& model, const MassMatrixSingularity& singularity) {
  const std::string message =
      "the mass matrix at the default pose is not positive definite (smallest unit-diagonal-scaled eigenvalue " +
      detail::formatNumber(singularity.smallest_scaled_eigenvalue) + "): " + singularity.description;
  const ModelData& data = model.data();
  if (!singularity.bodies.empty()) {
    const Body& body = data.bodies[static_cast<size_t>(singularity.bodies.front()) - 1];
    return InputError(body.source, "<body name=\"" + body.name + "\">", message);
  }
  if (!singularity.coordinates.empty()) {
    const Coordinate& c = model.coordinate(singularity.coordinates.front());
    return InputError(c.source, "<coordinate name=\"" + c.name + "\">", message);
  }
  return InputError(data.source, "<model name=\"" + data.name + "\">", message);
}

}  // namespace myospace
