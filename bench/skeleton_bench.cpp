// skeleton_bench: costs of Skeleton's queries on a chain of n links (pin joints about
// alternating axes via rotated joint frames, 3-D motion) and on a 34-dof tree-like chain
// of ball and pin joints. setState invalidates every cached stage, so "setState + X"
// is the cost of X at a new state. Prints one line per query: microseconds per call (median of
// several timed batches of thread CPU time).
//
// Usage: skeleton_bench [links=30] [repeats=2000]
// Not part of the test suite; numbers depend on the machine.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "model/model.h"
#include "skeleton/skeleton.h"

namespace myospace {
namespace {

Model buildChain(int links, bool balls) {
  ModelData data;
  data.name = "chain";
  std::string parent = "ground";
  for (int i = 0; i < links; ++i) {
    const std::string name = "link" + std::to_string(i);
    Body body;
    body.name = name;
    body.mass = 1.0 + 0.1 * i;
    body.mass_center = Vec3(0.1, -0.02, 0.01);
    body.inertia_moments = Vec3(0.01, 0.012, 0.011);
    data.bodies.push_back(body);
    Joint joint;
    joint.name = name + "_joint";
    const bool ball = balls && i % 3 == 0;
    joint.kind = ball ? JointKind::Ball : JointKind::Pin;
    joint.parent_body = parent;
    joint.child_body = name;
    joint.frame_in_parent.position = i == 0 ? Vec3::Zero() : Vec3(0.2, 0, 0);
    joint.frame_in_parent.orientation = Vec3(i % 2 == 0 ? 1.2 : -0.4, 0.3, 0);
    for (int c = 0; c < (ball ? 3 : 1); ++c) {
      Coordinate coordinate;
      coordinate.name = name + "_q" + std::to_string(c);
      coordinate.default_value = 0.1 * std::sin(i + c);
      coordinate.default_speed = 0.5 * std::cos(i + c);
      joint.coordinates.push_back(coordinate);
    }
    data.joints.push_back(joint);
    parent = name;
  }
  return Model(data);
}

/// CPU time of this thread, us (wall time would count the other processes sharing the
/// machine's two cores).
double threadCpuMicroseconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e6 * static_cast<double>(now.tv_sec) + 1e-3 * static_cast<double>(now.tv_nsec);
}

/// Median over batches of the thread CPU time per call, in microseconds.
double timePerCall(int repeats, const std::function<void()>& call) {
  std::vector<double> batches;
  for (int batch = 0; batch < 7; ++batch) {
    const double start = threadCpuMicroseconds();
    for (int r = 0; r < repeats; ++r) call();
    batches.push_back((threadCpuMicroseconds() - start) / repeats);
  }
  std::sort(batches.begin(), batches.end());
  return batches[batches.size() / 2];
}

void benchmark(const char* label, Skeleton& skeleton, int repeats) {
  const int nu = skeleton.nu();
  const int last_body = static_cast<int>(skeleton.model().bodies().size());
  const Vec3 point(0.2, 0, 0);
  const VectorX q = skeleton.defaultQ(), u = skeleton.defaultU();
  MatrixX A, J;
  VectorX b, g, udot, x, tau = VectorX::LinSpaced(nu, -1, 1);
  const std::vector<PointForce> forces{{last_body, point, Vec3(1, 2, 3)}};
  std::printf("%s: nq = %d, nu = %d, %d bodies\n", label, skeleton.nq(), nu, last_body);
  auto row = [&](const char* what, const std::function<void()>& call) {
    std::printf("  %-58s %9.2f us\n", what, timePerCall(repeats, call));
  };
  row("setState alone", [&] { skeleton.setState(q, u); });
  row("setState + calcMassMatrix (Simbody calcM)", [&] {
    skeleton.setState(q, u);
    skeleton.calcMassMatrix(A);
  });
  row("setState + calcCoriolis + calcGravity", [&] {
    skeleton.setState(q, u);
    skeleton.calcCoriolis(b);
    skeleton.calcGravity(g);
  });
  row("setState + multiplyByMassMatrixInverse", [&] {
    skeleton.setState(q, u);
    skeleton.multiplyByMassMatrixInverse(tau, x);
  });
  row("setState + calcAccelerations (tau, 1 point force)", [&] {
    skeleton.setState(q, u);
    skeleton.calcAccelerations(tau, forces, udot);
  });
  row("calcAccelerations again at the same state (new tau)", [&] {
    tau[0] += 1e-9;
    skeleton.calcAccelerations(tau, forces, udot);
  });
  row("setState + calcStationJacobian (tip)", [&] {
    skeleton.setState(q, u);
    skeleton.calcStationJacobian(last_body, point, J);
  });
  row("calcStationJacobian at a realized state", [&] { skeleton.calcStationJacobian(last_body, point, J); });
  row("setState + calcStationBiasAcceleration (tip)", [&] {
    skeleton.setState(q, u);
    (void)skeleton.calcStationBiasAcceleration(last_body, point);
  });
  row("calcBodyAngularJacobian at a realized state", [&] { skeleton.calcBodyAngularJacobian(last_body, J); });
  row("calcCenterOfMassJacobian at a realized state", [&] { skeleton.calcCenterOfMassJacobian(J); });
  row("setState + calcEnergy", [&] {
    skeleton.setState(q, u);
    (void)skeleton.calcEnergy();
  });
}

}  // namespace
}  // namespace myospace

int main(int argc, char** argv) {
  using namespace myospace;
  const int links = argc > 1 ? std::atoi(argv[1]) : 30;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 2000;
  if (links < 1 || repeats < 1) {
    std::fprintf(stderr, "usage: skeleton_bench [links>=1] [repeats>=1]\n");
    return 2;
  }
  Skeleton chain(buildChain(links, false));
  benchmark(("pin chain of " + std::to_string(links) + " links").c_str(), chain, repeats);
  // 20 links, every third a ball: 7 balls x 3 + 13 pins = 34 dof
  Skeleton mixed(buildChain(20, true));
  benchmark("mixed ball/pin chain (34 dof)", mixed, repeats);
  return 0;
}
