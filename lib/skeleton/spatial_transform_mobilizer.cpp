/// @file spatial_transform_mobilizer.cpp
/// References: Seth A, Sherman M, Eichenberger P, Delp S (2010). Minimal formulation of
/// joint motion for biomechanisms. Nonlinear Dynamics 62:291-303.
/// doi:10.1007/s11071-010-9717-3 (the OpenSim CustomJoint spatial transform).

#include "skeleton/spatial_transform_mobilizer.h"

#include "common/error.h"

namespace myospace {

SpatialTransformMobilizer::SpatialTransformMobilizer(SimTK::SimbodyMatterSubsystem& matter,
                                                     int num_mobilities,
                                                     const std::array<Axis, 6>& axes)
    : Implementation(matter, num_mobilities, num_mobilities, 0),
      m_matter(&matter),
      m_subsystem(matter.getMySubsystemIndex()),
      m_num_mobilities(num_mobilities),
      m_axes(axes) {
  MYO_DEMAND(num_mobilities >= 1 && num_mobilities <= kMaxMobilities, "1 to 6 mobilities");
  for (const Axis& axis : m_axes)
    MYO_DEMAND(axis.mobility >= -1 && axis.mobility < num_mobilities, "axis mobility out of range");
}

void SpatialTransformMobilizer::realizeTopology(SimTK::State& state) const {
  m_cache = state.allocateCacheEntry(m_subsystem, SimTK::Stage::Topology, new SimTK::Value<Cache>());
}

SpatialTransformMobilizer::Cache& SpatialTransformMobilizer::updCache(const SimTK::State& state) const {
  return SimTK::Value<Cache>::updDowncast(state.updCacheEntry(m_subsystem, m_cache)).upd();
}

void SpatialTransformMobilizer::evaluateAxes(const double* q,
                                             std::array<FunctionValue, 6>& values) const {
  for (int i = 0; i < 6; ++i) {
    const Axis& axis = m_axes[i];
    if (axis.mobility < 0) {
      values[i] = FunctionValue{axis.function.calcValue(0.0), 0.0, 0.0};
    } else {
      values[i] = axis.function.calcDerivatives(q[axis.mobility]);
    }
  }
}

SimTK::Transform SpatialTransformMobilizer::calcMobilizerTransformFromQ(const SimTK::State&,
                                                                        int nq,
                                                                        const SimTK::Real* q) const {
  MYO_DEMAND(nq == m_num_mobilities, "nq");
  std::array<FunctionValue, 6> values;
  evaluateAxes(q, values);
  // R_FM = R(a1, r1) R(a2, r2) R(a3, r3); p_FM = sum t_i b_i
  const SimTK::Rotation R_FM =
      SimTK::Rotation(values[0].value, SimTK::UnitVec3(m_axes[0].direction)) *
      SimTK::Rotation(values[1].value, SimTK::UnitVec3(m_axes[1].direction)) *
      SimTK::Rotation(values[2].value, SimTK::UnitVec3(m_axes[2].direction));
  const SimTK::Vec3 p_FM = values[3].value * m_axes[3].direction +
                           values[4].value * m_axes[4].direction +
                           values[5].value * m_axes[5].direction;
  return SimTK::Transform(R_FM, p_FM);
}

const SpatialTransformMobilizer::Cache& SpatialTransformMobilizer::updateH(
    const SimTK::State& state) const {
  Cache& cache = updCache(state);
  const SimTK::MobilizedBody& mobod = m_matter->getMobilizedBody(m_mobod);
  std::array<double, kMaxMobilities> q{};
  for (int k = 0; k < m_num_mobilities; ++k) q[k] = mobod.getOneQ(state, k);
  if (cache.h_valid && cache.q_of_h == q) return cache;

  std::array<FunctionValue, 6> values;
  evaluateAxes(q.data(), values);
  // W = [a1, R1 a2, R12 a3]: the rotation axes as turned by the earlier rotations
  const SimTK::Rotation R1(values[0].value, SimTK::UnitVec3(m_axes[0].direction));
  const SimTK::Rotation R12 = R1 * SimTK::Rotation(values[1].value, SimTK::UnitVec3(m_axes[1].direction));
  const SimTK::Vec3 W[3] = {m_axes[0].direction, R1 * m_axes[1].direction, R12 * m_axes[2].direction};
  // column k of H: sum over the axes driven by mobility k of (axis) * df/dq
  for (int k = 0; k < m_num_mobilities; ++k) cache.h[k] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int i = 0; i < 6; ++i) {
    const int k = m_axes[i].mobility;
    if (k < 0) continue;
    if (i < 3) {
      cache.h[k][0] += W[i] * values[i].d1;
    } else {
      cache.h[k][1] += m_axes[i].direction * values[i].d1;
    }
  }
  cache.q_of_h = q;
  cache.h_valid = true;
  return cache;
}

