/// @file skeleton_build.cpp
/// Builds the Simbody system of a Model: bodies, mobilizers, constraints, locks, gravity.
///
/// Joints map to Simbody mobilizers with the joint frames F (on the parent) and M (on the
/// child) as the mobilizer's inboard and outboard frames: weld -> Weld, pin -> Pin (about
/// z), slider -> Slider (along x), universal -> Universal, ball -> Ball (quaternion),
/// planar -> Planar, free -> Free, ellipsoid -> Ellipsoid (quaternion, as ball; M's
/// origin at D R_FM z on the ellipsoid D = diag(radii) in F), custom -> SpatialTransformMobilizer, a
/// MobilizedBody::Custom (OpenSim CustomJoint: the six spatial axes rotation1..3,
/// translation1..3; the joint's coordinates are its mobilities in Joint::coordinates
/// order; see spatial_transform_mobilizer.h for why not Simbody's FunctionBased),
/// scapulothoracic -> ScapulothoracicMobilizer, a MobilizedBody::Custom with the four
/// coordinates as its q = u (OpenSim's Ellipsoid + Pin + Weld chain in one mobilizer).
/// Couplers are Constraint::CoordinateCoupler with
/// c = q_dependent - f(q_independent) (OpenSim CoordinateCouplerConstraint), welds
/// Constraint::Weld, points Constraint::Ball, points on lines Constraint::PointOnLine,
/// constant distances Constraint::Rod. Passive force elements: passive_forces.cpp. A locked coordinate is held at its default
/// value by Constraint::PrescribedMotion (as OpenSim locks coordinates); a locked ball or
/// free rotation (all three together) by Constraint::ConstantOrientation of M relative to
/// F at the default rotation. A clamped
/// coordinate's range is not enforced in dynamics (as in OpenSim, where clamping limits
/// what a user or an assembly sets, not what the dynamics does).

#include <array>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "common/error.h"
#include "skeleton/simbody_function.h"
#include "skeleton/scapulothoracic_mobilizer.h"
#include "skeleton/spatial_transform_mobilizer.h"
#include "skeleton/skeleton_impl.h"

namespace myospace {

namespace {

SimTK::Vec3 toSimTK(const Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

std::string elementName(const char* kind, const std::string& name) {
  return std::string("<") + kind + " name=\"" + name + "\">";
}

FrameOffset frame(const Vec3& position, const Vec3& orientation) {
  FrameOffset offset;
  offset.position = position;
  offset.orientation = orientation;
  return offset;
}

/// A frame's transform in its body: position, body-fixed X-Y-Z rotation.
SimTK::Transform toTransform(const FrameOffset& frame) {
  const Vec3& o = frame.orientation;
  return SimTK::Transform(SimTK::Rotation(SimTK::BodyRotationSequence, o[0], SimTK::XAxis, o[1],
                                          SimTK::YAxis, o[2], SimTK::ZAxis),
                          toSimTK(frame.position));
}

// OpenSim's fallback for an inertia SimTK::Inertia rejects: diag = |(Ixx, Iyy, Izz)| / sqrt(3)
Eigen::Matrix3d fallbackSphere(const Body& body) {
  return body.inertia_moments.norm() / std::sqrt(3.0) * Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d inertiaMatrix(const Vec3& m, const Vec3& p) {
  Eigen::Matrix3d inertia;
  inertia << m[0], p[0], p[1], p[0], m[1], p[2], p[1], p[2], m[2];
  return inertia;
}

/// Mass properties about the body origin from a central inertia (kg m^2, body axes).
SimTK::MassProperties toMassProperties(const Body& body, const Eigen::Matrix3d& I) {
  const SimTK::Vec3 com = toSimTK(body.mass_center);
  try {
    const SimTK::Inertia central(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)), SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)));
    // parallel axis theorem: I_o = I_c + m (|c|^2 1 - c c^T), c = origin from the COM
    return SimTK::MassProperties(body.mass, com, central.shiftFromMassCenter(-com, body.mass));
  } catch (const std::exception& e) {
    throw InputError(body.source, elementName("body", body.name),
                     std::string("inertia is not physical: ") + e.what());
  }
}

