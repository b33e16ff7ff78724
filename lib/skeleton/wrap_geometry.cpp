/// @file wrap_geometry.cpp
/// Dispatch over the wrap surface kinds and the helpers they share (wrap_geometry.h).

#include "skeleton/wrap_geometry.h"

namespace myospace {

void setWrapEndDirections(const Vec3& p1, const Vec3& p2, WrapGeometry& g) {
  const Vec3 d1 = g.t1 - p1, d2 = p2 - g.t2;
  const double n1 = d1.norm(), n2 = d2.norm();
  g.e1 = n1 > 0 ? Vec3(d1 / n1) : Vec3::Zero();
  g.e2 = n2 > 0 ? Vec3(d2 / n2) : Vec3::Zero();
}

WrapGeometry calcWrap(const Vec3& p1, const Vec3& p2, const WrapSurface& surface) {
  switch (surface.kind) {
    case WrapSurface::Kind::Cylinder: return wrapCylinder(p1, p2, surface);
    case WrapSurface::Kind::Sphere: return wrapSphere(p1, p2, surface);
    case WrapSurface::Kind::Ellipsoid: return wrapEllipsoid(p1, p2, surface);
    case WrapSurface::Kind::Torus: return wrapTorus(p1, p2, surface);
  }
  return {};
}

}  // namespace myospace
