// Tests of wrapped muscle paths (muscle_path.h, "Wrapping"): the wrap loop over a path's
// segments and wraps (range, order, inactive surfaces), the length through tangent points
// against closed forms, the muscle Jacobian with the tangent points fixed on the surface's
// body against central differences of the length (exact for the cylinder and the sphere,
// whose wrapped paths are geodesics), l_dot = L u, and allocation-free updates.

#include <cmath>
#include <string>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "support/allocation_counter.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// A planar pulley: `arm` turns about the ground z axis through the origin; a cylinder of
// radius r = 0.02 m (axis z) sits on ground at the origin. `over` runs from (0, 0.25, 0) on
// ground to (0, -0.2, 0) on the arm, on the +x side of the cylinder; `ranged` has the same
// ends plus a via-free middle point and a wrap restricted to its last segment; `sphere3d`
// crosses three joints and wraps a sphere fixed on the middle link (its wrench is the
// tangent points' on that body).
const char* kPulleyModel = R"(<?xml version="1.0"?>
<myospace_model version="1" name="pulley">
  <bodies>
    <body name="arm" mass="1" mass_center="0 -0.1 0" inertia="0.01 0.01 0.01"/>
    <body name="link1" mass="1" mass_center="0 -0.1 0" inertia="0.01 0.01 0.01"/>
    <body name="link2" mass="1" mass_center="0 -0.1 0" inertia="0.01 0.01 0.01"/>
    <body name="link3" mass="1" mass_center="0 -0.1 0" inertia="0.01 0.01 0.01"/>
  </bodies>
  <joints>
    <joint name="turn" kind="pin" parent="ground" child="arm">
      <coordinate name="theta" range="-3 3"/>
    </joint>
    <joint name="j1" kind="pin" parent="ground" child="link1">
      <frame_in_parent position="1 0 0"/>
      <coordinate name="q1" default_value="0.2" range="-3 3"/>
    </joint>
    <joint name="j2" kind="pin" parent="link1" child="link2">
      <frame_in_parent position="0 -0.2 0" orientation="0 1.5707963267948966 0"/>
      <coordinate name="q2" default_value="-0.3" range="-3 3"/>
    </joint>
    <joint name="j3" kind="pin" parent="link2" child="link3">
      <frame_in_parent position="0 -0.2 0" orientation="1.5707963267948966 0 0"/>
      <coordinate name="q3" default_value="0.4" range="-3 3"/>
    </joint>
  </joints>
  <wrap_objects>
    <wrap_object name="pulley" body="ground" kind="cylinder" dimensions="0.02 0.1 0" quadrant="+x"/>
    <wrap_object name="ball" body="link2" kind="sphere" dimensions="0.03 0 0">
      <frame position="0.025 -0.04 -0.01"/>
    </wrap_object>
    <wrap_object name="off" body="ground" kind="cylinder" dimensions="0.02 0.1 0" active="false"/>
    <wrap_object name="left" body="ground" kind="cylinder" dimensions="0.01 0.1 0" quadrant="-y">
      <frame position="-0.05 -0.5 0"/>
    </wrap_object>
    <wrap_object name="right" body="ground" kind="cylinder" dimensions="0.01 0.1 0" quadrant="-y">
      <frame position="0.05 -0.5 0"/>
    </wrap_object>
  </wrap_objects>
  <muscles>
    <muscle name="over" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0 0.25 0"/>
        <fixed_point body="arm" location="0 -0.2 0"/>
        <wrap object="pulley"/>
      </path>
    </muscle>
    <muscle name="ranged" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0 0.25 0"/>
        <fixed_point body="ground" location="0.1 0.25 0"/>
        <fixed_point body="arm" location="0 -0.2 0"/>
        <wrap object="pulley" range="1 2"/>
      </path>
    </muscle>
    <muscle name="inactive" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="0 0.25 0"/>
        <fixed_point body="arm" location="0 -0.2 0"/>
        <wrap object="off"/>
      </path>
    </muscle>
    <muscle name="belt" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="ground" location="-0.1 -0.45 0"/>
        <fixed_point body="arm" location="0.1 -0.45 0"/>
        <wrap object="left"/>
        <wrap object="right"/>
      </path>
    </muscle>
    <muscle name="sphere3d" family="millard2012" max_isometric_force="100" optimal_fiber_length="0.1"
            tendon_slack_length="0.2">
      <path>
        <fixed_point body="link1" location="0.04 -0.05 0.0"/>
        <fixed_point body="link3" location="0.03 -0.08 0.02"/>
        <wrap object="ball"/>
      </path>
    </muscle>
  </muscles>
