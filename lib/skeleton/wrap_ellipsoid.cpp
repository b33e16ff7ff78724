/// @file wrap_ellipsoid.cpp
/// Wrapping of one path segment over an ellipsoid (wrap_geometry.h), reproducing the
/// results of OpenSim 4.6 WrapEllipsoid::wrapLine (method of P. Loan / SIMM; the wrap
/// plane from the "Frans" axial and "fan" constructions, closest points after
/// D. Eberly, "Distance from a point to an ellipse/ellipsoid", Graphics Gems IV, and the
/// tangent points by OpenSim's damped Gauss-Newton solve of the plane-tangency equations).
///
/// Outline (all inside the function in coordinates scaled by k = 3 / (a + b + c), so that
/// the ellipsoid has radii near 1, exactly as OpenSim does; its tolerances are in those
/// units):
///  1. An end point inside the ellipsoid -> InsideRadius.  End points in (almost) the
///     same direction from the centre, or a segment that does not cross the ellipsoid
///     (unless both intersections of its line lie strictly between p1 and p2) -> NoWrap.
///     So the ellipsoid wraps only a crossing segment (always MandatoryWrap), and the
///     quadrant never turns a crossing into NoWrap: it only chooses the side the path
///     goes over.
///  2. A surface point c1 on the side the path should go: by the method (midpoint,
///     axial "Frans", or the hybrid blend of Frans with the averaged "fan" of closest
///     points along the chord).  With a quadrant, c1 is mirrored onto the allowed side.
///  3. The wrap plane contains the segment and c1.  In it, the tangent points from p1 and
///     p2 are found from c1 (or, for axial, sometimes from the chord ends).
///  4. The arc between the tangent points is OpenSim's polyline: rays from a point a0 of
///     the plane at equal angle steps, N = floor(chord / 1 mm) (<= 499) chords.  With a
///     quadrant, a first or last chord that turns back toward its end point means the
///     near arc runs the wrong way: the far arc (2 pi - angle) is taken instead.
///
/// This function is history free, and so is OpenSim's result: OpenSim copies r1, r2, c1,
/// sv and the scale of the previous wrap (PathWrap::getPreviousWrap) into the result
/// first, but overwrites each of them before reading it.  The one exception is a 3-D
/// closest-point Newton solve that fails to converge in 64 steps (OpenSim then leaves
/// its output as it was): for the midpoint and the pure-fan c1 that output is the
/// previous wrap's c1.  Here a failed solve leaves the point it was asked about (the
/// chord midpoint, the fan point).  The solve converges for every point it is given in
/// practice (they lie within a few radii of the centre).
///
/// Deliberate difference: where OpenSim's arc rays miss the ellipsoid (far-side arcs cast
/// from a point a0 outside it) OpenSim takes the square root of a negative number and the
/// length is NaN; here that discriminant is clamped to 0 (the ray's nearest point), so
/// the length stays finite.  The arc angle's cosine is clamped to [-1, 1] likewise.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Dense>

#include "skeleton/wrap_geometry.h"

