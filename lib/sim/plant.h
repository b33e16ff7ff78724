#pragma once
/// @file plant.h
/// The musculoskeletal plant: the coupled skeleton + muscle ODE of the paper's Fig 3
/// (feed-forward path), as an OdeSystem for CVODE.
///
/// State y = [q | u | a | l_M] (docs/architecture.md): Simbody's generalized coordinates q (nq) and
/// speeds u (nu), one activation a per muscle (r), and one fibre length l_M per
/// elastic-tendon muscle (r_e <= r; stiff-tendon muscles have none). The right-hand side
///   q' = N(q) u,
///   u' = forward dynamics under Gamma = -L^T f_T (Eq 3) + applied torques + external
///        point forces, with gravity and constraint forces (Eq 1, 18),
///   a' = activation dynamics (Eq 4-5 or Thelen 2003, Eq 9),
///   l_M' = contraction dynamics (Eq 6-8, 10),
/// allocates nothing.
///
/// Jacobian ("structured" strategy, calcJacobian()): the columns of q and u by forward
/// differences of the whole right-hand side (nq + nu evaluations); the columns of each
/// muscle's own states (a_i, l_M,i) from that muscle alone: its activation rate and fibre
/// velocity by differences of the one-muscle functions, and the effect on u' through
/// G (-L_i^T) df_T,i, where G = d u'/d Gamma is measured once per Jacobian by nu forward
/// dynamics with unit torques (exact with constraints, since u' is affine in Gamma).
/// Cost: nq + nu right-hand sides + nu forward dynamics + a few one-muscle evaluations,
/// instead of n = nq + nu + r + r_e right-hand sides for a dense difference quotient.
///
/// Inputs the caller sets between integration boundaries: excitations (a function of
/// time, or held values), applied generalized torques, external point forces by time
/// window. The plant never changes them itself.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/model.h"
#include "model/scenario.h"
#include "muscle/muscle_set.h"
#include "sim/actuator_forces.h"
#include "sim/ode_system.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"

namespace myospace {

/// Index ranges of the plant state y = [q | u | a | l_M].
struct PlantLayout {
  int nq = 0, nu = 0, num_muscles = 0, num_elastic = 0;
  int q_begin() const { return 0; }
  int u_begin() const { return nq; }
  int a_begin() const { return nq + nu; }
  int lm_begin() const { return nq + nu + num_muscles; }
  int size() const { return nq + nu + num_muscles + num_elastic; }
};

/// Excitations at time t, one per muscle, written into `excitation` (size r, in [0, 1]).
/// Must not allocate.
using ExcitationFunction = std::function<void(double t, VectorX& excitation)>;

/// Extra generalized torques (size nu) at (t, state): e.g. a continuous controller in
/// ideal-torque mode. The skeleton's working state is set to the current (q, u). Must not
/// allocate.
using TorqueFunction = std::function<void(double t, const Skeleton& skeleton, VectorX& torque)>;

class MusculoskeletalPlant : public OdeSystem {
 public:
  /// Builds the skeleton, the muscle paths and the muscle numerics of `model`.
  /// `prescriptions` drive coordinates as functions of time (Skeleton).
  explicit MusculoskeletalPlant(const Model& model, const std::vector<CoordinatePrescription>& prescriptions = {});

  const Model& model() const { return m_model; }
  const PlantLayout& layout() const { return m_layout; }
  Skeleton& skeleton() { return *m_skeleton; }
  const Skeleton& skeleton() const { return *m_skeleton; }
  MusclePaths& paths() { return *m_paths; }
  /// The actuators and path springs (model/actuator.h): their controls are inputs like
  /// the excitations (ActuatorForces::setControlFunction, setHeldControls).
  ActuatorForces& actuators() { return *m_actuators; }
  const ActuatorForces& actuators() const { return *m_actuators; }
  const MuscleSet& muscles() const { return *m_muscles; }
  /// Muscle index (model order) of elastic state k.
  const std::vector<int>& elasticMuscles() const { return m_muscles->getElasticMuscleIndices(); }

