#pragma once
/// @file operational_space.h
/// Operational-space dynamics of a TaskStack (De Sapio et al. 2005, Sect. 4), with
/// strict priorities between levels (Khatib et al. 2004; Sentis & Khatib 2005).
///
/// One level (the paper's case), with A u_dot + b + g = Gamma (Eq 1):
///   J-bar  = A^-1 J^T Lambda                  dynamically consistent inverse (Eq 20)
///   Lambda = (J A^-1 J^T)^-1                  task-space inertia (Eq 22)
///   mu     = J-bar^T b - Lambda Jdot u        Coriolis/centrifugal (Eq 23)
///   p      = J-bar^T g                        gravity (Eq 24)
///   N^T    = I - J^T J-bar^T                  null-space projector (Eq 27)
/// so that Lambda xddot + mu + p = f (Eq 21) and Gamma = J^T f + N^T Gamma_o (Eq 26)
/// gives xddot = a* for f = Lambda a* + mu + p whatever Gamma_o is. g holds gravity and
/// the load of the skeleton's passive force elements other than contact (joint limits,
/// springs, bushings, expression laws: Skeleton::calcPassiveElementLoad()), which act
/// like gravity on the plant; contact (Hunt-Crossley, smooth) is an interaction with the
/// world and is not compensated.
///
/// Priority levels k = 0, 1, ... (0 highest). With N_0 = I and, after level k,
/// N_{k+1} = N_k - J-bar_{k|prec} J_{k|prec}, the null-space projector of all levels up
/// to k:
///   J_{k|prec} = J_k N_k                      level k restricted to what higher levels leave
///   Lambda_k   = (J_{k|prec} A^-1 J_{k|prec}^T)^+ ,  J-bar_{k|prec} = A^-1 J_{k|prec}^T Lambda_k
///   mu_k       = Lambda_k (J_k A^-1 b - Jdot_k u),   p_k = Lambda_k J_k A^-1 g
///   f_k        = Lambda_k (a*_k - J_k A^-1 Gamma_{<k}) + mu_k + p_k
///   Gamma      = sum_k J_{k|prec}^T f_k + N_K^T Gamma_posture
/// where Gamma_{<k} is the torque of the levels above k. Then
/// J_k u_dot + Jdot_k u = a*_k wherever level k is not in conflict with higher levels
/// (exactly: the projection of a*_k onto range(J_{k|prec})), and no lower level nor the
/// posture changes a higher level's acceleration (J_i A^-1 J_{k|prec}^T = 0 for i < k).
/// For level 0 these are exactly Eq 20-24. This compensation of higher-level torques
/// follows from the dynamics directly; it equals Sentis & Khatib's formulation.
///
/// Singular tasks. J A^-1 J^T is factored by a symmetric eigendecomposition; eigenvalues
/// below `singular_value_threshold` times the largest eigenvalue of the unprojected
/// J_k A^-1 J_k^T are treated as zero (a truncated
/// pseudo-inverse), which keeps N an exact projector (J A^-1 N^T = 0) when J loses rank.
/// Optional damping replaces 1/s by s / (s^2 + damping^2) in the Lambda used for f only
/// (smooth near singularities; N stays exact). Rank and condition number are reported.
///
/// Every A^-1 v is Simbody's O(n) articulated-body operator (Skeleton::
/// multiplyByMassMatrixInverse): neither A nor its inverse is formed in an update.
///
/// Constraints (the paper has none): with the skeleton's constraint equations G u_dot = c
/// (couplers, welds and loops such as feet welded to the ground, locks; Skeleton::
/// calcConstraintAccelerationEquations) the plant moves by
///   A u_dot + b + g = Gamma + G^T lambda,  G u_dot = c
///   =>  u_dot = P (Gamma - b - g) + d,  P = A^-1 - A^-1 G^T S^+ G A^-1,  S = G A^-1 G^T,
///       d = A^-1 G^T S^+ c
/// (constraint-consistent dynamics: Aghili 2005; Mistry & Righetti 2012). Everything above
/// holds with P in place of A^-1 (P is symmetric, positive semi-definite, and P G^T = 0)
/// and J_k d added to the bias: mu_k = Lambda_k (J_k P b - Jdot_k u - J_k d). So the tasks
/// get exactly a*_k on the constrained plant, N is exact (J P N^T = 0), and torques in
/// range(G^T) change nothing (the constraints carry them): the activation solve matches
/// Gamma modulo range(G^T) (controller.h). S is inverted by a truncated eigendecomposition
/// of D^-1/2 S D^-1/2 (D = diag S), which keeps redundant constraints (S singular) exact.
/// Without constraints P = A^-1 and d = 0: the formulas are the paper's.
///
/// References:
/// - De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level control of
///   human motion. The Visual Computer 21(5):289-302. doi:10.1007/s00371-005-0297-6
/// - Khatib O (1987) A unified approach for motion and force control of robot
///   manipulators: the operational space formulation. IEEE J Robot Autom 3(1):43-53.
/// - Khatib O, Sentis L, Park J, Warren J (2004) Whole-body dynamic behavior and control
///   of human-like robots. Int J Humanoid Robotics 1(1):29-43.
/// - Sentis L, Khatib O (2005) Synthesis of whole-body behaviors through hierarchical
///   control of behavioral primitives. Int J Humanoid Robotics 2(4):505-518.

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <vector>

#include "control/task.h"