namespace myospace {
namespace {

using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

constexpr double kScaledRadiiSum = 3.0;           ///< scaled a + b + c (OpenSim's factor)
constexpr double kInsideTolerance = 1e-4;         ///< (x/a)^2+(y/b)^2+(z/c)^2 - 1 below -this: inside
constexpr double kOnSurfaceTolerance = 1e-4;      ///< |ellipsoid function| below this: end point on surface
constexpr double kCollinearTolerance = 1e-4;      ///< 1 - cos(angle p1, p2 from centre) below this: no wrap
constexpr double kRoundoff = 2e-13;               ///< OpenSim's ROUNDOFF_ERROR (near-zero coordinate)
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();  ///< normalize-or-zero limit
constexpr int kNewtonIterations = 64;             ///< Eberly closest-point Newton steps
constexpr double kNewtonTolerance = 1e-9;         ///< |secular polynomial| that counts as a root
constexpr double kBlendMin = 0.7073;              ///< |cos| to the best axis: below, 100 % fan
constexpr double kBlendMax = 0.9;                 ///< |cos| to the best axis: above, 100 % Frans
constexpr int kFanSamples = 300;                  ///< fan: chord split in 300, inner 298 samples
constexpr double kSvBoundaryBlend = 0.3;          ///< Frans point within 0.3 of a chord end: fade
constexpr double kTangentTolerance = 1e-8;        ///< sum of squared tangency residuals: converged
constexpr int kTangentIterations = 50;            ///< outer Gauss-Newton iterations
constexpr int kTangentInnerIterations = 1000;     ///< damping / step-doubling trials
constexpr double kTangentStepFraction = 1.0 / 16.0;  ///< each trial takes 1/16 of the step
constexpr double kSegmentLength = 0.001;          ///< m: desired chord length of the arc polyline
constexpr int kMaxSegments = 499;                 ///< at most 499 chords (500 points)

/// OpenSim's DSIGN: +1 for x >= 0, else -1.
int signOf(double x) { return x >= 0.0 ? 1 : -1; }

/// v / |v|, or 0 when |v| < machine epsilon (as OpenSim's WrapMath::NormalizeOrZero,
/// which also multiplies by the reciprocal).
Vec3 normalizedOrZero(const Vec3& v) {
  const double n = v.norm();
  return n >= kEpsilon ? Vec3(v * (1.0 / n)) : Vec3::Zero();
}

/// Closest point on the ellipse (x/a)^2 + (y/b)^2 = 1 to (u, v) (Eberly).  Points on or
/// near an axis are solved in closed form; otherwise Newton on the secular polynomial
///   f(t) = (t+a^2)^2 (t+b^2)^2 - a^2 u^2 (t+b^2)^2 - b^2 v^2 (t+a^2)^2
/// whose root gives x = a^2 u / (t+a^2), y = b^2 v / (t+b^2).
void closestPointOnEllipse(double a, double b, double u, double v, double& x, double& y) {
  const bool on_y_axis = std::fabs(u) <= kRoundoff;  // u ~ 0
  const bool on_x_axis = std::fabs(v) <= kRoundoff;  // v ~ 0
  if (on_y_axis && on_x_axis) {  // the centre: the nearer vertex, on the shorter radius
    if (a < b) {
      x = u < 0.0 ? -a : a;
      y = v;
    } else {
      x = u;
      y = v < 0.0 ? -b : b;
    }
    return;
  }
  if (on_y_axis) {
    // on the y axis: the vertex (0, +-b) unless the point is deep enough inside an
    // ellipse longer in y, where the normal from a side point reaches it
    if (a >= b || std::fabs(v) >= b - a * a / b) {
      x = u;
      y = v >= 0.0 ? b : -b;
    } else {
      y = b * b * v / (b * b - a * a);
      const double yb = y / b;
      x = a * std::sqrt(std::fabs(1.0 - yb * yb));
    }
    return;
  }
  if (on_x_axis) {  // the same on the x axis
    if (b >= a || std::fabs(u) >= a - b * b / a) {
      x = u >= 0.0 ? a : -a;
      y = v;
    } else {
      x = a * a * u / (a * a - b * b);
      const double xa = x / a;
      y = b * std::sqrt(std::fabs(1.0 - xa * xa));
    }
    return;
  }
  // (the products grouped as OpenSim's, so that the iterates round identically)
  const double a2 = a * a, b2 = b * b, a2u2 = a2 * (u * u), b2v2 = b2 * (v * v);
  const bool inside = (u / a) * (u / a) + (v / b) * (v / b) < 1.0;
  double t = inside ? 0.0 : std::fmax(a, b) * std::sqrt(u * u + v * v);  // right of the root
  double p = 0, q = 0;
  for (int i = 0; i < kNewtonIterations; ++i) {
    p = t + a2;
    q = t + b2;
    const double p2 = p * p, q2 = q * q;
    const double f = p2 * q2 - a2u2 * q2 - b2v2 * p2;
    if (std::fabs(f) < kNewtonTolerance) break;
    const double df = 2.0 * (p * q * (p + q) - a2u2 * q - b2v2 * p);  // f'(t)
    t -= f / df;
  }
  x = a2 * u / p;  // p, q of the last evaluated t (as OpenSim)
  y = b2 * v / q;
}

/// Eberly's 3-D secular polynomial for the closest point to `w` on the ellipsoid of
/// radii `r`:
///   f(t) = P^2 Q^2 R^2 - a^2 u^2 Q^2 R^2 - b^2 v^2 P^2 R^2 - c^2 w^2 P^2 Q^2,
///   P = t + a^2, Q = t + b^2, R = t + c^2;  closest point (a^2 u / P, b^2 v / Q, c^2 w / R).
/// Its largest root is the wanted one; f > 0 to the right of it.
struct Secular {
  Vec3 r2;   ///< a^2, b^2, c^2
  Vec3 rw2;  ///< a^2 u^2, b^2 v^2, c^2 w^2

