#pragma once
/// @file muscle_actuation.h
/// What the controller needs to know about the muscles: the affine map from activations
/// to generalized forces of the stiff-tendon model,
///   Gamma = Gamma_P + K_Gamma a,   K_Gamma = -L^T K_f,  Gamma_P = -L^T f_P   (Eq 15-17),
/// and the activation bounds. An interface, so the controller does not depend on how the
/// muscle and path modules compute it (StiffTendonActuation is the model-based one).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) Simulating the task-level
/// control of human motion. The Visual Computer 21(5):289-302.
/// doi:10.1007/s00371-005-0297-6

#include <memory>
#include <vector>

#include "common/math.h"
#include "skeleton/skeleton.h"

namespace myospace {

class MusclePaths;
class Musculotendon;

/// The muscles as an affine activation-to-torque map at a skeleton state.
class MuscleActuation {
 public:
  virtual ~MuscleActuation() = default;
  /// r, the number of muscles.
  virtual int getNumMuscles() const = 0;
  /// a_min per muscle (dimensionless, in [0, 1)); the upper bound is 1.
  virtual const VectorX& getMinimumActivations() const = 0;
  /// K_Gamma (nu x r, N m or N per unit activation) and Gamma_P (nu, N m or N) at the
  /// skeleton's working state (q and u; Velocity stage).
  virtual void calcActivationGains(const Skeleton& skeleton, MatrixX& torque_activation_gain,
                                   VectorX& passive_torques) = 0;
};

/// Actuators other than muscles that the controller may use beside them (reserve
/// actuators, as in OpenSim's CMC): each adds G_j c_j to the generalized forces, linear in
/// its control c_j within [c_min, c_max], at an effort w_j c_j^2 in the same minimum-effort
/// solve as the muscles' w_i a_i^2 (activation_solver.h). An interface, so the controller
/// does not depend on how the plant computes the actuators' forces.
class ReserveActuation {
 public:
  virtual ~ReserveActuation() = default;
  /// m, the number of reserve actuators.
  virtual int getNumActuators() const = 0;
  /// c_min and c_max per actuator (finite, c_min <= c_max), and the effort weights w > 0.
  virtual const VectorX& getMinimumControls() const = 0;
  virtual const VectorX& getMaximumControls() const = 0;
  virtual const VectorX& getWeights() const = 0;
  /// G (nu x m, N m or N per unit control) at the skeleton's working state.
  virtual void calcControlGains(const Skeleton& skeleton, MatrixX& control_gain) = 0;
};

/// The model's muscles with the stiff-tendon model (Eq 11-17): paths from lib/skeleton
/// (l, l_dot, L), forces from lib/muscle (K_f = f_S cos alpha, f_P), for every muscle
/// whatever its own tendon model (the controller's internal model, as in the paper).
class StiffTendonActuation : public MuscleActuation {
 public:
  /// @param skeleton kept by reference; must outlive this object.
  explicit StiffTendonActuation(const Skeleton& skeleton);
  ~StiffTendonActuation() override;
  int getNumMuscles() const override;
  const VectorX& getMinimumActivations() const override { return m_minimum_activations; }
  void calcActivationGains(const Skeleton& skeleton, MatrixX& torque_activation_gain,
                           VectorX& passive_torques) override;
  /// calcActivationGains() after a change of the skeleton's working state that only the
  /// listed muscles can see (it moved coordinates only they cross, MusclePaths::crosses()):
  /// their paths and stiff-tendon gains are recomputed, the others' are kept from the last
  /// call; the same K_Gamma and Gamma_P to roundoff, at a fraction of the cost.
  void updateActivationGains(const Skeleton& skeleton, const std::vector<int>& muscles,
                             MatrixX& torque_activation_gain, VectorX& passive_torques);
  /// calcActivationGains() on paths already computed at the skeleton's working state by
  /// another MusclePaths of the same model (e.g. the plant's, evaluated at the same q and
  /// u): the same K_Gamma and Gamma_P without a path update. This object's own paths are
  /// left as they were: an updateActivationGains() needs a calcActivationGains() first.
  void calcActivationGainsFromPaths(const MusclePaths& paths, MatrixX& torque_activation_gain,
                                    VectorX& passive_torques);
  /// The paths and stiff-tendon gains of the listed muscles alone at the skeleton's working
  /// state, into their rows of `jacobian` (L, r x nu) and their entries of `force_gains`
  /// (K_f) and `passive_forces` (f_P, size r); nothing else there changes. For finite
  /// differences that keep the other muscles' values themselves (makeMuscleEffortGradient):
  /// unlike updateActivationGains() it needs no restoring evaluation afterwards.
  void calcMuscleGains(const Skeleton& skeleton, const std::vector<int>& muscles, MatrixX& jacobian,
                       VectorX& force_gains, VectorX& passive_forces);
  /// K_f and f_P (size r) of the last calcActivationGains(), or calcMuscleGains() for its muscles.
  const VectorX& getForceGains() const { return m_force_gains; }
  const VectorX& getPassiveForces() const { return m_passive_forces; }
  /// The paths the gains are computed on (for crosses()).
  const MusclePaths& paths() const { return *m_paths; }

 private:
  void updateGains(const MusclePaths& paths, int i);
  std::unique_ptr<MusclePaths> m_paths;
  std::vector<Musculotendon> m_muscles;
  VectorX m_minimum_activations, m_force_gains, m_passive_forces;
};

}  // namespace myospace
