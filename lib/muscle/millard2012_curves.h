#pragma once
/// @file millard2012_curves.h
/// The Millard (2012) muscle curves: quintic Bezier splines built from OpenSim's curve
/// parameters exactly as OpenSim 4.x's SmoothSegmentedFunctionFactory builds them.
///
/// Curves (all dimensionless): active force-length f_L(l~) and fibre (passive)
/// force-length f_PE(l~) over normalised fibre length l~ = l_M / l_M^o; force-velocity
/// f_V(v~) over v~ = v_M / (v_max l_M^o), lengthening positive, and its inverse; tendon
/// force-length f_T(l~_T) over l~_T = l_T / l_T^s. Forces are normalised by F_iso.
///
/// References:
/// - Millard M, Uchida T, Seth A, Delp SL (2013) Flexing computational muscle: modeling and
///   simulation of musculotendon dynamics. J Biomech Eng 135(2):021005. doi:10.1115/1.4023390
/// - OpenSim 4.x: SmoothSegmentedFunctionFactory.cpp, ActiveForceLengthCurve.cpp,
///   FiberForceLengthCurve.cpp, ForceVelocityCurve.cpp, ForceVelocityInverseCurve.cpp,
///   TendonForceLengthCurve.cpp, Millard2012EquilibriumMuscle.cpp (read; code written here).
///
/// Formulations (Millard2012EquilibriumMuscle::extendFinalizeFromProperties):
/// - Damped (fiber_damping >= 0.001, or a rigid tendon): f_L's minimum_value is forced to 0
///   and f_V's end slopes at +-v_max to 0; the fibre velocity comes from the damped
///   equilibrium (Millard 2013 Eq 8).
/// - Classic Hill (elastic tendon, fiber_damping < 0.001): f_L's minimum_value is raised
///   to at least 0.1 and f_V's end slopes to at least half the "near v_max" slopes; the
///   fibre velocity comes from the inverse force-velocity curve (Millard 2013 Eq 6), whose
///   end slopes are half the near slopes so that it stays invertible.

#include "muscle/muscle_parameters.h"
#include "muscle/quintic_bezier.h"

namespace myospace {

/// OpenSim's threshold below which Millard2012EquilibriumMuscle drops fibre damping.
constexpr double kMillardMinimumDamping = 0.001;

/// Which Millard formulation a curve set is prepared for (see file doc).
enum class MillardFormulation {
  Damped,       ///< fibre damping (and every rigid-tendon Millard muscle)
  ClassicHill,  ///< elastic tendon without damping: inverse force-velocity curve
};

/// The Millard (2012) curve set of one muscle.
class Millard2012Curves {
 public:
  /// Builds the curves from OpenSim curve parameters with the formulation's adjustments.
  Millard2012Curves(const MillardCurveParameters& parameters, MillardFormulation formulation);

  MillardFormulation getFormulation() const { return m_formulation; }
  const QuinticBezierCurve& getActiveForceLength() const { return m_active_force_length; }
  const QuinticBezierCurve& getFiberForceLength() const { return m_fiber_force_length; }
  const QuinticBezierCurve& getForceVelocity() const { return m_force_velocity; }
  /// Only built for ClassicHill (empty otherwise).
  const QuinticBezierCurve& getForceVelocityInverse() const { return m_force_velocity_inverse; }
  const QuinticBezierCurve& getTendonForceLength() const { return m_tendon_force_length; }
  /// min_norm_active_fiber_length: below it the active force is zero (fibre clamp).
  double getMinActiveNormFiberLength() const { return m_min_active_norm_fiber_length; }

  /// OpenSim ActiveForceLengthCurve (curviness fixed at 1, as OpenSim's buildCurve).
  /// @param x0 min_norm_active_fiber_length, @param x1 transition_norm_fiber_length,
  /// @param x2 1 (optimal), @param x3 max_norm_active_fiber_length,
  /// @param ylow minimum_value, @param dydx shallow_ascending_slope.
  static QuinticBezierCurve makeActiveForceLengthCurve(double x0, double x1, double x2, double x3,
                                                       double ylow, double dydx,
                                                       double curviness);
  /// OpenSim FiberForceLengthCurve: zero below 1 + e_zero, slope k_iso beyond 1 + e_iso.
  static QuinticBezierCurve makeFiberForceLengthCurve(double e_zero, double e_iso, double k_low,
                                                      double k_iso, double curviness);
  /// OpenSim ForceVelocityCurve over v~ in [-1, 1] (linear beyond with the end slopes).
  static QuinticBezierCurve makeForceVelocityCurve(double fmax_ecc, double dydx_conc,
                                                   double dydx_near_conc, double dydx_iso,
                                                   double dydx_ecc, double dydx_near_ecc,
                                                   double conc_curviness, double ecc_curviness);
  /// OpenSim ForceVelocityInverseCurve: the same control points with x and y swapped.
  /// @pre dydx_conc > 0 and dydx_ecc > 0 (else the inverse has infinite end slopes).
  static QuinticBezierCurve makeForceVelocityInverseCurve(
      double fmax_ecc, double dydx_conc, double dydx_near_conc, double dydx_iso, double dydx_ecc,
      double dydx_near_ecc, double conc_curviness, double ecc_curviness);
  /// OpenSim TendonForceLengthCurve: zero below 1, slope k_iso beyond the toe.
  static QuinticBezierCurve makeTendonForceLengthCurve(double e_iso, double k_iso, double f_toe,
                                                       double curviness);

 private:
  MillardFormulation m_formulation;
  QuinticBezierCurve m_active_force_length, m_fiber_force_length, m_force_velocity,
      m_force_velocity_inverse, m_tendon_force_length;
  double m_min_active_norm_fiber_length;
};

}  // namespace myospace
