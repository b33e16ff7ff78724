#pragma once
/// @file musculotendon.h
/// One musculotendon actuator compiled for evaluation: its parameters, activation
/// dynamics, pennation geometry and its family's curve set (muscle_family.h: the family's
/// MuscleFamilyDefinition makes the MuscleCurves), built once and then only read. The contraction computations that use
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
#include "muscle/muscle_family.h"
#include "muscle/muscle_parameters.h"
#include "muscle/thelen2003_curves.h"

namespace myospace {

/// Smallest a_min, dimensionless, of an elastic-tendon muscle whose fibre velocity inverts
/// the force-velocity relation (see invertsForceVelocity()): that inverse is singular at
/// zero activation. OpenSim's rule for Thelen2003 and undamped Millard2012; ours for
/// undamped DeGrooteFregly2016.
constexpr double kMinimumActivationWithoutDamping = 0.01;

/// True when these parameters give an elastic-tendon muscle whose fibre velocity comes from
/// inverting f_V (file doc; the family's MuscleFamilyDefinition::invertsForceVelocity):
/// Thelen2003, Millard2012 with fiber_damping below kMillardMinimumDamping, or
/// DeGrooteFregly2016 with fiber_damping = 0. Such a muscle needs minimum_activation >=
/// kMinimumActivationWithoutDamping. @pre p.family is registered.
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
  /// @param shared_curves optional curves its family made for parameters that
  ///        MuscleFamilyDefinition::sameCurves() accepts for these (a MuscleSet shares one
  ///        set between equal muscles); null: made here.
  explicit Musculotendon(const MuscleParameters& parameters, std::string name = "",
                         std::shared_ptr<const MuscleCurves> shared_curves = nullptr);

  const std::string& getName() const { return m_name; }
  const MuscleParameters& getParameters() const { return m_p; }
  MuscleFamily getFamily() const { return m_p.family; }
  /// Its family (muscle_family.h).
  const MuscleFamilyDefinition& getFamilyDefinition() const { return *m_family; }
  /// Its curves (shared with equal muscles of a MuscleSet).
  const MuscleCurves& getCurves() const { return *m_curves; }
  const std::shared_ptr<const MuscleCurves>& getSharedCurves() const { return m_curves; }
  TendonModel getTendonModel() const { return m_p.tendon; }
  const ActivationDynamics& getActivationDynamics() const { return m_activation; }
  const FixedWidthPennation& getPennation() const { return m_pennation; }
  /// Shortest admissible fibre, m (see file doc).
  double getMinimumFiberLength() const { return m_pennation.getMinimumFiberLength(); }
  /// Fibre damping beta used (normalised, dimensionless); 0 for Thelen and undamped Millard
  /// (MuscleFamilyDefinition::fiberDamping).
  double getFiberDamping() const { return m_damping; }
  /// v_max l_M^o, m/s: the velocity normaliser (l_M^o / time_scale for Schutte1993;
  /// MuscleFamilyDefinition::maxFiberVelocity).
  double getMaxFiberVelocity() const { return m_max_fiber_velocity; }

  /// f_L(l~), active force-length multiplier, and its slope.
  CurveValue calcActiveForceLength(double l) const { return m_curves->activeForceLength(l); }
  /// f_PE(l~), passive fibre force-length multiplier, and its slope.
  CurveValue calcPassiveForceLength(double l) const { return m_curves->passiveForceLength(l); }
  /// f_T(l~_T), tendon force-length multiplier, and its slope.
  CurveValue calcTendonForceLength(double l) const { return m_curves->tendonForceLength(l); }
  /// Values only of f_L, f_PE (at l~) and f_T (at l~_T): the right-hand side's fast path.
  double calcActiveForceLengthValue(double l) const { return m_curves->activeForceLengthValue(l); }
  double calcPassiveForceLengthValue(double l) const { return m_curves->passiveForceLengthValue(l); }
  double calcTendonForceLengthValue(double l) const { return m_curves->tendonForceLengthValue(l); }
  /// f_V(v~) and its slope. Millard, De Groote: the force-velocity curve. Thelen: the curve
  /// at activation a (Thelen's f_V depends on a).
  CurveValue calcForceVelocity(double v, double activation) const { return m_curves->forceVelocity(v, activation); }

  /// The concrete curves of three built-in families (families/built_in_curves.h), for code
  /// that studies one family. @pre getFamily() is that family (MYO_DEMAND).
  const Thelen2003Curves& getThelenCurves() const;
  const DeGrooteFregly2016Curves& getDeGrooteCurves() const;
  const Millard2012Curves& getMillardCurves() const;
  /// Millard formulation in use (meaningful for Millard muscles only; Damped for others).
  MillardFormulation getMillardFormulation() const;

  /// The Millard formulation these parameters select (see file doc).
  static MillardFormulation selectMillardFormulation(const MuscleParameters& parameters);

 private:
  MuscleParameters m_p;
  std::string m_name;
  const MuscleFamilyDefinition* m_family;
  ActivationDynamics m_activation;
  FixedWidthPennation m_pennation;
  std::shared_ptr<const MuscleCurves> m_curves;
  double m_damping = 0.0;
  double m_max_fiber_velocity = 0.0;
};

}  // namespace myospace
