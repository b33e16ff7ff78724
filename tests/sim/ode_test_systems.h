#pragma once
// Test systems with closed forms or published reference values, shared by the integrator
// tests (cvode_integrator_test.cpp, rosenbrock_integrator_test.cpp).

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "common/error.h"
#include "common/math.h"
#include "sim/ode_system.h"

namespace myospace {
namespace test_systems {

// ---------------------------------------------------------------------------------------
// Test systems

// y' = -lambda (y - cos t) - sin t: y(t) = cos t + (y0 - 1) e^{-lambda t}. Stiff for
// lambda = 1000 (a transient of 1 ms, then a slow solution).
class StiffLinear : public OdeSystem {
 public:
  explicit StiffLinear(double lambda) : m_lambda(lambda) {}
  int size() const override { return 1; }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = -m_lambda * (y[0] - std::cos(t)) - std::sin(t);
    return OdeStatus::Ok;
  }
  double calcExact(double t, double y0) const {
    return std::cos(t) + (y0 - 1.0) * std::exp(-m_lambda * t);
  }

 private:
  double m_lambda;
};

// Robertson (1966) chemical kinetics, the classic stiff test (Hairer & Wanner, Solving
// ODEs II, sec. IV.1; the CVODE example cvRoberts_dns).
class Robertson : public OdeSystem {
 public:
  int size() const override { return 3; }
  OdeStatus calcDerivative(double, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    ydot[2] = 3e7 * y[1] * y[1];
    ydot[1] = -ydot[0] - ydot[2];
    return OdeStatus::Ok;
  }
  std::string getComponentName(int i) const override {
    return std::string("species") + std::to_string(i + 1) + ".concentration";
  }
  bool hasJacobianPattern() const override { return true; }
  JacobianPattern getJacobianPattern() const override {
    JacobianPattern pattern(3);
    pattern.addBlock(0, 2, 0, 3);
    pattern.add(2, 1);
    return pattern;
  }
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef& y, const ConstVectorRef&,
                         MatrixRef jacobian) override {
    jacobian(0, 0) = -0.04;
    jacobian(0, 1) = 1e4 * y[2];
    jacobian(0, 2) = 1e4 * y[1];
    jacobian(2, 1) = 6e7 * y[1];
    jacobian(1, 0) = 0.04;
    jacobian(1, 1) = -1e4 * y[2] - 6e7 * y[1];
    jacobian(1, 2) = -1e4 * y[1];
    return OdeStatus::Ok;
  }
};

// The 1-D Brusselator with diffusion (Hairer & Wanner, Solving ODEs II, sec. IV.1, problem
// BRUSS), states interleaved [u_1 v_1 u_2 v_2 ...]: a banded Jacobian of bandwidth 2.
class Brusselator : public OdeSystem {
 public:
  explicit Brusselator(int cells) : m_cells(cells) {}
  int size() const override { return 2 * m_cells; }
  OdeStatus calcDerivative(double, const ConstVectorRef& y, VectorRef ydot) override {
    ++m_evaluations;
    const double c = kAlpha * (m_cells + 1) * (m_cells + 1);
    for (int i = 0; i < m_cells; ++i) {
      const double u = y[2 * i], v = y[2 * i + 1];
      const double u_left = i > 0 ? y[2 * i - 2] : 1.0, u_right = i + 1 < m_cells ? y[2 * i + 2] : 1.0;
      const double v_left = i > 0 ? y[2 * i - 1] : 3.0, v_right = i + 1 < m_cells ? y[2 * i + 3] : 3.0;
      ydot[2 * i] = 1 + u * u * v - 4 * u + c * (u_left - 2 * u + u_right);
      ydot[2 * i + 1] = 3 * u - u * u * v + c * (v_left - 2 * v + v_right);
    }
    return OdeStatus::Ok;
  }
  bool hasJacobianPattern() const override { return true; }
  JacobianPattern getJacobianPattern() const override {
    JacobianPattern pattern(size());
    for (int i = 0; i < m_cells; ++i)
      for (int row = 2 * i; row < 2 * i + 2; ++row) {
        pattern.addBlock(row, 1, 2 * i, 2);                       // local reaction
        if (i > 0) pattern.add(row, row - 2);                     // left neighbour
        if (i + 1 < m_cells) pattern.add(row, row + 2);           // right neighbour
      }
    return pattern;
  }
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef& y, const ConstVectorRef&,
                         MatrixRef jacobian) override {
    const double c = kAlpha * (m_cells + 1) * (m_cells + 1);
    for (int i = 0; i < m_cells; ++i) {
      const double u = y[2 * i], v = y[2 * i + 1];
      const int ru = 2 * i, rv = 2 * i + 1;
      jacobian(ru, ru) = 2 * u * v - 4 - 2 * c;
      jacobian(ru, rv) = u * u;
      jacobian(rv, ru) = 3 - 2 * u * v;
      jacobian(rv, rv) = -u * u - 2 * c;
      if (i > 0) jacobian(ru, ru - 2) = c, jacobian(rv, rv - 2) = c;
      if (i + 1 < m_cells) jacobian(ru, ru + 2) = c, jacobian(rv, rv + 2) = c;
    }
    return OdeStatus::Ok;
  }
  VectorX calcInitialState() const {
    VectorX y(size());
    for (int i = 0; i < m_cells; ++i) {
      const double x = (i + 1.0) / (m_cells + 1.0);
      y[2 * i] = 1 + std::sin(2 * kPi * x);
      y[2 * i + 1] = 3;
    }
    return y;
  }
  long getEvaluations() const { return m_evaluations; }

 private:
  static constexpr double kAlpha = 1.0 / 50.0;
  int m_cells;
  long m_evaluations = 0;
};

