/// @file wrap_sphere.cpp
/// Wrapping of one path segment over a sphere centred at the origin (wrap_geometry.h).
/// Semantics follow OpenSim 4.6 WrapSphere::wrapLine (which side, when it reports
/// InsideRadius / NoWrap / Wrapped / MandatoryWrap); the geometry is the closed form of
/// a great-circle wrap: the path lies in the plane through the centre, p1 and p2, each
/// straight part is tangent to the sphere, and
///   length = sqrt(|p1|^2 - r^2) + r * theta + sqrt(|p2|^2 - r^2).
///
/// Planar picture used throughout (plane normal n = unit(p1 x p2)): p1 sits at polar
/// angle 0, p2 at angle Delta in (0, pi), measured positively about n. The tangent points
/// seen from a point at distance R sit at +-alpha from it, cos(alpha) = r / R. Two wraps
/// are physical:
///   side A ("near"): t1 at +alpha1, t2 at Delta - alpha2, arc Delta - alpha1 - alpha2,
///                    bulging toward the segment's midpoint (the shorter route);
///   side B ("far"):  t1 at -alpha1, t2 at Delta + alpha2, arc 2 pi - Delta - alpha1 - alpha2.
/// OpenSim's four-pair "largest dot product" search always returns side A, and its
/// quadrant search (tangent points facing away from p1 + p2) always returns side B before
/// its flip test; both are written here directly in those terms.
///
/// The arcs are evaluated in closed form (one atan2 of angle-sum cosines and sines), not
/// by OpenSim's acos of the tangent-point dot product; OpenSim's far-side test on side B,
/// (t1 + t2) . ((t1 - p1) + (t2 - p2)) < 0, holds exactly when Delta + alpha1 + alpha2 < pi,
/// i.e. when the side-B route exceeds half a circle, so the two agree.
///
/// Deliberate differences from OpenSim 4.6:
///  - far-side routes: OpenSim stores the arc as -(2 pi - acos(...)) r, a negative
///    length; arc_length here is the positive route length (2 pi - acos(...)) r;
///  - p1, centre and p2 collinear: OpenSim reuses the previous call's tangent points
///    (state; -infinity after a reset, so its result is not finite without history);
///    here the wrap plane is chosen deterministically (wrapCollinear), which gives the
///    geometric length, the same for every plane through the line.
/// Every other decision, including the quirks noted at the lines that reproduce them, is
/// OpenSim's.

#include "skeleton/wrap_geometry.h"

#include <Eigen/Geometry>
#include <cmath>

