#pragma once
/// @file spatial_transform_mobilizer.h
/// Private to lib/skeleton: the mobilizer of a custom joint (OpenSim CustomJoint /
/// SpatialTransform) as a Simbody MobilizedBody::Custom implementation.
///
/// X_FM(q): R_FM = R(a1, r1) R(a2, r2) R(a3, r3) (body-fixed: each later rotation axis
/// turns with the earlier rotations), p_FM = t1 b1 + t2 b2 + t3 b3 (in F), where a_i, b_i
/// are the rotation and translation axes (unit, in F) and r_i = f_i(q_c(i)), t_i = g_i(q_c(i))
/// the axis functions of one coordinate each (or constants). Velocity V_FM = H u with
///   w_FM = W Fq_r u,  W = [a1, R(a1,r1) a2, R(a1,r1) R(a2,r2) a3],  Fq = d(r, t)/dq,
///   v_FM = B Fq_t u,  B = [b1 b2 b3],
/// and the bias HDot u with HDot = [Wdot Fq_r + W Fqdot_r ; B Fqdot_t], where
/// Wdot = [0, w1 x (R1 a2), (w1 + R1 a2 r2dot) x (R12 a3)], w1 = a1 r1dot.
///
/// Why not Simbody's MobilizedBody::FunctionBased: its HDot (Simbody 3.7,
/// MobilizedBodyImpl.h, buildHdot) forms Wdot from the velocity of the first one or two
/// *mobilities*, which is right only when rotation k is driven by mobilities < k + 1 and
/// rotation 3 does not reuse rotation 1's coordinate. Shoulder models such as Holzbaur
/// et al. (2005) drive rotation1 and rotation3 with the same coordinate (elv_angle and its
/// negative); there FunctionBased's bias accelerations (Coriolis terms, Jdot u) are wrong
/// (measured: an error of 0.77 rad/s^2 in a unit-speed test). This implementation uses the
/// exact time derivative for any assignment of coordinates to axes, and needs no
/// independent axes (the model validates the axes that carry coordinates).

#include <Simbody.h>

#include <array>
#include <ostream>

#include "common/function.h"

namespace myospace {

class SpatialTransformMobilizer : public SimTK::MobilizedBody::Custom::Implementation {
 public:
  /// One of the six spatial axes: unit direction in F, the driving mobility (-1: a
  /// constant f(0)), the function.
  struct Axis {
    SimTK::Vec3 direction{1, 0, 0};
    int mobility = -1;
    Function function;
  };

  /// @param axes rotation1..3 then translation1..3.
  SpatialTransformMobilizer(SimTK::SimbodyMatterSubsystem& matter, int num_mobilities,
                            const std::array<Axis, 6>& axes);

  /// Tells the mobilizer which mobilized body it is (to read its q and u from a State);
  /// call right after constructing the MobilizedBody::Custom.
  void setMobilizedBodyIndex(SimTK::MobilizedBodyIndex index) { m_mobod = index; }

  Implementation* clone() const override { return new SpatialTransformMobilizer(*this); }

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

 private:
  static constexpr int kMaxMobilities = 6;

  // H and HDot columns at the q (and u) they were computed for; a Topology-stage cache
  // entry validated by comparing q and u, so that stale values can never be used
  struct Cache {
    std::array<double, kMaxMobilities> q_of_h{}, q_of_hdot{}, u_of_hdot{};
    bool h_valid = false, hdot_valid = false;
    std::array<SimTK::SpatialVec, kMaxMobilities> h, hdot;
  };
  friend std::ostream& operator<<(std::ostream& out, const Cache&) { return out << "H cache"; }

  // function values and first/second derivatives along each axis at q
  void evaluateAxes(const double* q, std::array<FunctionValue, 6>& values) const;
  const Cache& updateH(const SimTK::State& state) const;
  const Cache& updateHDot(const SimTK::State& state) const;
  Cache& updCache(const SimTK::State& state) const;

  const SimTK::SimbodyMatterSubsystem* m_matter;
  SimTK::SubsystemIndex m_subsystem;
  int m_num_mobilities;
  std::array<Axis, 6> m_axes;
  SimTK::MobilizedBodyIndex m_mobod;
  mutable SimTK::CacheEntryIndex m_cache;
};

}  // namespace myospace