  Secular(const Vec3& r, const Vec3& w)
      : r2(r.cwiseProduct(r)), rw2(r2.cwiseProduct(w.cwiseProduct(w))) {}

  double value(double t) const {
    const double p = t + r2[0], q = t + r2[1], s = t + r2[2];
    const double p2 = p * p, q2 = q * q, s2 = s * s;
    return p2 * q2 * s2 - rw2[0] * q2 * s2 - rw2[1] * p2 * s2 - rw2[2] * p2 * q2;
  }
  double slope(double t) const {
    const double p = t + r2[0], q = t + r2[1], s = t + r2[2];
    const double pq = p * q, ps = p * s, qs = q * s;
    return 2.0 * (pq * s * (qs + ps + pq) - rw2[0] * qs * (q + s) - rw2[1] * ps * (p + s) -
                  rw2[2] * pq * (p + q));
  }
};

/// Newton on the secular polynomial from `t` (OpenSim: 64 steps, |f| < 1e-9).  Returns
/// false (and leaves `out`) when it does not converge; else `t` is the root.
bool newtonClosestPoint(const Secular& f, const Vec3& w, double& t, Vec3& out) {
  for (int i = 0; i < kNewtonIterations; ++i) {
    if (std::fabs(f.value(t)) < kNewtonTolerance) {
      out = Vec3(f.r2[0] * w[0] / (t + f.r2[0]), f.r2[1] * w[1] / (t + f.r2[1]),
                 f.r2[2] * w[2] / (t + f.r2[2]));
      return true;
    }
    t -= f.value(t) / f.slope(t);
  }
  return false;
}

/// OpenSim's start: 0 inside (the root is in (-min a^2, 0)), else max radius times |w|
/// (right of the root).
double newtonStart(const Vec3& r, const Vec3& w) {
  return w.cwiseQuotient(r).squaredNorm() < 1.0 ? 0.0 : r.maxCoeff() * w.norm();
}

bool closestPointGeneral(const Vec3& r, const Vec3& w, Vec3& out) {
  double t = newtonStart(r, w);
  return newtonClosestPoint(Secular(r, w), w, t, out);
}

/// Closest point on the ellipsoid to `w`.  A point near a coordinate plane (or the plane
/// `plane_axis` when >= 0) is solved in that elliptical cross-section; of several such
/// planes the one whose cross-section has the smallest radii sum.  On a failed 3-D solve
/// `out` is left as it was.
void closestPointOnEllipsoid(const Vec3& r, const Vec3& w, Vec3& out, int plane_axis = -1) {
  if (plane_axis < 0) {
    double best_sum = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (std::fabs(w[i]) > kRoundoff) continue;
      const double sum = r.sum() - r[i];  // radii of the cross-section normal to axis i
      if (best_sum > sum) {
        plane_axis = i;
        best_sum = sum;
      }
    }
  }
  if (plane_axis >= 0) {
    // the cross-section's own axes in cyclic order (y,z), (z,x), (x,y), as OpenSim
    const int i = (plane_axis + 1) % 3, j = (plane_axis + 2) % 3;
    out[plane_axis] = w[plane_axis];
    closestPointOnEllipse(r[i], r[j], w[i], w[j], out[i], out[j]);
    return;
  }
  closestPointGeneral(r, w, out);
}

/// The wrap problem in scaled coordinates.
struct Scaled {
  Vec3 radii;    ///< a, b, c times k
  Vec3 inv_r2;   ///< 1/a^2, 1/b^2, 1/c^2 (scaled)
  Vec3 p1, p2;   ///< end points times k
  double p1e = 0, p2e = 0;  ///< ellipsoid function (x/a)^2+(y/b)^2+(z/c)^2 - 1 at p1, p2
};

double ellipsoidFunction(const Vec3& radii, const Vec3& x) {
  return x.cwiseQuotient(radii).squaredNorm() - 1.0;
}

/// The two points where the segment's line crosses the ellipsoid, both strictly between
/// p1 and p2 (returns false otherwise).  Line x(l) = p2 + l (p1 - p2); r1 at the larger l
/// (nearer p1).
bool chordThroughEllipsoid(const Scaled& s, Vec3& r1, Vec3& r2) {
  const Vec3 d = s.p1 - s.p2;
  const Vec3 f1 = d.cwiseQuotient(s.radii), f2 = s.p2.cwiseQuotient(s.radii);
  const double qa = f1.squaredNorm(), qb = 2.0 * f1.dot(f2), qc = f2.squaredNorm() - 1.0;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc < 0.0) return false;
  const double l1 = (-qb + std::sqrt(disc)) / (2.0 * qa);
  const double l2 = (-qb - std::sqrt(disc)) / (2.0 * qa);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0)) return false;
  r1 = s.p2 + l1 * d;
  r2 = s.p2 + l2 * d;
  return true;
}

