// convertSimm on small inline joint and muscle files: SIMM's joint transform semantics
// (order, axes carried by earlier rotations, translations after rotations, joints written
// against the tree), gencoords (units, type inference, couplers), functions, muscles, and
// malformed input with file:line.

#include <Eigen/Geometry>
#include <fstream>
#include <random>
#include <unistd.h>

#include "convert/convert.h"
#include "convert/simm_build.h"
#include "skeleton/muscle_path.h"
#include "skeleton/skeleton.h"
#include "support/scratch_directory.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

// poses composed here and by Simbody agree to rounding
constexpr double kTransformTolerance = 1e-12;
constexpr double kDegree = kPi / 180.0;

// a fresh directory inside this program's scratch directory (removed at exit)
std::string tempDir() {
  std::string pattern = test::programScratchDirectory().file("simm_cv_XXXXXX");
  REQUIRE(::mkdtemp(pattern.data()) != nullptr);
  return pattern;
}

struct Files {
  std::string jnt, msl;
};

Files write(const std::string& jnt, const std::string& msl = "") {
  const std::string dir = tempDir();
  Files f{dir + "/t.jnt", msl.empty() ? "" : dir + "/t.msl"};
  std::ofstream(f.jnt, std::ios::binary) << jnt;
  if (!msl.empty()) std::ofstream(f.msl, std::ios::binary) << msl;
  return f;
}

ModelData convert(const Files& f, bool lenient = false, ConversionReport* report = nullptr) {
  ConvertOptions options;
  options.lenient = lenient;
  return convertSimm(f.jnt, f.msl, options, report);
}

const char* const kSegments = R"(
beginsegment ground
endsegment
beginsegment a
mass 2.0
masscenter 0.01 0.02 0.03
inertia 0.1 0.0 0.0
        0.0 0.2 0.0
        0.0 0.0 0.25
endsegment
beginsegment b
mass 1.0
inertia 0.01 0 0 0 0.01 0 0 0 0.01
endsegment
beginsegment c
mass 0.5
inertia 0.01 0 0 0 0.01 0 0 0 0.01
endsegment
beginsegment d
mass 0.3
inertia 0.01 0 0 0 0.01 0 0 0 0.01
endsegment
)";

const char* const kJointsAndFunctions = R"(
beginjoint j1
segments ground a
order t r3 r1 r2
axis1 1 0 0
axis2 0 1 0
axis3 0 0.6 0.8
tx constant 0.1
ty function f2(q1)
tz constant -0.2
r1 function f1(q2)
r2 constant 15.0
r3 function f1(q1)
endjoint
beginjoint j2
segments a b
order r1 t r2 r3
axis1 0 0 1
axis2 1 0 0
axis3 0 1 0
tx constant 0.05
ty constant 0.0
tz constant 0.0
r1 constant 30.0
r2 function f1 ( q3 )
r3 function f3(q3)
endjoint
/* written from c to b, but the tree from ground reaches b first */
beginjoint j3
segments c b
order t r1 r2 r3
axis1 0.0 0.0 1.0
axis2 0.0 1.0 0.0
axis3 0.0 0.0 1.0
tx constant 0.1
ty constant 0.2
tz constant 0.3
r1 function f1(q4)
r2 constant 0.0
r3 constant 0.0
endjoint
/* q2 drives a dof of another joint: a coupled coordinate */
beginjoint j4
segments a d
order t r1 r2 r3
tx function f2(q2)
ty constant 0.0
tz constant 0.0
r1 constant 0.0
r2 constant 0.0
r3 constant 0.0
endjoint
begingencoord q1
range -90 90
default_value 10
endgencoord
begingencoord q2
range 90 -45
unclamped
endgencoord
begingencoord q3
range -60 60
locked no
endgencoord
begingencoord q4
range -180 180
endgencoord
beginfunction f1
(-360.0, -360.0)
(360.0, 360.0)
endfunction
beginnaturalcubicspline f2
( -90.0, 0.01 ) (0.0, 0.02)
(45.0 , 0.015) /* comment inside the points */
(90.0,0.03)
endnaturalcubicspline
beginfunction f3
(-90,-10)
(0,0)
(30,5)
(90,20)
(120,22)
endfunction
)";

Eigen::Matrix3d rotation(const Vec3& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

Eigen::Isometry3d rot(const Vec3& axis, double deg) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = rotation(axis, deg * kDegree);
  return x;
}

Eigen::Isometry3d trans(const Vec3& t) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = t;
  return x;
}

