// CVODE (SUNDIALS 6) and Simbody (with its bundled CPodes, an old copy of SUNDIALS'
// C API under the same symbol names) work in one binary when linked by the rule of
// docs/architecture.md: SUNDIALS::cvode_static before the SimTK libraries and
// LINKER:--exclude-libs,ALL (see tests/skeleton/CMakeLists.txt). Linked the other way,
// SUNLinSol_Dense returns NULL or CPodes aborts; these tests then fail or crash.

#include <catch2/catch.hpp>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Simbody.h>

#include <cmath>

#include "model/model.h"
#include "skeleton/skeleton.h"
#include "skeleton/skeleton_simbody.h"

using namespace myospace;

namespace {

// y' = -y
int decayRhs(sunrealtype, N_Vector y, N_Vector ydot, void*) {
  NV_Ith_S(ydot, 0) = -NV_Ith_S(y, 0);
  return 0;
}

/// Integrates y' = -y, y(0) = 1 to t_end with CVODE BDF + Newton + dense solver.
double integrateDecayWithCvode(double t_end) {
  SUNContext context = nullptr;
  REQUIRE(SUNContext_Create(nullptr, &context) == 0);
  N_Vector y = N_VNew_Serial(1, context);
  REQUIRE(y != nullptr);
  NV_Ith_S(y, 0) = 1.0;
  void* cvode = CVodeCreate(CV_BDF, context);
  REQUIRE(cvode != nullptr);
  REQUIRE(CVodeInit(cvode, decayRhs, 0.0, y) == CV_SUCCESS);
  REQUIRE(CVodeSStolerances(cvode, 1e-10, 1e-14) == CV_SUCCESS);
  SUNMatrix matrix = SUNDenseMatrix(1, 1, context);
  REQUIRE(matrix != nullptr);
  SUNLinearSolver solver = SUNLinSol_Dense(y, matrix, context);
  REQUIRE(solver != nullptr);  // NULL here is the symptom of the wrong link order
  REQUIRE(CVodeSetLinearSolver(cvode, solver, matrix) == CV_SUCCESS);
  sunrealtype t = 0;
  REQUIRE(CVode(cvode, t_end, y, &t, CV_NORMAL) == CV_SUCCESS);
  const double result = NV_Ith_S(y, 0);
  CVodeFree(&cvode);
  SUNLinSolFree(solver);
  SUNMatDestroy(matrix);
  N_VDestroy(y);
  SUNContext_Free(&context);
  return result;
}

/// A point-mass pendulum (1 kg, 1 m) on a pin about z, gravity -y, released at q0.
Model buildPendulum(double q0) {
  ModelData data;
  data.name = "pendulum";
  Body bob;
  bob.name = "bob";
  bob.mass = 1.0;
  bob.mass_center = Vec3(0, -1.0, 0);
  data.bodies.push_back(bob);
  Joint pin;
  pin.name = "pin";
  pin.kind = JointKind::Pin;
  pin.parent_body = "ground";
  pin.child_body = "bob";
  Coordinate angle;
  angle.name = "angle";
  angle.default_value = q0;
  pin.coordinates.push_back(angle);
  data.joints.push_back(pin);
  return Model(data);
}

/// q(t_end) of the pendulum integrated by a Simbody integrator at the given accuracy.
double integratePendulum(SimTK::Integrator& integrator, const Skeleton& skeleton, double t_end) {
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(SkeletonSimbodyAccess::getSystem(skeleton), integrator);
  SimTK::State state = SkeletonSimbodyAccess::getState(skeleton);
  state.setTime(0);
  stepper.initialize(state);
  stepper.stepTo(t_end);
  return integrator.getState().getQ()[0];
}

}  // namespace

TEST_CASE("CVODE integrates y' = -y to exp(-t) in a binary that links Simbody", "[link]") {
  // rtol 1e-10 on a smooth decay: the global error stays well inside 1e-8 relative
  constexpr double kDecayTolerance = 1e-8;
  for (double t : {0.5, 2.0}) CHECK(std::fabs(integrateDecayWithCvode(t) / std::exp(-t) - 1) < kDecayTolerance);
}

TEST_CASE("Simbody's CPodes and CVODE run side by side in one binary", "[link]") {
  Skeleton skeleton(buildPendulum(0.5));
  const Model& model = skeleton.model();
  REQUIRE(model.numCoordinates() == 1);

  // CPodes (Simbody's own copy of SUNDIALS) against Runge-Kutta-Merson, both at 1e-9:
  // the two trajectories agree to a few times the requested accuracy
  constexpr double kIntegratorAgreement = 1e-6;  // rad
  SimTK::CPodesIntegrator cpodes(SkeletonSimbodyAccess::getSystem(skeleton),
                                 SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  const double q_cpodes = integratePendulum(cpodes, skeleton, 1.0);
  const double decay_after_cpodes = integrateDecayWithCvode(1.0);
  SimTK::RungeKuttaMersonIntegrator merson(SkeletonSimbodyAccess::getSystem(skeleton));
  const double q_merson = integratePendulum(merson, skeleton, 1.0);
  CHECK(std::fabs(q_cpodes - q_merson) < kIntegratorAgreement);
  CHECK(std::fabs(decay_after_cpodes / std::exp(-1.0) - 1) < 1e-8);
  // the pendulum did swing (0.5 rad release, period ~2.1 s: far from 0.5 after 1 s)
  CHECK(std::fabs(q_merson - 0.5) > 0.1);
}
