/// @file scapulothoracic_mobilizer.cpp
/// References: Seth A, Matias R, Veloso AP, Delp SL (2016). A biomechanical model of the
/// scapulothoracic joint to accurately capture scapular kinematics during shoulder
/// movements. PLoS ONE 11(1):e0141028. doi:10.1371/journal.pone.0141028; OpenSim 4.6
/// ScapulothoracicJoint and Simbody 3.7 MobilizedBody::Ellipsoid (the chain this
/// mobilizer reproduces; see the header).

#include "skeleton/scapulothoracic_mobilizer.h"

#include <cmath>

#include "common/error.h"

namespace myospace {

namespace {

// D v: the ellipsoid's diagonal scaling
SimTK::Vec3 scale(const SimTK::Vec3& radii, const SimTK::Vec3& v) {
  return SimTK::Vec3(radii[0] * v[0], radii[1] * v[1], radii[2] * v[2]);
}

}  // namespace

ScapulothoracicMobilizer::ScapulothoracicMobilizer(SimTK::SimbodyMatterSubsystem& matter,
                                                   const SimTK::Vec3& radii,
                                                   const SimTK::Vec2& winging_origin,
                                                   double winging_direction)
    : Implementation(matter, kMobilities, kMobilities, 0),
      m_matter(&matter),
      m_subsystem(matter.getMySubsystemIndex()),
      m_radii(radii),
      m_wing_origin(winging_origin[0], winging_origin[1], 0),
      m_wing_axis(SimTK::Vec3(-std::sin(winging_direction), std::cos(winging_direction), 0)) {
  MYO_DEMAND(radii[0] > 0 && radii[1] > 0 && radii[2] > 0, "ellipsoid radii must be > 0");
}

void ScapulothoracicMobilizer::realizeTopology(SimTK::State& state) const {
  m_cache = state.allocateCacheEntry(m_subsystem, SimTK::Stage::Topology, new SimTK::Value<Cache>());
}

ScapulothoracicMobilizer::Cache& ScapulothoracicMobilizer::updCache(const SimTK::State& state) const {
  return SimTK::Value<Cache>::updDowncast(state.updCacheEntry(m_subsystem, m_cache)).upd();
}

ScapulothoracicMobilizer::Geometry ScapulothoracicMobilizer::geometry(const SimTK::Real* q) const {
  Geometry out;
  // S: abduction about F's y, then elevation about the turned -x, then upward rotation
  // about the turned z (the ellipsoid normal direction n)
  const SimTK::Rotation R_a(q[0], SimTK::YAxis);
  const SimTK::Rotation R_ae = R_a * SimTK::Rotation(-q[1], SimTK::XAxis);
  out.R_FS = R_ae * SimTK::Rotation(q[2], SimTK::ZAxis);
  out.R_FM = out.R_FS * SimTK::Rotation(q[3], m_wing_axis);
  out.axis[0] = SimTK::Vec3(0, 1, 0);
  out.axis[1] = -(R_a * SimTK::Vec3(1, 0, 0));
  out.axis[2] = R_ae * SimTK::Vec3(0, 0, 1);
  out.axis[3] = out.R_FS * SimTK::Vec3(m_wing_axis);
  out.n = out.axis[2];
  out.g = out.R_FS * m_wing_origin;
  out.h = out.R_FM * m_wing_origin;
  return out;
}

SimTK::Transform ScapulothoracicMobilizer::calcMobilizerTransformFromQ(const SimTK::State&, int nq,
                                                                       const SimTK::Real* q) const {
  MYO_DEMAND(nq == kMobilities, "nq");
  const Geometry x = geometry(q);
  return SimTK::Transform(x.R_FM, scale(m_radii, x.n) + x.g - x.h);
}

const ScapulothoracicMobilizer::Cache& ScapulothoracicMobilizer::updateH(const SimTK::State& state) const {
  Cache& cache = updCache(state);
  const SimTK::MobilizedBody& mobod = m_matter->getMobilizedBody(m_mobod);
  std::array<double, kMobilities> q{};
  for (int k = 0; k < kMobilities; ++k) q[k] = mobod.getOneQ(state, k);
  if (cache.h_valid && cache.q_of_h == q) return cache;

  const Geometry x = geometry(q.data());
  const SimTK::Vec3 offset = x.g - x.h;  // from S's origin to M's origin
  for (int i = 0; i < 3; ++i) {
    const SimTK::Vec3& A = x.axis[i];
    cache.h[i] = SimTK::SpatialVec(A, scale(m_radii, A % x.n) + A % offset);
  }
  cache.h[3] = SimTK::SpatialVec(x.axis[3], -(x.axis[3] % x.h));
  cache.q_of_h = q;
  cache.h_valid = true;
  return cache;
}

const ScapulothoracicMobilizer::Cache& ScapulothoracicMobilizer::updateHDot(
    const SimTK::State& state) const {
  updateH(state);
  Cache& cache = updCache(state);
  const SimTK::MobilizedBody& mobod = m_matter->getMobilizedBody(m_mobod);
  std::array<double, kMobilities> u{};
  for (int k = 0; k < kMobilities; ++k) u[k] = mobod.getOneU(state, k);
  if (cache.hdot_valid && cache.q_of_hdot == cache.q_of_h && cache.u_of_hdot == u) return cache;

  const Geometry x = geometry(cache.q_of_h.data());
  // angular velocities of the intermediate frames of the rotation sequence
  const SimTK::Vec3 w0 = x.axis[0] * u[0];
  const SimTK::Vec3 w1 = w0 + x.axis[1] * u[1];
  const SimTK::Vec3 wS = w1 + x.axis[2] * u[2];
  const SimTK::Vec3 wM = wS + x.axis[3] * u[3];
  // each axis is fixed in the frame before its own rotation
  const SimTK::Vec3 axis_dot[kMobilities] = {SimTK::Vec3(0), w0 % x.axis[1], w1 % x.axis[2],
                                             wS % x.axis[3]};
  const SimTK::Vec3 n_dot = w1 % x.n;
  const SimTK::Vec3 offset = x.g - x.h;
  const SimTK::Vec3 offset_dot = wS % x.g - wM % x.h;
  for (int i = 0; i < 3; ++i) {
    const SimTK::Vec3& A = x.axis[i];
    const SimTK::Vec3& Adot = axis_dot[i];
    cache.hdot[i] = SimTK::SpatialVec(
        Adot, scale(m_radii, Adot % x.n + A % n_dot) + Adot % offset + A % offset_dot);
  }
  const SimTK::Vec3 h_dot = wM % x.h;
  cache.hdot[3] = SimTK::SpatialVec(axis_dot[3], -(axis_dot[3] % x.h + x.axis[3] % h_dot));
  cache.q_of_hdot = cache.q_of_h;
  cache.u_of_hdot = u;
  cache.hdot_valid = true;
  return cache;
}

SimTK::SpatialVec ScapulothoracicMobilizer::multiplyByHMatrix(const SimTK::State& state, int nu,
                                                              const SimTK::Real* u) const {
  MYO_DEMAND(nu == kMobilities, "nu");
  const Cache& cache = updateH(state);
  SimTK::SpatialVec V(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int k = 0; k < nu; ++k) V += cache.h[k] * u[k];
  return V;
}

void ScapulothoracicMobilizer::multiplyByHTranspose(const SimTK::State& state,
                                                    const SimTK::SpatialVec& F, int nu,
                                                    SimTK::Real* f) const {
  MYO_DEMAND(nu == kMobilities, "nu");
  const Cache& cache = updateH(state);
  for (int k = 0; k < nu; ++k) f[k] = ~cache.h[k][0] * F[0] + ~cache.h[k][1] * F[1];
}

SimTK::SpatialVec ScapulothoracicMobilizer::multiplyByHDotMatrix(const SimTK::State& state, int nu,
                                                                 const SimTK::Real* u) const {
  MYO_DEMAND(nu == kMobilities, "nu");
  const Cache& cache = updateHDot(state);
  SimTK::SpatialVec A(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int k = 0; k < nu; ++k) A += cache.hdot[k] * u[k];
  return A;
}

void ScapulothoracicMobilizer::multiplyByHDotTranspose(const SimTK::State& state,
                                                       const SimTK::SpatialVec& F, int nu,
                                                       SimTK::Real* f) const {
  MYO_DEMAND(nu == kMobilities, "nu");
  const Cache& cache = updateHDot(state);
  for (int k = 0; k < nu; ++k) f[k] = ~cache.hdot[k][0] * F[0] + ~cache.hdot[k][1] * F[1];
}

}  // namespace myospace