/// The surface point c1 that fixes the wrap plane, by the method (see the file comment).
struct PlaneSeed {
  Vec3 c1 = Vec3::Zero();
  double fan_weight = -std::numeric_limits<double>::infinity();  ///< share of the fan in c1
  double t_axis = 0;  ///< chord parameter where the best axis's coordinate plane is crossed
};

constexpr int kFanInner = kFanSamples - 2;  ///< samples i = 1 .. 298

/// Doubles operated on element by element (GCC/Clang vector extension; the compiler
/// issues SSE2 instructions, or AVX ones in the clone below).  Each element goes through
/// exactly the IEEE operations of the scalar expression it replaces, in the same order
/// (no fused multiply-add: neither SSE2 nor AVX has one), so every lane's result is
/// bitwise that of the scalar code.
constexpr int kLanes = 4;
typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
using LaneMask = decltype(Lanes{} < Lanes{});  ///< per lane all bits set (true) or clear
constexpr int kFanPadded = (kFanInner + kLanes - 1) / kLanes * kLanes;

/// The fan samples' Newton solves in progress, one entry per sample still iterating.
struct FanSolves {
  alignas(32) double t[kFanPadded], ru[kFanPadded], rv[kFanPadded], rw[kFanPadded];
  alignas(32) double next[kFanPadded];
  alignas(32) long long converged[kFanPadded];
  int sample[kFanPadded];
};

/// One Newton evaluation of every listed solve (the expressions of Secular): whether
/// |f(t)| < 1e-9, and the next iterate.  Independent across entries, so it streams.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx", "default")))
#endif
void fanNewtonSweep(FanSolves& f, int count, double a2s, double b2s, double c2s) {
  const Lanes a2 = Lanes{} + a2s, b2 = Lanes{} + b2s, c2 = Lanes{} + c2s;
  const Lanes tolerance = Lanes{} + kNewtonTolerance, two = Lanes{} + 2.0;
  for (int k = 0; k < count; k += kLanes) {
    Lanes t, ru, rv, rw;  // (copied in, not returned: a vector return would change the ABI)
    std::memcpy(&t, f.t + k, sizeof t);
    std::memcpy(&ru, f.ru + k, sizeof ru);
    std::memcpy(&rv, f.rv + k, sizeof rv);
    std::memcpy(&rw, f.rw + k, sizeof rw);
    const Lanes p = t + a2, q = t + b2, s = t + c2;
    const Lanes p2 = p * p, q2 = q * q, s2 = s * s;
    const Lanes value = p2 * q2 * s2 - ru * q2 * s2 - rv * p2 * s2 - rw * p2 * q2;
    const LaneMask converged = (value < tolerance) & (value > -tolerance);  // |value| < tolerance
    const Lanes pq = p * q, ps = p * s, qs = q * s;
    const Lanes slope =
        two * (pq * s * (qs + ps + pq) - ru * qs * (q + s) - rv * ps * (p + s) - rw * pq * (p + q));
    const Lanes next = t - value / slope;
    std::memcpy(f.converged + k, &converged, sizeof converged);
    std::memcpy(f.next + k, &next, sizeof next);
  }
}

