#pragma once
/// @file posture.h
/// Posture control: muscle-effort potentials U_p(q) and their gradients (De Sapio et al.
/// 2005, Sect. 5.2, Eq 32-35 and 39).
///
/// Potentials:
/// - Eq 32, joint-level strength: U_p = sum_i w_i (g_i / Gamma_B_i)^2 with Gamma_B_i the
///   upper muscle torque bound where the gravity load g_i >= 0 (the muscles must push
///   positively to hold it) and the lower bound where g_i < 0 (calcJointStrengthEffort).
/// - Eq 33, coupled muscle effort: U_p = g^T (K_Gamma K_Gamma^T)^-1 g over the dofs the
///   muscles actuate (calcMuscleEffort). By the activation solver's identity this is the
///   least sum of squared activations that holds g (bounds aside).
/// - Joint centering: U_p = 1/2 sum_i w_i ((q_i - c_i) / h_i)^2, c_i the middle of the
///   coordinate's range and h_i half its width (JointCenteringPotential).
/// The muscle potentials depend on q alone: K_Gamma and Gamma_B are evaluated at the
/// configuration with zero speeds (isometric; the paper writes U_p(q)).
///
/// Posture servo (Eq 35/39): Gamma_p = -K_p grad U_p - K_d u, in u space: component i of
/// grad U_p is the derivative of U_p along the motion of generalized speed u_i
/// (dU/dt = grad U_p . u), which is dU/dq_i for scalar coordinates.
///
/// Gradients of callable potentials are central differences along the q-space direction
/// of each u_i, d_i = N(q) e_i (q_dot = N(q) u; quaternions are renormalised by the
/// skeleton): (U(q + h d_i) - U(q - h d_i)) / (2 h). Error: h^2 U''' / 6 from truncation
/// plus ~eps U / h from roundoff, balanced at h ~ (3 eps)^(1/3) ~ 1e-5 for O(1)
/// coordinates (rad, m) and potentials smooth on that scale: the default step. A
/// potential computed with its own solver tolerance tol (e.g. wrapping) needs
/// h ~ (3 tol)^(1/3) instead.
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion. The Visual Computer 21(5):289-302.
/// doi:10.1007/s00371-005-0297-6. Deviation: the paper does not define Gamma_B beyond
/// "upper or lower muscle induced torque boundary" (skeleton/muscle_torques.h states
/// ours).

#include <functional>
#include <vector>

#include "common/math.h"
#include "control/muscle_actuation.h"
#include "skeleton/muscle_torques.h"
#include "skeleton/skeleton.h"

namespace myospace {

/// A posture potential U_p(q) (dimensionless effort, or J): q of size nq.
using PosturePotential = std::function<double(const VectorX& q)>;

/// Default finite-difference step, rad or m (see file comment).
constexpr double kPostureGradientStep = 1e-5;

/// grad U_p (size nu, in u space) at the skeleton's working q by central differences
/// (file comment). The potential may change the skeleton's working state; this
/// function restores q and u before returning.
/// @pre step > 0.
void calcPotentialGradient(const PosturePotential& potential, Skeleton& skeleton, double step,
                           VectorX& gradient);

/// U_p = 1/2 sum_i w_i ((q_i - c_i) / h_i)^2 over scalar coordinates (file comment).
class JointCenteringPotential {
 public:
  /// All scalar coordinates of the skeleton's model (ball and free rotations skipped),
  /// each with weight `weight`. Unbounded ranges (h_i = 0 or infinite) are skipped.
  JointCenteringPotential(const Skeleton& skeleton, double weight = 1.0);
  /// As above with one weight w_i >= 0 per model coordinate (size numCoordinates(); the
  /// entries of skipped coordinates are unused).
  JointCenteringPotential(const Skeleton& skeleton, const std::vector<double>& coordinate_weights);
  /// Whether model coordinate c has a term (scalar, unlocked, with a finite range).
  static bool centers(const Skeleton& skeleton, int coordinate);
  /// U_p at q (size nq).
  double calcValue(const VectorX& q) const;
  /// Analytic gradient in u space (size nu).
  void calcGradient(const VectorX& q, VectorX& gradient) const;
  /// As a callable for calcPotentialGradient() and the controller.
  PosturePotential asPotential() const;