  // ---- inputs ----
  void setExcitationFunction(ExcitationFunction f) { m_excitation_function = std::move(f); }
  /// Holds these excitations (size r) until changed (replaces any function).
  void setHeldExcitations(const VectorX& excitation);
  /// Held applied torques (size nu), added to the muscle torques.
  void setAppliedTorques(const VectorX& torque) { m_applied_torque = torque; }
  void setTorqueFunction(TorqueFunction f) { m_torque_function = std::move(f); }
  /// With false the muscles still evolve but apply no force (ideal-torque control).
  void setMuscleForcesEnabled(bool enabled) { m_muscle_forces = enabled; }
  /// External forces, each active for start <= t < end, its components the scenario's
  /// signals evaluated at every time t of that window.
  void setExternalForces(const std::vector<ExternalForce>& forces);

  // ---- state ----
  /// A consistent initial state at time t: q, u given (size nq, nu) projected onto the
  /// constraints, activations a (size r) clamped to each muscle's [a_min, 1] (below
  /// a_min the activation rate is the one at a_min, so a state there would stay below
  /// the activation that produces force), and fibre lengths by static fibre-tendon
  /// equilibrium at (q, u, a).
  /// @throws SimulationError if an equilibrium solve fails (naming the muscle).
  VectorX makeInitialState(double t, const VectorX& q, const VectorX& u, const VectorX& a);

  /// Evaluates everything at (t, y) into the plant's workspace (skeleton state, paths,
  /// muscle outputs, excitations, torques): what outputs read afterwards.
  void evaluate(double t, const ConstVectorRef& y);
  const MuscleSetOutputs& muscleOutputs() const { return m_out; }
  const VectorX& excitations() const { return m_excitation; }
  const VectorX& muscleTorques() const { return m_tau; }

  // ---- OdeSystem ----
  int size() const override { return m_layout.size(); }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override;
  std::string getComponentName(int i) const override;
  /// A singular mass matrix met at a non-finite evaluation, else checked at (t, y): the
  /// time, the bodies and the coordinates (Skeleton::findMassMatrixSingularity()); else
  /// the first non-finite value met: a state, a path, a muscle's or actuator's output, a
  /// generalized force or acceleration, with its component, time and value.
  std::string diagnoseFailure(double t, const ConstVectorRef& y) override;
  VectorX getAbsoluteTolerances() const override { return m_atol_scale; }
  bool hasProjection() const override { return m_needs_projection; }
  OdeStatus project(double t, const ConstVectorRef& y, VectorRef correction, double tolerance,
                    VectorRef error) override;
  bool hasJacobianPattern() const override { return true; }
  /// q' <- (q, u); u' <- everything; a_i' <- a_i; l_M,i' <- (q, u, a_i, l_M,i).
  JacobianPattern getJacobianPattern() const override;
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double t, const ConstVectorRef& y, const ConstVectorRef& fy,
                         MatrixRef jacobian) override;

  /// Relative scale of each state for absolute tolerances: 1 (rad, m; rad/s, m/s;
  /// activation), and for a fibre length min(l_M^o, e_T l_T^s), the tendon stretch at
  /// F_iso with e_T the tendon strain at F_iso of the muscle's own family (Thelen's
  /// FmaxTendonStrain, Millard's or De Groote's strain at one normalised force).
  /// Multiply by the scalar atol.
  const VectorX& toleranceScale() const { return m_atol_scale; }
  /// The absolute size (m, rad) of one unit of the integrator's weighted norm on q: its
  /// absolute tolerance. project() turns CVODE's tolerance (in that norm) into Simbody's
  /// constraint accuracy (absolute) with it, so that constraints hold to the integrator's
  /// own accuracy. Default 1e-3 (an integrator whose tolerances are unknown).
  void setProjectionUnit(double absolute_tolerance) { m_projection_unit = absolute_tolerance; }
  /// Right-hand sides evaluated inside calcJacobian() so far (the integrator does not see them).
  long jacobianRhsEvaluations() const { return m_jacobian_rhs_evaluations; }