</myospace_model>
)";

constexpr double kR = 0.02, kD1 = 0.25, kD2 = 0.2;  // pulley radius, distances of the ends

// Closed form of `over`: tangent lengths sqrt(d^2 - r^2) and the arc r phi on the +x side,
// phi = pi - theta - acos(r/d1) - acos(r/d2); dl/dtheta = -r while it wraps.
double pulleyLength(double theta) {
  const double phi = kPi - theta - std::acos(kR / kD1) - std::acos(kR / kD2);
  return std::sqrt(kD1 * kD1 - kR * kR) + std::sqrt(kD2 * kD2 - kR * kR) + kR * phi;
}
double straightLength(double theta) {
  const Vec3 o(0, kD1, 0), i(kD2 * std::sin(theta), -kD2 * std::cos(theta), 0);
  return (i - o).norm();
}
// the largest theta at which `over` still wraps (phi = 0)
const double kLiftOff = kPi - std::acos(kR / kD1) - std::acos(kR / kD2);

struct Rig {
  Model model = parseModelXml(kPulleyModel, "pulley.xml");
  Skeleton skeleton{model};
  MusclePaths paths{skeleton};
  void set(const VectorX& q) {
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    paths.updatePositions();
  }
  VectorX at(const std::string& coordinate, double value) {
    VectorX q = skeleton.defaultQ();
    q[skeleton.coordinateQIndex(model.findCoordinateIndex(coordinate))] = value;
    return q;
  }
};

}  // namespace

TEST_CASE("a string over a cylinder: length and moment arm in closed form", "[wrap][path]") {
  Rig rig;
  const int over = rig.model.findMuscleIndex("over"), theta = rig.model.findCoordinateIndex("theta");
  for (double t = -1.0; t < kLiftOff - 0.05; t += 0.1) {
    INFO("theta = " << t);
    rig.set(rig.at("theta", t));
    // closed forms are exact; rounding of ~10 operations on 0.25 m lengths
    CHECK(std::abs(rig.paths.getLengths()[over] - pulleyLength(t)) < 1e-12);
    CHECK(std::abs(rig.paths.getMomentArm(over, theta) - kR) < 1e-12);
    REQUIRE(rig.paths.getNumPathNodes(over) == 4);
    CHECK(rig.paths.getPathNodeWrap(over, 1) == 0);
    CHECK(rig.paths.getPathNodeWrap(over, 2) == 0);
    // tangent points on the cylinder's +x side
    CHECK(std::abs(rig.paths.getPathNode(over, 1).head<2>().norm() - kR) < 1e-12);
    CHECK(rig.paths.getPathNode(over, 1).x() > 0);
  }
  // past lift-off the straight segment misses the cylinder: straight length, no tangent points
  for (double t = kLiftOff + 0.05; t < 1.5; t += 0.1) {
    rig.set(rig.at("theta", t));
    CHECK(rig.paths.getNumPathNodes(over) == 2);
    CHECK(std::abs(rig.paths.getLengths()[over] - straightLength(t)) < 1e-12);
  }
}

