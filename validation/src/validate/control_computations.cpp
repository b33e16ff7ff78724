/// @file control_computations.cpp
/// Computation kinds of the operational-space controller (computations.h): the
/// identities of De Sapio et al. (2005) Eq 20-27 checked against Simbody's forward
/// dynamics, over a sweep of one coordinate.
///
/// At each state: f = Lambda a* + mu + p (Eq 21, 31) and Gamma = J^T f + N^T Gamma_o (Eq 26);
/// Simbody's forward dynamics under Gamma must give J u_dot + Jdot u = a* whatever the
/// posture torque Gamma_o, the posture torque alone must not accelerate the task
/// (J A^-1 N^T Gamma_o = 0), J J-bar = I (Eq 20) and Lambda J A^-1 J^T = I (Eq 22). A^-1 is
/// Simbody's O(n) operator here, independent of the controller's Cholesky factor.
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) The Visual Computer
/// 21(5):289-302.

#include <cmath>

#include "common/error.h"
#include "common/math.h"
#include "control/operational_space.h"
#include "control/task.h"
#include "io/model_xml.h"
#include "skeleton/skeleton.h"
#include "validate/computation_kinds.h"
#include "validate/svg_plot.h"

namespace myospace::validate {

ComputationResult computeOpspaceIdentities(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "model", "station", "axes", "coordinate", "from", "to", "points", "speeds", "posture_torque",
           "task_acceleration"});
  const Model model = readModelXml(resolveCasePath(a.requireString("model"), root));
  Skeleton skeleton(model);
  const std::string station = a.requireString("station");
  std::vector<int> axes;
  for (double v : a.requireNumbers("axes")) {
    if (v != 0 && v != 1 && v != 2) a.fail("axes: " + detail::formatNumber(v) + " is not 0, 1 or 2");
    axes.push_back(static_cast<int>(v));
  }
  const std::string coordinate_name = a.requireString("coordinate");
  const int coordinate = model.findCoordinateIndex(coordinate_name);
  if (coordinate < 0) a.fail("coordinate = \"" + coordinate_name + "\" is not a coordinate of the model");
  const double from = a.requireNumber("from"), to = a.requireNumber("to");
  const int points = static_cast<int>(a.requireNumber("points"));
  if (points < 2 || !(to > from)) a.fail("need points >= 2 and to > from");
  const std::vector<double> speeds = a.requireNumbers("speeds"), posture = a.requireNumbers("posture_torque"),
                            desired = a.requireNumbers("task_acceleration");
  if (static_cast<int>(speeds.size()) != skeleton.nu() || static_cast<int>(posture.size()) != skeleton.nu())
    a.fail("speeds and posture_torque need one value per generalized speed (" + std::to_string(skeleton.nu()) + ")");
  if (desired.size() != axes.size()) a.fail("task_acceleration needs one value per axis");

  TaskStack stack;
  stack.addTask(StationTask::fromStation(skeleton, station, axes), 0);
  OperationalSpace opspace(stack, skeleton);
  const int m = static_cast<int>(axes.size()), nu = skeleton.nu();
  const VectorX u = Eigen::Map<const VectorX>(speeds.data(), nu);
  const VectorX posture_torque = Eigen::Map<const VectorX>(posture.data(), nu);
  const VectorX a_star = Eigen::Map<const VectorX>(desired.data(), m);

  ComputationResult r;
  r.x_label = coordinate_name + " angle";
  r.x_unit = "deg";
  const char* axis_names[3] = {"x", "y", "z"};
  for (int i = 0; i < m; ++i)
    r.columns.push_back({std::string("task_acceleration_") + axis_names[axes[i]],
                         std::string("task acceleration ") + axis_names[axes[i]] + " (Simbody forward dynamics)", "m/s^2"});
  r.columns.push_back({"posture_task_acceleration", "task acceleration of N^T Gamma_o alone, largest component", "m/s^2"});
  r.columns.push_back({"jacobian_identity", "max |J J-bar - I| (Eq 20)", "1"});
  r.columns.push_back({"inertia_identity", "max |Lambda J A^-1 J^T - I| (Eq 22)", "1"});
  for (const ColumnInfo& column : r.columns) {
    Series s;
    s.group = station + " task";
    s.name = column.name.rfind("task_acceleration_", 0) == 0 ? "a* = desired" : "identity";
    s.column = column.name;
    r.series.push_back(s);
  }
  r.reference_label = "exact";
  r.reference_markers = false;

  double worst_condition = 0, worst_condition_x = 0;
  std::vector<VectorX> forces;
  VectorX task_torque, projected, udot, scratch(nu), column_result(nu);
  for (int k = 0; k < points; ++k) {
    const double value = from + (to - from) * k / (points - 1);
    VectorX q = skeleton.defaultQ();
    q[skeleton.coordinateQIndex(coordinate)] = value;
    skeleton.setState(q, u);
    opspace.update(skeleton);
    const TaskLevel& level = opspace.getLevel(0);
    // the controller's torque, and what Simbody does with it
    opspace.calcTaskTorque({a_star}, forces, task_torque);
    opspace.projectPostureTorque(posture_torque, projected);
    skeleton.calcAccelerations(task_torque + projected, {}, udot);
    const VectorX achieved = level.kin.J * udot + level.kin.bias;
    // the posture torque alone: J A^-1 N^T Gamma_o
    skeleton.multiplyByMassMatrixInverse(projected, scratch);
    const VectorX posture_effect = level.kin.J * scratch;
    // J A^-1 J^T column by column with Simbody's operator
    MatrixX JAinvJt(m, m);
    for (int j = 0; j < m; ++j) {
      const VectorX jt = level.kin.J.row(j).transpose();
      skeleton.multiplyByMassMatrixInverse(jt, column_result);
      JAinvJt.col(j) = level.kin.J * column_result;
    }
    const double x = value * 180 / kPi;
    if (level.condition_number > worst_condition) {
      worst_condition = level.condition_number;
      worst_condition_x = x;
    }
    for (int i = 0; i < m; ++i) {
      r.series[i].x.push_back(x);
      r.series[i].reference.push_back(a_star[i]);
      r.series[i].computed.push_back(achieved[i]);
    }
    const double residuals[3] = {posture_effect.cwiseAbs().maxCoeff(),
                                 (level.kin.J * level.Jbar - MatrixX::Identity(m, m)).cwiseAbs().maxCoeff(),
                                 (level.Lambda * JAinvJt - MatrixX::Identity(m, m)).cwiseAbs().maxCoeff()};
    for (int i = 0; i < 3; ++i) {
      r.series[m + i].x.push_back(x);
      r.series[m + i].reference.push_back(0.0);
      r.series[m + i].computed.push_back(residuals[i]);
    }
  }
  r.notes.push_back("model " + a.requireString("model") + ", task: station \"" + station + "\", other coordinates at their defaults, u = (" +
                    a.requireString("speeds") + "), Gamma_o = (" + a.requireString("posture_torque") + ") N m, a* = (" +
                    a.requireString("task_acceleration") + ") m/s^2");
  r.notes.push_back("largest condition number of J A^-1 J^T on the sweep: " + formatShort(worst_condition, 3) + " at " +
                    formatShort(worst_condition_x, 4) + " deg");
  return r;
}

}  // namespace myospace::validate
