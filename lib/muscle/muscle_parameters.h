#pragma once
/// @file muscle_parameters.h
/// Parameters of one Hill-type musculotendon actuator: the types the Model holds and the
/// muscle numerics consume. Plain data with named fields; units on every field.
///
/// Defaults are OpenSim 4.x's (Thelen2003Muscle, Millard2012EquilibriumMuscle), so a
/// model file that omits a value gets what an OpenSim user expects.

#include <cstring>
#include <memory>
#include <ostream>

#include "common/function.h"

namespace myospace {

/// Which family of constitutive curves (force-length, force-velocity, tendon) a muscle uses:
/// its XML word (the model file's `family` attribute). Everything a family does is behind
/// the seam in muscle_family.h (one MuscleFamilyDefinition per family, registered by word);
/// this type only names it. Compare with == (the words are compared).
///
/// The four built-in families are the constants below. A family registered outside the
/// library (registerMuscleFamily) is named by MuscleFamily("its_word"); the word must be a
/// string that outlives every use (a literal, or MuscleFamilyDefinition::family()).
class MuscleFamily {
 public:
  constexpr explicit MuscleFamily(const char* word) : m_word(word) {}
  /// The XML word, e.g. "thelen2003".
  constexpr const char* word() const { return m_word; }
  friend bool operator==(MuscleFamily a, MuscleFamily b) {
    return a.m_word == b.m_word || std::strcmp(a.m_word, b.m_word) == 0;
  }
  friend bool operator!=(MuscleFamily a, MuscleFamily b) { return !(a == b); }
  friend bool operator<(MuscleFamily a, MuscleFamily b) { return std::strcmp(a.m_word, b.m_word) < 0; }
  friend std::ostream& operator<<(std::ostream& out, MuscleFamily f) { return out << f.m_word; }

  static const MuscleFamily Thelen2003;          ///< Thelen (2003) closed forms, as in OpenSim's Thelen2003Muscle.
  static const MuscleFamily Millard2012;         ///< Millard et al. (2013) quintic Bezier curves, OpenSim defaults.
  static const MuscleFamily DeGrooteFregly2016;  ///< De Groote et al. (2016) smooth analytic curves.
  /// Schutte (1993) as OpenSim 4.6's Schutte1993Muscle_Deprecated: tabulated SIMM-spline
  /// curves, a closed-form damped force-velocity law, time normalised by time_scale.
  static const MuscleFamily Schutte1993;

