// Tests of the ROS2 Rosenbrock-W integrator (lib/sim/rosenbrock_integrator.h) on problems
// with closed forms or published reference values.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "common/error.h"
#include "ode_test_systems.h"
#include "sim/cvode_integrator.h"
#include "sim/rosenbrock_integrator.h"

namespace myospace {
namespace {

using namespace test_systems;

// x' = v, v' = -w^2 x: x = cos(w t). Its Jacobian can be given scaled by a factor (a wrong
// Jacobian: ROS2 is a W-method and keeps its order for any matrix in W), and with or
// without a sparsity pattern (KLU or the dense LU).
class Oscillator : public OdeSystem {
 public:
  Oscillator(double omega, double jacobian_scale, bool pattern)
      : m_omega(omega), m_scale(jacobian_scale), m_pattern(pattern) {}
  int size() const override { return 2; }
  OdeStatus calcDerivative(double, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = y[1];
    ydot[1] = -m_omega * m_omega * y[0];
    return OdeStatus::Ok;
  }
  bool hasJacobianPattern() const override { return m_pattern; }
  JacobianPattern getJacobianPattern() const override {
    JacobianPattern p(2);
    p.add(0, 1);
    p.add(1, 0);
    return p;
  }
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef&, const ConstVectorRef&, MatrixRef j) override {
    j(0, 1) = m_scale;
    j(1, 0) = -m_scale * m_omega * m_omega;
    return OdeStatus::Ok;
  }

 private:
  double m_omega, m_scale;
  bool m_pattern;
};

// The shared test systems with their (exact) Jacobians.
class StiffLinearWithJacobian : public StiffLinear {
 public:
  explicit StiffLinearWithJacobian(double lambda) : StiffLinear(lambda), m_lambda(lambda) {}
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef&, const ConstVectorRef&, MatrixRef j) override {
    j(0, 0) = -m_lambda;
    return OdeStatus::Ok;
  }

 private:
  double m_lambda;
};

class LagWithJacobian : public FirstOrderLag {
 public:
  explicit LagWithJacobian(double rate) : FirstOrderLag(rate), m_rate(rate) {}
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef&, const ConstVectorRef&, MatrixRef j) override {
    j(0, 0) = -m_rate;
    ++jacobians;
    return OdeStatus::Ok;
  }
  int jacobians = 0;

 private:
  double m_rate;
};

class RotatingWithJacobian : public RotatingPoint {
 public:
  RotatingWithJacobian(double omega, bool project) : RotatingPoint(omega, project), m_omega(omega) {}
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef&, const ConstVectorRef&, MatrixRef j) override {
    j(0, 1) = -m_omega;
    j(1, 0) = m_omega;
    return OdeStatus::Ok;
  }

 private:
  double m_omega;
};

class BlowUpWithJacobian : public BlowUp {
 public:
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef& y, const ConstVectorRef&, MatrixRef j) override {
    j(0, 0) = -1;
    j(1, 1) = 2 * y[1];
    return OdeStatus::Ok;
  }
};

class FailsLateWithJacobian : public FailsLate {
 public:
  using FailsLate::FailsLate;
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef&, const ConstVectorRef&, MatrixRef j) override {
    j(0, 0) = -1;
    return OdeStatus::Ok;
  }
};

// Robertson's Jacobian without its pattern: the dense LU path.
class RobertsonDense : public Robertson {
 public:
  bool hasJacobianPattern() const override { return false; }
};

// Tolerances so loose that every step passes the error test: steps of exactly max_step.
RosenbrockSettings fixedSteps(double h) {
  RosenbrockSettings s;
  s.relative_tolerance = 1e12;
  s.absolute_tolerance = 1e12;
  s.max_step = h;
  return s;
}

