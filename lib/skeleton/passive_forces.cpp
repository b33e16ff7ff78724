/// @file passive_forces.cpp
/// The model's passive force elements (model/force_elements.h) as Simbody force elements,
/// wired as OpenSim 4.6 wires the classes they come from, so that they are evaluated in
/// every realization of the Dynamics stage (each right-hand side of the plant):
/// - coordinate limit forces (OpenSim CoordinateLimitForce): a Force::Custom computing
///   OpenSim's calcLimitForce (quintic SimTK::Function::Step stiffness transitions; the
///   damping scaled by the same transitions) and its computePotentialEnergy;
/// - coordinate springs (OpenSim SpringGeneralizedForce): a Force::Custom,
///   f = -k (q - q0) - c q_dot on the coordinate's mobility;
/// - point springs (OpenSim PointToPointSpring): Force::TwoPointLinearSpring;
/// - bushings (OpenSim 4 BushingForce): Force::LinearBushing between the two frames
///   (X-Y-Z body-fixed deflection angles, stiffness and damping ordered rotations first);
/// - contact (OpenSim HuntCrossleyForce): one contact set of a GeneralContactSubsystem per
///   element, the surfaces added with their frames in the body (X_BF X_FP) and their
///   materials, and a SimTK::HuntCrossleyForce on that set with the element's transition
///   velocity (OpenSim's HuntCrossleyForce::extendAddToSystem);
/// - coordinate expressions (OpenSim ExpressionBasedCoordinateForce): a Force::Custom,
///   f = expression(q, qdot) on the coordinate's mobility;
/// - point expressions (OpenSim ExpressionBasedPointToPointForce): a Force::Custom applying
///   F = expression(d, ddot) along the line between the points, pulling them together;
/// - smooth contact (OpenSim SmoothSphereHalfSpaceForce): SimTK::SmoothSphereHalfSpaceForce
///   with the sphere's centre and the half space's frame in their bodies (OpenSim's
///   extendAddToSystem). Like Hunt-Crossley contact it is not a passive element the
///   controller compensates.
/// The expressions are parsed here, once, when the Skeleton is built (the Model has
/// validated them).

#include <cmath>
#include <string>

#include "common/error.h"
#include "model/expression.h"
#include "skeleton/skeleton_impl.h"