/// Closest surface points of the fan samples off the coordinate planes.  Each sample
/// gets exactly closestPointGeneral's iterates (start, Newton steps on the secular
/// polynomial, stop at |f| < 1e-9 within 64 evaluations, else no output).  The solves
/// advance together one step per sweep; converged ones leave the list.
void fanClosestPoints(const Vec3& radii, const std::array<Vec3, kFanInner>& w,
                      const std::array<bool, kFanInner>& general,
                      std::array<Vec3, kFanInner>& out, std::array<bool, kFanInner>& ok) {
  const Vec3 r2 = radii.cwiseProduct(radii);
  FanSolves f;
  int count = 0;
  for (int i = 0; i < kFanInner; ++i) {
    if (!general[i]) continue;
    const Vec3& x = w[i];
    f.sample[count] = i;
    f.t[count] = newtonStart(radii, x);
    f.ru[count] = r2[0] * (x[0] * x[0]);
    f.rv[count] = r2[1] * (x[1] * x[1]);
    f.rw[count] = r2[2] * (x[2] * x[2]);
    ok[i] = false;
    ++count;
  }
  for (int step = 0; step < kNewtonIterations && count > 0; ++step) {
    for (int k = count; k < kFanPadded && k % kLanes != 0; ++k)  // spare lanes: a harmless copy
      f.t[k] = f.t[0], f.ru[k] = f.ru[0], f.rv[k] = f.rv[0], f.rw[k] = f.rw[0];
    fanNewtonSweep(f, count, r2[0], r2[1], r2[2]);
    int kept = 0;
    for (int k = 0; k < count; ++k) {
      const int i = f.sample[k];
      if (f.converged[k] != 0) {
        const Vec3& x = w[i];
        const double t = f.t[k];
        out[i] = Vec3(r2[0] * x[0] / (t + r2[0]), r2[1] * x[1] / (t + r2[1]), r2[2] * x[2] / (t + r2[2]));
        ok[i] = true;
        continue;
      }
      f.sample[kept] = i;
      f.t[kept] = f.next[k];
      f.ru[kept] = f.ru[k];
      f.rv[kept] = f.rv[k];
      f.rw[kept] = f.rw[k];
      ++kept;
    }
    count = kept;
  }
}

/// Fan construction: unit vectors from the 298 chord samples to their closest surface
/// points, summed in sample order; returns the chord midpoint plus the unit mean
/// direction.  A failed solve contributes nothing (OpenSim would reuse the previous
/// sample's point).
Vec3 fanPoint(const Vec3& radii, const Vec3& r1, const Vec3& chord) {
  std::array<Vec3, kFanInner> sample, closest;
  std::array<bool, kFanInner> general, ok;
  for (int i = 0; i < kFanInner; ++i) {
    sample[i] = r1 + (double(i + 1) / kFanSamples) * chord;
    general[i] = sample[i].cwiseAbs().minCoeff() > kRoundoff;  // off the coordinate planes
    if (!general[i]) {
      closest[i] = sample[i];
      closestPointOnEllipsoid(radii, sample[i], closest[i]);
      ok[i] = true;
    }
  }
  fanClosestPoints(radii, sample, general, closest, ok);
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < kFanInner; ++i)
    if (ok[i]) sum += normalizedOrZero(closest[i] - sample[i]);
  return r1 + 0.5 * chord + normalizedOrZero(sum);
}

