/// @file wrap_torus.cpp
/// A muscle-path segment wrapping over the inside of a torus (axis z, ring radius
/// d1 = OpenSim's outer_radius, tube radius d0 = OpenSim's inner_radius), reproducing the
/// results of OpenSim 4.6 WrapTorus::wrapLine: find the point of the ring nearest the line
/// p1p2 (WrapTorus::findClosestPoint, a 1-D least-squares problem OpenSim hands to
/// MINPACK's Levenberg-Marquardt lmdif), then wrap over the cylinder of the tube's
/// radius tangent to the ring there, on its side facing the torus axis (quadrant +x of
/// that cylinder), with the cylinder wrap of wrap_cylinder.cpp.

#include <Eigen/Geometry>
#include <cmath>

#include "skeleton/wrap_cylinder.h"

namespace myospace {
namespace {

constexpr double kLocalCylinderLength = 10000.0;  ///< m, OpenSim's effectively infinite cylinder
// MINPACK lmdif settings of OpenSim's findClosestPoint.
constexpr double kStepBoundFactor = 0.2;  ///< initial trust radius (scaled units)
constexpr double kFTol = 1e-4;            ///< relative reduction of the squared residual
constexpr double kXTol = 1e-4;            ///< relative size of the trust region
constexpr int kMaxEvaluations = 500;      ///< OpenSim's max_iter, counted in evaluations

/// The stationarity residual OpenSim minimises along the line x(u) = p + u n (n unit):
/// d/du of |x|^2 + (2R)^2 - 2 (2R) rho(u), rho = |x_xy|, i.e. of the squared distance to
/// a ring of radius 2R. (OpenSim's calcCircleResids carries a factor 2 on its ring term,
/// so its root is the point nearest the ring of twice the radius; its caller then puts
/// the result on the true ring by scaling its horizontal direction.)
struct RingResidual {
  Vec3 p, n;
  double ring_radius;