TEST_CASE("the wrapped length is continuous at contact onset", "[wrap][path]") {
  Rig rig;
  const int over = rig.model.findMuscleIndex("over");
  // either side of lift-off by 1e-7 rad: lengths differ by |dl/dtheta| * 2e-7 <= 0.2 m * 2e-7
  rig.set(rig.at("theta", kLiftOff - 1e-7));
  const double before = rig.paths.getLengths()[over];
  rig.set(rig.at("theta", kLiftOff + 1e-7));
  const double after = rig.paths.getLengths()[over];
  CHECK(std::abs(before - after) < 0.2 * 2e-7 + 1e-12);
  // and the closed form meets the straight line there (tangent points coincide)
  CHECK(std::abs(pulleyLength(kLiftOff) - straightLength(kLiftOff)) < 1e-12);
}

TEST_CASE("a wrap's range limits the segments it may wrap; an inactive surface never wraps", "[wrap][path]") {
  Rig rig;
  const int ranged = rig.model.findMuscleIndex("ranged"), inactive = rig.model.findMuscleIndex("inactive");
  rig.set(rig.at("theta", 0.0));
  // range 1 2 holds only the first segment, (0, 0.25) -> (0.1, 0.25), which misses the
  // cylinder: the segment to the arm, which cuts it, stays straight
  CHECK(rig.paths.getNumPathNodes(ranged) == 3);
  const double straight = 0.1 + (Vec3(0, -0.2, 0) - Vec3(0.1, 0.25, 0)).norm();
  CHECK(std::abs(rig.paths.getLengths()[ranged] - straight) < 1e-12);
  CHECK(rig.paths.getNumPathNodes(inactive) == 2);
  CHECK(std::abs(rig.paths.getLengths()[inactive] - 0.45) < 1e-12);
}

TEST_CASE("a belt under two cylinders: the wrap loop converges to the common tangent", "[wrap][path]") {
  // ends 5 cm above two cylinders (r = 1 cm, centres 10 cm apart) that may be wrapped only
  // on their lower side (-y): the shortest path goes down to the left cylinder, along the
  // common tangent under both, and up. Closed form per side: tangent sqrt(d^2 - r^2) and
  // arc r (pi/2 + beta - acos(r/d)), d the end's distance to its centre, beta the angle of
  // the end above the horizontal through the centre; plus the 10 cm bottom segment.
  Rig rig;
  const int belt = rig.model.findMuscleIndex("belt");
  rig.set(rig.at("theta", 0.0));
  const double r = 0.01, dx = 0.05, dy = 0.05;
  const double d = std::hypot(dx, dy), beta = std::atan2(dy, dx);
  const double side = std::sqrt(d * d - r * r) + r * (kPi / 2 + beta - std::acos(r / d));
  const double exact = 2 * side + 0.1;
  REQUIRE(rig.paths.getNumPathNodes(belt) == 6);
  CHECK(rig.paths.getWrapGeometry(belt, 0).wraps());
  CHECK(rig.paths.getWrapGeometry(belt, 1).wraps());
  // the loop stops once a pass changes the length by less than kWrapLoopLengthTolerance
  // (1e-6 m); it converges geometrically, so the remaining error is below that
  const double error = std::abs(rig.paths.getLengths()[belt] - exact);
  INFO("length " << rig.paths.getLengths()[belt] << " closed form " << exact);
  CHECK(error < kWrapLoopLengthTolerance);
  // the middle segment runs along the bottoms of the cylinders (y = -0.51)
  CHECK(std::abs(rig.paths.getPathNode(belt, 2).y() + 0.51) < 1e-3);
  CHECK(std::abs(rig.paths.getPathNode(belt, 3).y() + 0.51) < 1e-3);
}

