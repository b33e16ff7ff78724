// OpenSim models with massless bodies: Arnold et al. (2010)'s lower limb (the shared
// Arnold2010_pelvisFixed.osim) moves each tibia by a walker knee: a custom joint whose
// child, tibia_wlkr, is massless, with the tibia (the mass) welded to it. Its massless
// femur_wlkr and shaft_axis frames are welded to the femur and merged into it.

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <string>

#include "convert/convert.h"
#include "model/model.h"
#include "skeleton/skeleton.h"
#include "support/test_support.h"

using namespace myospace;

namespace {

constexpr const char* kArnold = "models/opensim/Arnold2010/Arnold2010_pelvisFixed.osim";

}  // namespace

TEST_CASE("Arnold2010_pelvisFixed.osim converts with its massless walker-knee bodies and wrapping",
          "[convert][massless]") {
  MYO_REQUIRE_SHARED(kArnold);
  ConversionReport report;
  const Model model(convertOsim(test::sharedPath(kArnold), ConvertOptions{}, &report));  // strict
  for (const char* side : {"r", "l"}) {
    INFO(side);
    const std::string s = side;
    // the walker knee's massless child stays (a custom joint moves it), the tibia welded to it
    const int wlkr = model.findBodyIndex("tibia_wlkr_" + s);
    REQUIRE(wlkr > 0);
    CHECK(model.bodies()[static_cast<size_t>(wlkr) - 1].mass == 0);
    const Joint& knee = model.joints()[static_cast<size_t>(model.findJointOfBody("tibia_wlkr_" + s))];
    CHECK(knee.kind == JointKind::Custom);
    CHECK(knee.parent_body == "femur_" + s);  // femur_wlkr (massless, welded) merged into the femur
    const Joint& tibia = model.joints()[static_cast<size_t>(model.findJointOfBody("tibia_" + s))];
    CHECK(tibia.kind == JointKind::Weld);
    CHECK(tibia.parent_body == "tibia_wlkr_" + s);
    CHECK(model.findBodyIndex("femur_wlkr_" + s) < 0);
    CHECK(model.findBodyIndex("shaft_axis_" + s) < 0);
  }
  CHECK(model.muscles().size() == 96);
  CHECK(model.data().wrap_objects.size() == 34);
  size_t wraps = 0;
  for (const Muscle& m : model.muscles()) wraps += m.path.wraps.size();
  CHECK(wraps == 50);

  // the skeleton builds (Simbody accepts intermediate massless bodies) with a positive
  // definite mass matrix, and forward dynamics is finite
  Skeleton skeleton(model);
  CHECK_FALSE(skeleton.findMassMatrixSingularity().has_value());
  MatrixX A;
  skeleton.calcMassMatrix(A);
  const Eigen::SelfAdjointEigenSolver<MatrixX> eigen(A);
  CHECK(eigen.eigenvalues()[0] > 0);
  VectorX udot;
  skeleton.calcAccelerations(VectorX::Zero(skeleton.nu()), {}, udot);
  CHECK(udot.allFinite());
  CHECK(skeleton.totalMass() == Approx(65.9).epsilon(1e-3));
  // the toes' inertias (diagonal failing the triangle inequality; OpenSim 4.6 simulates them
  // as they are) are used as given on their locked mtp joints
  for (const char* toes : {"toes_r", "toes_l"}) {
    const Body& b = model.bodies()[static_cast<size_t>(model.findBodyIndex(toes)) - 1];
    CHECK(b.allow_nonphysical_inertia);
    CHECK(b.inertia_moments == Vec3(0.00008849, 0.00017698, 0.00088488));
  }
}
