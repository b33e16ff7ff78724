// cvode_bench: Jacobian strategies and linear solvers of CvodeIntegrator on a synthetic
// system shaped like the musculoskeletal plant: nd degrees of freedom (q, u: a dense
// block through the mass matrix) and r muscles with two states each (a, l_M), coupled
// both ways to the block (l_M' reads q, u through path length and speed; u' reads every
// muscle's tendon force through M^-1 R). Prints one line per strategy.
//
// Usage: cvode_bench [dofs=30] [muscles=144] [extra_rhs_cost_us=0] [t_end=1] [only=""]
// extra_rhs_cost_us spins inside every full right-hand side to stand in for the real
// plant's muscle-path and Simbody work (the synthetic f alone costs a few us).
//
// Not part of the test suite; numbers depend on the machine.

#include <Eigen/Cholesky>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/error.h"
#include "sim/cvode_integrator.h"

namespace myospace {
namespace {

class SyntheticPlant : public OdeSystem {
 public:
  SyntheticPlant(int dofs, int muscles, double extra_cost_us)
      : m_nd(dofs), m_nm(muscles), m_extra_cost_us(extra_cost_us) {
    // a dense SPD mass matrix, kg m^2
    MatrixX b(m_nd, m_nd);
    for (int i = 0; i < m_nd; ++i)
      for (int j = 0; j < m_nd; ++j) b(i, j) = 0.05 * std::sin(1.0 + i * 7.0 + j * 3.0);
    m_mass0 = b * b.transpose() + 0.05 * MatrixX::Identity(m_nd, m_nd);
    m_mass = m_mass0;
    m_r0 = MatrixX::Zero(m_nd, m_nm);
    for (int k = 0; k < m_nm; ++k) {
      m_r0(k % m_nd, k) = (k % 2 ? 1 : -1) * (0.02 + 0.0002 * (k % 17));
      m_r0((k + 1) % m_nd, k) = (k % 3 ? 1 : -1) * 0.015;
    }
    m_force.resize(m_nm);
    m_tau.resize(m_nd);
    m_udot.resize(m_nd);
    m_r = m_r0;
    m_llt.compute(m_mass);
  }

  int size() const override { return 2 * m_nd + 2 * m_nm; }

  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    ++m_full_evaluations;
    spin();
    const auto q = y.segment(0, m_nd);
    const auto u = y.segment(m_nd, m_nd);
    updatePosition(q);
    for (int k = 0; k < m_nm; ++k) {
      double a_dot, l_dot;
      m_force[k] = calcMuscle(t, k, q, y[2 * m_nd + k], y[2 * m_nd + m_nm + k], a_dot, l_dot);
      ydot[2 * m_nd + k] = a_dot;
      ydot[2 * m_nd + m_nm + k] = l_dot;
    }
    ydot.segment(0, m_nd) = u;
    calcAcceleration(q, u);
    ydot.segment(m_nd, m_nd) = m_udot;
    return OdeStatus::Ok;
  }

  bool hasJacobianPattern() const override { return true; }
  JacobianPattern getJacobianPattern() const override {
    const int nd = m_nd;
    JacobianPattern pattern(size());
    pattern.addBlock(0, nd, nd, nd);           // q' = u
    pattern.addBlock(nd, nd, 0, 2 * nd);       // u' <- q, u
    pattern.addBlock(nd, nd, 2 * nd + m_nm, m_nm);  // u' <- every l_M (tendon force)
    for (int k = 0; k < m_nm; ++k) {
      const int a = 2 * nd + k, l = 2 * nd + m_nm + k;
      pattern.add(a, a);                       // activation: itself only
      pattern.addBlock(l, 1, 0, nd);           // l_M' <- q (path length)
      pattern.add(l, a);
      pattern.add(l, l);
    }
    return pattern;
  }