double oscillatorError(double h, double jacobian_scale, bool pattern) {
  const double omega = 2 * kPi;
  Oscillator system(omega, jacobian_scale, pattern);
  RosenbrockIntegrator integrator(system, fixedSteps(h));
  const double t_end = 0.3;
  integrator.integrate(0.0, Eigen::Vector2d(1, 0), t_end, {}, {}, nullptr);
  REQUIRE(integrator.getStatistics().steps == std::lround(t_end / h));
  const VectorX& y = integrator.getState();
  return std::hypot(y[0] - std::cos(omega * t_end), (y[1] + omega * std::sin(omega * t_end)) / omega);
}

}  // namespace

TEST_CASE("ROS2 converges at order 2 with the exact Jacobian and with a wrong one (a W-method)", "[rosenbrock]") {
  // 0.3 periods of x'' = -(2 pi)^2 x with fixed steps h = 1/100 and 1/200 (not a whole period,
  // where the phase error cancels to higher order in x): the global error of
  // an order-2 method falls by 2^2 = 4 when h halves (measured 3.9-4.0). A bound of [3.5, 4.5]
  // fails an order-1 method (ratio 2) and order 3 (8). With the Jacobian scaled by 0.5 (so
  // W = I - gamma h J/2) the order must stay 2: Verwer et al.'s W-method property, which is
  // what lets the integrator keep a Jacobian for many steps.
  for (bool pattern : {true, false}) {
    for (double scale : {1.0, 0.5}) {
      const double coarse = oscillatorError(0.01, scale, pattern), fine = oscillatorError(0.005, scale, pattern);
      INFO("pattern " << pattern << ", Jacobian x " << scale << ": errors " << coarse << ", " << fine << ", ratio "
                      << coarse / fine);
      CHECK(coarse / fine > 3.5);
      CHECK(coarse / fine < 4.5);
      CHECK(coarse < 0.1);  // and it is an error, not a blow-up
    }
  }
}

TEST_CASE("ROS2 follows a stiff linear problem with few steps and a global error near its tolerance", "[rosenbrock]") {
  // y' = -1e4 (y - cos t) - sin t, y(0) = 2: a 0.1 ms transient, then y = cos t. An explicit
  // method needs h < 2e-4 s (50000 steps to t = 10); L-stable ROS2 takes steps set by the
  // slow solution. Global error at rtol 1e-6, atol 1e-8: measured 3.2e-6 over 100 outputs
  // (interpolated by the Hermite cubic between steps); 1e-5 leaves a margin of 3 and fails the
  // method with its error estimate filtered through W^-1 (0.05 at the same tolerance: the
  // filter hides the error of the stiff, forced component).
  StiffLinearWithJacobian system(1e4);
  RosenbrockSettings settings;
  settings.relative_tolerance = 1e-6;
  settings.absolute_tolerance = 1e-8;
  settings.max_step = 0.1;
  RosenbrockIntegrator integrator(system, settings);
  const double y0 = 2.0;
  double worst = 0;
  integrator.integrate(0.0, VectorX::Constant(1, y0), 10.0, CvodeIntegrator::makeUniformTimes(0.0, 10.0, 10.0), {},
                       [&](double t, const VectorX& y) {
                         worst = std::max(worst, std::abs(y[0] - system.calcExact(t, y0)));
                       });
  const IntegratorStatistics stats = integrator.getStatistics();
  INFO("worst error " << worst << ", steps " << stats.steps << ", rejected " << stats.error_test_failures
                      << ", Jacobians " << stats.jacobian_evaluations << ", factorisations "
                      << stats.linear_solver_setups);
  CHECK(worst < 1e-5);
  CHECK(stats.steps < 50000 / 4);
  CHECK(integrator.getTime() == 10.0);
}