PlaneSeed seedPoint(const Scaled& s, const Vec3& r1, const Vec3& r2, WrapMethod method) {
  PlaneSeed seed;
  const Vec3 chord = r2 - r1;
  if (method == WrapMethod::Midpoint) {  // closest surface point to the chord's middle
    const Vec3 mid = r1 + 0.5 * chord;
    seed.c1 = mid;
    closestPointOnEllipsoid(s.radii, mid, seed.c1);
    return seed;
  }
  // Frans: the coordinate axis most parallel to the segment; the chord point on that
  // axis's coordinate plane, projected to the surface within that plane.
  const Vec3 dir = normalizedOrZero(s.p1 - s.p2).cwiseAbs();
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (dir[i] > dir[axis]) axis = i;
  double mu = dir[axis];
  seed.t_axis = -r1[axis] / chord[axis];
  const Vec3 sv = r1 + seed.t_axis * chord;
  Vec3 frans = sv;
  closestPointOnEllipsoid(s.radii, sv, frans, axis);
  if (method == WrapMethod::Axial) {
    seed.c1 = frans;
    return seed;
  }
  // Hybrid: fade Frans out when its point is outside or near the ends of the chord.
  if (mu > kBlendMin) {
    const double t = seed.t_axis;
    double fade = 1.0;
    if (t < 0.0 || t > 1.0) fade = 0.0;
    else if (t < kSvBoundaryBlend) fade = t / kSvBoundaryBlend;
    else if (t > 1.0 - kSvBoundaryBlend) fade = (1.0 - t) / kSvBoundaryBlend;
    if (fade < 1.0) mu = kBlendMin + fade * (mu - kBlendMin);
  }
  if (mu > kBlendMin) seed.c1 = frans;
  if (mu >= kBlendMax) return seed;  // pure Frans
  const Vec3 fan = fanPoint(s.radii, r1, chord);
  if (mu <= kBlendMin) {  // pure fan
    seed.c1 = fan;
    closestPointOnEllipsoid(s.radii, fan, seed.c1);
    seed.fan_weight = 1.0;
    return seed;
  }
  // linear blend of the two surface points, projected back to the surface
  const double w = (mu - kBlendMin) / (kBlendMax - kBlendMin);
  Vec3 fan_surface = fan;
  closestPointOnEllipsoid(s.radii, fan, fan_surface);
  const Vec3 blend = w * frans + (1.0 - w) * fan_surface;
  seed.c1 = frans;  // kept if the solve fails, as OpenSim
  closestPointOnEllipsoid(s.radii, blend, seed.c1);
  seed.fan_weight = 1.0 - w;
  return seed;
}

/// The wrap plane n . x + d = 0.
struct Plane {
  Vec3 n = Vec3::Zero();
  double d = 0;
};

/// Residuals of the tangent point x (with the free offset g of its tangent plane
/// grad . y + g = 0, grad = 2 x / a^2): in the wrap plane, on the ellipsoid, the tangent
/// plane through x, and through the end point p.
Vec4 tangentResiduals(const Scaled& s, const Plane& plane, const Vec3& x, double g, const Vec3& p) {
  const Vec3 grad = 2.0 * x.cwiseProduct(s.inv_r2);
  const double surface = x.cwiseProduct(x).dot(s.inv_r2) - 1.0;  // (x/a)^2 + ... - 1
  return Vec4(plane.n.dot(x) + plane.d, surface, grad.dot(x) + g,
              grad.dot(p) + g);
}

/// x^100 by squaring (x^64 x^32 x^4).
double power100(double x) {
  const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8, x32 = x16 * x16;
  return x32 * x32 * x32 * x4;
}

/// Tangent point from the end point p on the wrap plane, from the start `x` (OpenSim's
/// damped Gauss-Newton with its 1/16 steps, growing damping and step doubling, stopped at
/// a squared residual of 1e-8; its iterates are reproduced so the point matches).
void solveTangentPoint(const Scaled& s, const Plane& plane, double pe, const Vec3& p, Vec3& x) {
  if (std::fabs(pe) < kOnSurfaceTolerance) {  // the end point is on the surface
    x = p;
    return;
  }
  double g = -2.0 * x.cwiseProduct(s.inv_r2).dot(x);
  Vec4 e = tangentResiduals(s, plane, x, g, p);
  double ssq = e.squaredNorm(), ssq_old = ssq;
  double damping = 0.01;
  const Vec3 p_dir = normalizedOrZero(p);  // direction centre -> p
  for (int it = 0; ssq > kTangentTolerance && it < kTangentIterations; ++it) {
    // J(i, j) = d residual_j / d parameter_i, parameters (x, y, z, g)
    Mat4 jac;
    for (int i = 0; i < 3; ++i) {
      jac(i, 0) = plane.n[i];
      jac(i, 1) = 2.0 * x[i] * s.inv_r2[i];
      jac(i, 2) = 4.0 * x[i] * s.inv_r2[i];
      jac(i, 3) = 2.0 * p[i] * s.inv_r2[i];
    }
    jac.row(3) << 0.0, 0.0, 1.0, 1.0;
    // steps shrink as x approaches the foot of p on the centre line (p - x parallel to p)
    const double pcos = normalizedOrZero(p - x).dot(p_dir);
    const double shrink = pcos > 0.1 ? 1.0 - power100(pcos) : 1.0;
    const Vec4 grad = -jac * e;
    Mat4 normal = jac * jac.transpose();
    const Vec4 diag = normal.diagonal();
    Vec4 step = Vec4::Zero();
    // damping trials: each adds its step (OpenSim does not undo a failed trial)
    for (int k = 0; ssq >= ssq_old && k < kTangentInnerIterations; ++k) {
      normal.diagonal() = diag * (1.0 + damping);
      step = shrink * kTangentStepFraction * (normal.inverse() * grad);
      x += step.head<3>();
      g += step[3];
      e = tangentResiduals(s, plane, x, g, p);
      ssq_old = ssq;
      ssq = e.squaredNorm();
      damping *= 4.0;
    }
    damping /= 8.0;
    // step doubling while it helps, then back off the last (failed) doubling
    double scale = 0.5;
    for (int k = 0; ssq <= ssq_old && k < kTangentInnerIterations; ++k) {
      scale *= 2.0;
      x += scale * step.head<3>();
      g += scale * step[3];
      e = tangentResiduals(s, plane, x, g, p);
      ssq_old = ssq;
      ssq = e.squaredNorm();
    }
    x -= scale * step.head<3>();
    g -= scale * step[3];
    e = tangentResiduals(s, plane, x, g, p);
    ssq = e.squaredNorm();
    ssq_old = ssq;
  }
}

