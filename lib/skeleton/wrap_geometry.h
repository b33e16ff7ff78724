#pragma once
/// @file wrap_geometry.h
/// The geometry of one muscle-path segment wrapping over one surface: one pure function
/// per surface kind. Inputs: the two path points p1, p2 that bound the segment and the
/// surface, all in the surface's own frame. Outputs: whether the segment wraps, the two
/// tangent points, the length of the path on the surface between them, and the unit
/// directions of the straight parts at both ends.
///
/// Surfaces and frames follow OpenSim 4.6 (WrapCylinder, WrapSphere, WrapEllipsoid,
/// WrapTorus): every surface is centred at its frame's origin; the cylinder's axis and
/// the torus's axis of symmetry are the frame's z axis; the ellipsoid's semi-axes lie
/// along x, y, z. The quadrant (axis and sign) restricts the side of the surface the
/// path may wrap over; quadrant_axis = -1 is "all".
///
/// The path p1 -> t1 -> (arc on the surface) -> t2 -> p2 has length
///   |t1 - p1| + arc_length + |p2 - t2|.
/// The tangent points are what the muscle Jacobian needs (muscle_path.h): they are taken
/// as points fixed on the surface's body, as OpenSim does for its force directions, so
/// that the moment arms follow from the same virtual-power argument as straight paths.
///
/// All functions are pure (no state, no history), allocate nothing, and are safe to call
/// from any thread.

#include "common/math.h"

namespace myospace {

/// OpenSim PathWrap method (used by ellipsoids; other kinds ignore it).
enum class WrapMethod { Hybrid, Midpoint, Axial };

/// OpenSim's wrap return codes, in its order.
enum class WrapStatus {
  NoWrap,         ///< the straight segment does not touch the (allowed side of the) surface
  InsideRadius,   ///< an end point lies inside the surface: no wrap
  Wrapped,        ///< the segment wraps (it passes the allowed side without crossing it)
  MandatoryWrap,  ///< the straight segment crosses the surface: it must wrap
};

/// What a wrap kind is, in its own frame (see the file comment). Dimensions, m:
/// cylinder (radius, length, 0); sphere (radius, 0, 0); ellipsoid (semi-axes a, b, c
/// along x, y, z); torus (inner radius, outer radius, 0) as OpenSim's WrapTorus.
struct WrapSurface {
  enum class Kind { Cylinder, Sphere, Ellipsoid, Torus };
  Kind kind = Kind::Cylinder;
  Vec3 dimensions = Vec3::Zero();
  int quadrant_axis = -1;  ///< 0, 1, 2 (x, y, z) or -1 (all)
  int quadrant_sign = 0;   ///< +1 or -1 with an axis, 0 for all
  WrapMethod method = WrapMethod::Hybrid;
  /// Cylinder and torus: slide the tangent points until the straight parts meet the
  /// helix within 0.1 degree (wrap_cylinder.h). OpenSim 4.6 does so only when the path
  /// has more than one wrap (its WrapResult::singleWrap is false); MusclePaths sets it so.
  bool refine_tangents = false;
};

/// The result of wrapping one segment. For NoWrap and InsideRadius only `status` is set
/// (the path stays the straight segment).
struct WrapGeometry {
  WrapStatus status = WrapStatus::NoWrap;
  Vec3 t1 = Vec3::Zero();  ///< tangent point nearest p1, m, surface frame
  Vec3 t2 = Vec3::Zero();  ///< tangent point nearest p2, m, surface frame
  double arc_length = 0;   ///< m, along the surface from t1 to t2
  Vec3 e1 = Vec3::Zero();  ///< unit (t1 - p1) / |t1 - p1| (0 when they coincide)
  Vec3 e2 = Vec3::Zero();  ///< unit (p2 - t2) / |p2 - t2| (0 when they coincide)

  bool wraps() const { return status == WrapStatus::Wrapped || status == WrapStatus::MandatoryWrap; }
};

/// One function per kind. p1, p2 in the surface frame, m.
WrapGeometry wrapCylinder(const Vec3& p1, const Vec3& p2, const WrapSurface& surface);
WrapGeometry wrapSphere(const Vec3& p1, const Vec3& p2, const WrapSurface& surface);
WrapGeometry wrapEllipsoid(const Vec3& p1, const Vec3& p2, const WrapSurface& surface);
WrapGeometry wrapTorus(const Vec3& p1, const Vec3& p2, const WrapSurface& surface);

/// Dispatches on surface.kind.
WrapGeometry calcWrap(const Vec3& p1, const Vec3& p2, const WrapSurface& surface);

/// Fills e1 and e2 of `g` from p1, p2 and its tangent points (shared by the kinds).
void setWrapEndDirections(const Vec3& p1, const Vec3& p2, WrapGeometry& g);

}  // namespace myospace
