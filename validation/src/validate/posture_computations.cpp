/// @file posture_computations.cpp
/// The computation kind reach_effort_minimum (computations.h): the paper's Fig 5 and 7.
///
/// Each variant (a model with its posture gains) runs a reaching scenario; the settled
/// posture is compared with the minimum of U_p (Eq 33, stiff-tendon K_Gamma, the
/// potential the controller descends in the task's null space, Eq 35) along the
/// self-motion manifold at the hand target, traced independently of the controller by
/// Newton continuation (self_motion.h). Optionally: a variant with stronger distal muscles
/// should settle with the shoulder raised, one with stronger proximal muscles lowered,
/// relative to a nominal variant (Fig 7).
///
/// Reference: De Sapio V, Warren J, Khatib O, Delp S (2005) The Visual Computer
/// 21(5):289-302, Fig 5 and 7.

#include <cmath>
#include <map>

#include "common/error.h"
#include "common/math.h"
#include "control/muscle_actuation.h"
#include "control/posture.h"
#include "io/model_xml.h"
#include "io/scenario_xml.h"
#include "sim/simulation.h"
#include "validate/computation_kinds.h"
#include "validate/self_motion.h"
#include "validate/svg_plot.h"

namespace myospace::validate {
namespace {

constexpr double kDegree = kPi / 180;

struct VariantRun {
  std::string name;
  std::vector<double> times;
  std::vector<std::vector<double>> angles;  // per coordinate, deg
  Eigen::VectorXd settled;                  // q at the end, rad
  double hand_error = 0;                    // m, at the end
  SelfMotionManifold manifold;
  double settled_potential = 0;
};

}  // namespace

ComputationResult computeReachEffortMinimum(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "scenario", "models", "names", "posture_kp", "posture_kd", "end_time", "sweep_coordinate", "step",
           "effort_x", "raised", "lowered", "relative_to", "side_margin"});
  const Scenario base = readScenarioXml(resolveCasePath(a.requireString("scenario"), root));
  const std::vector<std::string> models = a.requireWords("models"), names = a.requireWords("names");
  const std::vector<double> kp = a.requireNumbers("posture_kp"), kd = a.requireNumbers("posture_kd");
  if (names.size() != models.size() || kp.size() != models.size() || kd.size() != models.size())
    a.fail("models, names, posture_kp and posture_kd need one entry per variant (" + std::to_string(models.size()) + " models)");
  const double end_time = a.number("end_time", base.end_time);
  const double step = a.number("step", 0.05) * kDegree;
  if (!(end_time > base.start_time) || !(step > 0)) a.fail("need end_time > the scenario's start and step > 0");
  const std::string effort_x = a.has("effort_x") ? a.requireWord("effort_x", {"deviation", "angle"}) : "deviation";
  auto attribute = [&](const char* name) {
    const auto& a = base.controller.tasks[0].attributes;
    return a.count(name) ? a.at(name) : std::string();
  };
  if (!base.controller.enabled || base.controller.tasks.size() != 1 || base.controller.tasks[0].kind != "station" ||
      attribute("station").empty() || attribute("axes") != "x y" || base.controller.tasks[0].goals.empty())
    a.fail("scenario: needs a controller with one station task on axes x y with a target");
  const TaskSpec& task = base.controller.tasks[0];
  const std::vector<double>& target = task.goals.back().value;

  ComputationResult r;
  std::vector<VariantRun> runs;
  for (size_t v = 0; v < models.size(); ++v) {
    Scenario s = base;
    s.model_file = resolveCasePath(models[v], root);
    s.end_time = end_time;
    s.controller.posture.kp = kp[v];
    s.controller.posture.kd = kd[v];
    const Model model = readModelXml(s.model_file);
    const std::string sweep_name = a.string("sweep_coordinate", model.coordinateNames()[0]);
    const int sweep = model.findCoordinateIndex(sweep_name);
    if (sweep < 0) a.fail("sweep_coordinate = \"" + sweep_name + "\" is not a coordinate of " + models[v]);
    Simulation simulation(model, s);
    const Trajectory t = simulation.run();
    if (!t.complete) throw SimulationError("reach_effort_minimum: variant \"" + names[v] + "\": " + t.failure);
    VariantRun run;
    run.name = names[v];
    run.times = t.times;
    Skeleton skeleton(model);
    if (skeleton.nq() != 3 || model.numCoordinates() != 3) a.fail(models[v] + ": needs a planar arm of 3 coordinates");
    run.settled = Eigen::VectorXd(3);
    for (int k = 0; k < 3; ++k) {
      std::vector<double> q = t.column(model.coordinateNames()[k] + ".q");
      run.settled[skeleton.coordinateQIndex(k)] = q.back();
      for (double& value : q) value /= kDegree;
      run.angles.push_back(std::move(q));
    }
    run.hand_error = t.column(task.name + ".error").back();
    StiffTendonActuation muscles(skeleton);
    const PosturePotential effort = makeMuscleEffortPotential(skeleton, muscles, MuscleEffortMeasure::MuscleEffort);
    SelfMotionSpec spec;
    const int station = model.findStationIndex(task.attributes.at("station"));
    spec.body = model.findBodyIndex(model.stations()[station].body);
    spec.point = model.stations()[station].location;
    spec.target_x = target[0];
    spec.target_y = target[1];
    spec.coordinate = sweep;
    spec.step = step;
    run.manifold = traceSelfMotionManifold(skeleton, spec, run.settled, effort);
    run.settled_potential = effort(run.settled);
    r.notes.push_back(run.name + " (" + models[v] + ", posture K_p = " + detail::formatNumber(kp[v]) + ", K_d = " +
                      detail::formatNumber(kd[v]) + "): settled at (" + formatShort(run.settled[0] / kDegree, 5) + ", " +
                      formatShort(run.settled[1] / kDegree, 5) + ", " + formatShort(run.settled[2] / kDegree, 5) +
                      ") deg, manifold minimum (" + formatShort(run.manifold.minimum_q[0] / kDegree, 5) + ", " +
                      formatShort(run.manifold.minimum_q[1] / kDegree, 5) + ", " +
                      formatShort(run.manifold.minimum_q[2] / kDegree, 5) + ") deg, U_p " +
                      formatShort(run.settled_potential, 6) + " against " + formatShort(run.manifold.minimum_potential, 6) +
                      "; hand error " + formatShort(run.hand_error * 1000, 3) + " mm; " + simulation.statistics().summary());
    runs.push_back(std::move(run));
  }
  const Model first_model = readModelXml(resolveCasePath(models[0], root));
  const int sweep = first_model.findCoordinateIndex(a.string("sweep_coordinate", first_model.coordinateNames()[0]));
  const std::string sweep_name = first_model.coordinateNames()[sweep];
  Skeleton first_skeleton(first_model);
  const int sweep_q = first_skeleton.coordinateQIndex(sweep);

  r.x_label = "joint";
  r.x_unit = "";
  r.reference_label = "U_p minimum";
  r.computed_label = "settled";
  r.columns.push_back({"posture_deg", "joint angle", "deg"});
  for (const VariantRun& run : runs) {
    Series s;
    s.group = "settled vs minimum";
    s.name = run.name;
    s.column = "posture_deg";
    s.x_categories = first_model.coordinateNames();
    for (int k = 0; k < 3; ++k) {
      const int qi = first_skeleton.coordinateQIndex(k);
      s.x.push_back(k + 1);
      s.reference.push_back(run.manifold.minimum_q[qi] / kDegree);
      s.computed.push_back(run.settled[qi] / kDegree);
    }
    r.series.push_back(std::move(s));
  }

  // Fig 7: the side of the nominal shoulder angle each strength variant settles on
  if (a.has("raised") || a.has("lowered")) {
    auto find = [&](const std::string& attribute) -> const VariantRun& {
      const std::string name = a.requireString(attribute);
      for (const VariantRun& run : runs)
        if (run.name == name) return run;
      a.fail(attribute + " = \"" + name + "\" is not one of names");
    };
    const VariantRun& nominal = find("relative_to");
    const double margin = a.requireNumber("side_margin");
    r.columns.push_back({"side_shortfall_deg", "side shortfall", "deg"});
    Series s;
    s.group = sweep_name + " side of nominal";
    s.name = "max(0, margin - shift)";
    s.column = "side_shortfall_deg";
    s.x_label = "variant (expected side of " + nominal.name + ")";
    s.x_categories = {"raised: " + a.string("raised", "-"), "lowered: " + a.string("lowered", "-")};
    std::string shifts;
    for (const char* attribute : {"raised", "lowered"}) {
      if (!a.has(attribute)) continue;
      const VariantRun& run = find(attribute);
      const double sign = std::string(attribute) == "raised" ? 1 : -1;
      const double shift = sign * (run.settled[sweep_q] - nominal.settled[sweep_q]) / kDegree;
      s.x.push_back(sign > 0 ? 1 : 2);
      s.reference.push_back(0.0);
      s.computed.push_back(std::max(0.0, margin - shift));
      shifts += run.name + " " + (sign > 0 ? "raised" : "lowered") + " by " + formatShort(shift, 4) + " deg; ";
    }
    r.series.push_back(std::move(s));
    r.notes.push_back(sweep_name + " relative to " + nominal.name + " (" + formatShort(nominal.settled[sweep_q] / kDegree, 5) +
                      " deg): " + shifts + "side_margin " + detail::formatNumber(margin) + " deg");
  }

  // illustrations: U_p along each manifold, joint angles over time
  ColumnInfo effort_column{"effort", "U_p (Eq 33)", "1"};
  effort_column.illustration = true;
  if (runs.size() > 1) effort_column.label = "U_p / its minimum";
  r.columns.push_back(effort_column);
  for (const VariantRun& run : runs) {
    const double minimum_angle = run.manifold.minimum_q[sweep_q] / kDegree;
    const double offset = effort_x == "deviation" ? minimum_angle : 0.0;
    const double scale = runs.size() > 1 ? run.manifold.minimum_potential : 1.0;
    Series s;
    s.group = "manifold (markers: minimum, settled)";
    s.column = "effort";
    s.x_label = effort_x == "deviation" ? sweep_name + " angle - minimum's" : sweep_name + " angle";
    s.x_unit = "deg";
    s.name = run.name;
    for (size_t i = 0; i < run.manifold.postures.size(); ++i) {
      s.curve_x.push_back(run.manifold.postures[i][sweep_q] / kDegree - offset);
      s.curve_y.push_back(run.manifold.potentials[i] / scale);
    }
    s.x = {minimum_angle - offset, run.settled[sweep_q] / kDegree - offset};
    s.computed = {run.manifold.minimum_potential / scale, run.settled_potential / scale};
    s.reference = s.computed;
    r.series.push_back(std::move(s));
  }
  if (runs.size() > 1) {
    ColumnInfo angle_column{"angle_time_deg", "angle", "deg"};
    angle_column.illustration = true;
    r.columns.push_back(angle_column);
    for (int k = 0; k < 3; ++k) {
      const int qi = first_skeleton.coordinateQIndex(k);
      for (const VariantRun& run : runs) {
        Series s;
        s.group = first_model.coordinateNames()[k] + " (marker: minimum)";
        s.column = "angle_time_deg";
        s.name = run.name;
        s.x_label = "time";
        s.x_unit = "s";
        s.curve_x = run.times;
        s.curve_y = run.angles[static_cast<size_t>(k)];
        s.x = {run.times.back()};
        s.computed = {run.manifold.minimum_q[qi] / kDegree};
        s.reference = s.computed;
        r.series.push_back(std::move(s));
      }
    }
  }
  r.notes.push_back("manifold: " + sweep_name + " swept in " + formatShort(step / kDegree, 3) +
                    " deg steps within the joint ranges, the other joints by Newton (hand at (" +
                    detail::formatNumber(target[0]) + ", " + detail::formatNumber(target[1]) +
                    ") m to 1e-12 m), minimum refined by golden section to 1e-7 rad; U_p of Eq 33 with the stiff-tendon K_Gamma");
  return r;
}

}  // namespace myospace::validate
