#pragma once
/// @file wrap_cylinder.h
/// The cylinder wrap with OpenSim 4.6's optional tangent-point refinement made explicit
/// (OpenSim 4.6 WrapCylinder semantics).
///
/// OpenSim slides the tangent points along the cylinder's generators until the straight
/// parts meet the helix at an angle within 0.1 degree of it (WrapCylinder's
/// _adjust_tangent_point) only when the path has more than one wrap object (or a
/// visualizer is running); for a path with a single wrap object and no visualizer it
/// keeps the first tangent points. `refine_tangents` selects the first behaviour;
/// wrapCylinder() and wrapTorus() take it from WrapSurface::refine_tangents.

#include "skeleton/wrap_geometry.h"

namespace myospace {

/// wrapCylinder() with OpenSim's tangent refinement on (refine_tangents) or off.
WrapGeometry wrapCylinderRefined(const Vec3& p1, const Vec3& p2, const WrapSurface& surface,
                                 bool refine_tangents);

/// wrapTorus() with OpenSim's tangent refinement of its local cylinder on or off.
WrapGeometry wrapTorusRefined(const Vec3& p1, const Vec3& p2, const WrapSurface& surface,
                              bool refine_tangents);

}  // namespace myospace
