// Test helper: models for the control tests (see control_test_models.h).

#include "control/control_test_models.h"

#include <string>

namespace myospace::test {
namespace {

Body makeBody(const std::string& name, double mass, const Vec3& com, const Vec3& inertia) {
  Body b;
  b.name = name;
  b.mass = mass;
  b.mass_center = com;
  b.inertia_moments = inertia;
  return b;
}

Coordinate makeCoordinate(const std::string& name, double value) {
  Coordinate c;
  c.name = name;
  c.default_value = value;
  c.range_min = -3;
  c.range_max = 3;
  return c;
}

Joint makeJoint(const std::string& name, JointKind kind, const std::string& parent,
                const std::string& child, const Vec3& position_in_parent) {
  Joint j;
  j.name = name;
  j.kind = kind;
  j.parent_body = parent;
  j.child_body = child;
  j.frame_in_parent.position = position_in_parent;
  return j;
}

}  // namespace

Model buildControlPlanarChain(int links) {
  ModelData d;
  d.name = "planar_chain";
  std::string parent = "ground";
  double parent_length = 0;
  for (int i = 0; i < links; ++i) {
    const double length = 0.5 - 0.05 * i, mass = 3.0 - 0.5 * i;
    const std::string name = "link" + std::to_string(i + 1);
    d.bodies.push_back(makeBody(name, mass, Vec3(0.5 * length, 0, 0),
                                Vec3(0.01, mass * length * length / 12, mass * length * length / 12)));
    Joint j = makeJoint("j" + std::to_string(i + 1), JointKind::Pin, parent, name,
                        Vec3(parent_length, 0, 0));
    j.coordinates = {makeCoordinate("q" + std::to_string(i + 1), 0.3 - 0.2 * i)};
    d.joints.push_back(j);
    if (i == 0) d.stations.push_back({"mid", name, Vec3(length, 0, 0), {}});
    if (i == links - 1) d.stations.push_back({"tip", name, Vec3(length, 0, 0), {}});
    parent = name;
    parent_length = length;
  }
  return Model(d);
}

Model buildControlSpatialArm() {
  ModelData d;
  d.name = "spatial_arm";
  d.bodies.push_back(makeBody("upper", 2.0, Vec3(0, -0.15, 0), Vec3(0.015, 0.004, 0.015)));
  d.bodies.push_back(makeBody("fore", 1.2, Vec3(0, -0.12, 0), Vec3(0.007, 0.002, 0.007)));
  d.bodies.push_back(makeBody("hand", 0.4, Vec3(0, -0.05, 0.01), Vec3(0.001, 0.0005, 0.001)));
  Joint shoulder = makeJoint("shoulder", JointKind::Ball, "ground", "upper", Vec3(0, 1.4, 0));
  shoulder.coordinates = {makeCoordinate("sx", 0.2), makeCoordinate("sy", -0.3),
                          makeCoordinate("sz", 0.4)};
  Joint elbow = makeJoint("elbow", JointKind::Pin, "upper", "fore", Vec3(0, -0.3, 0));
  elbow.coordinates = {makeCoordinate("elbow_flexion", 0.8)};
  Joint wrist = makeJoint("wrist", JointKind::Universal, "fore", "hand", Vec3(0, -0.25, 0));
  wrist.coordinates = {makeCoordinate("wrist_x", 0.1), makeCoordinate("wrist_y", -0.2)};
  d.joints = {shoulder, elbow, wrist};
  d.stations.push_back({"hand_tip", "hand", Vec3(0.01, -0.1, 0.02), {}});
  return Model(d);
}

void setRandomState(Skeleton& skeleton, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorX q = skeleton.defaultQ(), u(skeleton.nu());
  for (int i = 0; i < q.size(); ++i) q(i) += 0.8 * unit(rng);
  for (int i = 0; i < u.size(); ++i) u(i) = unit(rng);
  skeleton.setState(q, u);
  skeleton.project(1e-12);  // normalises quaternions
}

}  // namespace myospace::test