void requirePose(const Skeleton& skeleton, int body, const Eigen::Isometry3d& expected) {
  const BodyPose pose = skeleton.bodyPose(body);
  CHECK((pose.p_GB - expected.translation()).norm() < kTransformTolerance);
  CHECK((pose.R_GB - expected.linear()).norm() < kTransformTolerance);
}

}  // namespace

TEST_CASE("SIMM joint transforms are reproduced exactly: order, carried axes, frames, inverted joints, couplers") {
  const Files f = write(std::string(kSegments) + kJointsAndFunctions);
  ConversionReport report;
  const Model model(convert(f, false, &report));
  REQUIRE(model.joints().size() == 4);
  // j3 is inverted: parent b, child c
  const Joint& j3 = model.joints()[model.findJointIndex("j3")];
  CHECK(j3.parent_body == "b");
  CHECK(j3.child_body == "c");
  // q2 is owned by j1 (identity r1); j4's tx is the coupled coordinate j4_tx
  REQUIRE(model.data().couplers.size() == 1);
  CHECK(model.data().couplers[0].dependent == "j4_tx");
  CHECK(model.data().couplers[0].independent == "q2");
  // gencoord units and flags: degrees -> radians, the range sorted, defaults, clamped
  const Coordinate& q1 = model.coordinate(model.findCoordinateIndex("q1"));
  CHECK(q1.motion == MotionType::Rotational);
  CHECK(q1.range_min == Approx(-kPi / 2));
  CHECK(q1.default_value == Approx(10 * kDegree));
  CHECK(q1.clamped);
  const Coordinate& q2 = model.coordinate(model.findCoordinateIndex("q2"));
  CHECK(q2.range_min == Approx(-45 * kDegree));
  CHECK(q2.range_max == Approx(90 * kDegree));
  CHECK_FALSE(q2.clamped);

  Skeleton skeleton(model);
  const Function f2 = Function::simmSpline({-90, 0, 45, 90}, {0.01, 0.02, 0.015, 0.03});
  const Function f3 = Function::simmSpline({-90, 0, 30, 90, 120}, {-10, 0, 5, 20, 22});
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-80, 80);
  for (int pose = 0; pose < 10; ++pose) {
    const double q1d = angle(random), q2d = angle(random), q3d = angle(random), q4d = 2 * angle(random);
    VectorX q = skeleton.defaultQ();
    auto set = [&](const char* name, double value) {
      q[skeleton.coordinateQIndex(model.findCoordinateIndex(name))] = value;
    };
    set("q1", q1d * kDegree);
    set("q2", q2d * kDegree);
    set("q3", q3d * kDegree);
    set("q4", q4d * kDegree);
    set("j4_tx", f2.calcValue(q2d));
    skeleton.setState(q, VectorX::Zero(skeleton.nu()));
    // SIMM: walk `order`, translations along the current axes, rotations about the axes
    // as written, carried by the earlier rotations
    const Eigen::Isometry3d X_Ga = trans(Vec3(0.1, f2.calcValue(q1d), -0.2)) * rot(Vec3(0, 0.6, 0.8), q1d) *
                                   rot(Vec3(1, 0, 0), q2d) * rot(Vec3(0, 1, 0), 15.0);
    const Eigen::Isometry3d X_ab = rot(Vec3(0, 0, 1), 30.0) * trans(Vec3(0.05, 0, 0)) * rot(Vec3(1, 0, 0), q3d) *
                                   rot(Vec3(0, 1, 0), f3.calcValue(q3d));
    const Eigen::Isometry3d X_cb = trans(Vec3(0.1, 0.2, 0.3)) * rot(Vec3(0, 0, 1), q4d);
    const Eigen::Isometry3d X_ad = trans(Vec3(f2.calcValue(q2d), 0, 0));
    requirePose(skeleton, model.findBodyIndex("a"), X_Ga);
    requirePose(skeleton, model.findBodyIndex("b"), X_Ga * X_ab);
    requirePose(skeleton, model.findBodyIndex("c"), X_Ga * X_ab * X_cb.inverse());
    requirePose(skeleton, model.findBodyIndex("d"), X_Ga * X_ad);
    CHECK(skeleton.calcConstraintErrors().cwiseAbs().maxCoeff() < kTransformTolerance);
  }
  // body a's mass properties carried over
  const Body& a = model.bodies()[model.findBodyIndex("a") - 1];
  CHECK(a.mass == 2.0);
  CHECK(a.mass_center.isApprox(Vec3(0.01, 0.02, 0.03)));
  CHECK(a.inertia_moments.isApprox(Vec3(0.1, 0.2, 0.25)));
}