 private:
  struct Term {
    int q_index, u_index;
    double center, half_range, weight;
  };
  std::vector<Term> m_terms;
  int m_nu;
};

/// Eq 32: sum_i w_i (g_i / Gamma_B_i)^2, Gamma_B_i = upper_i if g_i >= 0 else lower_i.
/// Terms with w_i = 0 are skipped (e.g. dofs no muscle crosses).
/// @throws SimulationError if a weighted dof's bound cannot hold g_i (Gamma_B_i of the
/// wrong sign or zero while g_i != 0), naming the index and values.
double calcJointStrengthEffort(const VectorX& gravity, const MuscleTorqueBounds& bounds,
                               const VectorX& weights);

/// Eq 33: g_S^T (K_S K_S^T)^-1 g_S with S the rows `dofs` of g and K_Gamma (all rows
/// when `dofs` is empty). @throws SimulationError if K_S K_S^T is singular.
double calcMuscleEffort(const VectorX& gravity, const MatrixX& torque_activation_gain,
                        const std::vector<int>& dofs = {});

/// Which muscle-effort measure makeMuscleEffortPotential() builds.
enum class MuscleEffortMeasure {
  JointStrength,  ///< Eq 32
  MuscleEffort,   ///< Eq 33
};

/// The generalized speeds the muscles act on: the nonzero rows of K_Gamma at the
/// skeleton's working state.
std::vector<int> findActuatedDofs(Skeleton& skeleton, MuscleActuation& muscles);

/// U_p(q) from the muscles: sets the skeleton to (q, 0), evaluates g(q), K_Gamma and
/// Gamma_P (and for Eq 32 the bounds Gamma_B with a in [a_min, 1]). The dofs used are
/// findActuatedDofs() now. Eq 32 weighs dof i by dof_weights(i) (size nu, >= 0; empty:
/// 1 on every actuated dof); dofs no muscle acts on are left out (they have no torque
/// bound) and must have weight 0 when weights are given. Eq 33 takes no weights (its
/// coupling through K_Gamma is the weighting). The skeleton and muscles are kept by
/// reference.
PosturePotential makeMuscleEffortPotential(Skeleton& skeleton, MuscleActuation& muscles,
                                           MuscleEffortMeasure measure, const VectorX& dof_weights = VectorX());

/// grad U_p (size nu, u space) at the skeleton's working state, as calcPotentialGradient()
/// defines it; restores q and u. A potential may come with one that computes the same
/// numbers faster (makeMuscleEffortGradient).
using PostureGradient = std::function<void(Skeleton& skeleton, double step, VectorX& gradient)>;

/// The gradient of makeMuscleEffortPotential(skeleton, muscles, measure, dof_weights) by the
/// same central differences along d_i = N(q) e_i, but with each perturbed posture evaluated
/// incrementally: a perturbation of u_i moves only the coordinate(s) of u_i, so only the
/// muscles that cross them (MusclePaths::crosses()) get new paths and gains
/// (StiffTendonActuation::calcMuscleGains), and the posture's values of those muscles are
/// put back by copying (no restoring evaluation); g is recomputed whole. K_Gamma and
/// Gamma_P at each perturbed posture are exactly those of a full evaluation, so the
/// gradient is that of calcPotentialGradient to roundoff (test: 1e-9 of its scale on a
/// wrapped arm and the planar arm) at 2 |crossing(i)| instead of 2 r path evaluations per
/// dof: on the whole-body model, ~20 muscles cross a coordinate, 158 in all.
PostureGradient makeMuscleEffortGradient(Skeleton& skeleton, StiffTendonActuation& muscles,
                                         MuscleEffortMeasure measure, const VectorX& dof_weights = VectorX());

/// Posture servo gains of Eq 35/39.
struct PostureGains {
  double stiffness = 0;  ///< K_p, generalized force per unit of grad U_p (dimensionless scale).
  double damping = 0;    ///< K_d, N m s/rad (N s/m for translations); 1/s if inertial.
  /// Damping through the mass matrix, -K_d A u (K_d in 1/s): every dof damped at the same
  /// rate whatever it carries. With torque-level damping -K_d u a light dof (a clavicle,
  /// 1e-4 kg m^2) has the time constant I / K_d ~ 3e-5 s at K_d = 3, far below a control
  /// period: a held (zero-order) damping torque then overshoots and the loop goes unstable.
  bool inertial_damping = false;
};

/// Gamma_p = -K_p grad U_p - K_d u (Eq 35/39), size nu.
void calcPostureTorque(const PostureGains& gains, const VectorX& potential_gradient,
                       const VectorX& u, VectorX& posture_torque);

}  // namespace myospace