/// OpenSim's arc polyline between the tangent points r1, r2 (scaled), on the wrap plane.
/// Points: r1, N - 1 ray points, r2; rays from a0 (the plane's crossing of the
/// coordinate axis most normal to it) at equal angle steps; each ray point is the ray's
/// farther crossing of the ellipsoid.  `chord_m` = |r1 - r2| in metres sets N.  Returns
/// the polyline length (scaled) and, for the wrong-way test, the first and last interior
/// points.
struct ArcPolyline {
  double length = 0;
  int segments = 1;
  Vec3 first_inner = Vec3::Zero(), last_inner = Vec3::Zero();
};

ArcPolyline arcPolyline(const Scaled& s, const Plane& plane, const Vec3& r1, const Vec3& r2,
                        double chord_m, bool far_side) {
  ArcPolyline arc;
  if (chord_m < kSegmentLength) {  // shorter than one segment: the chord itself
    arc.length = (r1 - r2).norm();
    return arc;
  }
  const int n = std::min(static_cast<int>(chord_m / kSegmentLength), kMaxSegments);
  arc.segments = n;
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(plane.n[i]) > std::fabs(plane.n[axis])) axis = i;
  Vec3 a0 = Vec3::Zero();
  a0[axis] = -plane.d / plane.n[axis];  // on the wrap plane, on the axis
  const Vec3 u1 = normalizedOrZero(r1 - a0), u2 = normalizedOrZero(r2 - a0);
  const double angle = std::acos(std::fmax(-1.0, std::fmin(1.0, u1.dot(u2))));
  const double step = far_side ? -(2.0 * kPi - angle) / n : angle / n;
  const Vec3 axis_z = normalizedOrZero(u1.cross(u2));
  const Vec3 axis_y = axis_z.cross(u1);  // in the plane, 90 deg from u1 toward u2
  // ray a0 + m dir meets the ellipsoid where |(a0 + m dir)/radii|^2 = 1
  const Vec3 f2 = a0.cwiseQuotient(s.radii);
  const double qc = f2.squaredNorm() - 1.0;
  Vec3 prev = r1;
  // ray angles i * step by rotation: (cos, sin)(phi + step) from (cos, sin)(phi)
  const double cos_step = std::cos(step), sin_step = std::sin(step);
  double cos_phi = 1.0, sin_phi = 0.0;
  for (int i = 1; i < n; ++i) {
    const double c = cos_phi * cos_step - sin_phi * sin_step;
    sin_phi = sin_phi * cos_step + cos_phi * sin_step;
    cos_phi = c;
    const Vec3 dir = cos_phi * u1 + sin_phi * axis_y;
    const Vec3 f1 = dir.cwiseQuotient(s.radii);
    const double qa = f1.squaredNorm(), qb = 2.0 * f1.dot(f2);
    const double m = (-qb + std::sqrt(std::fmax(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa);
    const Vec3 point = a0 + m * dir;
    if (i == 1) arc.first_inner = point;
    arc.last_inner = point;
    arc.length += (point - prev).norm();
    prev = point;
  }
  arc.length += (r2 - prev).norm();
  return arc;
}

/// With a quadrant: the near arc runs the wrong way if its first (last) chord turns
/// back toward p1 (p2).
bool arcTurnsBack(const Scaled& s, const Vec3& r1, const Vec3& r2, const ArcPolyline& arc) {
  const double back1 = normalizedOrZero(s.p1 - r1).dot(normalizedOrZero(arc.first_inner - r1));
  const double back2 = normalizedOrZero(s.p2 - r2).dot(normalizedOrZero(arc.last_inner - r2));
  return back1 > 0.0 || back2 > 0.0;
}

}  // namespace