TEST_CASE("a gencoord that only drives a translation is translational and keeps its length units") {
  const Files f = write(std::string(kSegments).substr(0, std::string(kSegments).find("beginsegment b")) + R"(
beginjoint slide
segments ground a
order t r1 r2 r3
tx function f1(x)
ty constant 0
tz constant 0
r1 constant 0
r2 constant 0
r3 constant 0
endjoint
begingencoord x
range -0.1 0.2
default_value 0.05
endgencoord
beginfunction f1
(-1, -1)
(1, 1)
endfunction
)");
  const Model model(convert(f));
  const Coordinate& x = model.coordinate(0);
  CHECK(x.motion == MotionType::Translational);
  CHECK(x.range_min == -0.1);
  CHECK(x.range_max == 0.2);
  CHECK(x.default_value == 0.05);
}

TEST_CASE("unused rotations may share an axis in SIMM; the native joint gets independent axes") {
  const Files f = write(std::string(kSegments).substr(0, std::string(kSegments).find("beginsegment b")) + R"(
beginjoint knee
segments ground a
order t r1 r2 r3
tx constant 0
ty constant 0
tz constant 0
r1 function f0(k)
axis1 0 0 1
r2 constant 0
axis2 0 1 0
r3 constant 0
axis3 0 0 1
endjoint
begingencoord k
range -120 0
endgencoord
beginfunction f0
(-360,-360)
(360,360)
endfunction
)");
  const Model model(convert(f));
  const Joint& j = model.joints()[0];
  REQUIRE(j.kind == JointKind::Custom);
  Eigen::Matrix3d axes;
  for (int i = 0; i < 3; ++i) axes.row(i) = j.spatial[i].axis.transpose();
  CHECK(std::fabs(axes.determinant()) > 0.1);
  CHECK(j.spatial[0].axis.isApprox(Vec3(0, 0, 1)));
  Skeleton skeleton(model);  // Simbody accepts the axes
}

TEST_CASE("length_units mm and gravity are converted to SI") {
  const Files f = write(R"(
length_units mm
gravity +X
beginsegment ground
endsegment
beginsegment a
mass 1
masscenter 10 0 0
inertia 1000 0 0 0 1000 0 0 0 1000
endsegment
beginjoint j
segments ground a
order t r1 r2 r3
tx constant 100
ty function f1(y)
tz constant 0
r1 constant 0
r2 constant 0
r3 constant 0
endjoint
begingencoord y
range -50 50
endgencoord
beginfunction f1
(-1000, -1000)
(1000, 1000)
endfunction
)");
  const ModelData d = convert(f);
  CHECK(d.gravity.isApprox(Vec3(9.80665, 0, 0)));
  CHECK(d.bodies[0].mass_center.isApprox(Vec3(0.01, 0, 0)));
  CHECK(d.bodies[0].inertia_moments.isApprox(Vec3(1e-3, 1e-3, 1e-3)));
  CHECK(d.joints[0].frame_in_parent.position.isApprox(Vec3(0.1, 0, 0)));
  CHECK(d.joints[0].coordinates[0].range_max == Approx(0.05));
}

TEST_CASE("a function translation after a changing rotation is refused, naming the joint and line") {
  const Files f = write(std::string(kSegments).substr(0, std::string(kSegments).find("beginsegment b")) + R"(
beginjoint bad
segments ground a
order r1 t r2 r3
axis1 0 0 1
axis2 1 0 0
axis3 0 1 0
tx function f1(q)
ty constant 0
tz constant 0
r1 function f1(q)
r2 constant 0
r3 constant 0
endjoint
begingencoord q
range -1 1
endgencoord
beginfunction f1
(-360,-360)
(360,360)
endfunction
)");
  CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:14:") && Catch::Contains("<joint name=\"bad\">") &&
                                    Catch::Contains("translation tx") && Catch::Contains("after a rotation"));
}

TEST_CASE("function numbers shared between the joint and the muscle file: an error, or leniently SIMM's rule") {
  const std::string jnt = std::string(kSegments).substr(0, std::string(kSegments).find("beginsegment b")) + R"(
beginjoint j
segments ground a
order t r1 r2 r3
tx function f2(q)
ty constant 0
tz constant 0
r1 function f1(q)
axis1 0 0 1
r2 constant 0
r3 constant 0
endjoint
begingencoord q
range -90 90
endgencoord
beginfunction f1
(-360,-360)
(360,360)
endfunction
beginfunction f2
(-90, 0.0)
(90, 0.1)
endfunction
)";
  const std::string msl = R"(
