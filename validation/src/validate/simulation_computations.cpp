/// @file simulation_computations.cpp
/// Computation kinds that run scenarios (computations.h): a forward simulation against a
/// reference trajectory, and the convergence of a run's error with integrator tolerance.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "common/error.h"
#include "convert/convert.h"
#include "convert/osim_convert.h"
#include "io/scenario_xml.h"
#include "io/table.h"
#include "sim/simulation.h"
#include "view/view_page.h"
#include "view/view_scene.h"
#include "validate/computation_kinds.h"
#include "validate/svg_plot.h"

namespace myospace::validate {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// the unit of a trajectory column "<element>.<quantity>" (docs/architecture.md output names)
std::string columnUnit(const Model& model, const std::string& column) {
  const size_t dot = column.rfind('.');
  const std::string element = dot == std::string::npos ? column : column.substr(0, dot);
  const std::string quantity = dot == std::string::npos ? "" : column.substr(dot + 1);
  if (quantity == "q" || quantity == "u") {
    const int c = model.findCoordinateIndex(element);
    const bool translational = c >= 0 && model.coordinate(c).motion == MotionType::Translational;
    if (quantity == "q") return translational ? "m" : "rad";
    return translational ? "m/s" : "rad/s";
  }
  if (quantity == "fiber_length" || quantity == "x" || quantity == "y" || quantity == "z") return "m";
  if (quantity == "tendon_force") return "N";
  return "1";  // excitation, activation
}

// linear interpolation of (times, values) at t; held beyond the ends
double interpolate(const std::vector<double>& times, const std::vector<double>& values, double t) {
  if (t <= times.front()) return values.front();
  if (t >= times.back()) return values.back();
  const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
  return values[k - 1] + w * (values[k] - values[k - 1]);
}

struct LoadedScenario {
  Scenario scenario;
  Model model;
  int osim_activations = 0;  // initial activations taken from the .osim file
};

// the scenario and its model; an OpenSim model's default activations become the initial
// activations of the muscles the scenario leaves unset, so the run starts from OpenSim's
// default state (a scenario otherwise starts each muscle at its excitation)
// Removes the named wrap objects and the path wraps that use them (attribute
// drop_wrap_objects: a reference made on a model modified the same way).
void dropWrapObjects(const Attributes& a, ModelData& data) {
  for (const std::string& name : a.words("drop_wrap_objects", {})) {
    auto& objects = data.wrap_objects;
    const auto it = std::find_if(objects.begin(), objects.end(), [&](const WrapObject& o) { return o.name == name; });
    if (it == objects.end()) a.fail("drop_wrap_objects: \"" + name + "\" is not a wrap object of the model");
    objects.erase(it);
    auto drop = [&](std::vector<PathWrap>& wraps) {
      wraps.erase(std::remove_if(wraps.begin(), wraps.end(), [&](const PathWrap& w) { return w.wrap_object == name; }),
                  wraps.end());
    };
    for (Muscle& m : data.muscles) drop(m.path.wraps);
    for (Actuator& act : data.actuators) drop(act.path.wraps);
  }
}

// Removes the named muscles (attribute drop_muscles: a reference made on a model without
// them) and their initial activations.
void dropMuscles(const Attributes& a, ModelData& data, std::map<std::string, double>* activations) {
  for (const std::string& name : a.words("drop_muscles", {})) {
    auto& muscles = data.muscles;
    const auto it = std::find_if(muscles.begin(), muscles.end(), [&](const Muscle& m) { return m.name == name; });
    if (it == muscles.end()) a.fail("drop_muscles: \"" + name + "\" is not a muscle of the model");
    muscles.erase(it);
    if (activations) activations->erase(name);
  }
}

LoadedScenario loadScenario(const Attributes& a, const std::string& root) {
  const std::string path = resolveCasePath(a.requireString("scenario"), root);
  Scenario scenario = readScenarioXml(path);
  ConvertOptions options;
  options.ignore_wrapping = scenario.model_ignore_wrapping ||
                            (a.has("ignore_wrapping") && a.requireWord("ignore_wrapping", {"true", "false"}) == "true");
  options.lenient = scenario.model_lenient;
  if (!endsWith(scenario.model_file, ".osim")) {
    if (!a.has("drop_wrap_objects") && !a.has("drop_muscles")) {
      Model model = loadModelFiles({scenario.model_file}, options);
      return {std::move(scenario), std::move(model), 0};
    }
    ModelData data = loadModelFiles({scenario.model_file}, options).data();
    dropWrapObjects(a, data);
    dropMuscles(a, data, nullptr);
    Model model(std::move(data));
    return {std::move(scenario), std::move(model), 0};
  }
  ConversionReport report;
  OsimInitialState initial;
  ModelData data = convertOsim(scenario.model_file, options, &report, &initial);
  dropWrapObjects(a, data);
  dropMuscles(a, data, &initial.activations);
  int taken = 0;
  for (const auto& [muscle, activation] : initial.activations)
    if (scenario.initial_activations.emplace(muscle, activation).second) ++taken;
  Model model(std::move(data));
  return {std::move(scenario), std::move(model), taken};
}

Trajectory runToCompletion(const Model& model, const Scenario& scenario, RunStatistics* statistics) {
  Simulation simulation(model, scenario);
  Trajectory trajectory = simulation.run();
  if (!trajectory.complete)
    throw SimulationError("scenario \"" + scenario.name + "\" (rtol " +
                          detail::formatNumber(scenario.integrator.relative_tolerance) + "): " + trajectory.failure);
  if (statistics) *statistics = simulation.statistics();
  return trajectory;
}

}  // namespace