/// The q and u index of coordinate k within its mobilizer (-1 q: quaternion rotation).
void mobilizerSlot(JointKind kind, int k, int& mobilizer_q, int& mobilizer_u) {
  mobilizer_u = k;
  if (kind == JointKind::Ball || kind == JointKind::Ellipsoid) {
    mobilizer_q = -1;
  } else if (kind == JointKind::Free) {
    mobilizer_q = k < 3 ? -1 : k + 1;  // quaternion (4 q), then x, y, z
  } else {
    mobilizer_q = k;
  }
}

/// A custom joint's mobilizer: the six spatial axes as functions of the joint's
/// coordinates (its mobilities, in Joint::coordinates order).
SimTK::MobilizedBodyIndex addCustomMobilizer(SimTK::SimbodyMatterSubsystem& matter,
                                             const Joint& joint,
                                             SimTK::MobilizedBody& parent_mobod,
                                             const SimTK::Transform& X_PF,
                                             const SimTK::Body::Rigid& body_info,
                                             const SimTK::Transform& X_BM) {
  const std::string element = elementName("joint", joint.name);
  const int count = static_cast<int>(joint.coordinates.size());
  // the six spatial axes as functions of the joint's coordinates (its mobilities)
  std::array<SpatialTransformMobilizer::Axis, 6> axes;
  std::vector<bool> used(joint.coordinates.size(), false);
  for (int i = 0; i < 6; ++i) {
    const SpatialAxis& axis = joint.spatial[i];
    const double norm = axis.axis.norm();
    if (!(norm > 0) || !std::isfinite(norm))
      throw InputError(joint.source, element,
                       "spatial axis " + std::to_string(i + 1) + " has no direction");
    axes[i].direction = toSimTK(axis.axis / norm);
    axes[i].function = axis.function;
    if (axis.coordinate.empty()) continue;
    for (int c = 0; c < count; ++c)
      if (joint.coordinates[c].name == axis.coordinate) axes[i].mobility = c;
    if (axes[i].mobility < 0)
      throw InputError(joint.source, element,
                       "spatial axis " + std::to_string(i + 1) + " names coordinate \"" +
                           axis.coordinate + "\", which is not one of the joint's");
    used[axes[i].mobility] = true;
  }
  for (int c = 0; c < count; ++c)
    if (!used[c])
      throw InputError(joint.coordinates[c].source,
                       elementName("coordinate", joint.coordinates[c].name),
                       "no spatial axis of custom joint \"" + joint.name +
                           "\" uses it (its mass matrix column would vanish)");
  MYO_DEMAND(count >= 1 && count <= 6, "custom joint coordinate count not validated");
  auto* mobilizer = new SpatialTransformMobilizer(matter, count, axes);  // owned by Simbody
  const SimTK::MobilizedBodyIndex index =
      SimTK::MobilizedBody::Custom(parent_mobod, mobilizer, X_PF, body_info, X_BM)
          .getMobilizedBodyIndex();
  mobilizer->setMobilizedBodyIndex(index);
  return index;
}

/// A scapulothoracic joint's mobilizer (its coordinates in order are the mobilities).
SimTK::MobilizedBodyIndex addScapulothoracicMobilizer(SimTK::SimbodyMatterSubsystem& matter,
                                                      const Joint& joint,
                                                      SimTK::MobilizedBody& parent_mobod,
                                                      const SimTK::Transform& X_PF,
                                                      const SimTK::Body::Rigid& body_info,
                                                      const SimTK::Transform& X_BM) {
  const ScapulothoracicParameters& p = joint.scapulothoracic;
  auto* mobilizer = new ScapulothoracicMobilizer(  // owned by Simbody
      matter, toSimTK(p.ellipsoid_radii),
      SimTK::Vec2(p.winging_axis_origin[0], p.winging_axis_origin[1]), p.winging_axis_direction);
  const SimTK::MobilizedBodyIndex index =
      SimTK::MobilizedBody::Custom(parent_mobod, mobilizer, X_PF, body_info, X_BM)
          .getMobilizedBodyIndex();
  mobilizer->setMobilizedBodyIndex(index);
  return index;
}

}  // namespace