// y' = -rate (y - input), with a piecewise-constant input the test changes at boundaries.
// Records the largest t at which f saw each input value.
class FirstOrderLag : public OdeSystem {
 public:
  explicit FirstOrderLag(double rate) : m_rate(rate) {}
  int size() const override { return 1; }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = -m_rate * (y[0] - m_input);
    m_latest_time_of_segment = std::max(m_latest_time_of_segment, t);
    return OdeStatus::Ok;
  }
  void setInput(double input) {
    m_input = input;
    m_latest_time_of_segment = -1e300;
  }
  double getLatestTimeOfSegment() const { return m_latest_time_of_segment; }

 private:
  double m_rate;
  double m_input = 0;
  double m_latest_time_of_segment = -1e300;
};

// A point rotating on the unit circle, y = (x, z), y' = omega (-z, x), with projection
// back onto |y| = 1.
class RotatingPoint : public OdeSystem {
 public:
  RotatingPoint(double omega, bool project) : m_omega(omega), m_project(project) {}
  int size() const override { return 2; }
  OdeStatus calcDerivative(double, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = -m_omega * y[1];
    ydot[1] = m_omega * y[0];
    return OdeStatus::Ok;
  }
  bool hasProjection() const override { return m_project; }
  OdeStatus project(double, const ConstVectorRef& y, VectorRef correction, double,
                    VectorRef error) override {
    const double radius = y.norm();
    if (!(radius > 0)) return OdeStatus::Recoverable;
    correction = y / radius - y;
    if (error.size() == 2) {
      // keep only the error's tangential part
      const Eigen::Vector2d normal = (y + correction) / 1.0;
      error -= normal * normal.dot(error);
    }
    return OdeStatus::Ok;
  }

 private:
  double m_omega;
  bool m_project;
};

// x' = x^2 blows up at t = 1 / x(0); z' = -z stays harmless.
class BlowUp : public OdeSystem {
 public:
  int size() const override { return 2; }
  OdeStatus calcDerivative(double, const ConstVectorRef& y, VectorRef ydot) override {
    ydot[0] = -y[0];
    ydot[1] = y[1] * y[1];
    return OdeStatus::Ok;
  }
  std::string getComponentName(int i) const override {
    return i == 0 ? "decay.value" : "blowup.value";
  }
};

// y' = -y, but f fails for t > t_fail, either by status or by throwing.
class FailsLate : public OdeSystem {
 public:
  FailsLate(double t_fail, bool throws) : m_t_fail(t_fail), m_throws(throws) {}
  int size() const override { return 1; }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    if (t > m_t_fail) {
      if (m_throws)
        throw SimulationError("BIClong: fiber_length = -0.01 m; must be > 0");
      return OdeStatus::Unrecoverable;
    }
    ydot[0] = -y[0];
    return OdeStatus::Ok;
  }
  std::string getComponentName(int) const override { return "BIClong.fiber_length"; }

 private:
  double m_t_fail;
  bool m_throws;
};