  bool hasJacobian() const override { return true; }
  // The plant's structured strategy: q, u columns by forward differences of f; each
  // muscle's columns from that muscle alone, and their effect on u' by M^-1 R_k dF_k.
  OdeStatus calcJacobian(double t, const ConstVectorRef& y, const ConstVectorRef& fy,
                         MatrixRef jacobian) override {
    const int n = size(), nd = m_nd;
    const double sqrt_eps = std::sqrt(std::numeric_limits<double>::epsilon());
    m_y_work = y;
    m_f_work.resize(n);
    for (int j = 0; j < 2 * nd; ++j) {
      const double h = sqrt_eps * std::max(1.0, std::abs(y[j]));
      m_y_work[j] = y[j] + h;
      calcDerivative(t, m_y_work, m_f_work);
      m_y_work[j] = y[j];
      jacobian.col(j) = (m_f_work - fy) / h;
    }
    const auto q = y.segment(0, nd);
    updatePosition(q);
    m_minv_r = m_llt.solve(m_r);  // nd x r: u' per unit tendon force
    for (int k = 0; k < m_nm; ++k) {
      const int ia = 2 * nd + k, il = 2 * nd + m_nm + k;
      const double a = y[ia], l = y[il];
      double a_dot0, l_dot0, a_dot, l_dot;
      const double f0 = calcMuscle(t, k, q, a, l, a_dot0, l_dot0);
      const double ha = sqrt_eps * std::max(1.0, std::abs(a));
      const double fa = calcMuscle(t, k, q, a + ha, l, a_dot, l_dot);
      jacobian(ia, ia) = (a_dot - a_dot0) / ha;
      jacobian(il, ia) = (l_dot - l_dot0) / ha;
      jacobian.block(nd, ia, nd, 1) = m_minv_r.col(k) * ((fa - f0) / ha);
      const double hl = sqrt_eps * std::max(1.0, std::abs(l));
      const double fl = calcMuscle(t, k, q, a, l + hl, a_dot, l_dot);
      jacobian(il, il) = (l_dot - l_dot0) / hl;
      jacobian.block(nd, il, nd, 1) = m_minv_r.col(k) * ((fl - f0) / hl);
    }
    return OdeStatus::Ok;
  }

  VectorX calcInitialState() const {
    VectorX y = VectorX::Zero(size());
    for (int k = 0; k < m_nm; ++k) {
      y[2 * m_nd + k] = 0.2;
      y[2 * m_nd + m_nm + k] = kOptimalLength;
    }
    // start near equilibrium: tendon just taut
    return y;
  }
  long getFullEvaluations() const { return m_full_evaluations; }

 private:
  static constexpr double kOptimalLength = 0.1;  // m
  static constexpr double kSlackLength = 0.2;    // m
  static constexpr double kMaxForce = 500;       // N
  static constexpr double kMaxVelocity = 1.0;    // m/s (10 optimal lengths/s)

  void spin() const {
    if (m_extra_cost_us <= 0) return;
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() <
           m_extra_cost_us) {
    }
  }

  template <class Q>
  void updatePosition(const Q& q) {
    for (int j = 0; j < m_nd; ++j) m_mass(j, j) = m_mass0(j, j) + 0.02 * std::cos(q[j]) * std::cos(q[j]);
    m_llt.compute(m_mass);
    for (int k = 0; k < m_nm; ++k)
      for (int j : {k % m_nd, (k + 1) % m_nd}) m_r(j, k) = m_r0(j, k) * (1 + 0.2 * std::sin(q[j]));
  }

  // tendon force (N) and the muscle's state rates
  template <class Q>
  double calcMuscle(double t, int k, const Q& q, double a, double l, double& a_dot,
                    double& l_dot) const {
    const double excitation = 0.3 + 0.2 * std::sin(2 * kPi * t + k);
    const double tau = excitation > a ? 0.01 * (0.5 + 1.5 * a) : 0.04 / (0.5 + 1.5 * a);
    a_dot = (excitation - a) / tau;
    // path length from the moment arms r = -dl/dq (the fibre velocity follows from
    // the force balance, so the path speed does not enter, as in an elastic tendon)
    double length = kOptimalLength + kSlackLength + 0.002;
    for (int j : {k % m_nd, (k + 1) % m_nd})
      length -= m_r0(j, k) * (q[j] - 0.2 * std::cos(q[j]) + 0.2);
    const double strain = (length - l - kSlackLength) / kSlackLength;
    constexpr double kSharpness = 400;
    const double force = kMaxForce * 30 * std::log1p(std::exp(kSharpness * strain)) / kSharpness;
    const double x = (l / kOptimalLength - 1) / 0.45;
    const double active = std::exp(-x * x);
    const double passive = 0.02 * std::exp(5 * (l / kOptimalLength - 1));
    l_dot = 0.25 * kMaxVelocity * (force / kMaxForce - passive - a * active) / (a * active + 0.1);
    return force;
  }

  template <class Q>
  void calcAcceleration(const Q& q, const Q& u) {
    m_tau = m_r * m_force;
    for (int j = 0; j < m_nd; ++j) m_tau[j] += -2.0 * u[j] - 20.0 * q[j] - 5.0 * std::sin(q[j]);
    m_udot = m_llt.solve(m_tau);
  }

