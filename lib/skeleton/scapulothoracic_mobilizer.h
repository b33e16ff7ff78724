#pragma once
/// @file scapulothoracic_mobilizer.h
/// Private to lib/skeleton: the mobilizer of a scapulothoracic joint (OpenSim
/// ScapulothoracicJoint) as one Simbody MobilizedBody::Custom with four mobilities.
///
/// Frames: F on the thorax (the joint's frame_in_parent), S sliding on the thoracic
/// ellipsoid (semi-axes D = diag(rx, ry, rz) along F's axes, centred at F's origin), M on the
/// scapula (frame_in_child). Coordinates q = (a, e, r, w): abduction, elevation, upward
/// rotation, winging; the generalized speeds are their rates, u = qdot.
///
///   R_FS = Ry(a) Rx(-e) Rz(r) (body-fixed),  n = R_FS z (S's z axis, in F),
///   p_FS = D n  (a point of the ellipsoid, since |n| = 1),
///   R_SM = rotation by w about k = (-sin d, cos d, 0) (in S), through the point
///          o = (ox, oy, 0) of S: p_SM = o - R_SM o.
///   X_FM = X_FS X_SM:  R_FM = R_FS R_SM,  p_FM = D n + g - h,  g = R_FS o,  h = R_FM o.
///
/// OpenSim 4.6 builds the same motion from three Simbody mobilizers (an Ellipsoid
/// mobilizer on a frame turned by +90 degrees about the thorax frame's z, with the radii
/// (ry, rx, rz) and Euler angles (a, e, r); a Pin for winging; a Weld to the scapula).
/// Conjugating the Ellipsoid's X-Y-Z Euler rotation by that 90 degree turn gives the
/// Y, -X, Z sequence above, and its position diag(radii) R z becomes D n. This mobilizer
/// is that chain in closed form with one body, so no massless bodies enter the dynamics.
/// One difference: OpenSim's Ellipsoid mobilizer has the angular velocity as its three
/// speeds (qdot != u there); here u = qdot for all four coordinates, as for every other
/// scalar coordinate of the model, so they can be locked, coupled and prescribed.
///
/// Velocity V_FM = H u (angular; linear velocity of M's origin, both in F), with the
/// rotation axes, in F, of the four coordinates
///   A0 = y,  A1 = -Ry(a) x,  A2 = Ry(a) Rx(-e) z (= n),  A3 = R_FS k,
/// and columns H_i = [A_i ; D (A_i x n) + A_i x (g - h)] for i < 3 (turning S moves its
/// origin on the ellipsoid and carries the winging point g and M's offset -h along), and
/// H_3 = [A3 ; -A3 x h] (M turns about the winging axis through g). HDot is the exact
/// time derivative of H in F: with the partial angular velocities w_0 = A0 u0,
/// w_1 = w_0 + A1 u1, w_S = w_1 + A2 u2, w_M = w_S + A3 u3,
///   A0dot = 0, A1dot = w_0 x A1, A2dot = w_1 x A2, A3dot = w_S x A3,
///   ndot = w_1 x n,  gdot = w_S x g,  hdot = w_M x h.
/// The H columns of a and r become parallel at e = +-pi/2 (the Euler sequence's gimbal
/// lock): the mass matrix is singular there, as OpenSim's N(q) is.

#include <Simbody.h>

#include <array>
#include <ostream>

namespace myospace {

class ScapulothoracicMobilizer : public SimTK::MobilizedBody::Custom::Implementation {
 public:
  /// @param radii ellipsoid semi-axes along F's x, y, z (m, > 0)
  /// @param winging_origin (ox, oy) of the winging axis in S (m)
  /// @param winging_direction d (rad)
  ScapulothoracicMobilizer(SimTK::SimbodyMatterSubsystem& matter, const SimTK::Vec3& radii,
                           const SimTK::Vec2& winging_origin, double winging_direction);

  /// Tells the mobilizer which mobilized body it is (to read its q and u from a State);
  /// call right after constructing the MobilizedBody::Custom.
  void setMobilizedBodyIndex(SimTK::MobilizedBodyIndex index) { m_mobod = index; }

  Implementation* clone() const override { return new ScapulothoracicMobilizer(*this); }

  SimTK::Transform calcMobilizerTransformFromQ(const SimTK::State& state, int nq,
                                               const SimTK::Real* q) const override;
  SimTK::SpatialVec multiplyByHMatrix(const SimTK::State& state, int nu,
                                      const SimTK::Real* u) const override;
  void multiplyByHTranspose(const SimTK::State& state, const SimTK::SpatialVec& F, int nu,
                            SimTK::Real* f) const override;
  SimTK::SpatialVec multiplyByHDotMatrix(const SimTK::State& state, int nu,
                                         const SimTK::Real* u) const override;
  void multiplyByHDotTranspose(const SimTK::State& state, const SimTK::SpatialVec& F, int nu,
                               SimTK::Real* f) const override;
  void realizeTopology(SimTK::State& state) const override;

  static constexpr int kMobilities = 4;

 private:
  // the q-dependent vectors of the header's formulas, all in F
  struct Geometry {
    SimTK::Rotation R_FS, R_FM;
    SimTK::Vec3 axis[kMobilities];  // A0..A3
    SimTK::Vec3 n, g, h;
  };
  Geometry geometry(const SimTK::Real* q) const;

  // H and HDot columns at the q (and u) they were computed for; a Topology-stage cache
  // entry validated by comparing q and u, so that stale values are never used
  struct Cache {
    std::array<double, kMobilities> q_of_h{}, q_of_hdot{}, u_of_hdot{};
    bool h_valid = false, hdot_valid = false;
    std::array<SimTK::SpatialVec, kMobilities> h, hdot;
  };
  friend std::ostream& operator<<(std::ostream& out, const Cache&) { return out << "H cache"; }

  const Cache& updateH(const SimTK::State& state) const;
  const Cache& updateHDot(const SimTK::State& state) const;
  Cache& updCache(const SimTK::State& state) const;

  const SimTK::SimbodyMatterSubsystem* m_matter;
  SimTK::SubsystemIndex m_subsystem;
  SimTK::Vec3 m_radii;         // D's diagonal
  SimTK::Vec3 m_wing_origin;   // o, in S
  SimTK::UnitVec3 m_wing_axis; // k, in S
  SimTK::MobilizedBodyIndex m_mobod;
  mutable SimTK::CacheEntryIndex m_cache;
};

}  // namespace myospace