namespace myospace {
namespace {

/// OpenSim's collinearity threshold: below this sine of the angle between the segment
/// and the centre->p2 direction, the plane through centre, p1 and p2 is ill-defined.
constexpr double kCollinearSine = 1e-5;
/// OpenSim's mandatory-wrap test compares the distance (m) from p1 to the foot of the
/// centre on the line against 1.0, as if it were the fraction along the segment.
constexpr double kOpenSimFootLimit = 1.0;  // m

/// OpenSim's DSIGN: zero counts as positive.
inline int signOf(double x) { return x >= 0.0 ? 1 : -1; }

/// OpenSim's contact test: the line p2 + l (p1 - p2) meets the sphere |x| = r at two
/// parameters l that both lie strictly inside (0, 1), i.e. the segment enters and leaves
/// the sphere. With f(l) = a l^2 + b l + c, both roots are in (0, 1) exactly when the
/// roots are real, the vertex -b / 2a is in (0, 1), and f(0) = |p2|^2 - r^2 and
/// f(1) = |p1|^2 - r^2 are positive (no square root needed).
bool segmentCrossesSphere(const Vec3& p1, const Vec3& p2, double r) {
  const Vec3 d = p1 - p2;
  const double a = d.squaredNorm();
  if (!(a > 0.0)) return false;  // p1 == p2: no segment
  const double b = 2.0 * p2.dot(d);
  const double c = p2.squaredNorm() - r * r;
  if (b * b - 4.0 * a * c < 0.0) return false;  // the line misses the sphere
  return 0.0 < -b && -b < 2.0 * a && c > 0.0 && a + b + c > 0.0;
}

/// The tangent point seen from p (|p| = R > r) toward unit in-plane direction q
/// perpendicular to p: t = (r^2 / R^2) p + (r L / R) q with L = sqrt(R^2 - r^2), so that
/// |t| = r and t . (t - p) = 0 (the line p-t touches the sphere).
inline Vec3 tangentPoint(const Vec3& p, const Vec3& q, double r) {
  const double R2 = p.squaredNorm();
  const double L = std::sqrt(std::fmax(R2 - r * r, 0.0));
  return (r * r / R2) * p + (r * L / std::sqrt(R2)) * q;
}

/// Unit vector along u with its component along unit p removed (u not parallel to p).
inline Vec3 perpendicularTo(const Vec3& u, const Vec3& p_unit) {
  return (u - u.dot(p_unit) * p_unit).normalized();
}

/// p1, the centre and p2 (almost) on one line. OpenSim reuses the previous call's tangent
/// points here (history a pure function does not have); instead the wrap plane is chosen
/// to contain the quadrant axis (path over the allowed side) or, without a quadrant, the
/// coordinate axis least aligned with the segment. The length, pi - alpha1 - alpha2 of
/// arc plus the tangents, does not depend on that choice. OpenSim reports Wrapped.
void wrapCollinear(const Vec3& p1, const Vec3& p2, double r, const WrapSurface& s,
                   WrapGeometry& g) {
  constexpr double kMaxAxisAlignment = 0.9;  // |cos| above which an axis is too close to the line
  const Vec3 dir = (p1 - p2).normalized();
  Vec3 q = Vec3::Zero();
  if (s.quadrant_sign != 0 && std::fabs(dir[s.quadrant_axis]) < kMaxAxisAlignment) {
    q[s.quadrant_axis] = s.quadrant_sign;
  } else {
    int j = 0;
    dir.cwiseAbs().minCoeff(&j);
    q[j] = 1.0;
  }
  g.t1 = tangentPoint(p1, perpendicularTo(q, p1.normalized()), r);
  g.t2 = tangentPoint(p2, perpendicularTo(q, p2.normalized()), r);
  g.arc_length = r * std::atan2(g.t1.cross(g.t2).norm(), g.t1.dot(g.t2));
  g.status = WrapStatus::Wrapped;
  setWrapEndDirections(p1, p2, g);
}

/// OpenSim's status with a quadrant, given that the segment crosses the sphere. Sets
/// `g.status` and returns false when the wrap is rejected (NoWrap).
bool quadrantStatus(const Vec3& p1, const Vec3& p2, int axis, int sign, double r, int s1,
                    int s2, WrapGeometry& g) {
  g.status = WrapStatus::Wrapped;
  if (s1 != sign && s2 != sign) return true;  // both ends on the excluded side: wraps round
  const Vec3 dir = (p1 - p2).normalized();    // OpenSim's p2 -> p1 unit direction
  const double tt = p1.dot(dir);              // m from p1 to the foot, toward p2
  const Vec3 foot = p1 - tt * dir;            // closest point of the line to the centre
  if (foot.squaredNorm() < r * r && tt > 0.0 && tt < kOpenSimFootLimit) {
    g.status = WrapStatus::MandatoryWrap;     // always the case for segments under 1 m
    return true;
  }
  if (s1 != s2 && signOf(foot[axis]) != sign) return true;
  g.status = WrapStatus::NoWrap;
  return false;
}

/// The wrap plane in the planar picture of the file comment, with everything the closed
/// forms need: unit end directions u_i = p_i / R_i, in-plane unit normals
/// w_i = n x u_i (direction of increasing polar angle), cos and sin of the tangent
/// angles alpha_i (cos = r / R_i, sin = L_i / R_i, L_i = sqrt(R_i^2 - r^2)) and of Delta.
struct SpherePlane {
  Vec3 u1, u2, w1, w2;
  double R1, R2, L1, L2;
  double ca1, sa1, ca2, sa2;
  double cd, sd;
};

SpherePlane makePlane(const Vec3& p1, const Vec3& p2, double R1, double R2, const Vec3& c,
                      double c_norm, double r) {
  SpherePlane s;
  const double inv1 = 1.0 / R1, inv2 = 1.0 / R2;
  s.R1 = R1;
  s.R2 = R2;
  s.u1 = inv1 * p1;
  s.u2 = inv2 * p2;
  const Vec3 n = c / c_norm;  // unit p1 x p2: rotation from p1 toward p2 is positive
  s.w1 = n.cross(s.u1);
  s.w2 = n.cross(s.u2);
  s.L1 = std::sqrt(std::fmax(R1 * R1 - r * r, 0.0));
  s.L2 = std::sqrt(std::fmax(R2 * R2 - r * r, 0.0));
  s.ca1 = r * inv1;
  s.sa1 = s.L1 * inv1;
  s.ca2 = r * inv2;
  s.sa2 = s.L2 * inv2;
  s.cd = p1.dot(p2) * inv1 * inv2;  // cos(Delta)
  s.sd = c_norm * inv1 * inv2;      // sin(Delta) >= 0
  return s;
}

/// Tangent points and end directions of one route: side = +1 is A, -1 is B.
///   t1 = r (cos a1 u1 + side sin a1 w1),   t2 = r (cos a2 u2 - side sin a2 w2),
///   e1 = (t1 - p1) / L1 = -sin a1 u1 + side cos a1 w1,
///   e2 = (p2 - t2) / L2 =  sin a2 u2 + side cos a2 w2   (unit; 0 when L_i = 0).
void setRoute(const SpherePlane& s, double r, double side, WrapGeometry& g) {
  g.t1 = r * (s.ca1 * s.u1 + side * s.sa1 * s.w1);
  g.t2 = r * (s.ca2 * s.u2 - side * s.sa2 * s.w2);
  g.e1 = s.L1 > 0.0 ? Vec3(-s.sa1 * s.u1 + side * s.ca1 * s.w1) : Vec3::Zero();
  g.e2 = s.L2 > 0.0 ? Vec3(s.sa2 * s.u2 + side * s.ca2 * s.w2) : Vec3::Zero();
}

/// Arc angle of a route. With beta = alpha1 + alpha2: side A covers Delta - beta (in
/// [0, pi], as OpenSim's acos of the tangent-point dot product); side B covers
/// 2 pi - (Delta + beta), which exceeds pi exactly when OpenSim flags a far-side wrap.
double routeAngle(const SpherePlane& s, double side) {
  const double cb = s.ca1 * s.ca2 - s.sa1 * s.sa2;  // cos(beta)
  const double sb = s.sa1 * s.ca2 + s.ca1 * s.sa2;  // sin(beta)
  if (side > 0.0) {
    const double theta = std::atan2(s.sd * cb - s.cd * sb, s.cd * cb + s.sd * sb);
    return std::fmax(theta, 0.0);  // -ulp at contact onset, where Delta = beta
  }
  double gamma = std::atan2(s.sd * cb + s.cd * sb, s.cd * cb - s.sd * sb);  // Delta + beta
  if (gamma < 0.0) gamma += 2.0 * kPi;  // Delta + beta lies in (0, 2 pi)
  return 2.0 * kPi - gamma;
}

/// OpenSim's choice of route with a quadrant when the ends are not both on the allowed
/// side: start from side B (the tangent points that face away from p1 + p2) and use side
/// A instead if B's summed tangent directions (t1 - p1) + (t2 - p2) = L1 e1 - L2 e2 point
/// against the quadrant axis. An exactly zero component (wrap plane perpendicular to the
/// axis) keeps side B, as OpenSim's strict "< 0" does.
double quadrantSide(const SpherePlane& s, int axis, int sign) {
  const double e1 = -s.sa1 * s.u1[axis] - s.ca1 * s.w1[axis];  // e1 of side B
  const double e2 = s.sa2 * s.u2[axis] - s.ca2 * s.w2[axis];   // e2 of side B
  return sign * (s.L1 * e1 - s.L2 * e2) < 0.0 ? 1.0 : -1.0;
}

}  // namespace

WrapGeometry wrapSphere(const Vec3& p1, const Vec3& p2, const WrapSurface& surface) {
  WrapGeometry g;
  const double r = surface.dimensions[0];
  const double R1 = p1.norm(), R2 = p2.norm();
  if (R1 < r || R2 < r) {
    g.status = WrapStatus::InsideRadius;
    return g;
  }
  if (!segmentCrossesSphere(p1, p2, r)) return g;  // NoWrap

  // Collinearity as OpenSim measures it: the sine between the segment and the centre->p2
  // direction, |p1 x p2| / (|p1 - p2| R2), below kCollinearSine.
  const Vec3 c = p1.cross(p2);
  const double c2 = c.squaredNorm();
  if (c2 < kCollinearSine * kCollinearSine * (p1 - p2).squaredNorm() * R2 * R2) {
    wrapCollinear(p1, p2, r, surface, g);
    return g;
  }

  // Without a quadrant: the shorter route, side A. OpenSim reports Wrapped, not
  // MandatoryWrap, although the segment crosses the sphere.
  g.status = WrapStatus::Wrapped;
  double side = 1.0;
  const int axis = surface.quadrant_axis, sign = surface.quadrant_sign;
  const SpherePlane plane = makePlane(p1, p2, R1, R2, c, std::sqrt(c2), r);
  if (sign != 0) {
    const int s1 = signOf(p1[axis]), s2 = signOf(p2[axis]);
    if (!quadrantStatus(p1, p2, axis, sign, r, s1, s2, g)) return g;
    if (s1 != sign || s2 != sign) side = quadrantSide(plane, axis, sign);
  }
  setRoute(plane, r, side, g);
  g.arc_length = r * routeAngle(plane, side);
  return g;
}

}  // namespace myospace
