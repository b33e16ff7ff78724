// StiffTendonActuation: K_Gamma and Gamma_P of real muscle paths (Eq 15, 17), checked
// against closed-form geometry of a one-joint model.

#include "control/muscle_actuation.h"

#include <catch2/catch.hpp>

#include <cmath>

#include "muscle/musculotendon.h"
#include "muscle/stiff_tendon.h"

namespace myospace {
namespace {

// Straight two-point paths: the moment arm is exact geometry; the gains agree to the
// path module's length accuracy (roundoff).
constexpr double kGeometryTolerance = 1e-10;

PathPoint fixedPoint(const std::string& name, const std::string& body, const Vec3& location) {
  PathPoint p;
  p.name = name;
  p.body = body;
  p.location = location;
  return p;
}

// One pin about z at the origin, link along +x; muscle "up" runs from (0, 0.1) on ground
// to (0.2, 0) on the link (pulls the link towards +y: positive torque), "down" from
// (0, -0.1) (negative torque).
Model buildOneJointMuscleModel() {
  ModelData d;
  d.name = "one_joint";
  Body link;
  link.name = "link";
  link.mass = 1.0;
  link.mass_center = Vec3(0.15, 0, 0);
  link.inertia_moments = Vec3(0.001, 0.01, 0.01);
  d.bodies.push_back(link);
  Joint pin;
  pin.name = "pin";
  pin.kind = JointKind::Pin;
  pin.parent_body = "ground";
  pin.child_body = "link";
  Coordinate q;
  q.name = "q";
  q.range_min = -2;
  q.range_max = 2;
  pin.coordinates = {q};
  d.joints.push_back(pin);
  for (const auto& [name, y] : {std::pair<std::string, double>{"up", 0.1}, {"down", -0.1}}) {
    Muscle m;
    m.name = name;
    m.parameters.tendon = TendonModel::Stiff;
    m.parameters.optimal_fiber_length = 0.1;
    m.parameters.tendon_slack_length = 0.12;
    m.parameters.max_isometric_force = 500;
    m.path.points = {fixedPoint(name + "_origin", "ground", Vec3(0, y, 0)),
                     fixedPoint(name + "_insertion", "link", Vec3(0.2, 0, 0))};
    d.muscles.push_back(m);
  }
  return Model(d);
}

}  // namespace

TEST_CASE("stiff-tendon gains are moment arm times f_S cos(alpha), with the right signs") {
  const Model model = buildOneJointMuscleModel();
  Skeleton skeleton(model);
  StiffTendonActuation actuation(skeleton);
  REQUIRE(actuation.getNumMuscles() == 2);
  CHECK(actuation.getMinimumActivations()(0) == model.muscles()[0].parameters.minimum_activation);
  double largest_passive = 0;
  for (double angle : {-0.6, 0.0, 0.4, 1.1}) {
    skeleton.setState(VectorX::Constant(1, angle), VectorX::Constant(1, 0.3));
    MatrixX K;
    VectorX passive;
    actuation.calcActivationGains(skeleton, K, passive);
    REQUIRE(K.rows() == 1);
    REQUIRE(K.cols() == 2);
    for (int i = 0; i < 2; ++i) {
      const double y = i == 0 ? 0.1 : -0.1;
      // l^2 = 0.2^2 + y^2 - 2 (0.2) y sin q; moment arm -dl/dq = 0.2 y cos q / l
      const double l = std::sqrt(0.04 + y * y - 0.4 * y * std::sin(angle));
      const double moment_arm = 0.2 * y * std::cos(angle) / l;
      const double l_dot = -moment_arm * 0.3;
      const Musculotendon muscle(model.muscles()[i].parameters);
      const ContractionInfo info = calcStiffTendonContraction(muscle, 1.0, l, l_dot);
      INFO("muscle " << i << " q = " << angle);
      CHECK(K(0, i) == Approx(moment_arm * info.force_activation_gain).epsilon(kGeometryTolerance));
      CHECK((i == 0 ? K(0, i) > 0 : K(0, i) < 0));
    }
    // Gamma_P = sum of moment arm x f_P (Eq 17)
    double expected_passive = 0;
    for (int i = 0; i < 2; ++i) {
      const double y = i == 0 ? 0.1 : -0.1;
      const double l = std::sqrt(0.04 + y * y - 0.4 * y * std::sin(angle));
      const double moment_arm = 0.2 * y * std::cos(angle) / l;
      const Musculotendon muscle(model.muscles()[i].parameters);
      expected_passive += moment_arm * calcStiffTendonContraction(muscle, 1.0, l, -moment_arm * 0.3)
                                           .passive_force_along_tendon;
    }
    CHECK(passive(0) == Approx(expected_passive).epsilon(kGeometryTolerance).margin(1e-12));
    largest_passive = std::max(largest_passive, std::abs(passive(0)));
  }
  CHECK(largest_passive > 1.0);  // a stretched fibre's passive force does enter (N m)
}

}  // namespace myospace