TEST_CASE("ROS2 matches Robertson's kinetics at t = 40 with KLU and with the dense LU", "[rosenbrock]") {
  // Reference (Hairer & Wanner; the CVODE and IDA example outputs at t = 40). ROS2 is of order
  // 2: at rtol 1e-7 its global error here is measured up to 1.6e-7 relative (y2); 2e-6 is a
  // bound with a margin of 12 that fails a wrong stage or a Jacobian that is not used (the
  // problem is stiff: eigenvalues to -1e4).
  const double kReference[3] = {0.7158270687, 9.185534764e-6, 0.2841637457};
  for (bool dense : {false, true}) {
    Robertson sparse_system;
    RobertsonDense dense_system;
    OdeSystem& system = dense ? static_cast<OdeSystem&>(dense_system) : sparse_system;
    RosenbrockSettings settings;
    settings.relative_tolerance = 1e-7;
    settings.absolute_tolerances = Eigen::Vector3d(1e-12, 1e-16, 1e-12);
    settings.max_step = 1.0;
    RosenbrockIntegrator integrator(system, settings);
    integrator.integrate(0.0, Eigen::Vector3d(1, 0, 0), 40.0, {}, {}, nullptr);
    const VectorX& y = integrator.getState();
    for (int i = 0; i < 3; ++i) {
      INFO((dense ? "dense" : "KLU") << ": y" << i + 1 << " relative error "
                                     << std::abs(y[i] - kReference[i]) / kReference[i] << " in "
                                     << integrator.getStatistics().steps << " steps");
      CHECK(std::abs(y[i] - kReference[i]) <= 2e-6 * kReference[i]);
    }
    // mass is conserved by the equations and by every linear one-step method: to roundoff
    CHECK(std::abs(y.sum() - 1.0) < 1e-12);
  }
}

TEST_CASE("ROS2 stops exactly at boundaries, and a boundary costs no Jacobian and no factorisation", "[rosenbrock]") {
  // y' = -20 (y - input), the input switching at 0.3 and 0.7 (closed form per segment). Steps
  // never cross a boundary; the Jacobian of the start serves the run (its matrix does not
  // change) and W is refactored only when the step changes by more than the slack.
  const double k = 20.0;
  const std::vector<double> boundaries = {0.3, 0.7};
  const double inputs[] = {0.0, 1.0, -0.5};
  LagWithJacobian system(k);
  RosenbrockSettings settings;
  settings.relative_tolerance = 1e-6;
  settings.absolute_tolerance = 1e-8;
  settings.max_step = 0.05;
  RosenbrockIntegrator integrator(system, settings);
  auto exact = [&](double t) {
    double y = 0.8, t_start = 0.0;
    for (int segment = 0; segment < 3; ++segment) {
      const double t_end = segment < 2 ? boundaries[static_cast<size_t>(segment)] : 1e9;
      const double u = inputs[segment];
      const double y_here = u + (y - u) * std::exp(-k * (std::min(t, t_end) - t_start));
      if (t <= t_end) return y_here;
      y = y_here;
      t_start = t_end;
    }
    return y;
  };
  int segment = 0;
  bool crossed = false;
  system.setInput(inputs[0]);
  double worst = 0;
  integrator.integrate(
      0.0, VectorX::Constant(1, 0.8), 1.0, CvodeIntegrator::makeUniformTimes(0.0, 1.0, 200.0), boundaries,
      [&](double t, const VectorX& y) { worst = std::max(worst, std::abs(y[0] - exact(t))); },
      [&](double t, VectorX&) {
        if (system.getLatestTimeOfSegment() > t) crossed = true;
        system.setInput(inputs[++segment]);
      });
  const IntegratorStatistics stats = integrator.getStatistics();
  INFO("worst " << worst << ", steps " << stats.steps << ", Jacobians " << system.jacobians << ", factorisations "
                << stats.linear_solver_setups << ", rejected " << stats.error_test_failures);
  CHECK_FALSE(crossed);
  CHECK(segment == 2);
  CHECK(stats.reinitializations == 3);
  // rtol 1e-6 on a contractive scalar problem, outputs from the Hermite cubic: measured 6.4e-7
  CHECK(worst < 1e-5);
  // one Jacobian per jacobian_update_interval (100) steps, at most one per rejected step, none
  // per boundary
  CHECK(system.jacobians <= stats.steps / 100 + stats.error_test_failures + 1);
  CHECK(stats.linear_solver_setups < stats.steps / 4);
}

