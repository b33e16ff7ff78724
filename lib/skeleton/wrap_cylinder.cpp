/// @file wrap_cylinder.cpp
/// A muscle-path segment wrapping over a finite cylinder (axis z, radius d0, length d1,
/// centred at the origin), reproducing the results of OpenSim 4.6 WrapCylinder::wrapLine
/// and _make_spiral_path (P. Loan's SIMM algorithm): 2-D tangent points at each end
/// point's height, a slide of those points along the cylinder's generators onto the
/// plane through p1, p2 and the "apex" of the wrap, and a helical arc between them whose
/// length is that of the unrolled helix, sqrt((r * angle)^2 + dz^2).

#include "skeleton/wrap_cylinder.h"

#include <Eigen/Geometry>
#include <cmath>

namespace myospace {
namespace {

constexpr double kMachineEps = 2.220446049250313e-16;  ///< below this a norm counts as 0
constexpr double kParallelSinSq = 2e-13;   ///< sin^2 of the angle below which lines are parallel
constexpr double kPlaneHitEps = 1e-5;      ///< slack of the segment/plane intersection (-)
constexpr double kGeneratorHalfLength = 10.0;  ///< m, half the generator used for the slide
constexpr double kTangencyTolerance = 0.1 * kPi / 180.0;  ///< rad, refinement stops within it
constexpr int kMaxRefinements = 100;       ///< OpenSim's cap on refinement restarts
constexpr double kSpiralStep = 0.002;      ///< m, spacing of OpenSim's helix samples
constexpr double kRefinementOvershoot = 1.5;  ///< fraction of the correction applied per step

const Vec3 kAxis(0.0, 0.0, 1.0);

/// OpenSim's sign convention: 0 counts as positive.
int signOf(double x) { return x >= 0.0 ? 1 : -1; }

Vec3 unitOrZero(const Vec3& v) {
  const double n = v.norm();
  return n >= kMachineEps ? Vec3(v / n) : Vec3::Zero();
}

/// The point of the axis at the height of p.
Vec3 onAxis(const Vec3& p) { return Vec3(0.0, 0.0, p.z()); }

/// The closest points of the infinite line p1p2 and the z axis: `s` is the fraction
/// along p1 -> p2 of the point `near` on the line; NaN when the two are parallel.
struct LineAxisClosest {
  Vec3 near = Vec3::Zero();
  double s = std::nan("");
};

LineAxisClosest closestToAxis(const Vec3& p1, const Vec3& p2) {
  LineAxisClosest c;
  c.near = p1;
  const Vec3 d = p2 - p1;
  const double len = d.norm();
  const Vec3 u = len >= kMachineEps ? Vec3(d / len) : Vec3::Zero();
  const double sin_sq = u.x() * u.x() + u.y() * u.y();  // |u x z|^2
  if (sin_sq <= kParallelSinSq) return c;
  // Minimise |p1 + a u - (0,0,b)|^2 over a, b: a = (u_z p1_z - u . p1) / (1 - u_z^2).
  const double a = (u.z() * p1.z() - u.dot(p1)) / sin_sq;
  c.near = p1 + a * u;
  c.s = a / len;
  return c;
}

/// The two tangent points of the lines from p to the circle of radius r in p's
/// horizontal plane: the foot of the tangents lies at r^2 / rho along the radial unit
/// vector v, and the half chord is sqrt(r^2 - (r^2/rho)^2) along z x v.
struct TangentPair {
  Vec3 a, b;
};

TangentPair circleTangents(const Vec3& p, double r, double& rho) {
  const Vec3 radial(p.x(), p.y(), 0.0);
  rho = radial.norm();  // > r > 0: the caller has excluded end points inside the radius
  const Vec3 v = radial / rho;
  const double foot = r * (r / rho);
  const Vec3 centre = onAxis(p) + foot * v;
  const double half_chord = std::sqrt(r * r - foot * foot);
  const Vec3 side(-v.y(), v.x(), 0.0);  // z x v
  return {centre + half_chord * side, centre - half_chord * side};
}

/// The tangent points and the flags that steer the rest of OpenSim's construction.
struct TangentChoice {
  Vec3 t1, t2;
  bool far_side = false;   ///< the apex is the one away from the segment
  bool long_wrap = false;  ///< the helix goes the long way round
};

/// Unconstrained cylinder: the pair whose radial directions are closest (largest cosine),
/// ties resolved in OpenSim's order a-a, a-b, b-a, b-b. All radial vectors have length r,
/// so their dot products compare as the cosines do.
TangentChoice chooseUnconstrained(const TangentPair& q1, const TangentPair& q2,
                                  const Vec3& p1, const Vec3& p2) {
  const Vec3 a1 = q1.a - onAxis(p1), b1 = q1.b - onAxis(p1);
  const Vec3 a2 = q2.a - onAxis(p2), b2 = q2.b - onAxis(p2);
  const double aa = a1.dot(a2), ab = a1.dot(b2), ba = b1.dot(a2), bb = b1.dot(b2);
  TangentChoice c;
  if (aa > ab && aa > ba && aa > bb) {
    c.t1 = q1.a, c.t2 = q2.a;
  } else if (ab > ba && ab > bb) {
    c.t1 = q1.a, c.t2 = q2.b;
  } else if (ba > bb) {
    c.t1 = q1.b, c.t2 = q2.a;
  } else {
    c.t1 = q1.b, c.t2 = q2.b;
  }
  return c;
}

/// Constrained cylinder (quadrant axis k, sign s): the pairs considered are (1a, 2b) and
/// (1b, 2a), i.e. the two ways of going round. The pair is the one whose first tangent
/// point lies on the allowed side (the second decides when both or neither do; the
/// angles decide when no point does). The apex lies on the far side of the segment when
/// the chosen pair's radial vectors make the larger angle.
TangentChoice chooseConstrained(const TangentPair& q1, const TangentPair& q2, const Vec3& p1,
                                const Vec3& p2, int k, int s) {
  const Vec3 ra1 = q1.a - onAxis(p1), rb1 = q1.b - onAxis(p1);
  const Vec3 ra2 = q2.a - onAxis(p2), rb2 = q2.b - onAxis(p2);
  // alpha (angle 1a-2b) > beta (angle 1b-2a)  <=>  cos alpha < cos beta; all four radial
  // vectors have length r, so the dot products compare as the cosines do.
  const bool alpha_larger = ra1.dot(rb2) < rb1.dot(ra2);
  const bool on1a = signOf(q1.a[k]) == s, on1b = signOf(q1.b[k]) == s;
  const bool on2a = signOf(q2.a[k]) == s, on2b = signOf(q2.b[k]) == s;
  bool use_ab;  // (1a, 2b) rather than (1b, 2a)
  if (on1a != on1b)
    use_ab = on1a;  // exactly one first tangent point is allowed
  else if (on1a)
    use_ab = !on2a;  // both are: 2a allowed -> (1b, 2a)
  else
    use_ab = on2a ? false : (on2b || alpha_larger);  // neither: the second decides
  TangentChoice c;
  c.t1 = use_ab ? q1.a : q1.b;
  c.t2 = use_ab ? q2.b : q2.a;
  c.far_side = use_ab ? alpha_larger : !alpha_larger;
  // Long wrap when the end-to-tangent vectors and the radial vectors point opposite ways.
  const Vec3 to_tangents = (c.t1 - p1) + (c.t2 - p2);
  const Vec3 radial_sum = (c.t1 - onAxis(p1)) + (c.t2 - onAxis(p2));
  c.long_wrap = radial_sum.dot(to_tangents) < 0.0;
  return c;
}

/// The apex: the point of the cylinder, at the height of the point m of p1p2 that divides
/// it in the ratio of the end points' axial distances, in the plane through p1, p2 and the
/// axis point below m, on the segment's side (or the far side).
Vec3 apexPoint(const Vec3& p1, const Vec3& p2, double rho1, double rho2, double r,
               bool far_side) {
  const Vec3 m = p1 + (rho1 / (rho1 + rho2)) * (p2 - p1);
  const Vec3 c = onAxis(m);
  const Vec3 normal = (p1 - c).cross(p2 - c);  // its length does not matter here
  const Vec3 out = unitOrZero(kAxis.cross(normal));  // horizontal, in that plane
  const Vec3 apex1 = c + r * out, apex2 = c - r * out;
  const bool first_nearer = (m - apex1).squaredNorm() < (m - apex2).squaredNorm();
  return first_nearer != far_side ? apex1 : apex2;
}

/// Slides tangent point t along its generator (the vertical line through it, +-10 m)
/// onto the plane through p1, p2 and the apex, when the slid point ends up nearer in
/// height to the other end point than its own end point is (OpenSim's test; it is made
/// by projecting on a line whose direction is the other end's axis foot, so there is no
/// slide when that foot is the origin, i.e. the other end point is at z = 0).
void slideOntoPlane(Vec3& t, const Vec3& own_foot, const Vec3& other_foot,
                    const Vec3& normal, double offset) {
  const Vec3 bottom = t - kGeneratorHalfLength * kAxis;
  const double along = 2.0 * kGeneratorHalfLength * normal.z();  // (top - bottom) . n
  if (std::abs(along) < kPlaneHitEps) return;
  const double f = (-offset - normal.dot(bottom)) / along;  // plane: n . x + offset = 0
  if (f < -kPlaneHitEps || f > 1.0 + kPlaneHitEps) return;
  const Vec3 hit = bottom + f * (2.0 * kGeneratorHalfLength * kAxis);
  if (other_foot.norm() < kMachineEps) return;  // OpenSim projects on a zero direction
  const Vec3 hit_foot = onAxis(hit);
  if ((hit_foot - other_foot).squaredNorm() < (own_foot - other_foot).squaredNorm()) t = hit;
}

/// Point at fraction f of OpenSim's helix from t1: t1 turned by sense * f * angle about z
/// and raised by f * dz.
/// The turn of helixPoint (cos and sin of angle * f), kept while angle and f stay.
struct HelixTurn {
  double c = 1, s = 0;
  void set(double angle, double f) {
    c = std::cos(angle * f);
    s = std::sin(angle * f);
  }
};

Vec3 helixPoint(const Vec3& t1, const HelixTurn& turn, double dz, double f) {
  const double c = turn.c, s = turn.s;
  return Vec3(c * t1.x() - s * t1.y(), s * t1.x() + c * t1.y(), t1.z() + f * dz);
}

/// OpenSim's tangency test |acos(a_z / |a|) - acos(b_z / |b|)| <= 0.1 degree (the polar
/// angles from z of a and b, each direction as unitOrZero gives it), decided without the
/// two arc cosines where that is safe. With h^2 = x^2 + y^2 and n^2 = |v|^2, the polar
/// angles have sin = h / n and cos = z / n, so sin^2(polar_a - polar_b) =
/// (h_a^2 b_z^2 + a_z^2 h_b^2 - 2 a_z b_z h_a h_b) / (n_a^2 n_b^2) and cos(...) =
/// (a_z b_z + h_a h_b) / (n_a n_b), with a single square root (h_a h_b). Where that sine
/// is farther from sin(0.1 degree) than a margin that bounds the rounding of both ways of
/// computing the difference (the cancellation in the sum above; the arc cosine of a
/// rounded a_z / |a| errs by about eps n / h), the answer is that of the arc cosines;
/// within the margin (and for near-zero or near-vertical vectors) the arc cosines decide
/// as before, so the result is the same in every case.
bool polarAnglesWithinTolerance(const Vec3& a, const Vec3& b) {
  const double ha2 = a.x() * a.x() + a.y() * a.y(), hb2 = b.x() * b.x() + b.y() * b.y();
  const double na2 = ha2 + a.z() * a.z(), nb2 = hb2 + b.z() * b.z();
  constexpr double kSmall = 1e-100;  // squared norms far from under- and overflow below
  if (na2 > kSmall && nb2 > kSmall && na2 < 1.0 / kSmall && nb2 < 1.0 / kSmall && ha2 > 1e-12 * na2 &&
      hb2 > 1e-12 * nb2) {
    const double hh = std::sqrt(ha2 * hb2), zz = a.z() * b.z();
    const double cosine = zz + hh;                               // times n_a n_b
    if (cosine <= 0.0 || cosine * cosine < 0.25 * (na2 * nb2)) return false;  // more than 60 degrees apart
    const double scale = 1.0 / (na2 * nb2);
    const double sine2 = (ha2 * (b.z() * b.z()) + (a.z() * a.z()) * hb2 - 2.0 * zz * hh) * scale;
    // |error| of sine2: 32 eps (the sum) + 2 sin(tol) x the arc cosines' error in the angle
    const double angle_error = 1e-14 + 8.0 * kMachineEps * (na2 / ha2 + nb2 / hb2);
    static const double threshold = std::sin(kTangencyTolerance);
    const double margin = 1e-13 + 32.0 * kMachineEps + 2.0 * (threshold + angle_error) * angle_error;
    if (sine2 < threshold * threshold - margin) return true;
    if (sine2 > threshold * threshold + margin) return false;
  }
  const double polar_a = std::acos(unitOrZero(a).z());
  const double polar_b = std::acos(unitOrZero(b).z());
  return std::abs(polar_a - polar_b) <= kTangencyTolerance;
}

/// OpenSim's _adjust_tangent_point: when the straight part p -> t and the helix chord
/// t -> w leave t at polar angles (from z) more than the tolerance apart, move t along its
/// generator 1.5 times towards the point of the generator nearest the line p -> w.
bool refineTangent(const Vec3& p, Vec3& t, const Vec3& w) {
  if (polarAnglesWithinTolerance(t - p, w - t)) return false;
  const Vec3 d = unitOrZero(w - p);
  const double sin_sq = d.x() * d.x() + d.y() * d.y();
  if (sin_sq <= kParallelSinSq || std::abs(w.z() - p.z()) < kMachineEps) return false;
  // Generator q + b z with q = (t_x, t_y, p_z): nearest to p + a d at b = -d_z (d . w0) /
  // (1 - d_z^2), w0 = p - q (horizontal).
  const Vec3 w0(p.x() - t.x(), p.y() - t.y(), 0.0);
  const double b = -d.z() * d.dot(w0) / sin_sq;
  t.z() += kRefinementOvershoot * (p.z() + b - t.z());
  return true;
}

/// Angle (rad, signed about +z) from t1's radial direction to t2's, made the long way
/// round when asked as OpenSim does (2 pi - angle, whatever the angle's sign).
double helixAngle(const Vec3& t1, const Vec3& t2, bool long_wrap) {
  const double turn = std::atan2(t1.x() * t2.y() - t1.y() * t2.x(),  // (u x v) . z
                                 t1.x() * t2.x() + t1.y() * t2.y());
  return long_wrap ? 2.0 * kPi - turn : turn;
}

/// The helix from t1 to t2 (OpenSim _make_spiral_path): its length is that of the
/// unrolled helix, the hypotenuse of (r * angle, dz). With `refine`, repeats OpenSim's
/// tangency refinement at its first helix sample (0.002 m steps) from both ends.
double helixLength(const Vec3& p1, const Vec3& p2, double r, bool long_wrap, bool refine,
                   Vec3& t1, Vec3& t2) {
  const double sense = long_wrap ? -1.0 : 1.0;
  // The refinement moves t1 and t2 along their generators only (refineTangent changes z
  // alone), so their x, y and with them the angle stay; the helix samples' turns change
  // only with the sample count. Both are computed once per value: the same numbers as
  // recomputing them at every restart, for a third of the cost.
  const double angle = helixAngle(t1, t2, long_wrap);
  const double arc = r * angle;
  int turn_samples = -1;
  HelixTurn turn_first, turn_last;
  for (int restarts = 0;; ++restarts) {
    const double dz = t2.z() - t1.z();
    const double length = std::sqrt(arc * arc + dz * dz);
    if (!refine || restarts >= kMaxRefinements) return length;
    const int samples = static_cast<int>(length / kSpiralStep);
    if (samples < 2) return length;  // OpenSim refines at its second sample only
    const double f = 1.0 / samples;
    if (samples != turn_samples) {
      turn_first.set(sense * angle, f);
      turn_last.set(sense * angle, 1.0 - f);
      turn_samples = samples;
    }
    const bool moved1 = refineTangent(p1, t1, helixPoint(t1, turn_first, dz, f));
    // OpenSim turns the already moved t1 with the angle and rise of before the move.
    const bool moved2 = refineTangent(p2, t2, helixPoint(t1, turn_last, dz, 1.0 - f));
    if (!moved1 && !moved2) return length;
  }
}

/// Quadrant gate for a constrained cylinder (OpenSim): with an end point on the allowed
/// side, the segment wraps only if it crosses the cylinder (mandatory) or its ends lie on
/// opposite sides with the segment's closest point to the axis on the forbidden side.
/// With both ends on the forbidden side it is sent round the allowed side.
WrapStatus constrainedStatus(const Vec3& p1, const Vec3& p2, const LineAxisClosest& c,
                             bool crosses, int k, int s) {
  if (signOf(p1[k]) != s && signOf(p2[k]) != s) return WrapStatus::Wrapped;
  if (crosses) return WrapStatus::MandatoryWrap;
  if (signOf(p1[k]) != signOf(p2[k]) && signOf(c.near[k]) != s) return WrapStatus::Wrapped;
  return WrapStatus::NoWrap;
}

}  // namespace

WrapGeometry wrapCylinderRefined(const Vec3& p1, const Vec3& p2, const WrapSurface& surface,
                                 bool refine_tangents) {
  WrapGeometry g;
  const double r = surface.dimensions[0], half_length = 0.5 * surface.dimensions[1];
  // An end point within the radius of the (infinite) axis: no wrap.
  if (p1.x() * p1.x() + p1.y() * p1.y() < r * r || p2.x() * p2.x() + p2.y() * p2.y() < r * r) {
    g.status = WrapStatus::InsideRadius;
    return g;
  }
  // Does the segment pass within r of the axis (lines' closest points, segment interior)?
  const LineAxisClosest near = closestToAxis(p1, p2);
  const bool crosses = near.near.x() * near.near.x() + near.near.y() * near.near.y() < r * r &&
                       near.s > 0.0 && near.s < 1.0;
  const int k = surface.quadrant_axis, s = surface.quadrant_sign;
  const bool constrained = k >= 0 && k <= 2 && s != 0;
  g.status = constrained ? constrainedStatus(p1, p2, near, crosses, k, s)
                         : (crosses ? WrapStatus::MandatoryWrap : WrapStatus::NoWrap);
  if (g.status == WrapStatus::NoWrap) return g;

  double rho1 = 0, rho2 = 0;
  const TangentPair q1 = circleTangents(p1, r, rho1), q2 = circleTangents(p2, r, rho2);
  const TangentChoice choice =
      constrained ? chooseConstrained(q1, q2, p1, p2, k, s) : chooseUnconstrained(q1, q2, p1, p2);
  g.t1 = choice.t1;
  g.t2 = choice.t2;

  // Slide both tangent points along their generators onto the plane (p1, p2, apex).
  const Vec3 apex = apexPoint(p1, p2, rho1, rho2, r, choice.far_side);
  const Vec3 normal = unitOrZero((p1 - apex).cross(p2 - apex));
  const double offset = -p1.dot(normal);
  slideOntoPlane(g.t1, onAxis(p1), onAxis(p2), normal, offset);
  slideOntoPlane(g.t2, onAxis(p2), onAxis(p1), normal, offset);

  // Both tangent points beyond the ends of the finite cylinder: no wrap.
  const auto beyond = [half_length](const Vec3& t) { return t.z() < -half_length || t.z() > half_length; };
  if (beyond(g.t1) && beyond(g.t2)) {
    g = WrapGeometry();
    return g;
  }
  g.arc_length = helixLength(p1, p2, r, choice.long_wrap, refine_tangents, g.t1, g.t2);
  setWrapEndDirections(p1, p2, g);
  return g;
}

WrapGeometry wrapCylinder(const Vec3& p1, const Vec3& p2, const WrapSurface& surface) {
  return wrapCylinderRefined(p1, p2, surface, surface.refine_tangents);
}

}  // namespace myospace