// ---- forward simulation against a reference trajectory ---------------------------------------

ComputationResult computeForwardSimulation(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "scenario", "ignore_wrapping", "drop_wrap_objects", "drop_muscles", "columns", "reference_columns",
           "output_rate"});
  LoadedScenario loaded = loadScenario(a, root);
  const Table reference = readTable(requireReferenceFile(c));
  const int time_col = reference.findColumn("time");
  if (time_col < 0) throw InputError(reference.file + ": reference trajectory has no \"time\" column");
  const std::vector<double>& ref_times = reference.data[static_cast<size_t>(time_col)];
  if (ref_times.size() < 2) throw InputError(reference.file + ": reference trajectory has fewer than 2 rows");
  loaded.scenario.output.rate = a.number("output_rate", loaded.scenario.output.rate);

  RunStatistics statistics;
  const Trajectory ours = runToCompletion(loaded.model, loaded.scenario, &statistics);
  // our columns and the reference's: by the same name, or paired in order
  std::vector<std::string> columns = a.words("columns", {});
  std::vector<std::string> reference_columns = a.words("reference_columns", columns);
  if (columns.empty())
    for (const std::string& name : ours.columns)
      if (reference.findColumn(name) >= 0) columns.push_back(name);
  if (reference_columns.empty()) reference_columns = columns;
  if (columns.empty()) a.fail("our trajectory and the reference share no column; name them with columns=\"...\"");
  if (reference_columns.size() != columns.size())
    a.fail("columns and reference_columns differ in count (" + std::to_string(columns.size()) + " and " +
           std::to_string(reference_columns.size()) + ")");

  ComputationResult r;
  r.x_label = "time";
  r.x_unit = "s";
  r.reference_markers = false;
  for (size_t k = 0; k < columns.size(); ++k) {
    const int ours_col = ours.findColumn(columns[k]);
    if (ours_col < 0) a.fail("columns: \"" + columns[k] + "\" is not a column of our trajectory");
    const int ref_col = reference.findColumn(reference_columns[k]);
    if (ref_col < 0) a.fail("reference_columns: \"" + reference_columns[k] + "\" is not a column of " + reference.file);
    const std::vector<double> ours_values = ours.column(columns[k]);
    r.columns.push_back({columns[k], columns[k], columnUnit(loaded.model, columns[k])});
    Series s;
    const size_t dot = columns[k].rfind('.');
    s.group = dot == std::string::npos ? columns[k] : columns[k].substr(dot + 1);
    s.name = columns[k].substr(0, dot);
    s.column = columns[k];
    for (size_t i = 0; i < ref_times.size(); ++i) {
      const double t = ref_times[i];
      if (t < ours.times.front() - 1e-12 || t > ours.times.back() + 1e-12) continue;
      s.x.push_back(t);
      s.reference.push_back(reference.data[static_cast<size_t>(ref_col)][i]);
      s.computed.push_back(interpolate(ours.times, ours_values, t));
    }
    r.series.push_back(std::move(s));
  }
  if (loaded.osim_activations > 0)
    r.notes.push_back(std::to_string(loaded.osim_activations) +
                      " initial activations from the .osim file's default_activation (OpenSim's default state)");
  r.notes.push_back("our run: " + statistics.summary() + "; ours interpolated linearly to the reference times (output at " +
                    detail::formatNumber(loaded.scenario.output.rate) + " Hz)");
  // the motion in 3D beside the report (30 frames per second keep the page small)
  try {
    Table table;
    table.file = "case " + c.name;
    table.columns.push_back("time");
    table.data.push_back(ours.times);
    for (const std::string& name : ours.columns) {
      table.columns.push_back(name);
      table.data.push_back(ours.column(name));
    }
    ViewScene scene(loaded.model, loaded.scenario.controller.tasks);
    RecordedViewOptions view;
    view.title = c.name + " - myospace validation";
    view.max_rate = 30;
    view.scenario = &loaded.scenario;
    view.plot_columns = std::vector<std::string>(columns.begin(), columns.begin() + std::min<size_t>(columns.size(), 4));
    r.view_page = renderRecordedView(scene, table, view);
  } catch (const InputError& e) {
    r.notes.push_back(std::string("no view of the motion: ") + e.what());
  }
  return r;
}