namespace myospace {
namespace {

SimTK::Vec3 toSimTK(const Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

SimTK::Transform toTransform(const FrameOffset& frame) {
  const Vec3& o = frame.orientation;
  return SimTK::Transform(SimTK::Rotation(SimTK::BodyRotationSequence, o[0], SimTK::XAxis, o[1],
                                          SimTK::YAxis, o[2], SimTK::ZAxis),
                          toSimTK(frame.position));
}

// SimTK::Function::Step's quintic: 0 at x <= x0, 1 at x >= x1, 10s^3 - 15s^4 + 6s^5 between
double step01(double x, double x0, double x1) {
  if (x <= x0) return 0;
  if (x >= x1) return 1;
  return SimTK::stepUp((x - x0) / (x1 - x0));
}

/// OpenSim CoordinateLimitForce on one scalar mobility (q index = u index).
class CoordinateLimitImplementation : public SimTK::Force::Custom::Implementation {
 public:
  CoordinateLimitImplementation(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex mobod,
                                int q, int u, const CoordinateLimitForce& p)
      : m_matter(matter), m_mobod(mobod), m_q(q), m_u(u), m_p(p) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    const SimTK::MobilizedBody& mobod = m_matter.getMobilizedBody(m_mobod);
    const double q = mobod.getOneQ(state, m_q);
    const double qdot = mobod.getOneU(state, m_u);
    const CoordinateLimitForce& p = m_p;
    // OpenSim: _upStep = Step(0, K_up, q_up, q_up + dq), _loStep = Step(K_lo, 0, q_lo - dq, q_lo)
    const double k_up = p.upper_stiffness * step01(q, p.upper_limit, p.upper_limit + p.transition);
    const double k_lo = p.lower_stiffness * (1 - step01(q, p.lower_limit - p.transition, p.lower_limit));
    const double f_up = -k_up * (q - p.upper_limit);
    const double f_lo = k_lo * (p.lower_limit - q);
    const double f_damp = -p.damping * (k_up / p.upper_stiffness + k_lo / p.lower_stiffness) * qdot;
    mobod.applyOneMobilityForce(state, m_u, f_up + f_lo + f_damp, mobility_forces);
  }

  // OpenSim's computePotentialEnergy
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    const double q = m_matter.getMobilizedBody(m_mobod).getOneQ(state, m_q);
    const CoordinateLimitForce& p = m_p;
    double k = 0, delta = 0;
    if (q > p.upper_limit) {
      k = p.upper_stiffness;
      delta = q - p.upper_limit;
    } else if (q < p.lower_limit) {
      k = p.lower_stiffness;
      delta = p.lower_limit - q;
    } else {
      return 0;
    }
    const double trans = p.transition;
    if (delta >= trans) return k * ((-2.0 / 14.0) * trans * trans + 0.5 * delta * delta);
    const double x = delta / trans;
    return k * x * x * x * (2.0 - 2.5 * x + (6.0 / 7.0) * x * x) * (delta * delta);
  }

  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const SimTK::SimbodyMatterSubsystem& m_matter;
  SimTK::MobilizedBodyIndex m_mobod;
  int m_q, m_u;
  CoordinateLimitForce m_p;
};

/// OpenSim SpringGeneralizedForce on one scalar mobility.
class CoordinateSpringImplementation : public SimTK::Force::Custom::Implementation {
 public:
  CoordinateSpringImplementation(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex mobod,
                                 int q, int u, const CoordinateSpring& p)
      : m_matter(matter), m_mobod(mobod), m_q(q), m_u(u), m_p(p) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    const SimTK::MobilizedBody& mobod = m_matter.getMobilizedBody(m_mobod);
    const double q = mobod.getOneQ(state, m_q);
    const double qdot = mobod.getOneU(state, m_u);
    mobod.applyOneMobilityForce(state, m_u, -m_p.stiffness * (q - m_p.rest_value) - m_p.viscosity * qdot,
                                mobility_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    const double dq = m_matter.getMobilizedBody(m_mobod).getOneQ(state, m_q) - m_p.rest_value;
    return 0.5 * m_p.stiffness * dq * dq;
  }

  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const SimTK::SimbodyMatterSubsystem& m_matter;
  SimTK::MobilizedBodyIndex m_mobod;
  int m_q, m_u;
  CoordinateSpring m_p;
};

Expression parseValidated(const std::string& text, const std::vector<std::string>& variables,
                           const SourceLocation& where, const std::string& element) {
  try {
    return Expression::parse(text, variables);
  } catch (const ExpressionError& e) {
    throw InputError(where, element, std::string("expression ") + e.what());
  }
}

/// OpenSim ExpressionBasedCoordinateForce on one scalar mobility.
class CoordinateExpressionImplementation : public SimTK::Force::Custom::Implementation {
 public:
  CoordinateExpressionImplementation(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex mobod,
                                     int q, int u, Expression law)
      : m_matter(matter), m_mobod(mobod), m_q(q), m_u(u), m_law(std::move(law)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    const SimTK::MobilizedBody& mobod = m_matter.getMobilizedBody(m_mobod);
    const double q = mobod.getOneQ(state, m_q);      // rad or m
    const double qdot = mobod.getOneU(state, m_u);   // rad/s or m/s
    mobod.applyOneMobilityForce(state, m_u, m_law.evaluate({q, qdot}), mobility_forces);  // N m or N
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }  // as OpenSim: none
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const SimTK::SimbodyMatterSubsystem& m_matter;
  SimTK::MobilizedBodyIndex m_mobod;
  int m_q, m_u;
  Expression m_law;
};

/// OpenSim ExpressionBasedPointToPointForce between a station on each of two bodies.
class PointExpressionImplementation : public SimTK::Force::Custom::Implementation {
 public:
  PointExpressionImplementation(const SimTK::SimbodyMatterSubsystem& matter, SimTK::MobilizedBodyIndex body1,
                                const SimTK::Vec3& point1, SimTK::MobilizedBodyIndex body2, const SimTK::Vec3& point2,
                                Expression law)
      : m_matter(matter), m_body1(body1), m_body2(body2), m_point1(point1), m_point2(point2), m_law(std::move(law)) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const SimTK::MobilizedBody& b1 = m_matter.getMobilizedBody(m_body1);
    const SimTK::MobilizedBody& b2 = m_matter.getMobilizedBody(m_body2);
    const SimTK::Vec3 r = b2.findStationLocationInGround(state, m_point2) -
                          b1.findStationLocationInGround(state, m_point1);  // point1 to point2, m
    const double d = r.norm();                                              // m
    const SimTK::Vec3 v = b2.findStationVelocityInGround(state, m_point2) -
                          b1.findStationVelocityInGround(state, m_point1);  // m/s
    const double ddot = SimTK::dot(v, r) / d;                               // d' = v . r / d
    const double tension = m_law.evaluate({d, ddot});                       // N
    const SimTK::Vec3 f1 = (tension / d) * r;  // on body1, toward point2 when the tension is positive
    b1.applyForceToBodyPoint(state, m_point1, f1, body_forces);
    b2.applyForceToBodyPoint(state, m_point2, -f1, body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }  // as OpenSim: none
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const SimTK::SimbodyMatterSubsystem& m_matter;
  SimTK::MobilizedBodyIndex m_body1, m_body2;
  SimTK::Vec3 m_point1, m_point2;
  Expression m_law;
};

SimTK::ContactGeometry contactGeometry(const ContactSurface& s) {
  if (s.shape == ContactShape::Sphere) return SimTK::ContactGeometry::Sphere(s.radius);
  return SimTK::ContactGeometry::HalfSpace();
}

}  // namespace