// A small system shaped like the musculoskeletal plant: nd coordinates q with speeds u
// (q' = u; u' = M^-1 (R F - D u - K q) with a dense constant M) and m "muscles" with an
// activation a (a' = (e(t) - a) / tau) and a length l whose rate follows a force balance,
// l' = (F - a F0) / c, with a nonlinear tendon F(x) = k x + k3 x^3, x = L0 - R^T q - l.
// So u' reads every muscle (dense rows), l' reads q, and q' lacks a diagonal.
class ArrowSystem : public OdeSystem {
 public:
  ArrowSystem(int dofs, int muscles) : m_nd(dofs), m_nm(muscles) {
    MatrixX b(m_nd, m_nd);
    for (int i = 0; i < m_nd; ++i)
      for (int j = 0; j < m_nd; ++j) b(i, j) = 0.3 * std::sin(1.0 + 7 * i + 3 * j);
    m_mass_inverse = (b * b.transpose() + 0.2 * MatrixX::Identity(m_nd, m_nd)).inverse();
    m_r = MatrixX::Zero(m_nd, m_nm);
    for (int k = 0; k < m_nm; ++k) {
      m_r(k % m_nd, k) = (k % 2 ? 1 : -1) * 0.04;
      m_r((k + 1) % m_nd, k) = 0.02;
    }
    m_force.resize(m_nm);
  }
  int size() const override { return 2 * m_nd + 2 * m_nm; }
  OdeStatus calcDerivative(double t, const ConstVectorRef& y, VectorRef ydot) override {
    const auto q = y.segment(0, m_nd);
    const auto u = y.segment(m_nd, m_nd);
    for (int k = 0; k < m_nm; ++k) {
      const double a = y[2 * m_nd + k], l = y[2 * m_nd + m_nm + k];
      const double x = stretch(k, q, l);
      m_force[k] = kStiffness * x + kCubic * x * x * x;
      ydot[2 * m_nd + k] = (excitation(t, k) - a) / kTau;
      ydot[2 * m_nd + m_nm + k] = (m_force[k] - a * kMaxForce) / kDamping;
    }
    ydot.segment(0, m_nd) = u;
    ydot.segment(m_nd, m_nd) =
        m_mass_inverse * (m_r * m_force - kJointDamping * u - kJointStiffness * q);
    return OdeStatus::Ok;
  }
  bool hasJacobianPattern() const override { return true; }
  JacobianPattern getJacobianPattern() const override {
    const int n = size(), nd = m_nd;
    JacobianPattern pattern(n);
    pattern.addBlock(0, nd, nd, nd);           // q' <- u
    pattern.addBlock(nd, nd, 0, 2 * nd);       // u' <- q, u
    pattern.addBlock(nd, nd, 2 * nd + m_nm, m_nm);  // u' <- every l (tendon forces)
    for (int k = 0; k < m_nm; ++k) {
      const int a = 2 * nd + k, l = 2 * nd + m_nm + k;
      pattern.add(a, a);
      pattern.addBlock(l, 1, 0, nd);           // l' <- q (path length)
      pattern.add(l, a);
      pattern.add(l, l);
    }
    return pattern;
  }
  bool hasJacobian() const override { return true; }
  OdeStatus calcJacobian(double, const ConstVectorRef& y, const ConstVectorRef&,
                         MatrixRef jacobian) override {
    const int nd = m_nd;
    const auto q = y.segment(0, nd);
    jacobian.block(0, nd, nd, nd).setIdentity();
    MatrixX dforce_dq(m_nm, nd);  // (test code: allocation is fine here)
    for (int k = 0; k < m_nm; ++k) {
      const int a = 2 * nd + k, l = 2 * nd + m_nm + k;
      const double x = stretch(k, q, y[l]);
      const double slope = kStiffness + 3 * kCubic * x * x;  // dF/dx
      dforce_dq.row(k) = -slope * m_r.col(k).transpose();
      jacobian(a, a) = -1 / kTau;
      jacobian.block(l, 0, 1, nd) = dforce_dq.row(k) / kDamping;
      jacobian(l, a) = -kMaxForce / kDamping;
      jacobian(l, l) = -slope / kDamping;
      jacobian.block(nd, l, nd, 1) = m_mass_inverse * m_r.col(k) * (-slope);
    }
    jacobian.block(nd, 0, nd, nd) =
        m_mass_inverse * (m_r * dforce_dq - kJointStiffness * MatrixX::Identity(nd, nd));
    jacobian.block(nd, nd, nd, nd) = -kJointDamping * m_mass_inverse;
    return OdeStatus::Ok;
  }
  VectorX calcInitialState() const {
    VectorX y = VectorX::Zero(size());
    y.segment(2 * m_nd, m_nm).setConstant(0.1);
    return y;
  }

 private:
  static constexpr double kStiffness = 2e4;     // N/m
  static constexpr double kCubic = 1e7;         // N/m^3
  static constexpr double kMaxForce = 100;      // N
  static constexpr double kDamping = 50;        // N s/m: l' = (F - a F0) / c
  static constexpr double kTau = 0.02;          // s
  static constexpr double kJointDamping = 0.5;  // N m s/rad
  static constexpr double kJointStiffness = 5;  // N m/rad
  template <class Q>
  double stretch(int k, const Q& q, double l) const {
    return 0.001 - m_r.col(k).dot(q) - l;
  }
  static double excitation(double t, int k) { return 0.3 + 0.2 * std::sin(6 * t + k); }
  int m_nd, m_nm;
  MatrixX m_mass_inverse, m_r;
  VectorX m_force;
};

inline double parseFailureTime(const std::string& message) {
  const std::string key = "failed at t = ";
  const auto at = message.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(message.c_str() + at + key.size(), nullptr);
}

}  // namespace test_systems
}  // namespace myospace