TEST_CASE("ROS2 keeps a projected rotating point on the unit circle, outputs between steps included", "[rosenbrock]") {
  // every accepted step and every interpolated output is projected; the phase stays within
  // the integration error (rtol 1e-7 over five turns of an order-2 method: measured 3.2e-6)
  const double omega = 2 * kPi;
  RotatingWithJacobian system(omega, true);
  RosenbrockSettings settings;
  settings.relative_tolerance = 1e-7;
  settings.absolute_tolerance = 1e-9;
  settings.max_step = 0.1;
  RosenbrockIntegrator integrator(system, settings);
  double worst_radius = 0, worst_position = 0;
  integrator.integrate(0.0, Eigen::Vector2d(1, 0), 5.0, CvodeIntegrator::makeUniformTimes(0.0, 5.0, 100.0), {},
                       [&](double t, const VectorX& y) {
                         worst_radius = std::max(worst_radius, std::abs(y.norm() - 1.0));
                         worst_position = std::max(
                             worst_position, (y - Eigen::Vector2d(std::cos(omega * t), std::sin(omega * t))).norm());
                       });
  INFO("radius " << worst_radius << ", position " << worst_position);
  CHECK(worst_radius < 1e-12);
  CHECK(worst_position < 1e-3);
  CHECK(integrator.getStatistics().projection_evaluations > 0);
}

TEST_CASE("ROS2 failures name the time, the reason and the components", "[rosenbrock]") {
  SECTION("a blow-up: x' = x^2 from x = 1 ends at t = 1") {
    BlowUpWithJacobian system;
    RosenbrockSettings settings;
    settings.relative_tolerance = 1e-6;
    settings.absolute_tolerance = 1e-8;
    settings.max_step = 0.1;
    RosenbrockIntegrator integrator(system, settings);
    try {
      integrator.integrate(0.0, Eigen::Vector2d(1, 1), 2.0, {}, {}, nullptr);
      FAIL("no failure");
    } catch (const SimulationError& e) {
      const std::string m = e.what();
      INFO(m);
      CHECK(m.find("blowup.value") != std::string::npos);
      const double t = parseFailureTime(m);
      // the exact blow-up is at t = 1; the numerical solution's, shifted by the global error of
      // an order-2 method at rtol 1e-6 (measured 1 + 2.5e-6), is where the step collapses
      CHECK(t > 0.99);
      CHECK(t < 1.01);
    }
  }
  SECTION("a right-hand side that throws or fails for good") {
    for (bool throws : {true, false}) {
      FailsLateWithJacobian system(0.5, throws);
      RosenbrockIntegrator integrator(system, fixedSteps(0.01));
      try {
        integrator.integrate(0.0, VectorX::Constant(1, 1.0), 1.0, {}, {}, nullptr);
        FAIL("no failure");
      } catch (const SimulationError& e) {
        const std::string m = e.what();
        INFO(m);
        CHECK(m.find(throws ? "BIClong: fiber_length = -0.01 m" : "failed for good") != std::string::npos);
        const double t = parseFailureTime(m);  // the step from 0.5 (to roundoff) whose stage is past it
        CHECK(t > 0.49);
        CHECK(t < 0.52);
      }
    }
  }
}

TEST_CASE("ROS2 refuses bad settings naming the setting and its value", "[rosenbrock]") {
  Oscillator system(1.0, 1.0, true);
  RosenbrockSettings s;
  s.relative_tolerance = 0;
  CHECK_THROWS_WITH(RosenbrockIntegrator(system, s), Catch::Contains("relative_tolerance = 0"));
  s = RosenbrockSettings();
  s.max_step = 0;
  CHECK_THROWS_WITH(RosenbrockIntegrator(system, s), Catch::Contains("max_step = 0"));
  StiffLinear no_jacobian(1.0);
  CHECK_THROWS_WITH(RosenbrockIntegrator(no_jacobian), Catch::Contains("calcJacobian"));
}

}  // namespace myospace
