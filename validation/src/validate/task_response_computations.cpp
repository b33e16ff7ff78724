/// @file task_response_computations.cpp
/// The computation kind task_error_response (computations.h): the closed-loop task error
/// of the scenario's controller in ideal-torque, continuous mode against its closed form.
///
/// With the exact model, f = Lambda f* + mu + p (Eq 30, 31) and f* = x_d'' - K_v e' - K_x e
/// with e = x - x_d (Eq 30, 38), the task obeys e'' + K_v e' + K_x e = 0 whatever the
/// posture torque in the null space. After a step of a constant target at t = 0, with the
/// arm at rest (e'(0) = 0), each task coordinate's error is, with omega = sqrt(K_x) and
/// zeta = K_v / (2 omega):
///   critical (zeta = 1):  e(t) = e0 (1 + omega t) exp(-omega t)
///   under    (zeta < 1):  e(t) = e0 exp(-zeta omega t) (cos(omega_d t) + zeta omega / omega_d sin(omega_d t)),
///                         omega_d = omega sqrt(1 - zeta^2)
///   over     (zeta > 1):  e(t) = e0 (r2 exp(r1 t) - r1 exp(r2 t)) / (r2 - r1),
///                         r1,2 = -zeta omega +- omega sqrt(zeta^2 - 1)
/// The simulation (Simbody plant, CVODE) is compared with it over time.
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) The Visual Computer
/// 21(5):289-302, Eq 30, 31, 38.

#include <cmath>

#include "common/error.h"
#include "common/math.h"
#include "io/model_xml.h"
#include "sim/simulation.h"
#include "validate/computation_kinds.h"
#include "validate/svg_plot.h"

namespace myospace::validate {
namespace {

/// e(t) / e0 of e'' + kv e' + kx e = 0 from e(0) = e0, e'(0) = 0 (kx > 0 1/s^2, kv > 0 1/s).
double calcStepResponseShape(double kx, double kv, double t) {
  const double omega = std::sqrt(kx), zeta = kv / (2 * omega);
  constexpr double kCriticalBand = 1e-12;  // |zeta - 1| below which the closed forms coincide to rounding
  if (std::abs(zeta - 1) < kCriticalBand) return (1 + omega * t) * std::exp(-omega * t);
  if (zeta < 1) {
    const double omega_d = omega * std::sqrt(1 - zeta * zeta);
    return std::exp(-zeta * omega * t) * (std::cos(omega_d * t) + zeta * omega / omega_d * std::sin(omega_d * t));
  }
  const double root = omega * std::sqrt(zeta * zeta - 1);
  const double r1 = -zeta * omega + root, r2 = -zeta * omega - root;
  return (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
}

}  // namespace

ComputationResult computeTaskErrorResponse(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "model", "station", "axes", "kx", "kv", "target", "posture", "end_time", "relative_tolerance",
           "output_rate"});
  const std::string model_file = a.requireString("model");
  const Model model = readModelXml(resolveCasePath(model_file, root));
  const std::string station = a.requireString("station");
  if (model.findStationIndex(station) < 0) a.fail("station = \"" + station + "\" is not a station of " + model_file);
  std::vector<int> axes;
  for (double v : a.requireNumbers("axes")) {
    if (v != 0 && v != 1 && v != 2) a.fail("axes: " + detail::formatNumber(v) + " is not 0, 1 or 2");
    axes.push_back(static_cast<int>(v));
  }
  const double kx = a.requireNumber("kx"), kv = a.requireNumber("kv");
  if (!(kx > 0) || !(kv > 0)) a.fail("kx = " + detail::formatNumber(kx) + ", kv = " + detail::formatNumber(kv) + "; both must be > 0");
  const std::vector<double> target = a.requireNumbers("target");
  if (target.size() != axes.size()) a.fail("target needs one value per axis (" + std::to_string(axes.size()) + ")");
  const std::string posture = a.has("posture") ? a.requireWord("posture", {"joint_centering", "none"}) : "joint_centering";
  const double end_time = a.requireNumber("end_time");
  const double rtol = a.number("relative_tolerance", 1e-10);
  const double rate = a.number("output_rate", 100);
  if (!(end_time > 0) || !(rtol > 0) || !(rate > 0)) a.fail("end_time, relative_tolerance and output_rate must be > 0");