beginfunction f2
(-90, 0.5)
(90, 0.7)
endfunction
beginmuscle m
beginpoints
0 0 0 segment ground
0.1 0 0 segment a
endpoints
max_force 100
optimal_fiber_length 0.1
tendon_slack_length 0.2
endmuscle
)";
  const Files f = write(jnt, msl);
  CHECK_THROWS_WITH(convert(f), Catch::Contains("t.msl:2:") && Catch::Contains("<function name=\"f2\">") &&
                                    Catch::Contains("t.jnt:30:"));
  ConversionReport report;
  const ModelData d = convert(f, true, &report);
  // SIMM: the muscle file's f2 replaces the joint file's, also for the joint
  CHECK(d.joints[0].spatial[3].function.calcValue(0.0) == Approx(0.6));
  REQUIRE(!report.warnings.empty());
}

TEST_CASE("muscles: default-muscle inheritance, both via-point syntaxes, moving points, units") {
  const std::string jnt = std::string(kSegments) + kJointsAndFunctions;
  const std::string msl = R"(
begindynamicparameters
timescale
activation1
activation2
enddynamicparameters
beginmuscle defaultmuscle
max_force 500.0
optimal_fiber_length 0.1
tendon_slack_length 0.2
timescale 0.1
activation1 7.0
activation2 2.0
endmuscle
beginmuscle m1
beginpoints
0.0 0.1 0.0 segment ground
0.01 0.0 0.02 segment a ranges 1 q2 (30.0, -10.0)
0.02 0.0 0.02 segment a range q3 ( -20 , 40 )
f2(q3) 0.05 0.0 segment b
0.0 -0.1 0.0 segment b
endpoints
max_force 800.0
pennation_angle 12.0
begingroups flexors right endgroups
endmuscle
)";
  ConversionReport report;
  const ModelData d = convert(write(jnt, msl), true, &report);
  REQUIRE(d.muscles.size() == 1);
  const Muscle& m = d.muscles[0];
  CHECK(m.parameters.max_isometric_force == 800.0);    // own
  CHECK(m.parameters.optimal_fiber_length == 0.1);     // inherited
  CHECK(m.parameters.tendon_slack_length == 0.2);      // inherited
  CHECK(m.parameters.pennation_angle_at_optimal == Approx(12 * kDegree));
  // Schutte activation: tau_a = timescale / (a1 + a2), tau_d = timescale / a2 (at u = 1, 0)
  CHECK(m.parameters.activation_time_constant == Approx(0.1 / 9.0));
  CHECK(m.parameters.deactivation_time_constant == Approx(0.1 / 2.0));
  REQUIRE(m.path.points.size() == 5);
  const PathPoint& via_old = m.path.points[1];
  CHECK(via_old.kind == PathPointKind::Via);
  CHECK(via_old.coordinate == "q2");
  CHECK(via_old.range_min == Approx(-10 * kDegree));
  CHECK(via_old.range_max == Approx(30 * kDegree));
  CHECK(m.path.points[2].kind == PathPointKind::Via);
  CHECK(m.path.points[2].range_max == Approx(40 * kDegree));
  const PathPoint& moving = m.path.points[3];
  CHECK(moving.kind == PathPointKind::Moving);
  CHECK(moving.moving_coordinate[0] == "q3");
  CHECK(moving.moving_coordinate[1].empty());
  CHECK(moving.location[1] == 0.05);
  // x = f2(q3 in degrees), here as a function of radians
  CHECK(moving.moving_function[0].calcValue(45 * kDegree) == Approx(0.015));
  CHECK(m.path.points[0].name == "m1-P1");
  // the model builds and the path works
  const Model model(d);
  Skeleton skeleton(model);
  MusclePaths paths(skeleton);
  paths.updatePositions();
  CHECK(paths.getLengths()[0] > 0);
  bool groups_noted = false;
  for (const std::string& n : report.notes) groups_noted |= n.find("flexors") != std::string::npos;
  CHECK(groups_noted);
}

