#pragma once
/// @file muscle_set.h
/// All r muscles of a model evaluated at once: activation dynamics (paper Eq 9), elastic
/// contraction (Eq 10) or stiff-tendon contraction (Eq 11-14) per muscle, over contiguous
/// arrays (structure of arrays) into preallocated outputs. The evaluation allocates nothing.
///
/// Array conventions: every input and output array has one entry per muscle, in the order
/// of the parameter vector. The fibre-length input l_M is read only for elastic-tendon
/// muscles (getElasticMuscleIndices() lists them, in order: the l_M part of the state);
/// for stiff-tendon muscles the outputs hold the fibre length and velocity that follow
/// from the path. Units: m, m/s, N, rad, 1/s.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/math.h"
#include "muscle/contraction_dynamics.h"
#include "muscle/equilibrium.h"
#include "muscle/musculotendon.h"

namespace myospace {

/// Per-muscle results of a MuscleSet evaluation, one entry per muscle (see ContractionInfo
/// for the meaning and unit of each quantity).
struct MuscleSetOutputs {
  explicit MuscleSetOutputs(int muscle_count = 0) { resize(muscle_count); }
  /// Allocates every array for muscle_count muscles (the only allocating call).
  void resize(int muscle_count);
  int size() const { return static_cast<int>(tendon_force.size()); }
  /// Stores one muscle's contraction results at index i.
  void store(int i, const ContractionInfo& info);

  VectorX activation_rate;           ///< da/dt, 1/s (paper Eq 9)
  VectorX activation;                ///< clamp(a, a_min, 1)
  VectorX fiber_length;              ///< l_M, m (clamped)
  VectorX norm_fiber_length;         ///< l_M / l_M^o
  VectorX fiber_velocity;            ///< dl_M/dt, m/s (paper Eq 10)
  VectorX norm_fiber_velocity;       ///< v_M / (v_max l_M^o)
  VectorX pennation_angle;           ///< alpha, rad
  VectorX cos_pennation;             ///< cos(alpha)
  VectorX tendon_length;             ///< l_T, m
  VectorX tendon_strain;             ///< l_T / l_T^s - 1
  VectorX tendon_velocity;           ///< dl_T/dt, m/s
  VectorX active_force_length;       ///< f_L
  VectorX passive_force_length;      ///< f_PE
  VectorX force_velocity;            ///< f_V
  VectorX active_fiber_force;        ///< f_A, N
  VectorX passive_fiber_force;       ///< F_iso f_PE, N
  VectorX damping_force;             ///< Millard fibre damping force, N
  VectorX fiber_force;               ///< N
  VectorX fiber_force_along_tendon;  ///< N
  VectorX tendon_force;              ///< f_T, N
  VectorX norm_tendon_force;         ///< f_T / F_iso
  VectorX saturation_force;          ///< f_S, N
  VectorX force_activation_gain;     ///< K_f (paper Eq 11-12), N
  VectorX passive_force_along_tendon;  ///< f_P (paper Eq 14), N
  Eigen::VectorXi fiber_clamped;     ///< 1 where the fibre is held at its minimum length
};

/// The compiled muscles of a model (immutable once built).
class MuscleSet {
 public:
  /// Compiles every muscle; equal Millard curve parameters share one curve set.
  /// @param parameters as a Model guarantees them (see the Musculotendon constructor).
  /// @param names one per muscle (diagnostics), or empty.
  explicit MuscleSet(const std::vector<MuscleParameters>& parameters,
                     const std::vector<std::string>& names = {});

  int size() const { return static_cast<int>(m_muscles.size()); }
  const Musculotendon& getMuscle(int i) const { return m_muscles[i]; }
  /// Indices of the elastic-tendon muscles (those with an l_M state), ascending.
  const std::vector<int>& getElasticMuscleIndices() const { return m_elastic; }
  /// Outputs sized for this set.
  MuscleSetOutputs makeOutputs() const { return MuscleSetOutputs(size()); }

  /// Full right-hand side quantities of every muscle with its own tendon model: da/dt
  /// from (activation, excitation), dl_M/dt and forces from (activation, l, l_dot, l_M).
  /// @pre every array has size() entries; out was sized for this set.
  void calcDynamics(const Eigen::Ref<const VectorX>& activation,
                    const Eigen::Ref<const VectorX>& excitation,
                    const Eigen::Ref<const VectorX>& musculotendon_length,
                    const Eigen::Ref<const VectorX>& musculotendon_speed,
                    const Eigen::Ref<const VectorX>& fiber_length, MuscleSetOutputs& out) const;

  /// da/dt of every muscle (paper Eq 9), 1/s.
  void calcActivationRates(const Eigen::Ref<const VectorX>& activation,
                           const Eigen::Ref<const VectorX>& excitation,
                           Eigen::Ref<VectorX> activation_rate) const;

  /// Every muscle evaluated with a stiff tendon (paper Eq 11-14), whatever its own tendon
  /// model: K_f, f_P, f_S and f_T = f_P + K_f a for the controller. activation_rate is 0.
  void calcStiffTendon(const Eigen::Ref<const VectorX>& activation,
                       const Eigen::Ref<const VectorX>& musculotendon_length,
                       const Eigen::Ref<const VectorX>& musculotendon_speed,
                       MuscleSetOutputs& out) const;

  /// Equilibrium fibre length of every muscle (equilibrium.h); stiff-tendon entries get the
  /// fibre length that follows from the path.
  /// @throws SimulationError naming the muscle if a solve fails.
  void calcEquilibriumFiberLengths(const Eigen::Ref<const VectorX>& activation,
                                   const Eigen::Ref<const VectorX>& musculotendon_length,
                                   const Eigen::Ref<const VectorX>& musculotendon_speed,
                                   Eigen::Ref<VectorX> fiber_length,
                                   EquilibriumVelocity velocity = EquilibriumVelocity::Static) const;

 private:
  std::vector<Musculotendon> m_muscles;
  std::vector<int> m_elastic;
};

}  // namespace myospace