// ---- convergence with integrator tolerance -----------------------------------------------------

ComputationResult computeConvergence(const ValidationCase& c, const std::string& root) {
  const Attributes& a = c.computation;
  a.allow({"kind", "scenario", "ignore_wrapping", "drop_wrap_objects", "drop_muscles", "relative_tolerances",
           "reference_tolerance", "columns", "error_scale", "against"});
  const LoadedScenario loaded = loadScenario(a, root);
  const std::vector<double> tolerances = a.requireNumbers("relative_tolerances");
  // against="self": the same scenario at reference_tolerance; against="reference": the
  // case's reference trajectory (e.g. OpenSim at accuracy 1e-8), ours interpolated to its times
  const std::string against = a.has("against") ? a.requireWord("against", {"self", "reference"}) : "self";
  const bool external = against == "reference";
  const double reference_tolerance = external ? a.number("reference_tolerance", 0.0) : a.requireNumber("reference_tolerance");
  const double error_scale = a.number("error_scale", 1.0);
  if (!external)
    for (double t : tolerances)
      if (!(t > reference_tolerance)) a.fail("relative_tolerances: " + detail::formatNumber(t) + " must exceed reference_tolerance");
  if ((!external && !(reference_tolerance > 0)) || !(error_scale > 0)) a.fail("reference_tolerance and error_scale must be > 0");
  for (size_t k = 1; k < tolerances.size(); ++k)
    if (!(tolerances[k] < tolerances[k - 1])) a.fail("relative_tolerances must decrease (loosest first)");

  auto run_at = [&](double rtol, RunStatistics* statistics) {
    Scenario scenario = loaded.scenario;
    scenario.integrator.relative_tolerance = rtol;
    scenario.integrator.absolute_tolerance = rtol;
    return runToCompletion(loaded.model, scenario, statistics);
  };
  RunStatistics reference_statistics;
  Trajectory reference;
  if (external) {
    // the case's reference file as a trajectory (its columns by name, "time" first)
    const Table table = readTable(requireReferenceFile(c));
    const int time_col = table.findColumn("time");
    if (time_col < 0) throw InputError(table.file + ": reference trajectory has no \"time\" column");
    reference.times = table.data[static_cast<size_t>(time_col)];
    std::vector<int> kept;
    for (size_t k = 0; k < table.columns.size(); ++k)
      if (static_cast<int>(k) != time_col) {
        reference.columns.push_back(table.columns[k]);
        kept.push_back(static_cast<int>(k));
      }
    for (size_t row = 0; row < reference.times.size(); ++row)
      for (int k : kept) reference.values.push_back(table.data[static_cast<size_t>(k)][row]);
  } else {
    reference = run_at(reference_tolerance, &reference_statistics);
  }
  std::vector<std::string> columns = a.words("columns", {});
  if (columns.empty())
    for (const std::string& name : reference.columns)
      if (endsWith(name, ".q")) columns.push_back(name);
  std::string unit;
  for (const std::string& name : columns) {
    if (reference.findColumn(name) < 0) a.fail("columns: \"" + name + "\" is not a column of the reference");
    const std::string u = columnUnit(loaded.model, name);
    if (!unit.empty() && u != unit) a.fail("columns mix units (" + unit + ", " + u + "); the error is a max over them");
    unit = u;
  }

  ComputationResult r;
  r.x_label = "relative tolerance rtol (atol = rtol, scaled per state)";
  r.x_unit = "1";
  r.log_x = r.log_y = true;
  r.reference_markers = false;
  r.reference_label = "rtol x " + detail::formatNumber(error_scale) + " " + unit;
  r.computed_label = "measured global error";
  r.columns = {{"global_error", "max |q - q_ref| over time and coordinates", unit}};
  // against a reference: how the error changes from one tolerance to the next, tenfold
  // tighter (error at this rtol over the error at the previous one: > 1 means it grew)
  if (external) r.columns.push_back({"error_growth", "error at rtol over the error at the previous, looser rtol", "1"});
  Series s;
  s.group = "error against tolerance";
  s.name = loaded.scenario.name;
  s.column = "global_error";
  Series growth;
  growth.group = "error growth from the previous tolerance";
  growth.name = loaded.scenario.name;
  growth.column = "error_growth";
  std::ostringstream work;
  double previous_error = -1;
  for (double rtol : tolerances) {
    RunStatistics statistics;
    const Trajectory run = run_at(rtol, &statistics);
    if (!external && run.numRows() != reference.numRows())
      throw SimulationError("convergence: run at rtol " + detail::formatNumber(rtol) + " has " +
                            std::to_string(run.numRows()) + " rows, the reference " + std::to_string(reference.numRows()));
    double error = 0;
    for (const std::string& name : columns) {
      const int i = run.findColumn(name), j = reference.findColumn(name);
      if (i < 0) a.fail("columns: \"" + name + "\" is not a column of our trajectory");
      if (external) {
        const std::vector<double> ours = run.column(name);
        for (size_t row = 0; row < reference.numRows(); ++row) {
          const double t = reference.times[row];
          if (t < run.times.front() - 1e-12 || t > run.times.back() + 1e-12) continue;
          error = std::max(error, std::fabs(interpolate(run.times, ours, t) - reference.at(row, static_cast<size_t>(j))));
        }
      } else {
        for (size_t row = 0; row < run.numRows(); ++row)
          error = std::max(error, std::fabs(run.at(row, static_cast<size_t>(i)) - reference.at(row, static_cast<size_t>(j))));
      }
    }
    if (external && previous_error >= 0) {
      growth.x.push_back(rtol);
      growth.computed.push_back(error);
      growth.reference.push_back(previous_error);
    }
    previous_error = error;
    s.x.push_back(rtol);
    s.computed.push_back(error);
    s.reference.push_back(rtol * error_scale);
    work << "rtol " << detail::formatNumber(rtol) << ": error " << formatShort(error, 3) << " " << unit << ", "
         << statistics.steps << " steps, "
         << detail::formatNumber(std::round(statistics.wall_seconds * 1000) / 1000) << " s; ";
  }
  r.series.push_back(std::move(s));
  if (external) {
    r.series.push_back(std::move(growth));
    r.notes.push_back("reference: " + requireReferenceFile(c) + " (ours interpolated linearly to its times); columns: " +
                      std::to_string(columns.size()) + " coordinates");
    if (loaded.osim_activations > 0)
      r.notes.push_back(std::to_string(loaded.osim_activations) +
                        " initial activations from the .osim file's default_activation (OpenSim's default state)");
  } else {
    r.notes.push_back("reference: the same scenario at rtol = atol = " + detail::formatNumber(reference_tolerance) + " (" +
                      std::to_string(reference_statistics.steps) + " steps); columns: " + std::to_string(columns.size()) +
                      " coordinates");
  }
  r.notes.push_back(work.str());
  return r;
}

}  // namespace myospace::validate