void SkeletonSystem::addForceElements() {
  const ForceElements& f = model.data().forces;
  // the coordinate's mobilizer and its q, u index there (the Model checked it is scalar)
  auto slotOf = [&](const std::string& coordinate, const SourceLocation& where, const std::string& element)
      -> const CoordinateSlot& {
    const int c = model.findCoordinateIndex(coordinate);
    if (c < 0 || coordinates[c].mobilizer_q < 0)
      throw InputError(where, element, "coordinate \"" + coordinate + "\" is not a scalar coordinate");
    return coordinates[c];
  };
  auto mobod = [&](const std::string& body) -> SimTK::MobilizedBody& {
    return matter.updMobilizedBody(body_mobods[model.findBodyIndex(body)]);
  };
  for (const CoordinateLimitForce& c : f.coordinate_limits) {
    const CoordinateSlot& slot = slotOf(c.coordinate, c.source, "<coordinate_limit name=\"" + c.name + "\">");
    passive_elements.push_back(SimTK::Force::Custom(
        forces, new CoordinateLimitImplementation(matter, slot.mobod, slot.mobilizer_q, slot.mobilizer_u, c)));
  }
  for (const CoordinateSpring& c : f.coordinate_springs) {
    const CoordinateSlot& slot = slotOf(c.coordinate, c.source, "<coordinate_spring name=\"" + c.name + "\">");
    passive_elements.push_back(SimTK::Force::Custom(
        forces, new CoordinateSpringImplementation(matter, slot.mobod, slot.mobilizer_q, slot.mobilizer_u, c)));
  }
  for (const PointSpring& s : f.point_springs)
    passive_elements.push_back(SimTK::Force::TwoPointLinearSpring(
        forces, mobod(s.body1), toSimTK(s.point1), mobod(s.body2), toSimTK(s.point2), s.stiffness, s.rest_length));
  for (const Bushing& b : f.bushings) {
    const Vec3 &ks = b.rotational_stiffness, &kt = b.translational_stiffness;
    const Vec3 &cs = b.rotational_damping, &ct = b.translational_damping;
    passive_elements.push_back(SimTK::Force::LinearBushing(
        forces, mobod(b.body1), toTransform(b.frame1), mobod(b.body2), toTransform(b.frame2),
        SimTK::Vec6(ks[0], ks[1], ks[2], kt[0], kt[1], kt[2]), SimTK::Vec6(cs[0], cs[1], cs[2], ct[0], ct[1], ct[2])));
  }
  for (const CoordinateExpression& c : f.coordinate_expressions) {
    const std::string element = "<coordinate_expression name=\"" + c.name + "\">";
    const CoordinateSlot& slot = slotOf(c.coordinate, c.source, element);
    passive_elements.push_back(SimTK::Force::Custom(
        forces, new CoordinateExpressionImplementation(matter, slot.mobod, slot.mobilizer_q, slot.mobilizer_u,
                                                       parseValidated(c.expression, {"q", "qdot"}, c.source, element))));
  }
  for (const PointExpression& p : f.point_expressions) {
    const std::string element = "<point_expression name=\"" + p.name + "\">";
    passive_elements.push_back(SimTK::Force::Custom(
        forces, new PointExpressionImplementation(matter, mobod(p.body1).getMobilizedBodyIndex(), toSimTK(p.point1),
                                                  mobod(p.body2).getMobilizedBodyIndex(), toSimTK(p.point2),
                                                  parseValidated(p.expression, {"d", "ddot"}, p.source, element))));
  }
  // as OpenSim's SmoothSphereHalfSpaceForce::extendAddToSystem; contact: not a passive element
  for (const SmoothContact& c : f.smooth_contacts) {
    SimTK::SmoothSphereHalfSpaceForce force(forces);
    force.setStiffness(c.stiffness);
    force.setDissipation(c.dissipation);
    force.setStaticFriction(c.static_friction);
    force.setDynamicFriction(c.dynamic_friction);
    force.setViscousFriction(c.viscous_friction);
    force.setTransitionVelocity(c.transition_velocity);
    force.setConstantContactForce(c.constant_contact_force);
    force.setHertzSmoothing(c.hertz_smoothing);
    force.setHuntCrossleySmoothing(c.hunt_crossley_smoothing);
    force.setContactSphereBody(mobod(c.sphere.body));
    force.setContactSphereLocationInBody(toSimTK(c.sphere.frame.position));  // the centre; orientation unused
    force.setContactSphereRadius(c.sphere.radius);
    force.setContactHalfSpaceBody(mobod(c.half_space.body));
    force.setContactHalfSpaceFrame(toTransform(c.half_space.frame));  // x > 0 of this frame is inside
  }
  if (f.contacts.empty()) return;
  // as OpenSim's Model: one GeneralContactSubsystem, a contact set and a HuntCrossleyForce
  // per element (the force keeps a reference to this handle: it is a member of Impl)
  this->contacts = std::make_unique<SimTK::GeneralContactSubsystem>(system);
  SimTK::GeneralContactSubsystem& contacts = *this->contacts;
  for (const ContactForce& c : f.contacts) {
    const SimTK::ContactSetIndex set = contacts.createContactSet();
    SimTK::HuntCrossleyForce force(forces, contacts, set);
    force.setTransitionVelocity(c.transition_velocity);
    for (const ContactSurface& s : c.surfaces) {
      contacts.addBody(set, mobod(s.body), contactGeometry(s), toTransform(s.frame));
      force.setBodyParameters(SimTK::ContactSurfaceIndex(contacts.getNumBodies(set) - 1), s.stiffness,
                              s.dissipation, s.static_friction, s.dynamic_friction, s.viscous_friction);
    }
  }
}

}  // namespace myospace