namespace myospace {

/// Numerical settings of OperationalSpace.
struct OperationalSpaceOptions {
  /// Eigenvalues of J_{k|prec} A^-1 J_{k|prec}^T below this times the largest of
  /// J_k A^-1 J_k^T (approximated by its largest diagonal entry) count as zero
  /// (dimensionless). 1e-10 is far above roundoff (~1e-16 relative) and far below any
  /// physically meaningful task inertia ratio.
  double singular_value_threshold = 1e-10;
  /// Damping of Lambda, in the units of J A^-1 J^T's eigenvalues (1/kg for positions,
  /// 1/(kg m^2) for angles); 0 = none.
  double damping = 0;
};

/// The operational-space quantities of one priority level at one state.
struct TaskLevel {
  int dimension = 0;   ///< m_k.
  TaskKinematics kin;  ///< stacked x, xdot, J_k (m_k x nu), Jdot_k u of the level's tasks.
  MatrixX J_projected; ///< J_{k|prec} = J_k N_k (m_k x nu); J_k for level 0.
  MatrixX Lambda;      ///< m_k x m_k, Eq 22 (pseudo-inverse; damped if asked).
  MatrixX Jbar;        ///< nu x m_k, Eq 20 (with the undamped pseudo-inverse).
  VectorX mu;          ///< m_k, Eq 23 (N, N m).
  VectorX p;           ///< m_k, Eq 24 (N, N m).
  int rank = 0;        ///< numerical rank of J_{k|prec} A^-1 J_{k|prec}^T.
  /// Largest over smallest eigenvalue of J_{k|prec} A^-1 J_{k|prec}^T (inf if singular).
  double condition_number = 0;
  bool isSingular() const { return rank < dimension; }

  // scratch of the update
  MatrixX Ainv_Jpt, Ainv_Jt, Phi, Lambda_truncated;
  Eigen::SelfAdjointEigenSolver<MatrixX> eigen;
};

/// Operational-space dynamics of a task stack at a skeleton's state (see file comment).
class OperationalSpace {
 public:
  /// @param stack the tasks (kept by reference: it must outlive this object).
  OperationalSpace(const TaskStack& stack, const Skeleton& skeleton,
                   OperationalSpaceOptions options = {});

  /// Recomputes everything at the skeleton's working state (Velocity stage).
  /// @throws SimulationError if A is not positive definite.
  void update(const Skeleton& skeleton);

  int getNumLevels() const { return static_cast<int>(m_levels.size()); }
  const TaskLevel& getLevel(int k) const { return m_levels[k]; }
  const TaskStack& getStack() const { return m_stack; }
  int nu() const { return m_nu; }

  /// A (Eq 1) at the last update's state, formed (O(n^2)) on the first request after it:
  /// the skeleton must still be at that state. The update itself never forms A.
  const MatrixX& getMassMatrix() const;
  const VectorX& getCoriolis() const { return m_b; }    ///< b (Eq 1).
  const VectorX& getGravity() const { return m_g; }     ///< g (Eq 1): gravity and passive-element load.
  /// N^T of all levels together (nu x nu); Eq 27 for one level.
  const MatrixX& getNullspaceProjectorTranspose() const { return m_NT; }
  /// x = A^-1 v and x = A v by Simbody's O(n) operators, at the skeleton's working state
  /// (that of the last update() as long as it is not moved).
  void solveMassMatrix(const VectorX& v, VectorX& x) const;
  void multiplyByMassMatrix(const VectorX& v, VectorX& x) const;
  /// x = P v, the constraint-consistent inverse (file comment; A^-1 v without constraints).
  void applyConstrainedInverse(const VectorX& v, VectorX& x) const;
  /// Rows of G (constraint equations at the last update; 0 without constraints), G itself
  /// (m x nu) and the rank of S = G A^-1 G^T (independent equations).
  int getNumConstraintEquations() const { return static_cast<int>(m_G.rows()); }
  const MatrixX& getConstraintJacobian() const { return m_G; }
  int getConstraintRank() const { return m_constraint_rank; }

  /// Task forces f_k (one per level) and the torque sum_k J_{k|prec}^T f_k that give the
  /// desired task accelerations a*_k (Eq 31 with f* = a* for one level).
  /// @pre desired_accelerations has one vector per level of the level's dimension.
  void calcTaskTorque(const std::vector<VectorX>& desired_accelerations,
                      std::vector<VectorX>& forces, VectorX& task_torque) const;
  /// N^T Gamma_posture (Eq 26), into `projected`.
  void projectPostureTorque(const VectorX& posture_torque, VectorX& projected) const;

 private:
  void updateLevel(TaskLevel& level, int k);
  void updateConstraints(const Skeleton& skeleton);
  /// X = P X (columns), in place.
  template <class M>
  void applyConstrainedInverseInPlace(M& X) const;

  const TaskStack& m_stack;
  int m_nu;
  OperationalSpaceOptions m_options;
  std::vector<TaskLevel> m_levels;
  const Skeleton* m_skeleton = nullptr;  // of the last update()
  mutable MatrixX m_A;                    // formed on request (getMassMatrix)
  mutable bool m_A_valid = false;
  MatrixX m_N, m_NT;
  VectorX m_b, m_g, m_Ainv_b, m_Ainv_g, m_passive_load;
  // constraints: G, c, A^-1 G^T, S^+, d = A^-1 G^T S^+ c (file comment)
  MatrixX m_G, m_Ainv_Gt, m_Sinv, m_S;
  VectorX m_c, m_constraint_acceleration, m_constraint_scale;
  Eigen::SelfAdjointEigenSolver<MatrixX> m_constraint_eigen;
  int m_constraint_rank = 0;
  mutable VectorX m_scratch_nu, m_scratch_nu2;
  std::vector<TaskKinematics> m_task_kin;  // one per task, all levels in order
};

}  // namespace myospace