  int m_nd, m_nm;
  double m_extra_cost_us;
  MatrixX m_mass0, m_mass, m_r0, m_r, m_minv_r;
  Eigen::LLT<MatrixX> m_llt;
  VectorX m_force, m_tau, m_udot, m_y_work, m_f_work;
  long m_full_evaluations = 0;
};

struct Strategy {
  const char* name;
  JacobianMethod jacobian;
  LinearSolverKind solver;
  long jacobian_update_interval;
  double max_gamma_change;
};

}  // namespace
}  // namespace myospace

int main(int argc, char** argv) {
  using namespace myospace;
  const int dofs = argc > 1 ? std::atoi(argv[1]) : 30;
  const int muscles = argc > 2 ? std::atoi(argv[2]) : 144;
  const double extra_us = argc > 3 ? std::atof(argv[3]) : 0.0;
  const double t_end = argc > 4 ? std::atof(argv[4]) : 1.0;
  const std::string only = argc > 5 ? argv[5] : "";  // run strategies whose name contains it

  const Strategy strategies[] = {
      {"cvode-dq + dense", JacobianMethod::CvodeDifferenceQuotient, LinearSolverKind::Dense, 51, 0.3},
      {"coloured-dq + dense", JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::Dense, 51, 0.3},
      {"coloured-dq + klu", JacobianMethod::ColoredDifferenceQuotient, LinearSolverKind::SparseKlu, 51, 0.3},
      {"structured + dense", JacobianMethod::Analytic, LinearSolverKind::Dense, 51, 0.3},
      {"structured + klu", JacobianMethod::Analytic, LinearSolverKind::SparseKlu, 51, 0.3},
      {"structured + klu, J every 200", JacobianMethod::Analytic, LinearSolverKind::SparseKlu, 200, 0.3},
      {"structured + klu, J 200, dgamma 1", JacobianMethod::Analytic, LinearSolverKind::SparseKlu, 200, 1.0},
  };
  std::printf("synthetic plant: %d dofs, %d muscles, n = %d, extra f cost %.0f us, t_end %.2f s\n",
              dofs, muscles, 2 * dofs + 2 * muscles, extra_us, t_end);
  {
    // cost of one full right-hand side
    SyntheticPlant plant(dofs, muscles, extra_us);
    const VectorX y = plant.calcInitialState();
    VectorX f(y.size());
    constexpr int kRepeats = 2000;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kRepeats; ++i) plant.calcDerivative(1e-3 * i, y, f);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / kRepeats;
    std::printf("one f evaluation: %.2f us\n", us);
  }
  std::printf("%-32s %7s %7s %9s %9s %7s %7s %9s %10s\n", "strategy", "steps", "groups",
              "f(steps)", "f(jac)", "jacs", "setups", "f total", "wall [s]");
  VectorX reference;
  for (const Strategy& strategy : strategies) {
    if (std::string(strategy.name).find(only) == std::string::npos) continue;
    SyntheticPlant plant(dofs, muscles, extra_us);
    CvodeSettings settings;
    settings.relative_tolerance = 1e-6;
    settings.absolute_tolerance = 1e-8;
    settings.jacobian = strategy.jacobian;
    settings.linear_solver = strategy.solver;
    settings.jacobian_update_interval = strategy.jacobian_update_interval;
    settings.max_gamma_change = strategy.max_gamma_change;
    CvodeIntegrator integrator(plant, settings);
    try {
      integrator.integrate(0.0, plant.calcInitialState(), t_end,
                           CvodeIntegrator::makeUniformTimes(0.0, t_end, 100.0), {}, nullptr);
    } catch (const SimulationError& error) {
      std::printf("%-32s failed: %s\n", strategy.name, error.what());
      continue;
    }
    const IntegratorStatistics s = integrator.getStatistics();
    if (reference.size() == 0) reference = integrator.getState();
    const double difference = (integrator.getState() - reference).cwiseAbs().maxCoeff();
    std::printf("%-32s %7ld %7d %9ld %9ld %7ld %7ld %9ld %10.4f  (|y - y_ref| %.1e; full f %ld)\n",
                strategy.name, s.steps, integrator.getJacobianGroupCount(), s.rhs_evaluations,
                s.jacobian_rhs_evaluations, s.jacobian_evaluations, s.linear_solver_setups,
                s.getTotalRhsEvaluations(), s.wall_time, difference, plant.getFullEvaluations());
  }
  return 0;
}