 private:
  const char* m_word;
};
inline constexpr MuscleFamily MuscleFamily::Thelen2003{"thelen2003"};
inline constexpr MuscleFamily MuscleFamily::Millard2012{"millard2012"};
inline constexpr MuscleFamily MuscleFamily::DeGrooteFregly2016{"degroote_fregly2016"};
inline constexpr MuscleFamily MuscleFamily::Schutte1993{"schutte1993"};

/// The parameter block of a family registered outside the library (muscle_family.h): its own
/// type, held type-erased by MuscleParameters::family_parameters and immutable once made.
class FamilyParameters {
 public:
  virtual ~FamilyParameters() = default;
  /// True when `other` is the same type with the same values (model comparison, the
  /// MuscleSet's curve sharing).
  virtual bool equals(const FamilyParameters& other) const = 0;
};

/// Activation dynamics law (maps excitation u to activation rate).
enum class ActivationLaw {
  /// The paper's Eq 4-5: tau = (tau_a - tau_d) u + tau_d if u >= a, else tau_d.
  Paper2005,
  /// Thelen (2003) / OpenSim: tau = tau_a (0.5 + 1.5 a) if u > a, else tau_d / (0.5 + 1.5 a).
  Thelen2003,
  /// Schutte (1993) / OpenSim Schutte1993Muscle_Deprecated::computeActuation:
  /// da/dt = (u - a)(activation1 u + activation2) / time_scale if u >= a,
  /// else (u - a) activation2 / time_scale (Schutte1993Parameters).
  Schutte1993,
};

/// Tendon compliance model.
enum class TendonModel {
  Elastic,  ///< Compliant tendon; fibre length l_M is a state (Eq 6-10).
  Stiff,    ///< Rigid tendon; l_M follows from l(q) (Eq 11-17). No l_M state.
};

/// Thelen (2003) curve parameters (OpenSim property names in brackets).
struct ThelenCurveParameters {
  double tendon_strain_at_max_force = 0.04;    ///< [FmaxTendonStrain] tendon strain at F_iso, dimensionless.
  double fiber_strain_at_max_passive = 0.6;    ///< [FmaxMuscleStrain] passive fibre strain at F_iso, dimensionless.
  double active_force_length_width = 0.45;     ///< [KshapeActive] Gaussian width gamma, dimensionless.
  double passive_force_length_shape = 5.0;     ///< [KshapePassive] exponential shape k_PE, dimensionless.
  double force_velocity_shape = 0.25;          ///< [Af] force-velocity shape factor, dimensionless.
  double max_lengthening_force = 1.4;          ///< [Flen] eccentric force limit, normalised by F_iso.
  double fv_linear_extrapolation_threshold = 0.95;  ///< [fv_linear_extrap_threshold] normalised force.
};

/// Millard (2012) curve parameters; each field is the OpenSim curve property of that name.
struct MillardCurveParameters {
  // ActiveForceLengthCurve
  double active_min_norm_fiber_length = 0.47 - 0.0259;   ///< [min_norm_active_fiber_length] 0.4441.
  double active_transition_norm_fiber_length = 0.73;     ///< [transition_norm_fiber_length].
  double active_max_norm_fiber_length = 1.8123;          ///< [max_norm_active_fiber_length].
  double active_shallow_ascending_slope = 0.8616;        ///< [shallow_ascending_slope].
  double active_minimum_value = 0.1;                     ///< [minimum_value].
  // FiberForceLengthCurve
  double passive_strain_at_zero_force = 0.0;             ///< [strain_at_zero_force].
  double passive_strain_at_one_norm_force = 0.7;         ///< [strain_at_one_norm_force].
  double passive_stiffness_at_low_force = 0.2;           ///< [stiffness_at_low_force] (0 = default rule).
  double passive_stiffness_at_one_norm_force = 2.0 / 0.7;  ///< [stiffness_at_one_norm_force].
  double passive_curviness = 0.75;                       ///< [curviness].
  // ForceVelocityCurve (velocities normalised by v_max, lengthening positive)
  double fv_concentric_slope_at_vmax = 0.0;              ///< [concentric_slope_at_vmax].
  double fv_concentric_slope_near_vmax = 0.25;           ///< [concentric_slope_near_vmax].
  double fv_isometric_slope = 5.0;                       ///< [isometric_slope].
  double fv_eccentric_slope_at_vmax = 0.0;               ///< [eccentric_slope_at_vmax].
  double fv_eccentric_slope_near_vmax = 0.15;            ///< [eccentric_slope_near_vmax].
  double fv_max_eccentric_force = 1.4;                   ///< [max_eccentric_velocity_force_multiplier].
  double fv_concentric_curviness = 0.6;                  ///< [concentric_curviness].
  double fv_eccentric_curviness = 0.9;                   ///< [eccentric_curviness].
  // TendonForceLengthCurve
  double tendon_strain_at_one_norm_force = 0.049;        ///< [strain_at_one_norm_force].
  double tendon_stiffness_at_one_norm_force = 1.375 / 0.049;  ///< [stiffness_at_one_norm_force] 28.06.
  double tendon_norm_force_at_toe_end = 2.0 / 3.0;       ///< [norm_force_at_toe_end].
  double tendon_curviness = 0.5;                         ///< [curviness].
  // Millard2012EquilibriumMuscle
  double fiber_damping = 0.1;  ///< [fiber_damping] normalised damping coefficient, dimensionless.
};

/// De Groote et al. (2016) curve parameters (OpenSim DeGrooteFregly2016Muscle property
/// names in brackets; OpenSim 4.x defaults).
struct DeGrooteFreglyCurveParameters {
  double active_force_width_scale = 1.0;  ///< [active_force_width_scale] f_L width factor, >= 1, dimensionless.
  double passive_fiber_strain_at_one_norm_force = 0.6;  ///< [passive_fiber_strain_at_one_norm_force] dimensionless.
  double tendon_strain_at_one_norm_force = 0.049;       ///< [tendon_strain_at_one_norm_force] dimensionless.
  double fiber_damping = 0.0;  ///< [fiber_damping] normalised damping coefficient, dimensionless, >= 0.
};

/// Schutte (1993) parameters, OpenSim Schutte1993Muscle_Deprecated property names; the
/// defaults are OpenSim 4.6's constructProperties() (the curves as SIMM splines).
struct Schutte1993Parameters {
  double time_scale = 0.1;       ///< [time_scale] s: time normaliser (velocities in l_M^o / time_scale).
  double activation1 = 7.667;    ///< [activation1] dimensionless: rise-rate slope in u.
  double activation2 = 1.459854; ///< [activation2] dimensionless: rise/fall rate constant.
  double damping = 0.1;          ///< [damping] normalised fibre damping, dimensionless.
  /// [tendon_force_length_curve] f_T / F_iso of tendon strain l_T / l_T^s - 1.
  Function tendon_force_length = defaultTendonForceLength();
  /// [active_force_length_curve] f_L of l_M / l_M^o.
  Function active_force_length = defaultActiveForceLength();
  /// [passive_force_length_curve] f_PE of l_M / l_M^o, used when passive_curve_given;
  /// otherwise OpenSim's calcNonzeroPassiveForce exponential exp(8 (l~ - 1)) / exp(4)
  /// (OpenSim's rule: the exponential applies while the property is at its default).
  Function passive_force_length = defaultPassiveForceLength();
  bool passive_curve_given = false;