  /// Wall time spent so far, s, by stage: in right-hand sides outside Jacobians (skeleton:
  /// state, torques, forward dynamics, q'; paths: lengths, speeds, L(q) with wrapping;
  /// muscles: activation and contraction dynamics) and in calcJacobian() as a whole.
  struct Profile {
    double skeleton = 0, paths = 0, muscles = 0, jacobian = 0;
  };
  const Profile& profile() const { return m_profile; }

 private:
  // adds the wall time of a scope to one stage of m_profile (not inside a Jacobian, whose
  // time is counted as a whole)
  class StageTimer;
  Profile m_profile;
  bool m_in_jacobian = false;

  void computeExcitations(double t);
  void computeDerivative(double t, const ConstVectorRef& y, VectorRef ydot);
  // ydot at a state that differs from the last computeDerivative() only in q_j (full
  // kinematics) or u_j (speeds only): re-evaluates just the muscles crossing coordinate j
  void computeColumnDerivative(double t, const ConstVectorRef& y, bool speeds_only,
                               const std::vector<int>& muscles, VectorRef ydot);
  void finishDerivative(VectorRef ydot);
  // m_tau from the muscle outputs, actuators, applied and controller torques
  void computeTorques(double t, bool positions_changed = true);
  // the first non-finite intermediate of the last evaluation at t (empty: none)
  std::string describeNonFinite(double t, const ConstVectorRef& y, const ConstVectorRef& ydot) const;

  Model m_model;
  std::unique_ptr<Skeleton> m_skeleton;
  std::unique_ptr<MusclePaths> m_paths;
  std::unique_ptr<MuscleSet> m_muscles;
  std::unique_ptr<ActuatorForces> m_actuators;
  PlantLayout m_layout;
  // 1 for muscles that apply force, 0 for those with applies_force = false
  VectorX m_applies_force;
  bool m_all_apply_force = true;
  VectorX m_applied_tendon_force;  // scratch: tendon forces times m_applies_force
  bool m_needs_projection = false;
  double m_projection_unit = 1e-3;
  VectorX m_atol_scale;

  // inputs
  ExcitationFunction m_excitation_function;
  VectorX m_held_excitation;
  VectorX m_applied_torque;
  TorqueFunction m_torque_function;
  struct ActiveForce {
    int body = 0;
    Vec3 point = Vec3::Zero();
    Signal fx, fy, fz;  // N in ground, evaluated at every time of the window
    double start = 0, end = 0;
  };
  std::vector<ActiveForce> m_external;
  std::vector<PointForce> m_point_forces;  // scratch, capacity reserved

  // workspace
  VectorX m_q, m_u, m_excitation, m_fiber_length, m_tau, m_extra_torque, m_udot, m_qdot;
  MuscleSetOutputs m_out;
  // Jacobian scratch
  VectorX m_y_perturbed, m_f_perturbed, m_unit_torque, m_udot0, m_column;
  MatrixX m_accel_gain;  // G = d u' / d Gamma
  long m_jacobian_rhs_evaluations = 0;
  // a singular mass matrix met at a non-finite derivative (first one): for diagnoseFailure()
  std::string m_singular_mass_matrix;
  // else the first non-finite value met at a failed evaluation (component, time, value)
  std::string m_nonfinite_cause;
  // per q and per u index: the muscles whose path depends on it (all, for quaternions)
  std::vector<std::vector<int>> m_muscles_of_q, m_muscles_of_u;
  MuscleSetOutputs m_out_base;
  bool m_muscle_forces = true;
};

}  // namespace myospace