SkeletonSystem::SkeletonSystem(const Model& model_in, const std::vector<CoordinatePrescription>& prescriptions)
    : model(model_in), matter(system), forces(system), applied_forces(forces, matter) {
  const ModelData& data = model.data();
  SimTK::Force::Gravity(forces, matter, toSimTK(data.gravity));
  addMobilizers();
  addCoordinateSlots();
  addConstraints();
  addForceElements();
  addPrescriptions(prescriptions);
  realizeAndIndex();
  computeDefaults();
  carryRefusedInertias();
  setUpMass();
}

SimTK::MobilizedBodyIndex SkeletonSystem::addMobilizer(const Joint& joint,
                                                       SimTK::MobilizedBodyIndex parent,
                                                       const Body& body) {
  SimTK::MobilizedBody& parent_mobod = matter.updMobilizedBody(parent);
  Eigen::Matrix3d inertia = inertiaMatrix(body.inertia_moments, body.inertia_products);
  if (body.allow_nonphysical_inertia && !isSimbodyValidInertia(body.inertia_moments, body.inertia_products)) {
    // Simbody refuses this inertia; the model holds the body rigid to its parent (a weld or
    // every coordinate locked), so it is built with OpenSim's fallback sphere and
    // carryRefusedInertias() shares its mass properties out with the parent
    carried_bodies.push_back(model.findBodyIndex(body.name));
    inertia = fallbackSphere(body);
  }
  const SimTK::Body::Rigid body_info(toMassProperties(body, inertia));
  const SimTK::Transform X_PF = toTransform(joint.frame_in_parent);
  const SimTK::Transform X_BM = toTransform(joint.frame_in_child);
  SimTK::MobilizedBodyIndex index;
  switch (joint.kind) {
    case JointKind::Weld:
      index = SimTK::MobilizedBody::Weld(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Pin:
      index = SimTK::MobilizedBody::Pin(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Slider:
      index = SimTK::MobilizedBody::Slider(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Universal:
      index = SimTK::MobilizedBody::Universal(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Ball:
      index = SimTK::MobilizedBody::Ball(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Planar:
      index = SimTK::MobilizedBody::Planar(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Free:
      index = SimTK::MobilizedBody::Free(parent_mobod, X_PF, body_info, X_BM)
                  .getMobilizedBodyIndex();
      break;
    case JointKind::Custom:
      index = addCustomMobilizer(matter, joint, parent_mobod, X_PF, body_info, X_BM);
      break;
    case JointKind::Scapulothoracic:
      index = addScapulothoracicMobilizer(matter, joint, parent_mobod, X_PF, body_info, X_BM);
      break;
    case JointKind::Ellipsoid:
      // as OpenSim's EllipsoidJoint: R_FM from the quaternion; p_FM = D R_FM z (m),
      // D = diag(ellipsoid_radii), a point of the ellipsoid centred at F's origin
      index = SimTK::MobilizedBody::Ellipsoid(parent_mobod, X_PF, body_info, X_BM,
                                              toSimTK(joint.ellipsoid_radii))
                  .getMobilizedBodyIndex();
      break;
  }
  return index;
}

// Bodies and mobilizers, parent before child.
void SkeletonSystem::addMobilizers() {
  const ModelData& data = model.data();
  body_mobods.assign(data.bodies.size() + 1, SimTK::MobilizedBodyIndex());
  body_mobods[0] = SimTK::GroundIndex;
  for (int joint_index : model.jointTopologicalOrder()) {
    const Joint& joint = data.joints[joint_index];
    const std::string element = elementName("joint", joint.name);
    const int parent = model.findBodyIndex(joint.parent_body);
    const int child = model.findBodyIndex(joint.child_body);
    if (parent < 0 || child <= 0 || !body_mobods[parent].isValid() || body_mobods[child].isValid())
      throw InputError(joint.source, element,
                       "parent_body \"" + joint.parent_body + "\" / child_body \"" +
                           joint.child_body + "\" do not form a tree rooted at ground");
    const int expected = jointKindCoordinateCount(joint.kind);
    const int count = static_cast<int>(joint.coordinates.size());
    if (expected >= 0 && count != expected)
      throw InputError(joint.source, element,
                       std::string(jointKindName(joint.kind)) + " joint has " +
                           std::to_string(count) + " coordinates; must have " +
                           std::to_string(expected));
    body_mobods[child] = addMobilizer(joint, body_mobods[parent], data.bodies[child - 1]);
  }
  for (std::size_t b = 1; b < body_mobods.size(); ++b)
    if (!body_mobods[b].isValid())
      throw InputError(data.bodies[b - 1].source, elementName("body", data.bodies[b - 1].name),
                       "no joint connects this body to the tree");
}

// Coordinate slots (the q, u indices follow after realizeModel).
void SkeletonSystem::addCoordinateSlots() {
  const ModelData& data = model.data();
  for (int j = 0; j < static_cast<int>(data.joints.size()); ++j) {
    const Joint& joint = data.joints[j];
    for (int k = 0; k < static_cast<int>(joint.coordinates.size()); ++k) {
      CoordinateSlot slot;
      slot.joint = j;
      slot.index_in_joint = k;
      slot.mobod = body_mobods[model.findBodyIndex(joint.child_body)];
      mobilizerSlot(joint.kind, k, slot.mobilizer_q, slot.mobilizer_u);
      if (slot.mobilizer_q < 0) slot.rotation_axis = k;
      coordinates.push_back(slot);
    }
  }
  MYO_DEMAND(static_cast<int>(coordinates.size()) == model.numCoordinates(),
             "coordinate count differs from the model's");
}

// Couplers, welds, points and locks.
void SkeletonSystem::addConstraints() {
  const ModelData& data = model.data();
  auto scalarSlot = [&](const std::string& name, const SourceLocation& where,
                        const std::string& element) -> const CoordinateSlot& {
    const int c = model.findCoordinateIndex(name);
    if (c < 0) throw InputError(where, element, "unknown coordinate \"" + name + "\"");
    if (coordinates[c].mobilizer_q < 0)
      throw InputError(where, element,
                       "coordinate \"" + name +
                           "\" is a rotation of a ball, ellipsoid or free joint (a quaternion); only "
                           "scalar coordinates can be coupled or locked");
    return coordinates[c];
  };
  for (const CoordinateCouplerConstraint& coupler : data.couplers) {
    const std::string element = elementName("coordinate_coupler", coupler.name);
    const CoordinateSlot& independent = scalarSlot(coupler.independent, coupler.source, element);
    const CoordinateSlot& dependent = scalarSlot(coupler.dependent, coupler.source, element);
    const std::vector<SimTK::MobilizedBodyIndex> mobods{independent.mobod, dependent.mobod};
    const std::vector<SimTK::MobilizerQIndex> qs{SimTK::MobilizerQIndex(independent.mobilizer_q),
                                                 SimTK::MobilizerQIndex(dependent.mobilizer_q)};
    constraints.push_back(SimTK::Constraint::CoordinateCoupler(
        matter, new SimbodyCouplerFunction(coupler.function), mobods, qs));
  }
  for (const WeldConstraint& weld : data.welds) {
    SimTK::MobilizedBody& body1 = matter.updMobilizedBody(body_mobods[model.findBodyIndex(weld.body1)]);
    SimTK::MobilizedBody& body2 = matter.updMobilizedBody(body_mobods[model.findBodyIndex(weld.body2)]);
    constraints.push_back(
        SimTK::Constraint::Weld(body1, toTransform(weld.frame1), body2, toTransform(weld.frame2)));
  }
  for (const PointConstraint& point : data.points) {
    SimTK::MobilizedBody& body1 = matter.updMobilizedBody(body_mobods[model.findBodyIndex(point.body1)]);
    SimTK::MobilizedBody& body2 = matter.updMobilizedBody(body_mobods[model.findBodyIndex(point.body2)]);
    constraints.push_back(SimTK::Constraint::Ball(body1, toSimTK(point.point1), body2,
                                                  toSimTK(point.point2)));
  }
  // OpenSim PointOnLineConstraint (the direction normalised) and ConstantDistanceConstraint
  for (const PointOnLineConstraint& c : data.points_on_line) {
    SimTK::MobilizedBody& line = matter.updMobilizedBody(body_mobods[model.findBodyIndex(c.line_body)]);
    SimTK::MobilizedBody& follower = matter.updMobilizedBody(body_mobods[model.findBodyIndex(c.follower_body)]);
    constraints.push_back(SimTK::Constraint::PointOnLine(line, SimTK::UnitVec3(toSimTK(c.line_direction)),
                                                         toSimTK(c.point_on_line), follower,
                                                         toSimTK(c.point_on_follower)));
  }
  for (const ConstantDistanceConstraint& c : data.constant_distances) {
    SimTK::MobilizedBody& body1 = matter.updMobilizedBody(body_mobods[model.findBodyIndex(c.body1)]);
    SimTK::MobilizedBody& body2 = matter.updMobilizedBody(body_mobods[model.findBodyIndex(c.body2)]);
    constraints.push_back(
        SimTK::Constraint::Rod(body1, toSimTK(c.point1), body2, toSimTK(c.point2), c.distance));
  }
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const Coordinate& coordinate = model.coordinate(c);
    if (!coordinate.locked) continue;
    if (coordinates[c].mobilizer_q < 0) {
      // a ball, ellipsoid or free rotation is locked as a whole (the model checks all three agree):
      // F rotated by the default R_FM keeps the orientation of M
      if (coordinates[c].rotation_axis != 0) continue;
      const Joint& joint = data.joints[coordinates[c].joint];
      const Vec3 angles(joint.coordinates[0].default_value, joint.coordinates[1].default_value,
                        joint.coordinates[2].default_value);
      const SimTK::Rotation R_FM0 = toTransform(frame(Vec3::Zero(), angles)).R();
      SimTK::MobilizedBody& parent =
          matter.updMobilizedBody(body_mobods[model.findBodyIndex(joint.parent_body)]);
      SimTK::MobilizedBody& child = matter.updMobilizedBody(coordinates[c].mobod);
      constraints.push_back(SimTK::Constraint::ConstantOrientation(
          parent, toTransform(joint.frame_in_parent).R() * R_FM0, child,
          toTransform(joint.frame_in_child).R()));
      continue;
    }
    const CoordinateSlot& slot =
        scalarSlot(coordinate.name, coordinate.source, elementName("coordinate", coordinate.name));
    constraints.push_back(SimTK::Constraint::PrescribedMotion(
        matter, new SimTK::Function::Constant(coordinate.default_value, 1), slot.mobod,
        SimTK::MobilizerQIndex(slot.mobilizer_q)));
  }
}

namespace {

// q(t) = offset + amplitude sin(omega t + phase), for Constraint::PrescribedMotion
class OffsetSinusoid : public SimTK::Function {
 public:
  OffsetSinusoid(double offset, double amplitude, double omega, double phase)
      : m_offset(offset), m_amplitude(amplitude), m_omega(omega), m_phase(phase) {}
  SimTK::Real calcValue(const SimTK::Vector& x) const override {
    return m_offset + m_amplitude * std::sin(m_omega * x[0] + m_phase);
  }
  SimTK::Real calcDerivative(const SimTK::Array_<int>& order, const SimTK::Vector& x) const override {
    const double angle = m_omega * x[0] + m_phase;
    switch (order.size()) {
      case 1: return m_amplitude * m_omega * std::cos(angle);
      case 2: return -m_amplitude * m_omega * m_omega * std::sin(angle);
      case 3: return -m_amplitude * m_omega * m_omega * m_omega * std::cos(angle);
      default: return 0;
    }
  }
  int getArgumentSize() const override { return 1; }
  int getMaxDerivativeOrder() const override { return 3; }

 private:
  double m_offset, m_amplitude, m_omega, m_phase;
};

}  // namespace

void SkeletonSystem::addPrescriptions(const std::vector<CoordinatePrescription>& prescriptions) {
  for (const CoordinatePrescription& p : prescriptions) {
    MYO_DEMAND(p.coordinate >= 0 && p.coordinate < model.numCoordinates(), "prescription coordinate");
    const Coordinate& coordinate = model.coordinate(p.coordinate);
    const std::string element = elementName("prescribe", coordinate.name);
    if (coordinate.locked)
      throw InputError(p.source, element, "coordinate \"" + coordinate.name + "\" is locked; it cannot also be prescribed");
    for (const CoordinateCouplerConstraint& c : model.data().couplers)
      if (c.dependent == coordinate.name)
        throw InputError(p.source, element,
                         "coordinate \"" + coordinate.name + "\" is driven by coupler \"" + c.name + "\"");
    for (const CoordinatePrescription& other : prescriptions)
      if (&other != &p && other.coordinate == p.coordinate)
        throw InputError(p.source, element, "coordinate \"" + coordinate.name + "\" is prescribed twice");
    const CoordinateSlot& slot = coordinates[p.coordinate];
    if (slot.mobilizer_q < 0)
      throw InputError(p.source, element,
                       "coordinate \"" + coordinate.name + "\" is a rotation of a ball, ellipsoid or free joint; only "
                       "scalar coordinates can be prescribed");
    constraints.push_back(SimTK::Constraint::PrescribedMotion(
        matter, new OffsetSinusoid(p.offset, p.amplitude, 2 * kPi * p.frequency, p.phase), slot.mobod,
        SimTK::MobilizerQIndex(slot.mobilizer_q)));
  }
}

// Topology, the working state, the coordinates' q and u indices.
void SkeletonSystem::realizeAndIndex() {
  const ModelData& data = model.data();
  try {
    system.realizeTopology();
    state = system.getDefaultState();
    system.realize(state, SimTK::Stage::Instance);
  } catch (const std::exception& e) {
    throw InputError(data.source, elementName("model", data.name),
                     std::string("Simbody could not build the system: ") + e.what());
  }
  num_q = state.getNQ();
  num_u = state.getNU();
  for (CoordinateSlot& slot : coordinates) {
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(slot.mobod);
    const int first_q = mobod.getFirstQIndex(state);
    const int first_u = mobod.getFirstUIndex(state);
    slot.u_index = first_u + slot.mobilizer_u;
    if (slot.mobilizer_q >= 0) {
      slot.q_index = first_q + slot.mobilizer_q;
    } else {
      slot.quaternion_q_index = first_q;
      MYO_DEMAND(mobod.getNumQ(state) == 4 || mobod.getNumQ(state) == 7,
                 "ball/ellipsoid/free joint is not using quaternions");
    }
  }
  for (const SimTK::Constraint& constraint : constraints) {
    int mp = 0, mv = 0, ma = 0;
    constraint.getNumConstraintEquationsInUse(state, mp, mv, ma);
    num_constraint_equations += mp;
  }
}

// q and u from the coordinates' defaults.
void SkeletonSystem::computeDefaults() {
  const ModelData& data = model.data();
  default_q.resize(num_q);
  default_u.resize(num_u);
  for (int i = 0; i < num_q; ++i) default_q[i] = state.getQ()[i];
  for (int i = 0; i < num_u; ++i) default_u[i] = 0;
  for (int c = 0; c < model.numCoordinates(); ++c) {
    const CoordinateSlot& slot = coordinates[c];
    const Coordinate& coordinate = model.coordinate(c);
    default_u[slot.u_index] = coordinate.default_speed;
    if (slot.q_index >= 0) {
      default_q[slot.q_index] = coordinate.default_value;
    } else if (slot.rotation_axis == 0) {
      // the joint's three rotations (x, y, z body-fixed) as one quaternion, scalar first
      const Joint& joint = data.joints[slot.joint];
      const SimTK::Rotation R_FM(SimTK::BodyRotationSequence,
                                 joint.coordinates[slot.index_in_joint].default_value,
                                 SimTK::XAxis,
                                 joint.coordinates[slot.index_in_joint + 1].default_value,
                                 SimTK::YAxis,
                                 joint.coordinates[slot.index_in_joint + 2].default_value,
                                 SimTK::ZAxis);
      const SimTK::Quaternion quaternion = R_FM.convertRotationToQuaternion();
      for (int i = 0; i < 4; ++i) default_q[slot.quaternion_q_index + i] = quaternion[i];
    }
  }
}

namespace {

// mass properties in one body's frame: mass (kg), centre of mass (m), inertia about it (kg m^2)
struct MassPacket {
  double mass = 0;
  Vec3 com = Vec3::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

Eigen::Matrix3d parallelAxis(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

// the rigid union of two packets in one frame (parallel-axis theorem)
MassPacket combine(const MassPacket& a, const MassPacket& b) {
  MassPacket out;
  out.mass = a.mass + b.mass;
  out.com = out.mass > 0 ? Vec3((a.mass * a.com + b.mass * b.com) / out.mass) : a.com;
  out.inertia = a.inertia + parallelAxis(a.mass, a.com - out.com) + b.inertia + parallelAxis(b.mass, b.com - out.com);
  return out;
}

// Simbody's test with a margin of 1e-9 of the trace, so that Simbody's own shift of the
// inertia to the body origin and back cannot tip it over
bool passesSimbodyTest(const Eigen::Matrix3d& I) {
  const double margin = 1e-9 * std::abs(I.trace());
  return isSimbodyValidInertia(Vec3(I(0, 0), I(1, 1), I(2, 2)) - Vec3::Constant(margin),
                               Vec3(I(0, 1), I(0, 2), I(1, 2)));
}

std::string inertiaText(const Eigen::Matrix3d& I) {
  using detail::formatNumber;
  return "moments " + formatNumber(I(0, 0)) + " " + formatNumber(I(1, 1)) + " " + formatNumber(I(2, 2)) +
         ", products " + formatNumber(I(0, 1)) + " " + formatNumber(I(0, 2)) + " " + formatNumber(I(1, 2)) + " kg m^2";
}

}  // namespace

// A body whose inertia Simbody refuses is held rigid to its parent (a weld or locked joint;
// Model checks it), so only the pair's total mass properties matter to the motion. The body
// keeps a share eps of its mass at its centre of mass with eps times the sphere of
// addMobilizer (a valid inertia), and its parent takes the rest: mass (1 - eps) m at the
// same centre of mass and inertia I - eps sphere, combined with the parent's own by the
// parallel-axis theorem at the default pose (where the locks hold the pair). The pair's
// mass, centre of mass and inertia are the file's, exactly, for any eps; eps is the largest
// of 1, 1/2, 1/5, 1/10, 1/100, 1/1000 for which the parent's sum passes Simbody's test (the
// moved mass adds its parallel-axis inertia to the parent's, which is what makes a small
// parent able to carry it). Where none does and the parent is itself rigid to its parent,
// the rest goes one body further up. A body rigid to ground does not move: its rest is
// dropped. Then the system is built again with the new mass properties. Everything that
// uses the model's masses (centre of mass, total mass) is unchanged.
void SkeletonSystem::carryRefusedInertias() {
  if (carried_bodies.empty()) return;
  const ModelData& data = model.data();
  SimTK::State pose = system.getDefaultState();
  for (int i = 0; i < num_q; ++i) pose.updQ()[i] = default_q[i];
  system.realize(pose, SimTK::Stage::Position);
  const std::size_t n = data.bodies.size() + 1;
  std::vector<int> parent_of(n, -1);
  std::vector<bool> rigid(n, false);
  for (const Joint& j : data.joints) {
    const int child = model.findBodyIndex(j.child_body);
    parent_of[child] = model.findBodyIndex(j.parent_body);
    bool locked = true;
    for (const Coordinate& c : j.coordinates) locked = locked && c.locked;
    rigid[child] = locked;
  }
  // a packet in body b's frame re-expressed in body a's (both at the default pose)
  auto toFrameOf = [&](int a, int b, const MassPacket& in_b) {
    const SimTK::Transform X = ~matter.getMobilizedBody(body_mobods[a]).getBodyTransform(pose) *
                               matter.getMobilizedBody(body_mobods[b]).getBodyTransform(pose);
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = X.R()[r][c];
    const Vec3 p(X.p()[0], X.p()[1], X.p()[2]);
    MassPacket out = in_b;
    out.com = p + R * in_b.com;
    out.inertia = R * in_b.inertia * R.transpose();
    return out;
  };
  // the mass properties each body gets in Simbody, starting from the file's
  std::vector<MassPacket> built(n);
  for (std::size_t b = 1; b < n; ++b) {
    const Body& body = data.bodies[b - 1];
    built[b] = MassPacket{body.mass, body.mass_center, inertiaMatrix(body.inertia_moments, body.inertia_products)};
  }
  std::vector<bool> changed(n, false);
  for (const int body : carried_bodies) {
    const Body& b = data.bodies[static_cast<std::size_t>(body) - 1];
    const MassPacket file = built[body];
    const Eigen::Matrix3d sphere = fallbackSphere(b);
    changed[body] = true;
    bool placed = false;
    for (int target = parent_of[body]; !placed;) {
      if (target == 0) {  // rigid to ground: nothing moves, the body keeps its sphere
        built[body] = MassPacket{file.mass, file.com, sphere};
        break;
      }
      for (double eps : {1.0, 0.5, 0.2, 0.1, 0.01, 0.001}) {
        const MassPacket rest{(1 - eps) * file.mass, file.com, file.inertia - eps * sphere};
        const MassPacket sum = combine(built[target], toFrameOf(target, body, rest));
        if (!passesSimbodyTest(sum.inertia)) continue;
        built[target] = sum;
        built[body] = MassPacket{eps * file.mass, file.com, eps * sphere};
        changed[target] = true;
        placed = true;
        break;
      }
      if (placed) break;
      if (!rigid[target]) {
        const Body& t = data.bodies[static_cast<std::size_t>(target) - 1];
        throw InputError(b.source, elementName("body", b.name),
                         "inertia " + inertiaText(file.inertia) + " fails Simbody's inertia test, and body \"" +
                             t.name + "\", which it is held rigid to, cannot carry the part Simbody refuses: its "
                             "sum fails the test too (" + inertiaText(built[target].inertia) +
                             " of its own) and its own joint moves");
      }
      target = parent_of[target];
    }
  }
  for (std::size_t b = 1; b < n; ++b) {
    if (!changed[b]) continue;
    Body as_built = data.bodies[b - 1];
    as_built.mass = built[b].mass;
    as_built.mass_center = built[b].com;
    matter.updMobilizedBody(body_mobods[b]).setDefaultMassProperties(toMassProperties(as_built, built[b].inertia));
  }
  num_constraint_equations = 0;
  realizeAndIndex();
  computeDefaults();
}

// Mass distribution.
void SkeletonSystem::setUpMass() {
  const ModelData& data = model.data();
  for (std::size_t b = 0; b < data.bodies.size(); ++b) {
    if (data.bodies[b].mass <= 0) continue;
    mass_bodies.push_back(body_mobods[b + 1]);
    mass_centers.push_back(toSimTK(data.bodies[b].mass_center));
    body_masses.push_back(data.bodies[b].mass);
    total_mass += data.bodies[b].mass;
  }
}

// A working state of the shared system: a copy of its default state, the applied forces
// zero, the scratch sized, q and u at the defaults.
Skeleton::Impl::Impl(std::shared_ptr<const SkeletonSystem> system_in)
    : shared(std::move(system_in)),
      model(shared->model),
      system(shared->system),
      matter(shared->matter),
      applied_forces(shared->applied_forces),
      passive_elements(shared->passive_elements),
      body_mobods(shared->body_mobods),
      coordinates(shared->coordinates),
      num_q(shared->num_q),
      num_u(shared->num_u),
      num_constraint_equations(shared->num_constraint_equations),
      default_q(shared->default_q),
      default_u(shared->default_u),
      mass_bodies(shared->mass_bodies),
      mass_centers(shared->mass_centers),
      body_masses(shared->body_masses),
      total_mass(shared->total_mass),
      state(shared->state) {
  const int num_bodies = matter.getNumBodies();
  mobility_scratch.resize(num_u);
  u_scratch.resize(num_u);
  body_scratch.resize(num_bodies);
  matrix_scratch.resize(num_u, num_u);
  mass_center_bias.resize(static_cast<int>(mass_bodies.size()));
  one_vec3.resize(1);
  one_spatial.resize(1);
  one_body.resize(1);
  one_station.resize(1);
  zero_u.resize(num_u);
  zero_u.setToZero();
  zero_body_forces.resize(num_bodies);
  zero_body_forces.setToZero();
  mobility_scratch.setToZero();
  body_scratch.setToZero();
  applied_forces.setAllMobilityForces(state, mobility_scratch);
  applied_forces.setAllBodyForces(state, body_scratch);
  SimTK::Vector& state_q = state.updQ();
  for (int i = 0; i < num_q; ++i) state_q[i] = default_q[i];
  SimTK::Vector& state_u = state.updU();
  for (int i = 0; i < num_u; ++i) state_u[i] = default_u[i];
  q = default_q;
  u = default_u;
}

}  // namespace myospace