TEST_CASE("wrap object references are errors, or leniently warnings naming them") {
  const std::string jnt = std::string(kSegments) + kJointsAndFunctions;
  const std::string msl = R"(
beginmuscle m1
beginpoints
0.0 0.1 0.0 segment ground
0.0 -0.1 0.0 segment b
endpoints
max_force 100
optimal_fiber_length 0.1
tendon_slack_length 0.2
muscle_model 9
wrapobject hum_cyl hybrid range 1 2
endmuscle
)";
  const Files f = write(jnt, msl);
  CHECK_THROWS_WITH(convert(f), Catch::Contains("t.msl:11:") && Catch::Contains("hum_cyl"));
  ConversionReport report;
  CHECK(convert(f, true, &report).muscles.size() == 1);
  bool named = false;
  for (const std::string& w : report.warnings) named |= w.find("wrapobject \"hum_cyl\"") != std::string::npos;
  CHECK(named);
}

TEST_CASE("wrap objects defined in the joint file are kept with the muscles' path wraps") {
  const std::string jnt = std::string(kSegments) + kJointsAndFunctions + R"(
beginwrapobject hum_cyl
wraptype cylinder
segment a
radius 0.02
height 0.3
translation 0.01 0.02 0.03
xyz_body_rotation 90.0 0.0 0.0
quadrant -y
active yes
endwrapobject
)";
  const std::string msl = R"(
beginmuscle m1
beginpoints
0.0 0.1 0.0 segment ground
0.0 0.0 0.0 segment a
0.0 -0.1 0.0 segment b
endpoints
max_force 100
optimal_fiber_length 0.1
tendon_slack_length 0.2
muscle_model 9
wrapobject hum_cyl midpoint range 3 2
endmuscle
)";
  const Files f = write(jnt, msl);
  const ModelData d = convert(f);
  REQUIRE(d.wrap_objects.size() == 1);
  const WrapObject& w = d.wrap_objects[0];
  CHECK(w.body == "a");
  CHECK(w.kind == WrapKind::Cylinder);
  CHECK(w.dimensions.isApprox(Vec3(0.02, 0.3, 0)));
  CHECK(w.frame.position.isApprox(Vec3(0.01, 0.02, 0.03)));
  CHECK(w.frame.orientation.isApprox(Vec3(kPi / 2, 0, 0)));
  CHECK(w.quadrant == "-y");
  REQUIRE(d.muscles[0].path.wraps.size() == 1);
  const PathWrap& pw = d.muscles[0].path.wraps[0];
  CHECK(pw.wrap_object == "hum_cyl");
  CHECK(pw.method == "midpoint");
  CHECK(pw.range_begin == 1);  // SIMM: start > end becomes end - 1
  CHECK(pw.range_end == 2);
  CHECK(pw.source.line == 12);
  // with ignore_wrapping they are dropped, with a warning naming the wrap
  ConvertOptions options;
  options.ignore_wrapping = true;
  ConversionReport report;
  const ModelData stripped = convertSimm(f.jnt, f.msl, options, &report);
  CHECK(stripped.wrap_objects.empty());
  CHECK(stripped.muscles[0].path.wraps.empty());
  bool named = false;
  for (const std::string& warning : report.warnings) named |= warning.find("hum_cyl") != std::string::npos;
  CHECK(named);
}

TEST_CASE("step and GCV functions are not native: errors, or leniently approximations with warnings") {
  const std::string base = std::string(kSegments).substr(0, std::string(kSegments).find("beginsegment b")) + R"(
beginjoint j
segments ground a
order t r1 r2 r3
tx function f2(q)
ty constant 0
tz constant 0
r1 function f1(q)
axis1 0 0 1
r2 constant 0
r3 constant 0
endjoint
begingencoord q
range -90 90
endgencoord
beginfunction f1
(-360,-360)
(360,360)
endfunction
)";
  const Files step = write(base + "beginstepfunction f2\n(-90, 0.0)\n(0, 0.1)\n(90, 0.2)\nendstepfunction\n");
  CHECK_THROWS_WITH(convert(step), Catch::Contains("t.jnt:") && Catch::Contains("step function"));
  ConversionReport report;
  const ModelData d = convert(step, true, &report);
  const Function& tx = d.joints[0].spatial[3].function;
  CHECK(tx.calcValue(-100 * kDegree) == Approx(0.0));  // below x0: y0
  CHECK(tx.calcValue(-45 * kDegree) == Approx(0.0));
  CHECK(tx.calcValue(45 * kDegree) == Approx(0.1));
  CHECK(tx.calcValue(120 * kDegree) == Approx(0.2));  // beyond the last knot: flat
  const Files gcv = write(base + "begingcvspline f2\n(-90,0)\n(-45,0.05)\n(0,0.1)\n(30,0.1)\n(60,0.12)\n(90,0.2)\nendgcvspline\n");
  CHECK_THROWS_WITH(convert(gcv), Catch::Contains("GCV spline"));
  CHECK_NOTHROW(convert(gcv, true));
}