TEST_CASE("the wrapped muscle Jacobian is dl/dq for geodesic surfaces, and l_dot = L u", "[wrap][path]") {
  Rig rig;
  const int sphere = rig.model.findMuscleIndex("sphere3d");
  VectorX q = rig.skeleton.defaultQ();
  rig.set(q);
  REQUIRE(rig.paths.getWrapGeometry(sphere, 0).wraps());  // the default pose wraps the ball
  const MatrixX L = rig.paths.getMuscleJacobian();
  for (const char* name : {"q1", "q2", "q3"}) {
    const int c = rig.model.findCoordinateIndex(name);
    const int qi = rig.skeleton.coordinateQIndex(c), ui = rig.skeleton.coordinateUIndex(c);
    // central differences, h = 1e-6 rad: truncation h^2 l''' / 6 ~ 1e-13 m, rounding
    // 1e-16 * 0.3 m / 1e-6 ~ 3e-11; 1e-8 leaves room for both
    const double h = 1e-6;
    VectorX qp = q, qm = q;
    qp[qi] += h;
    qm[qi] -= h;
    rig.set(qp);
    const double lp = rig.paths.getLengths()[sphere];
    rig.set(qm);
    const double lm = rig.paths.getLengths()[sphere];
    INFO(name);
    CHECK(std::abs(L(sphere, ui) - (lp - lm) / (2 * h)) < 1e-8);
  }
  // l_dot = L u at a state with speeds
  VectorX u(rig.skeleton.nu());
  for (int k = 0; k < u.size(); ++k) u[k] = 0.3 - 0.2 * k;
  rig.skeleton.setState(q, u);
  rig.paths.update();
  CHECK(std::abs(rig.paths.getLengtheningSpeeds()[sphere] - L.row(sphere).dot(u)) < 1e-14);
}

TEST_CASE("wrapped path updates allocate nothing beyond the Skeleton queries they make", "[wrap][path]") {
  // as for straight paths (muscle_path_test.cpp): the allocations of update() are exactly
  // those of the same Skeleton queries made directly at a fresh state
  Rig rig;
  Skeleton& skeleton = rig.skeleton;
  VectorX q = skeleton.defaultQ();
  const VectorX u = VectorX::Constant(skeleton.nu(), 0.1);
  skeleton.setState(q, u);
  rig.paths.update();  // warm-up
  MatrixX scratch(3, skeleton.nu());
  q[0] += 0.01;
  skeleton.setState(q, u);
  const std::size_t queries_start = test::allocationCount();
  skeleton.bodyPose(1);
  for (int body : rig.paths.getJacobianProbeBodies()) {
    skeleton.calcBodyAngularJacobian(body, scratch);
    skeleton.calcStationJacobian(body, Vec3::Zero(), scratch);
  }
  const std::size_t skeleton_allocations = test::allocationCount() - queries_start;
  q[0] += 0.01;
  skeleton.setState(q, u);
  const std::size_t update_start = test::allocationCount();
  rig.paths.update();
  CHECK(test::allocationCount() - update_start == skeleton_allocations);
}

TEST_CASE("a subset update gives exactly a full update's results for its muscles", "[wrap][path]") {
  // the pulley's two chains (arm; link1-link3) have one probe each, and a subset update
  // refreshes only the poses and probes its muscles use: every listed muscle's length and
  // L row must still be bitwise those of a full update of a fresh object at that state
  Rig rig, fresh;
  REQUIRE(rig.paths.getJacobianProbeBodies().size() == 2);
  VectorX q = rig.skeleton.defaultQ();
  rig.set(q);
  for (int k = 0; k < q.size(); ++k) q[k] += 0.05 * (k + 1);  // every coordinate moves
  rig.skeleton.setState(q, VectorX::Zero(rig.skeleton.nu()));
  fresh.set(q);
  const int theta = rig.model.findCoordinateIndex("theta"), q3 = rig.model.findCoordinateIndex("q3");
  for (const int coordinate : {theta, q3}) {
    const std::vector<int> listed = rig.paths.findMusclesCrossing(coordinate);
    REQUIRE(!listed.empty());
    rig.paths.updatePositions(listed);
    for (int m : listed) {
      INFO(rig.model.muscles()[m].name);
      CHECK(rig.paths.getLengths()[m] == fresh.paths.getLengths()[m]);
      CHECK(rig.paths.getMuscleJacobian().row(m) == fresh.paths.getMuscleJacobian().row(m));
    }
  }
}