  static Function defaultTendonForceLength();
  static Function defaultActiveForceLength();
  static Function defaultPassiveForceLength();
};

/// Everything that defines one musculotendon actuator's dynamics (not its path).
struct MuscleParameters {
  MuscleFamily family = MuscleFamily::Thelen2003;
  ActivationLaw activation_law = ActivationLaw::Thelen2003;
  TendonModel tendon = TendonModel::Elastic;

  double max_isometric_force = 1000.0;     ///< F_iso, N. > 0.
  double optimal_fiber_length = 0.1;       ///< l_M^o, m. > 0.
  double tendon_slack_length = 0.2;        ///< l_T^s, m. > 0.
  double pennation_angle_at_optimal = 0.0; ///< alpha_o, rad. In [0, pi/2).
  double max_contraction_velocity = 10.0;  ///< v_max, optimal fibre lengths per second. > 0.
  double activation_time_constant = 0.01;  ///< tau_a, s. > 0.
  double deactivation_time_constant = 0.04;///< tau_d, s. > 0.
  double minimum_activation = 0.01;        ///< a_min, dimensionless, in [0, 1).
  /// Largest pennation angle the fibre may reach, rad, in (0, pi/2). OpenSim: acos(0.1).
  double max_pennation_angle = 1.4706289056333368;

  ThelenCurveParameters thelen;
  MillardCurveParameters millard;
  DeGrooteFreglyCurveParameters degroote;
  Schutte1993Parameters schutte;
  /// The block of a family registered outside the library (its own FamilyParameters type;
  /// null: that family's defaults). The four built-in families keep the named blocks above.
  /// It belongs to `family`: the model reader refuses another family's block.
  std::shared_ptr<const FamilyParameters> family_parameters;
};

/// p.family_parameters as the family's own type T, or nullptr (absent or another type).
template <typename T>
const T* familyParametersAs(const MuscleParameters& p) {
  return dynamic_cast<const T*>(p.family_parameters.get());
}

}  // namespace myospace
