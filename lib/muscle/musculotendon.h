#pragma once
/// @file musculotendon.h
/// One musculotendon actuator compiled for evaluation: its parameters, activation
/// dynamics, pennation geometry and curve set (Thelen 2003 closed forms or Millard 2012
/// Bezier curves), built once and then only read. The contraction computations that use
/// it are in contraction_dynamics.h (elastic tendon), stiff_tendon.h and equilibrium.h.
///
/// Which fibre-velocity solution each family uses (elastic tendon):
/// - Thelen2003: the force-velocity relation is inverted in closed form (Thelen 2003 Eq 6-7
///   with OpenSim's linear extrapolation beyond f_V <= 0 and f_V >= threshold F_len), as
///   OpenSim's Thelen2003Muscle. Requires a_min > 0 (OpenSim: >= 0.01).
/// - Millard2012 with fiber_damping >= 0.001 (OpenSim's default, 0.1): damped equilibrium
///   f_T = (a f_L f_V(v) + f_PE + beta v) cos(alpha) solved for v (Millard 2013 Eq 8), defined
///   at zero activation, as OpenSim's Millard2012EquilibriumMuscle.
/// - Millard2012 with fiber_damping < 0.001: classic Hill, v from the inverse force-velocity
///   curve (Millard 2013 Eq 6). Requires a_min >= 0.01 (OpenSim's rule).
/// - DeGrooteFregly2016 with fiber_damping > 0: the same damped equilibrium, solved by a
///   bracketed Newton iteration on the closed-form f_V; with fiber_damping = 0: the closed-form
///   inverse f_V^-1 (OpenSim's explicit mode). Undamped requires a_min >= 0.01 (our rule, as
///   for the other undamped models). OpenSim's De Groote muscle uses the normalised tendon
///   force as its state; here, as for every family, the state is l_M.
///
/// Minimum fibre length (the fibre-length clamp), as OpenSim:
/// - Thelen2003: h / sin(alpha_max), exactly OpenSim 4.6's (MuscleFixedWidthPennationModel):
///   0 for an unpennated muscle, whose fibre may then shorten to zero length (gait2392's
///   gemelli do at excitation 0.5); a floor of 1 % of l_M^o here moved their tendon by
///   0.01 l_M^o and the hip by 2.6e-4 rad against OpenSim.
/// - Millard2012: max(h / sin(alpha_max), min_norm_active_fiber_length l_M^o).
/// - DeGrooteFregly2016: max(h / sin(alpha_max), 0.2 l_M^o) (the curves' lower domain end).
/// - Schutte1993: none in its contraction (OpenSim's class has none; schutte1993.h); the
///   muscle width h = l_M^o sin(alpha_o) for the equilibrium and stiff-tendon computations.
///
/// Schutte1993 (schutte1993.h): OpenSim 4.6's Schutte1993Muscle_Deprecated, its own damped
/// closed-form fibre velocity; velocities normalised by l_M^o / time_scale.

#include <memory>
#include <string>

#include "muscle/activation_dynamics.h"
#include "muscle/curve_value.h"
#include "muscle/degroote_fregly2016_curves.h"
#include "muscle/fixed_width_pennation.h"
#include "muscle/millard2012_curves.h"
#include "muscle/muscle_parameters.h"
#include "muscle/thelen2003_curves.h"