const SpatialTransformMobilizer::Cache& SpatialTransformMobilizer::updateHDot(
    const SimTK::State& state) const {
  updateH(state);
  Cache& cache = updCache(state);
  const SimTK::MobilizedBody& mobod = m_matter->getMobilizedBody(m_mobod);
  std::array<double, kMaxMobilities> u{};
  for (int k = 0; k < m_num_mobilities; ++k) u[k] = mobod.getOneU(state, k);
  if (cache.hdot_valid && cache.q_of_hdot == cache.q_of_h && cache.u_of_hdot == u) return cache;

  std::array<FunctionValue, 6> values;
  evaluateAxes(cache.q_of_h.data(), values);
  const SimTK::Rotation R1(values[0].value, SimTK::UnitVec3(m_axes[0].direction));
  const SimTK::Rotation R12 = R1 * SimTK::Rotation(values[1].value, SimTK::UnitVec3(m_axes[1].direction));
  const SimTK::Vec3 W[3] = {m_axes[0].direction, R1 * m_axes[1].direction, R12 * m_axes[2].direction};
  // rates of the axis amounts: r_i dot = f_i'(q) u
  double rate[6];
  for (int i = 0; i < 6; ++i)
    rate[i] = m_axes[i].mobility < 0 ? 0.0 : values[i].d1 * u[m_axes[i].mobility];
  // Wdot: the turned axes rotate with the angular velocity of the earlier rotations
  const SimTK::Vec3 w1 = W[0] * rate[0];
  const SimTK::Vec3 w12 = w1 + W[1] * rate[1];
  const SimTK::Vec3 Wdot[3] = {SimTK::Vec3(0), w1 % W[1], w12 % W[2]};
  // column k of HDot: d/dt of (axis * df/dq) = axis_dot f' + axis f'' qdot
  for (int k = 0; k < m_num_mobilities; ++k) cache.hdot[k] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int i = 0; i < 6; ++i) {
    const int k = m_axes[i].mobility;
    if (k < 0) continue;
    const double second = values[i].d2 * u[k];
    if (i < 3) {
      cache.hdot[k][0] += Wdot[i] * values[i].d1 + W[i] * second;
    } else {
      cache.hdot[k][1] += m_axes[i].direction * second;
    }
  }
  cache.q_of_hdot = cache.q_of_h;
  cache.u_of_hdot = u;
  cache.hdot_valid = true;
  return cache;
}

SimTK::SpatialVec SpatialTransformMobilizer::multiplyByHMatrix(const SimTK::State& state, int nu,
                                                               const SimTK::Real* u) const {
  MYO_DEMAND(nu == m_num_mobilities, "nu");
  const Cache& cache = updateH(state);
  SimTK::SpatialVec V(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int k = 0; k < nu; ++k) V += cache.h[k] * u[k];
  return V;
}

void SpatialTransformMobilizer::multiplyByHTranspose(const SimTK::State& state,
                                                     const SimTK::SpatialVec& F, int nu,
                                                     SimTK::Real* f) const {
  MYO_DEMAND(nu == m_num_mobilities, "nu");
  const Cache& cache = updateH(state);
  for (int k = 0; k < nu; ++k) f[k] = ~cache.h[k][0] * F[0] + ~cache.h[k][1] * F[1];
}

SimTK::SpatialVec SpatialTransformMobilizer::multiplyByHDotMatrix(const SimTK::State& state,
                                                                  int nu,
                                                                  const SimTK::Real* u) const {
  MYO_DEMAND(nu == m_num_mobilities, "nu");
  const Cache& cache = updateHDot(state);
  SimTK::SpatialVec A(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int k = 0; k < nu; ++k) A += cache.hdot[k] * u[k];
  return A;
}

void SpatialTransformMobilizer::multiplyByHDotTranspose(const SimTK::State& state,
                                                        const SimTK::SpatialVec& F, int nu,
                                                        SimTK::Real* f) const {
  MYO_DEMAND(nu == m_num_mobilities, "nu");
  const Cache& cache = updateHDot(state);
  for (int k = 0; k < nu; ++k) f[k] = ~cache.hdot[k][0] * F[0] + ~cache.hdot[k][1] * F[1];
}

}  // namespace myospace