  double rho(double u) const {
    const double x = p.x() + u * n.x(), y = p.y() + u * n.y();
    return std::sqrt(x * x + y * y);
  }
  double value(double u) const {
    const double c3 = p.x() * n.x() + p.y() * n.y(), c4 = n.x() * n.x() + n.y() * n.y();
    return 2.0 * (p.dot(n) + u) - 4.0 * ring_radius * (c4 * u + c3) / rho(u);
  }
  /// d value / du = 2 - 4R (c4 rho^2 - (c4 u + c3)^2) / rho^3.
  double slope(double u) const {
    const double c3 = p.x() * n.x() + p.y() * n.y(), c4 = n.x() * n.x() + n.y() * n.y();
    const double r = rho(u), g = c4 * u + c3;
    return 2.0 - 4.0 * ring_radius * (c4 * r * r - g * g) / (r * r * r);
  }
};

/// Minimises value(u)^2 from u = 0 with MINPACK lmdif's trust-region rules for one
/// unknown and one residual (scaling by the slope, step bound 0.2, its acceptance and
/// radius updates and its ftol/xtol tests), so that it settles on the root OpenSim finds.
/// Fixed size, no allocation.
double solveRingResidual(const RingResidual& res) {
  double x = 0.0, f = res.value(x), fnorm = std::abs(f);
  int evaluations = 1;
  double diag = 0.0, delta = 0.0, xnorm = 0.0, par = 0.0;
  for (int iter = 1; evaluations < kMaxEvaluations && fnorm > 0.0;) {
    const double jac = res.slope(x);
    if (!std::isfinite(jac) || jac == 0.0) return x;
    if (iter == 1) {
      diag = std::abs(jac);
      xnorm = diag * std::abs(x);
      delta = kStepBoundFactor * xnorm;
      if (delta == 0.0) delta = kStepBoundFactor;
    } else {
      diag = std::max(diag, std::abs(jac));
    }
    for (;;) {
      // Gauss-Newton step if it fits the trust region (10 % slack), else the step of
      // scaled length delta in the same direction (Levenberg parameter par).
      double step = -f / jac;
      par = 0.0;
      if (diag * std::abs(step) > 1.1 * delta) {
        step = std::copysign(delta / diag, step);
        par = (std::abs(jac * f) * diag / delta - jac * jac) / (diag * diag);
      }
      const double pnorm = diag * std::abs(step);
      if (iter == 1) delta = std::min(delta, pnorm);
      const double f1 = res.value(x + step);
      ++evaluations;
      const double fnorm1 = std::abs(f1);
      const double actred = 0.1 * fnorm1 < fnorm ? 1.0 - (fnorm1 / fnorm) * (fnorm1 / fnorm) : -1.0;
      const double t1 = std::abs(jac * step) / fnorm, t2 = std::sqrt(par) * pnorm / fnorm;
      const double prered = t1 * t1 + 2.0 * t2 * t2, dirder = -(t1 * t1 + t2 * t2);
      const double ratio = prered != 0.0 ? actred / prered : 0.0;
      if (ratio <= 0.25) {  // poor agreement: shrink the region
        double shrink = actred >= 0.0 ? 0.5 : 0.5 * dirder / (dirder + 0.5 * actred);
        if (0.1 * fnorm1 >= fnorm || shrink < 0.1) shrink = 0.1;
        delta = shrink * std::min(delta, pnorm / 0.1);
      } else if (par == 0.0 || ratio >= 0.75) {  // good agreement: grow it
        delta = pnorm / 0.5;
      }
      if (ratio >= 1e-4) {  // accept
        x += step;
        xnorm = diag * std::abs(x);
        f = f1;
        fnorm = fnorm1;
        ++iter;
      }
      const bool converged = (std::abs(actred) <= kFTol && prered <= kFTol && 0.5 * ratio <= 1.0) ||
                             delta <= kXTol * xnorm;
      if (converged || evaluations >= kMaxEvaluations || fnorm == 0.0) return x;
      if (ratio >= 1e-4) break;
    }
  }
  return x;
}

/// OpenSim's distance from point a to the ring of radius R (z = 0 plane).
double ringDistance(const Vec3& a, double ring_radius) {
  const double rho = std::sqrt(a.x() * a.x() + a.y() * a.y());
  return std::sqrt(a.squaredNorm() + ring_radius * ring_radius - 2.0 * ring_radius * rho);
}

/// The point of the ring nearest the line p1p2, found from both ends as OpenSim does;
/// with a quadrant, the candidate on the allowed side (nearest if both are). False
/// when neither candidate is on the allowed side.
bool closestRingPoint(const Vec3& p1, const Vec3& p2, double ring_radius, int axis, int sign,
                      Vec3& ring_point) {
  const double span = (p2 - p1).norm();
  if (!(span > 0.0)) return false;  // no line (OpenSim would divide by zero)
  const Vec3 n = (p2 - p1) / span;
  const RingResidual from1{p1, n, ring_radius}, from2{p2, -n, ring_radius};
  const Vec3 a1 = p1 + solveRingResidual(from1) * n;
  const Vec3 a2 = p2 - solveRingResidual(from2) * n;
  const double d1 = ringDistance(a1, ring_radius), d2 = ringDistance(a2, ring_radius);
  bool use_first = d1 < d2;
  if (axis >= 0 && axis <= 2 && sign != 0) {
    const bool ok1 = (a1[axis] >= 0.0 ? 1 : -1) == sign, ok2 = (a2[axis] >= 0.0 ? 1 : -1) == sign;
    if (!ok1 && !ok2) return false;
    use_first = ok1 && ok2 ? d1 < d2 : ok1;
  }
  const Vec3& a = use_first ? a1 : a2;
  const double rho = std::sqrt(a.x() * a.x() + a.y() * a.y());
  if (!(rho > 0.0)) return false;  // on the axis: no direction to the ring (OpenSim: NaN)
  ring_point = Vec3(a.x() * ring_radius / rho, a.y() * ring_radius / rho, 0.0);
  return true;
}

/// The local cylinder's frame at ring point c: x towards the torus axis (-c / |c|),
/// y = -z of the torus, z = x cross y (tangent to the ring); origin at c.
struct LocalCylinderFrame {
  Vec3 x, y, z, origin;
  Vec3 toCylinder(const Vec3& q) const { const Vec3 d = q - origin; return Vec3(x.dot(d), y.dot(d), z.dot(d)); }
  Vec3 toTorus(const Vec3& q) const { return origin + q.x() * x + q.y() * y + q.z() * z; }
};

LocalCylinderFrame localFrame(const Vec3& ring_point) {
  LocalCylinderFrame f;
  f.x = -ring_point.normalized();
  f.y = Vec3(0.0, 0.0, -1.0);
  f.z = f.x.cross(f.y);
  f.origin = ring_point;
  return f;
}

}  // namespace

WrapGeometry wrapTorusRefined(const Vec3& p1, const Vec3& p2, const WrapSurface& surface,
                              bool refine_tangents) {
  WrapGeometry g;
  const double tube_radius = surface.dimensions[0], ring_radius = surface.dimensions[1];
  Vec3 ring_point;
  if (!closestRingPoint(p1, p2, ring_radius, surface.quadrant_axis, surface.quadrant_sign,
                        ring_point))
    return g;
  const LocalCylinderFrame frame = localFrame(ring_point);
  WrapSurface cylinder;
  cylinder.kind = WrapSurface::Kind::Cylinder;
  cylinder.dimensions = Vec3(tube_radius, kLocalCylinderLength, 0.0);
  cylinder.quadrant_axis = 0;  // +x: the side of the tube facing the torus axis
  cylinder.quadrant_sign = 1;
  const WrapGeometry local = wrapCylinderRefined(frame.toCylinder(p1), frame.toCylinder(p2),
                                                 cylinder, refine_tangents);
  // OpenSim's torus reports every wrap as plain "wrapped", and a failed cylinder wrap
  // leaves the path straight (its InsideRadius is not passed on).
  if (!local.wraps()) return g;
  g.status = WrapStatus::Wrapped;
  g.t1 = frame.toTorus(local.t1);
  g.t2 = frame.toTorus(local.t2);
  g.arc_length = local.arc_length;
  setWrapEndDirections(p1, p2, g);
  return g;
}

WrapGeometry wrapTorus(const Vec3& p1, const Vec3& p2, const WrapSurface& surface) {
  return wrapTorusRefined(p1, p2, surface, surface.refine_tangents);
}

}  // namespace myospace