  Scenario s;
  s.name = c.name;
  s.model_file = resolveCasePath(model_file, root);
  s.end_time = end_time;
  s.integrator.relative_tolerance = rtol;
  s.integrator.absolute_tolerance = rtol;
  s.output.rate = rate;
  s.controller.enabled = true;
  s.controller.actuation = ControllerSpec::Actuation::Torques;  // ideal torques: the model is exact
  s.controller.rate = 0;                                         // continuous, inside the right-hand side
  TaskSpec task;
  task.name = station;
  task.kind = "station";
  task.attributes["station"] = station;
  std::string axes_text;
  for (int axis : axes) axes_text += std::string(axes_text.empty() ? "" : " ") + "xyz"[axis];
  task.attributes["axes"] = axes_text;
  task.kx = {kx};
  task.kv = {kv};
  TaskSpec::Goal goal;
  goal.value = target;  // duration 0: a step of the target at t = 0
  task.goals.push_back(goal);
  s.controller.tasks.push_back(task);
  s.controller.posture.potential =
      posture == "none" ? PostureSpec::Potential::None : PostureSpec::Potential::JointCentering;

  Simulation simulation(model, s);
  const Trajectory t = simulation.run();
  if (!t.complete) throw SimulationError("task_error_response: " + t.failure);
  // the closed form starts at rest: check that the run does
  for (const std::string& coordinate : model.coordinateNames())
    if (t.column(coordinate + ".u").front() != 0.0)
      a.fail("the model's default speeds must be zero (" + coordinate + ".u = " +
             detail::formatNumber(t.column(coordinate + ".u").front()) + " rad/s at t = 0)");

  const char* axis_names[3] = {"x", "y", "z"};
  ComputationResult r;
  r.x_label = "time";
  r.x_unit = "s";
  r.reference_label = "closed form";
  r.computed_label = "myospace";
  r.reference_markers = false;
  const size_t m = axes.size(), rows = t.numRows();
  std::vector<std::vector<double>> measured(m);
  std::vector<double> e0(m);
  for (size_t i = 0; i < m; ++i) {
    const std::string axis = axis_names[axes[i]];
    measured[i] = t.column(station + "." + axis);
    e0[i] = measured[i].front() - target[i];
    r.columns.push_back({"position_" + axis, station + " " + axis, "m"});
    Series series;
    series.group = station + " " + axis;
    series.name = station + " " + axis;
    series.column = "position_" + axis;
    r.series.push_back(std::move(series));
  }
  r.columns.push_back({"deviation", "|x - x_closed form|", "m"});
  Series deviation;
  deviation.group = "deviation from the closed form";
  deviation.name = "|x - x_closed form|";
  deviation.column = "deviation";
  double initial_error = 0;
  for (double e : e0) initial_error += e * e;
  initial_error = std::sqrt(initial_error);
  for (size_t k = 0; k < rows; ++k) {
    const double time = t.times[k] - t.times.front();
    const double shape = calcStepResponseShape(kx, kv, time);
    double squared = 0;
    for (size_t i = 0; i < m; ++i) {
      const double analytic = target[i] + e0[i] * shape;
      r.series[i].x.push_back(t.times[k]);
      r.series[i].reference.push_back(analytic);
      r.series[i].computed.push_back(measured[i][k]);
      squared += (measured[i][k] - analytic) * (measured[i][k] - analytic);
    }
    deviation.x.push_back(t.times[k]);
    deviation.reference.push_back(0.0);
    deviation.computed.push_back(std::sqrt(squared));
  }
  r.series.push_back(std::move(deviation));

  const double omega = std::sqrt(kx), zeta = kv / (2 * omega);
  r.notes.push_back("model " + model_file + ", ideal joint torques computed continuously (Eq 30, 31, 38), task: station \"" +
                    station + "\", K_x = " + detail::formatNumber(kx) + " 1/s^2, K_v = " + detail::formatNumber(kv) +
                    " 1/s (omega = " + formatShort(omega, 4) + " rad/s, zeta = " + formatShort(zeta, 4) +
                    "), target stepped at t = 0 to (" + a.requireString("target") + ") m, initial error " +
                    formatShort(initial_error * 1000, 4) + " mm, posture " + posture + " in the null space");
  r.notes.push_back("CVODE rtol = atol = " + detail::formatNumber(rtol) + "; " + simulation.statistics().summary());
  return r;
}

}  // namespace myospace::validate