TEST_CASE("malformed SIMM input gives errors with file and line") {
  const std::string seg = std::string(kSegments).substr(0, std::string(kSegments).find("beginsegment b"));
  const std::string gencoord = "begingencoord q\nrange -1 1\nendgencoord\nbeginfunction f1\n(-1,-1)\n(1,1)\nendfunction\n";
  SECTION("a truncated file") {
    const Files f = write(seg + "beginjoint j\nsegments ground a\norder t r1 r2 r3\ntx constant 0\n");
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:14:") && Catch::Contains("unexpected end of file") &&
                                      Catch::Contains("endjoint"));
  }
  SECTION("an unknown dof kind") {
    const Files f = write(seg + "beginjoint j\nsegments ground a\ntx spring f1(q)\nendjoint\n" + gencoord);
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:13:") && Catch::Contains("\"spring\" is not a dof kind"));
  }
  SECTION("an unknown keyword in a joint") {
    const Files f = write(seg + "beginjoint j\nsegments ground a\ntype_of_joint hinge\nendjoint\n");
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:13:") && Catch::Contains("unknown keyword \"type_of_joint\""));
  }
  SECTION("a joint with a dof missing") {
    const Files f = write(seg + "beginjoint j\nsegments ground a\ntx constant 0\nendjoint\n");
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:11:") && Catch::Contains("dof ty is missing"));
  }
  SECTION("an order that is not a permutation") {
    const Files f = write(seg + "beginjoint j\nsegments ground a\norder t r1 r1 r3\nendjoint\n");
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:13:") && Catch::Contains("permutation"));
  }
  SECTION("an unbalanced #if") {
    const Files f = write(seg + "#if 1\nbeginsegment b\nendsegment\n");
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:11:") && Catch::Contains("#if without a matching #endif"));
  }
  SECTION("a Fortran exponent") {
    const Files f = write("beginsegment ground\nendsegment\nbeginsegment a\nmass 1.0d0\nendsegment\n");
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:4:") && Catch::Contains("Fortran"));
  }
  SECTION("a via point on a missing segment") {
    const std::string jnt = seg + "beginjoint j\nsegments ground a\norder t r1 r2 r3\ntx function f1(q)\n"
                                  "ty constant 0\ntz constant 0\nr1 constant 0\nr2 constant 0\nr3 constant 0\n"
                                  "endjoint\n" + gencoord;
    const std::string msl = "beginmuscle m\nbeginpoints\n0 0 0 segment ground\n"
                            "0 0 0 segment femur_x range q (-0.5, 0.5)\n0 0 0 segment a\nendpoints\n"
                            "max_force 1\noptimal_fiber_length 0.1\ntendon_slack_length 0.1\nendmuscle\n";
    CHECK_THROWS_WITH(convert(write(jnt, msl)), Catch::Contains("t.msl:4:") && Catch::Contains("<muscle name=\"m\">") &&
                                                    Catch::Contains("segment \"femur_x\" is not defined"));
  }
  SECTION("a reference to an undefined gencoord") {
    const Files f = write(seg + "beginjoint j\nsegments ground a\norder t r1 r2 r3\ntx function f1(nope)\n"
                                "ty constant 0\ntz constant 0\nr1 constant 0\nr2 constant 0\nr3 constant 0\nendjoint\n" +
                          gencoord);
    CHECK_THROWS_WITH(convert(f), Catch::Contains("t.jnt:14:") && Catch::Contains("gencoord \"nope\" is not defined"));
  }
}

TEST_CASE("CRLF joint files read like LF ones") {
  std::string text = std::string(kSegments) + kJointsAndFunctions;
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const ModelData lf = convert(write(text)), cr = convert(write(crlf));
  REQUIRE(cr.joints.size() == lf.joints.size());
  for (size_t i = 0; i < lf.joints.size(); ++i) {
    CHECK(cr.joints[i].frame_in_parent.position == lf.joints[i].frame_in_parent.position);
    CHECK(cr.joints[i].source.line == lf.joints[i].source.line);
  }
}