namespace myospace {

/// Smallest a_min, dimensionless, of an elastic-tendon muscle whose fibre velocity inverts
/// the force-velocity relation (see invertsForceVelocity()): that inverse is singular at
/// zero activation. OpenSim's rule for Thelen2003 and undamped Millard2012; ours for
/// undamped DeGrooteFregly2016.
constexpr double kMinimumActivationWithoutDamping = 0.01;

/// True when these parameters give an elastic-tendon muscle whose fibre velocity comes from
/// inverting f_V (file doc): Thelen2003, Millard2012 with fiber_damping below
/// kMillardMinimumDamping, or DeGrooteFregly2016 with fiber_damping = 0. Such a muscle
/// needs minimum_activation >= kMinimumActivationWithoutDamping.
bool invertsForceVelocity(const MuscleParameters& parameters);

/// One musculotendon actuator's numerics (immutable once built).
class Musculotendon {
 public:
  /// @param parameters as the Model guarantees them: the Model's muscle-parameter checks
  ///        (model.h) are the only user-facing rules, with file:line; this constructor
  ///        only demands (aborts on) the preconditions of the numerics that those rules
  ///        imply (the Thelen force-velocity extrapolation, the De Groote curve
  ///        parameters, a_min for invertsForceVelocity()).
  /// @param name the muscle's name (diagnostics).
  /// @param shared_millard_curves optional prebuilt Millard curves for these exact
  ///        parameters and formulation (a MuscleSet shares one set between equal muscles).
  explicit Musculotendon(const MuscleParameters& parameters, std::string name = "",
                         std::shared_ptr<const Millard2012Curves> shared_millard_curves = nullptr);

  const std::string& getName() const { return m_name; }
  const MuscleParameters& getParameters() const { return m_p; }
  MuscleFamily getFamily() const { return m_p.family; }
  TendonModel getTendonModel() const { return m_p.tendon; }
  const ActivationDynamics& getActivationDynamics() const { return m_activation; }
  const FixedWidthPennation& getPennation() const { return m_pennation; }
  /// Shortest admissible fibre, m (see file doc).
  double getMinimumFiberLength() const { return m_pennation.getMinimumFiberLength(); }
  /// Fibre damping beta used (normalised, dimensionless); 0 for Thelen and undamped Millard.
  double getFiberDamping() const { return m_damping; }
  /// Millard formulation in use (meaningful for Millard muscles only).
  MillardFormulation getMillardFormulation() const { return m_millard_formulation; }
  /// v_max l_M^o, m/s: the velocity normaliser.
  double getMaxFiberVelocity() const { return m_max_fiber_velocity; }

  /// f_L(l~), active force-length multiplier, and its slope.
  CurveValue calcActiveForceLength(double norm_fiber_length) const;
  /// f_PE(l~), passive fibre force-length multiplier, and its slope.
  CurveValue calcPassiveForceLength(double norm_fiber_length) const;
  /// f_T(l~_T), tendon force-length multiplier, and its slope.
  CurveValue calcTendonForceLength(double norm_tendon_length) const;
  /// Values only of f_L, f_PE (at l~) and f_T (at l~_T): the right-hand side's fast path.
  double calcActiveForceLengthValue(double norm_fiber_length) const;
  double calcPassiveForceLengthValue(double norm_fiber_length) const;
  double calcTendonForceLengthValue(double norm_tendon_length) const;
  /// f_V(v~) and its slope. Millard, De Groote: the force-velocity curve. Thelen: the curve
  /// at activation a (Thelen's f_V depends on a).
  CurveValue calcForceVelocity(double norm_fiber_velocity, double activation) const;

  const Thelen2003Curves& getThelenCurves() const { return m_thelen; }
  const DeGrooteFregly2016Curves& getDeGrooteCurves() const { return m_degroote; }
  /// @pre getFamily() == MuscleFamily::Millard2012.
  const Millard2012Curves& getMillardCurves() const { return *m_millard; }

  /// The Millard formulation these parameters select (see file doc).
  static MillardFormulation selectMillardFormulation(const MuscleParameters& parameters);

 private:
  // Schutte1993 curves: 0 active f_L(l~), 1 passive f_PE(l~), 2 tendon f_T(l~_T)
  CurveValue calcSchutteCurve(int which, double x) const;

  MuscleParameters m_p;
  std::string m_name;
  ActivationDynamics m_activation;
  FixedWidthPennation m_pennation;
  Thelen2003Curves m_thelen;
  DeGrooteFregly2016Curves m_degroote;
  std::shared_ptr<const Millard2012Curves> m_millard;
  MillardFormulation m_millard_formulation = MillardFormulation::Damped;
  double m_damping = 0.0;
  double m_max_fiber_velocity = 0.0;
};

}  // namespace myospace