// the body a wrap object is fixed on
std::string wrapObjectBody(const Model& model, const std::string& name) {
  for (const WrapObject& o : model.data().wrap_objects)
    if (o.name == name) return o.body;
  FAIL("no wrap object " << name);
  return {};
}

TEST_CASE("wrapped muscle torques equal the generalized forces of the tension along the wrapped path (arm26)",
          "[wrap][path]") {
  // An independent computation of -L^T f: the tension applied as point forces at the path's
  // nodes (tangent points fixed on their surface's body, as OpenSim's force directions),
  // through Simbody's own J^T. Every wrapping muscle of arm26 (cylinders, ellipsoids, and
  // TRIlong over three surfaces), at poses where each kind is in contact.
  MYO_REQUIRE_SHARED("models/opensim/Arm26/arm26.osim");
  const Model model = loadModelFiles({test::sharedPath("models/opensim/Arm26/arm26.osim")});
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  const int shoulder = skeleton.coordinateQIndex(model.findCoordinateIndex("r_shoulder_elev"));
  const int elbow = skeleton.coordinateQIndex(model.findCoordinateIndex("r_elbow_flex"));
  int wrapped_poses = 0;
  for (double shoulder_value : {-0.3, 0.0, 0.8, 1.5708}) {
    for (double elbow_value : {0.1, 1.2, 2.2}) {
      VectorX q = skeleton.defaultQ();
      q[shoulder] = shoulder_value;
      q[elbow] = elbow_value;
      skeleton.setState(q, VectorX::Zero(skeleton.nu()));
      paths.updatePositions();
      for (int m = 0; m < paths.numMuscles(); ++m) {
        if (!paths.hasWraps(m)) continue;
        const int n = paths.getNumPathNodes(m);
        std::vector<int> bodies(n);
        for (int k = 0, active = 0; k < n; ++k) {
          const int w = paths.getPathNodeWrap(m, k);
          const Muscle& muscle = model.muscles()[m];
          bodies[k] = model.findBodyIndex(w >= 0 ? wrapObjectBody(model, muscle.path.wraps[w].wrap_object)
                                                 : muscle.path.points[paths.getActivePointIndex(m, active++)].body);
        }
        std::vector<PointForce> forces;
        for (int k = 0; k + 1 < n; ++k) {
          if (bodies[k] == bodies[k + 1]) continue;  // internal to one body (e.g. a wrap's arc)
          const Vec3 e = (paths.getPathNode(m, k + 1) - paths.getPathNode(m, k)).normalized();
          for (int end = 0; end < 2; ++end) {
            const int j = k + end;
            const BodyPose pose = skeleton.bodyPose(bodies[j]);
            const Vec3 local = pose.R_GB.transpose() * (paths.getPathNode(m, j) - pose.p_GB);
            forces.push_back({bodies[j], local, end == 0 ? Vec3(e) : Vec3(-e)});
          }
        }
        VectorX virtual_work;
        skeleton.calcGeneralizedForces(forces, virtual_work);
        const VectorX torques = -paths.getMuscleJacobian().row(m).transpose();  // unit tension
        INFO(model.muscles()[m].name << " at shoulder " << shoulder_value << ", elbow " << elbow_value);
        // sums of a few unit forces times 0.3 m lever arms: rounding ~1e-16
        CHECK((torques - virtual_work).norm() < 1e-12);
        bool wraps = false;
        for (int w = 0; w < static_cast<int>(model.muscles()[m].path.wraps.size()); ++w)
          wraps |= paths.getWrapGeometry(m, w).wraps();
        wrapped_poses += wraps ? 1 : 0;
      }
    }
  }
  CHECK(wrapped_poses > 20);  // the check really covers wrapped paths
}