WrapGeometry wrapEllipsoid(const Vec3& p1, const Vec3& p2, const WrapSurface& surface) {
  WrapGeometry out;
  const double k = kScaledRadiiSum / surface.dimensions.sum();  // scale to radii ~ 1
  Scaled s;
  s.radii = k * surface.dimensions;
  s.inv_r2 = s.radii.cwiseProduct(s.radii).cwiseInverse();
  s.p1 = k * p1;
  s.p2 = k * p2;
  s.p1e = ellipsoidFunction(s.radii, s.p1);
  s.p2e = ellipsoidFunction(s.radii, s.p2);
  if (s.p1e < -kInsideTolerance || s.p2e < -kInsideTolerance) {
    out.status = WrapStatus::InsideRadius;
    return out;
  }
  // p1, p2 seen from the centre in (almost) the same direction: no wrap
  if (std::fabs(normalizedOrZero(s.p1).dot(normalizedOrZero(s.p2)) - 1.0) < kCollinearTolerance) {
    out.status = WrapStatus::NoWrap;
    return out;
  }
  Vec3 r1, r2;
  if (!chordThroughEllipsoid(s, r1, r2)) {
    out.status = WrapStatus::NoWrap;
    return out;
  }
  PlaneSeed seed = seedPoint(s, r1, r2, surface.method);
  // start the tangent points at c1 (axial: only when its coordinate plane cuts the chord)
  const bool start_at_c1 =
      surface.method != WrapMethod::Axial || (seed.t_axis > 0.0 && seed.t_axis < 1.0);
  if (start_at_c1) r1 = r2 = seed.c1;
  const int q = surface.quadrant_axis;
  const bool sided = q >= 0 && surface.quadrant_sign != 0;
  if (sided && signOf(seed.c1[q]) != surface.quadrant_sign) {
    // mirror c1 onto the allowed side; the tangent points start there.  With a fan
    // share, pull c1 toward the dividing plane by that share and reproject.
    seed.c1[q] = -seed.c1[q];
    r1 = r2 = seed.c1;
    const double fan = std::fmin(seed.fan_weight, 1.0);
    if (fan > 0.0) {
      seed.c1[q] -= fan * seed.c1[q];  // toward the bisector, coordinate 0
      const Vec3 pulled = seed.c1;
      closestPointOnEllipsoid(s.radii, pulled, seed.c1);
    }
  }
  // wrap plane through the segment and c1
  Plane plane;
  plane.n = normalizedOrZero((s.p1 - s.p2).cross(s.p1 - seed.c1));
  plane.d = -plane.n.dot(seed.c1);
  solveTangentPoint(s, plane, s.p1e, s.p1, r1);
  solveTangentPoint(s, plane, s.p2e, s.p2, r2);
  const double chord_m = (r1 - r2).norm() / k;
  ArcPolyline arc = arcPolyline(s, plane, r1, r2, chord_m, false);
  if (sided && arc.segments >= 2 && arcTurnsBack(s, r1, r2, arc))
    arc = arcPolyline(s, plane, r1, r2, chord_m, true);  // the far way round
  out.status = WrapStatus::MandatoryWrap;
  out.t1 = r1 / k;
  out.t2 = r2 / k;
  out.arc_length = arc.length / k;
  setWrapEndDirections(p1, p2, out);
  return out;
}

}  // namespace myospace
