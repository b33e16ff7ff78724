// Test helper: models for the muscle path tests (see path_test_models.h).

#include "skeleton/path_test_models.h"

#include <string>

namespace myospace::test {
namespace {

Body makeBody(const std::string& name, const Vec3& com) {
  Body b;
  b.name = name;
  b.mass = 1.5;
  b.mass_center = com;
  b.inertia_moments = Vec3(0.02, 0.01, 0.02);
  return b;
}

Coordinate makeCoordinate(const std::string& name, double value, MotionType motion = MotionType::Rotational) {
  Coordinate c;
  c.name = name;
  c.motion = motion;
  c.default_value = value;
  c.range_min = -3;
  c.range_max = 3;
  return c;
}

Joint makeJoint(const std::string& name, JointKind kind, const std::string& parent, const std::string& child,
                const Vec3& position, const Vec3& orientation) {
  Joint j;
  j.name = name;
  j.kind = kind;
  j.parent_body = parent;
  j.child_body = child;
  j.frame_in_parent.position = position;
  j.frame_in_parent.orientation = orientation;
  return j;
}

PathPoint fixedPoint(const std::string& name, const std::string& body, const Vec3& location) {
  PathPoint p;
  p.name = name;
  p.body = body;
  p.kind = PathPointKind::Fixed;
  p.location = location;
  return p;
}

PathPoint viaPoint(const std::string& name, const std::string& body, const Vec3& location,
                   const std::string& coordinate, double lo, double hi) {
  PathPoint p = fixedPoint(name, body, location);
  p.kind = PathPointKind::Via;
  p.coordinate = coordinate;
  p.range_min = lo;
  p.range_max = hi;
  return p;
}

Muscle makeMuscle(const std::string& name, PathInterpolation interpolation, std::vector<PathPoint> points) {
  Muscle m;
  m.name = name;
  m.path.interpolation = interpolation;
  m.path.points = std::move(points);
  return m;
}

}  // namespace

Model buildPathRigModel() {
  ModelData d;
  d.name = "path_rig";
  for (const char* n : {"link1", "link2", "link3", "link4", "link5", "branch"})
    d.bodies.push_back(makeBody(n, Vec3(0.01, -0.12, 0.005)));

  Joint j1 = makeJoint("j1", JointKind::Pin, "ground", "link1", Vec3(0.02, 0.01, -0.03), Vec3(0.3, -0.2, 0.1));
  j1.coordinates = {makeCoordinate("q1", 0.7)};
  Joint j2 = makeJoint("j2", JointKind::Universal, "link1", "link2", Vec3(0.01, -0.3, 0.02), Vec3(0.1, 0.2, 0));
  j2.frame_in_child.position = Vec3(0.0, 0.02, 0.0);
  j2.coordinates = {makeCoordinate("q2a", 0.3), makeCoordinate("q2b", -0.4)};
  Joint j3 = makeJoint("j3", JointKind::Slider, "link2", "link3", Vec3(0, -0.25, 0.02), Vec3(0, 0.3, 1.2));
  j3.coordinates = {makeCoordinate("s3", 0.12, MotionType::Translational)};
  Joint j4 = makeJoint("j4", JointKind::Ball, "link3", "link4", Vec3(0.0, -0.2, 0.0), Vec3(0, 0, 0.4));
  j4.coordinates = {makeCoordinate("b4x", 0.4), makeCoordinate("b4y", -0.3), makeCoordinate("b4z", 0.6)};
  Joint j5 = makeJoint("j5", JointKind::Custom, "link4", "link5", Vec3(0.01, -0.22, 0.01), Vec3(0, 0, 0));
  j5.coordinates = {makeCoordinate("k5", 0.5), makeCoordinate("k5b", -0.3)};
  j5.spatial[0] = {Vec3(0.2, 0.1, 0.97).normalized(), "k5", Function::linear(1.0, 0.0)};
  j5.spatial[1] = {Vec3::UnitX(), "k5b", Function::linear(1.0, 0.0)};
  j5.spatial[2] = {Vec3::UnitY(), "", Function::constant(0.0)};
  j5.spatial[3] = {Vec3::UnitX(), "k5",
                   Function::naturalCubicSpline({-3, -1, 0, 1, 3}, {-0.02, -0.005, 0, 0.01, 0.03})};
  j5.spatial[4] = {Vec3::UnitY(), "", Function::constant(-0.02)};
  j5.spatial[5] = {Vec3::UnitZ(), "", Function::constant(0.0)};
  Joint j6 = makeJoint("j6", JointKind::Pin, "link1", "branch", Vec3(0.05, -0.1, 0.05), Vec3(0.5, 0, 0));
  j6.coordinates = {makeCoordinate("qb", 0.9)};
  d.joints = {j1, j2, j3, j4, j5, j6};

  d.muscles.push_back(makeMuscle("straight2", PathInterpolation::Straight,
                                 {fixedPoint("o", "ground", Vec3(0.05, 0.02, 0.03)),
                                  fixedPoint("m", "link1", Vec3(0.03, -0.1, 0.04)),
                                  fixedPoint("i", "link2", Vec3(0.02, -0.05, 0.03))}));
  d.muscles.push_back(makeMuscle("via", PathInterpolation::Straight,
                                 {fixedPoint("o", "link1", Vec3(-0.03, -0.15, 0.02)),
                                  viaPoint("v", "link2", Vec3(-0.04, -0.1, 0.01), "q2a", -0.5, 0.8),
                                  fixedPoint("m", "link3", Vec3(-0.02, -0.05, 0.03)),
                                  fixedPoint("i", "link4", Vec3(0.01, -0.06, -0.02))}));
  d.muscles.push_back(makeMuscle("spline", PathInterpolation::CatmullRom,
                                 {fixedPoint("o", "ground", Vec3(-0.04, 0.03, 0.02)),
                                  fixedPoint("a", "link1", Vec3(0.04, -0.2, 0.03)),
                                  viaPoint("v", "link2", Vec3(0.05, -0.1, -0.02), "q1", 0.0, 1.5),
                                  fixedPoint("b", "link3", Vec3(0.03, -0.1, 0.02)),
                                  fixedPoint("i", "link5", Vec3(0.02, -0.03, 0.01))}));
  PathPoint moving = fixedPoint("mv", "link2", Vec3(0.0, -0.12, 0.0));
  moving.kind = PathPointKind::Moving;
  moving.moving_coordinate = {"q1", "", "s3"};
  moving.moving_function[0] = Function::naturalCubicSpline({-3, -1, 0, 1, 3}, {0.02, 0.03, 0.035, 0.05, 0.04});
  moving.moving_function[2] = Function::linear(0.2, 0.01);
  d.muscles.push_back(makeMuscle("moving", PathInterpolation::Straight,
                                 {fixedPoint("o", "link1", Vec3(0.04, -0.05, -0.01)), moving,
                                  fixedPoint("i", "link4", Vec3(0.03, -0.02, 0.02))}));
  PathPoint moving2 = fixedPoint("mv", "link3", Vec3(0.03, 0.0, 0.02));
  moving2.kind = PathPointKind::Moving;
  moving2.moving_coordinate = {"", "k5", ""};
  moving2.moving_function[1] = Function::polynomial({0.01, -0.02, -0.08});
  d.muscles.push_back(makeMuscle("spline_moving", PathInterpolation::CatmullRom,
                                 {fixedPoint("o", "branch", Vec3(0.02, -0.1, 0.0)), moving2,
                                  fixedPoint("m", "link4", Vec3(-0.02, -0.1, 0.02)),
                                  fixedPoint("i", "link5", Vec3(0.0, -0.05, 0.03))}));
  d.muscles.push_back(makeMuscle("branch", PathInterpolation::Straight,
                                 {fixedPoint("o", "branch", Vec3(0.01, -0.15, 0.02)),
                                  fixedPoint("m", "link4", Vec3(0.02, -0.1, -0.03)),
                                  fixedPoint("i", "link5", Vec3(-0.01, -0.04, 0.02))}));
  return Model(std::move(d));
}

Model buildChainModel(int links) {
  ModelData d;
  d.name = "chain";
  const Vec3 orientations[3] = {Vec3(0, 0, 0), Vec3(0, kPi / 2, 0), Vec3(-kPi / 2, 0, 0)};  // z, x, y axes
  for (int k = 0; k < links; ++k) {
    const std::string name = "link" + std::to_string(k);
    d.bodies.push_back(makeBody(name, Vec3(0, -0.1, 0)));
    Joint j = makeJoint("joint" + std::to_string(k), JointKind::Pin, k == 0 ? "ground" : "link" + std::to_string(k - 1),
                        name, k == 0 ? Vec3::Zero() : Vec3(0, -0.2, 0), orientations[k % 3]);
    j.frame_in_child.orientation = orientations[k % 3];
    j.coordinates = {makeCoordinate("q" + std::to_string(k), 0.1 + 0.02 * k)};
    d.joints.push_back(j);
  }
  auto body = [](int k) { return k < 0 ? std::string("ground") : "link" + std::to_string(k); };
  for (int k = -1; k + 1 < links; ++k) {
    const std::string tag = std::to_string(k + 1);
    d.muscles.push_back(makeMuscle("one" + tag, PathInterpolation::Straight,
                                   {fixedPoint("o", body(k), Vec3(0.03, -0.15, 0.01)),
                                    fixedPoint("i", body(k + 1), Vec3(0.03, -0.05, 0.01))}));
    if (k + 2 < links)
      d.muscles.push_back(makeMuscle("two" + tag, PathInterpolation::Straight,
                                     {fixedPoint("o", body(k), Vec3(-0.03, -0.12, 0.02)),
                                      viaPoint("v", body(k + 1), Vec3(-0.035, -0.1, 0.02), "q" + std::to_string(k + 1), -1, 2),
                                      fixedPoint("i", body(k + 2), Vec3(-0.03, -0.06, 0.02))}));
    if (k + 3 < links)
      d.muscles.push_back(makeMuscle("three" + tag, PathInterpolation::CatmullRom,
                                     {fixedPoint("o", body(k), Vec3(0.02, -0.1, -0.03)),
                                      fixedPoint("a", body(k + 1), Vec3(0.025, -0.1, -0.03)),
                                      fixedPoint("b", body(k + 2), Vec3(0.025, -0.1, -0.03)),
                                      fixedPoint("i", body(k + 3), Vec3(0.02, -0.05, -0.03))}));
  }
  return Model(std::move(d));
}

}  // namespace myospace::test
