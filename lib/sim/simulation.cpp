#include "sim/simulation.h"

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <set>

#include "sim/cvode_integrator.h"
#include "sim/rosenbrock_integrator.h"
#include "sim/metabolics_outputs.h"
#include "sim/plant.h"
#include "sim/scenario_controller.h"

namespace myospace {

std::string RunStatistics::summary() const {
  char line[400];
  std::snprintf(line, sizeof line,
                "steps %ld, right-hand sides %ld (+%ld in %ld Jacobians), Newton iterations %ld "
                "(%ld convergence failures), error-test failures %ld, %s %ld, wall %.3f s "
                "for %.3f s simulated (%.2fx real time)",
                steps, rhs_evaluations, jacobian_rhs_evaluations, jacobian_evaluations, newton_iterations,
                newton_convergence_failures, error_test_failures,
                restarts_at_boundaries ? "restarts" : "boundaries (no restart)", restarts, wall_seconds,
                simulated_seconds,
                wall_seconds > 0 ? simulated_seconds / wall_seconds : 0.0);
  return line;
}

std::string RunStatistics::profile() const {
  const double total = wall_seconds > 0 ? wall_seconds : 1;
  const double control = controlSeconds();
  const double rest =
      wall_seconds - skeleton_seconds - paths_seconds - muscles_seconds - jacobian_seconds - output_seconds - control;
  char line[400];
  std::string control_part;
  if (control > 0) {
    char part[200];
    std::snprintf(part, sizeof part,
                  "control %.0f%% (posture gradient %.0f%%, operational space %.0f%%, activation solve %.0f%%, "
                  "excitations %.0f%%), ",
                  100 * control / total, 100 * posture_gradient_seconds / total, 100 * operational_space_seconds / total,
                  100 * activation_solve_seconds / total, 100 * excitation_seconds / total);
    control_part = part;
  }
  std::snprintf(line, sizeof line,
                "time: skeleton %.0f%%, paths %.0f%%, muscles %.0f%%, Jacobians %.0f%%, %soutput %.0f%%, "
                "integrator and linear solves %.0f%%",
                100 * skeleton_seconds / total, 100 * paths_seconds / total, 100 * muscles_seconds / total,
                100 * jacobian_seconds / total, control_part.c_str(), 100 * output_seconds / total,
                100 * std::max(rest, 0.0) / total);
  return line;
}

namespace {

std::string element(const char* tag, const char* attribute, const std::string& value) {
  return std::string("<") + tag + " " + attribute + "=\"" + value + "\">";
}

// every name the scenario uses must exist in the model
// A run never writes a non-finite value: the first one ends it, named.
// `diagnose` names the cause (the plant's first non-finite value).
void requireFiniteRow(const std::vector<std::string>& columns, double t, const std::vector<double>& row,
                      const std::function<std::string()>& diagnose) {
  for (size_t i = 0; i < row.size(); ++i)
    if (!std::isfinite(row[i])) {
      const std::string cause = diagnose();
      throw SimulationError("at t = " + detail::formatNumber(t) + " s the output " +
                            (i < columns.size() ? "\"" + columns[i] + "\"" : "column " + std::to_string(i)) + " = " +
                            detail::formatNumber(row[i]) + " is not finite (the run stops before writing it)" +
                            (cause.empty() ? std::string() : ": " + cause));
    }
}

// Plausibility ranges of the scenario's numbers (docs/scenario-format.md): what no
// simulation of a body needs and what would exhaust memory or time before a row is written.
constexpr double kMaxDuration = 1e6;           // s (11.6 days of simulated time)
constexpr double kMaxOutputRows = 1e7;         // rows of one run (rate x duration + 1)
constexpr double kMaxControlUpdates = 1e8;     // controller updates of one run
constexpr double kMinControlRate = 1;          // Hz: activation time constants are 10-40 ms
constexpr double kMaxControlRate = 1e6;        // Hz
constexpr double kMinRelativeTolerance = 1e-14;  // below it: under double rounding
constexpr double kMaxTaskStiffness = 1e8;      // K_x, 1/s^2 (a 1.6 kHz servo)
constexpr double kMaxTaskDamping = 1e5;        // K_v, 1/s
constexpr double kMaxPostureGain = 1e6;        // K_p, K_d

void checkScenarioRanges(const Scenario& s) {
  auto fail = [&](const SourceLocation& where, const std::string& element, const std::string& what) {
    throw InputError(where, element, what);
  };
  const double duration = s.end_time - s.start_time;
  if (!(duration > 0) || duration > kMaxDuration)
    fail(s.source, "<time>", "end - start = " + detail::formatNumber(duration) + " s; must be in (0, 1e6] s");
  const IntegratorSettings& in = s.integrator;
  if (!(in.relative_tolerance >= kMinRelativeTolerance) || !(in.relative_tolerance <= 1))
    fail(s.source, "<integrator>", "relative_tolerance = " + detail::formatNumber(in.relative_tolerance) +
                                       "; must be in [1e-14, 1] (below 1e-14 is under double rounding)");
  if (!(in.absolute_tolerance > 0))
    fail(s.source, "<integrator>", "absolute_tolerance = " + detail::formatNumber(in.absolute_tolerance) + "; must be > 0");
  const std::string method_problem = checkIntegratorMethod(in);
  if (!method_problem.empty()) fail(s.source, "<integrator>", method_problem);
  if (!(s.output.rate > 0) || duration * s.output.rate + 1 > kMaxOutputRows)
    fail(s.source, "<output>", "rate = " + detail::formatNumber(s.output.rate) + " Hz over " + detail::formatNumber(duration) +
                                   " s is " + detail::formatNumber(duration * s.output.rate + 1) +
                                   " rows; a run writes at most 1e7 (lower the rate or split the run)");
  const ControllerSpec& c = s.controller;
  if (!c.enabled) return;
  if (c.rate != 0 && (!(c.rate >= kMinControlRate) || !(c.rate <= kMaxControlRate)))
    fail(c.source, "<controller>", "rate = " + detail::formatNumber(c.rate) + " Hz; must be 0 (continuous) or in [1, 1e6] Hz");
  if (duration * c.rate > kMaxControlUpdates)
    fail(c.source, "<controller>", "rate = " + detail::formatNumber(c.rate) + " Hz over " + detail::formatNumber(duration) +
                                       " s is " + detail::formatNumber(duration * c.rate) + " updates; at most 1e8");
  for (const TaskSpec& t : c.tasks) {
    const std::string element = "<task name=\"" + t.name + "\">";
    for (double k : t.kx)
      if (!(k >= 0) || k > kMaxTaskStiffness)
        fail(t.source, element, "kx = " + detail::formatNumber(k) + " 1/s^2; must be in [0, 1e8]");
    for (double k : t.kv)
      if (!(k >= 0) || k > kMaxTaskDamping)
        fail(t.source, element, "kv = " + detail::formatNumber(k) + " 1/s; must be in [0, 1e5]");
  }
  if (c.posture.kp > kMaxPostureGain || c.posture.kd > kMaxPostureGain)
    fail(c.posture.source, "<posture>", "kp = " + detail::formatNumber(c.posture.kp) + ", kd = " +
                                            detail::formatNumber(c.posture.kd) + "; each must be at most 1e6");
}

void checkScenarioAgainstModel(const Model& model, const Scenario& s) {
  checkScenarioRanges(s);
  // (a locked coordinate is still a state: it is held by a lock, and a run shows it hold)
  if (model.numCoordinates() == 0 && model.muscles().empty())
    throw InputError(model.data().source, "<myospace_model name=\"" + model.data().name + "\">",
                     "nothing to simulate: the model has no coordinate and no muscle (" +
                         std::to_string(model.bodies().size()) + " bodies, " + std::to_string(model.numCoordinates()) +
                         " coordinates)");
  const std::string model_name = " (model " + model.data().source.file + ")";
  for (const auto& [muscle, signal] : s.excitations)
    if (model.findMuscleIndex(muscle) < 0)
      throw InputError(signal.source,
                       element(signal.element.empty() ? "excitation" : signal.element.c_str(), "muscle", muscle),
                       "muscle = \"" + muscle + "\" is not a muscle of the model" + model_name);
  for (const auto& [actuator, signal] : s.controls) {
    const std::string tag = element(signal.element.empty() ? "control" : signal.element.c_str(), "actuator", actuator);
    const int a = model.findActuatorIndex(actuator);
    if (a < 0) throw InputError(signal.source, tag, "actuator = \"" + actuator + "\" is not an actuator of the model" + model_name);
    if (!actuatorHasControl(model.actuators()[a].kind))
      throw InputError(signal.source, tag, "actuator = \"" + actuator + "\" is a path spring, which takes no control" + model_name);
  }
  auto sourceOf = [&](const std::string& name) {
    const auto it = s.initial_sources.find(name);
    return it == s.initial_sources.end() ? s.source : it->second;
  };
  for (const auto* values : {&s.initial_values, &s.initial_speeds})
    for (const auto& entry : *values)
      if (model.findCoordinateIndex(entry.first) < 0)
        throw InputError(sourceOf(entry.first), element("coordinate", "name", entry.first),
                         "name = \"" + entry.first + "\" is not a coordinate of the model" + model_name);
  for (const auto& entry : s.initial_activations) {
    const std::string& name = entry.first;
    if (model.findMuscleIndex(name) < 0)
      throw InputError(sourceOf(name), element("activation", "muscle", name),
                       "muscle = \"" + name + "\" is not a muscle of the model" + model_name);
  }
  if (!(s.end_time > s.start_time))
    throw InputError(s.source, "<time>",
                     "end = " + detail::formatNumber(s.end_time) + "; must be > start = " +
                         detail::formatNumber(s.start_time));
}

std::vector<CoordinatePrescription> prescriptionsOf(const Model& model, const Scenario& s) {
  std::vector<CoordinatePrescription> out;
  for (const PrescribedMotion& p : s.prescribed_motions) {
    CoordinatePrescription c;
    c.coordinate = model.findCoordinateIndex(p.coordinate);
    if (c.coordinate < 0)
      throw InputError(p.source, element("prescribed_motion", "coordinate", p.coordinate),
                       "coordinate = \"" + p.coordinate + "\" is not a coordinate of the model (model " +
                           model.data().source.file + ")");
    c.offset = p.offset;
    c.amplitude = p.amplitude;
    c.frequency = p.frequency;
    c.phase = p.phase;
    c.source = p.source;
    out.push_back(c);
  }
  return out;
}

}  // namespace

struct Simulation::Impl {
  Model model;
  Scenario scenario;
  MusculoskeletalPlant plant;
  RunStatistics statistics;
  std::vector<const Signal*> signals;  // per muscle
  std::vector<const Signal*> control_signals;  // per actuator
  Signal zero_control = Signal::constant(0.0);
  std::vector<std::string> columns;
  // output column sources
  struct CoordinateColumn {
    int q = -1, u = -1;  ///< state indices; q -1: a rotation of a ball, ellipsoid or free joint
    int coordinate = -1;
  };
  std::vector<CoordinateColumn> coordinate_columns;
  std::unique_ptr<ScenarioController> controller;
  // a stepped run (begin(), advanceTo())
  struct Stepped {
    bool begun = false;
    double t = 0;
    VectorX y;
    std::vector<std::string> columns;
    std::unique_ptr<Integrator> integrator;
    std::vector<ExternalForce> forces;  // the scenario's and the added ones
    long next_update = 1;               // index k of the next control update start + k period
  } stepped;
  MetabolicsOutputs metabolics{model};  // the model's probes (sim/metabolics_outputs.h)

  Impl(const Model& m, const Scenario& s) : model(m), scenario(s), plant(model, prescriptionsOf(model, scenario)) {
    checkScenarioAgainstModel(model, scenario);
    // each task's kind, attributes and names, gains and targets, before anything runs
    if (scenario.controller.enabled)
      for (const TaskSpec& t : scenario.controller.tasks) buildTask(t, plant.skeleton());
    if (scenario.controller.enabled && scenario.controller.actuation == ControllerSpec::Actuation::Muscles &&
        !scenario.excitations.empty())
      throw InputError(scenario.controller.source, "<controller>",
                       "the controller drives the muscles; the scenario's <excitations> for \"" +
                           scenario.excitations.begin()->first + "\" would conflict (remove one of them)");
    plant.setExternalForces(scenario.forces);
    const int r = static_cast<int>(model.muscles().size());
    signals.resize(r, &scenario.default_excitation);
    for (const auto& [name, signal] : scenario.excitations) signals[model.findMuscleIndex(name)] = &signal;
    plant.setExcitationFunction([this](double t, VectorX& e) {
      for (size_t i = 0; i < signals.size(); ++i) e[static_cast<int>(i)] = signals[i]->calcValue(t);
    });
    // actuators: their scenario controls, 0 where none is given
    control_signals.assign(model.actuators().size(), &zero_control);
    for (const auto& [name, signal] : scenario.controls) control_signals[model.findActuatorIndex(name)] = &signal;
    if (!control_signals.empty())
      plant.actuators().setControlFunction([this](double t, VectorX& c) {
        for (size_t i = 0; i < control_signals.size(); ++i) c[static_cast<int>(i)] = control_signals[i]->calcValue(t);
      });
    buildColumns();
  }

  void buildColumns() {
    const Skeleton& sk = plant.skeleton();
    const OutputSettings& o = scenario.output;
    if (o.coordinates)
      for (int c = 0; c < model.numCoordinates(); ++c) {
        const std::string& name = model.coordinateNames()[c];
        // a ball, ellipsoid or free joint's rotation has no q of its own (a quaternion): its .q column
        // is that body-fixed X-Y-Z angle of the quaternion, OpenSim's coordinate value
        CoordinateColumn cc{sk.coordinateQIndex(c), sk.coordinateUIndex(c), c};
        columns.push_back(name + ".q");
        columns.push_back(name + ".u");
        coordinate_columns.push_back(cc);
      }
    if (o.muscles)
      for (const Muscle& m : model.muscles())
        for (const char* q : {"excitation", "activation", "fiber_length", "tendon_force"})
          columns.push_back(m.name + "." + q);
    if (o.stations)
      for (const Station& st : model.stations())
        for (const char* axis : {"x", "y", "z"}) columns.push_back(st.name + "." + axis);
    if (o.actuators)
      for (const Actuator& a : model.actuators()) {
        if (actuatorHasControl(a.kind)) columns.push_back(a.name + ".control");
        columns.push_back(a.name + ".force");
      }
    for (const std::string& c : metabolics.columns()) columns.push_back(c);
  }

  // the output row at (t, y) into `row` (cleared first)
  void calcRow(double t, const VectorX& y, std::vector<double>& row) {
    plant.evaluate(t, y);
    const PlantLayout& L = plant.layout();
    row.clear();
    const OutputSettings& o = scenario.output;
    if (o.coordinates)
      for (const CoordinateColumn& cc : coordinate_columns) {
        row.push_back(cc.q >= 0 ? y[L.q_begin() + cc.q] : plant.skeleton().coordinateValue(cc.coordinate));
        row.push_back(y[L.u_begin() + cc.u]);
      }
    if (o.muscles) {
      const MuscleSetOutputs& m = plant.muscleOutputs();
      for (int i = 0; i < L.num_muscles; ++i) {
        row.push_back(plant.excitations()[i]);
        row.push_back(y[L.a_begin() + i]);
        row.push_back(m.fiber_length[i]);
        row.push_back(m.tendon_force[i]);
      }
    }
    if (o.stations)
      for (const Station& st : model.stations()) {
        const Vec3 p = plant.skeleton().calcStationPosition(model.findBodyIndex(st.body), st.location);
        for (int k = 0; k < 3; ++k) row.push_back(p[k]);
      }
    if (o.actuators) {
      const ActuatorForces& act = plant.actuators();
      for (int i = 0; i < act.size(); ++i) {
        if (actuatorHasControl(model.actuators()[i].kind)) row.push_back(act.controls()[i]);
        row.push_back(act.forces()[i]);
      }
    }
    metabolics.append(plant.muscleOutputs(), plant.excitations(), row);
    if (controller) controller->appendOutputs(t, y, row);
  }

  VectorX initialState() {
    const Skeleton& sk = plant.skeleton();
    VectorX q = sk.defaultQ(), u = sk.defaultU();
    for (const auto& [name, value] : scenario.initial_values) {
      const int c = model.findCoordinateIndex(name);
      const int qi = sk.coordinateQIndex(c);
      if (qi < 0)
        throw InputError(scenario.initial_sources.at(name), element("coordinate", "name", name),
                         "\"" + name + "\" is a rotation of a ball, ellipsoid or free joint; its value cannot be set");
      q[qi] = value;
    }
    for (const auto& [name, value] : scenario.initial_speeds)
      u[sk.coordinateUIndex(model.findCoordinateIndex(name))] = value;
    const int r = static_cast<int>(model.muscles().size());
    VectorX a(r);
    for (int i = 0; i < r; ++i) {
      const auto it = scenario.initial_activations.find(model.muscles()[i].name);
      a[i] = it != scenario.initial_activations.end() ? it->second : signals[i]->calcValue(scenario.start_time);
    }
    VectorX y0 = plant.makeInitialState(scenario.start_time, q, u, a);
    requireRegularInitialPose(y0);
    return y0;
  }

  // A singular pose (Euler angles at gimbal lock, a massless chain) at the start fails in
  // Simbody or grinds in Jacobians: refused here, naming the coordinates and their values.
  void requireRegularInitialPose(const VectorX& y0) {
    Skeleton& sk = plant.skeleton();
    const PlantLayout& L = plant.layout();
    sk.setTime(scenario.start_time);
    sk.setState(y0.segment(L.q_begin(), L.nq), y0.segment(L.u_begin(), L.nu));
    const std::optional<MassMatrixSingularity> singular = sk.findMassMatrixSingularity();
    if (!singular) return;
    // the values of every coordinate of the joints involved (at gimbal lock the middle
    // angle, often the one the scenario set, is not among the dependent ones)
    std::set<std::string> involved;
    for (int c : singular->coordinates) involved.insert(model.coordinateNames()[c]);
    std::string values;
    SourceLocation where = model.data().source;
    std::string element = "<myospace_model>";
    for (const Joint& joint : model.joints()) {
      bool in_joint = false;
      for (const Coordinate& c : joint.coordinates) in_joint = in_joint || involved.count(c.name) > 0;
      if (!in_joint) continue;
      for (const Coordinate& c : joint.coordinates) {
        values += (values.empty() ? "joint \"" + joint.name + "\": " : ", ") + c.name + " = " +
                  detail::formatNumber(sk.coordinateValue(model.findCoordinateIndex(c.name)));
        if (scenario.initial_sources.count(c.name)) {
          where = scenario.initial_sources.at(c.name);
          element = "<coordinate name=\"" + c.name + "\">";
        }
      }
    }
    throw InputError(where, element,
                     "the initial pose is singular (" + (values.empty() ? std::string("no coordinate named") : values) +
                         "): " + singular->description +
                         "; start the coordinates away from it (for Euler angles, the middle rotation away from "
                         "+-90 deg), or lock one of them");
  }

  std::vector<double> boundaries() const {
    std::vector<double> b;
    auto add = [&](double t) {
      if (t > scenario.start_time && t < scenario.end_time) b.push_back(t);
    };
    for (const Signal* s : signals)
      for (double t : s->breakpoints()) add(t);
    for (const Signal* s : control_signals)
      for (double t : s->breakpoints()) add(t);
    for (const ExternalForce& f : scenario.forces) {
      add(f.start);
      add(f.end);
    }
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
  }

  CvodeSettings settings() const {
    const IntegratorSettings& s = scenario.integrator;
    CvodeSettings c;
    c.relative_tolerance = s.relative_tolerance;
    c.absolute_tolerance = s.absolute_tolerance;
    c.absolute_tolerances = s.absolute_tolerance * plant.toleranceScale();
    c.max_step = s.max_step;
    c.max_steps = s.max_steps;
    // control updates restart CVODE every few steps (zero-order hold): keep the Jacobian
    c.reuse_jacobian_across_restarts =
        s.reuse_jacobian && scenario.controller.enabled && scenario.controller.rate > 0;
    // and its step size: a quarter of the step it would have taken (CvodeSettings)
    if (c.reuse_jacobian_across_restarts) c.restart_step_fraction = 0.25;
    // "grouped": the plant's structured Jacobian with KLU on its sparsity pattern (the
    // dense LU dominates the cost beyond ~100 states); "dense": CVODE's own difference
    // quotient and dense LU, the baseline.
    if (s.jacobian == "dense") {
      c.jacobian = JacobianMethod::CvodeDifferenceQuotient;
      c.linear_solver = LinearSolverKind::Dense;
    } else {
      c.jacobian = JacobianMethod::Analytic;
      // a Jacobian costs nq + nu right-hand sides: reuse it longer (refactoring
      // I - gamma J with the current gamma in between)
      c.jacobian_update_interval = 200;
      c.max_gamma_change = 1.0;
      c.linear_solver = CvodeIntegrator::isSparseKluAvailable() ? LinearSolverKind::SparseKlu
                                                                  : LinearSolverKind::Dense;
    }
    return c;
  }

  // the scenario's integrator: CVODE's BDF, or the linearly implicit ROS2 (closed loops)
  std::unique_ptr<Integrator> makeIntegrator() {
    const IntegratorSettings& s = scenario.integrator;
    if (s.method == "ros2") {
      RosenbrockSettings r;
      r.relative_tolerance = s.relative_tolerance;
      r.absolute_tolerance = s.absolute_tolerance;
      r.absolute_tolerances = s.absolute_tolerance * plant.toleranceScale();
      // no step limit: the first step tried spans the run, the error test cuts it
      r.max_step = s.max_step > 0 ? s.max_step : std::max(scenario.end_time - scenario.start_time, 1e-6);
      r.max_steps = s.max_steps;
      return std::make_unique<RosenbrockIntegrator>(plant, r);
    }
    return std::make_unique<CvodeIntegrator>(plant, settings());
  }
};

namespace {

// Output column names are unique (a file with two "hand.x" columns cannot be read back).
void requireUniqueColumns(const std::vector<std::string>& columns, const Scenario& scenario) {
  std::set<std::string> seen;
  for (const std::string& c : columns)
    if (!seen.insert(c).second)
      throw InputError(scenario.source, "<scenario name=\"" + scenario.name + "\">",
                       "output column \"" + c + "\" would appear twice; rename one of the elements it comes from");
}

}  // namespace

Simulation::Simulation(const Model& model, const Scenario& scenario)
    : m_impl(std::make_unique<Impl>(model, scenario)) {}
Simulation::~Simulation() = default;

const RunStatistics& Simulation::statistics() const { return m_impl->statistics; }
const Model& Simulation::model() const { return m_impl->model; }
const Scenario& Simulation::scenario() const { return m_impl->scenario; }

Trajectory Simulation::run(const ProgressCallback& progress) {
  TrajectoryRecorder recorder;
  run(recorder, progress);
  return std::move(recorder.trajectory());
}

RunOutcome Simulation::run(TrajectorySink& sink, const ProgressCallback& progress) {
  Impl& im = *m_impl;
  const Scenario& s = im.scenario;
  RunOutcome outcome;
  outcome.columns = im.columns;
  VectorX y0 = im.initialState();
  std::vector<double> boundaries = im.boundaries();
  BoundaryCallback on_boundary;
  if (s.controller.enabled) {
    // the task-level controller: an update at the start and at every control time
    im.controller = std::make_unique<ScenarioController>(s.controller, im.plant, s.start_time, y0);
    if (s.controller.settle) y0 = im.controller->settleActivations(s.start_time, y0);
    for (const std::string& c : im.controller->columns()) outcome.columns.push_back(c);
    requireUniqueColumns(outcome.columns, s);
    const std::vector<double> updates = im.controller->updateTimes(s.start_time, s.end_time);
    boundaries.insert(boundaries.end(), updates.begin(), updates.end());
    std::sort(boundaries.begin(), boundaries.end());
    boundaries.erase(std::unique(boundaries.begin(), boundaries.end()), boundaries.end());
    on_boundary = [&im, updates](double t, VectorX& y) {
      // the controller updates on its own schedule only (not at excitation corners or
      // force-window edges, where the run restarts too)
      const auto it = std::lower_bound(updates.begin(), updates.end(), t - 1e-12);
      if (it != updates.end() && *it <= t + 1e-12) im.controller->update(t, y);
    };
  }
  im.plant.setProjectionUnit(im.scenario.integrator.absolute_tolerance);
  const std::vector<double> output_times =
      CvodeIntegrator::makeUniformTimes(s.start_time, s.end_time, s.output.rate);
  const auto wall_start = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  // from here on a failure, at t = start included, leaves the rows so far (perhaps only
  // the header) marked incomplete
  sink.begin(outcome.columns);
  std::vector<double> row;  // reused: one row's values at a time
  double last_time = s.start_time;
  // the output rows' time, and the plant stages they used (not the integration's)
  struct OutputTime {
    double seconds = 0;
    MusculoskeletalPlant::Profile stages;
  } output_time;
  struct OutputClock {
    const MusculoskeletalPlant& plant;
    OutputTime& total;
    MusculoskeletalPlant::Profile before;
    std::chrono::steady_clock::time_point start;
    OutputClock(const MusculoskeletalPlant& p, OutputTime& t)
        : plant(p), total(t), before(p.profile()), start(std::chrono::steady_clock::now()) {}
    ~OutputClock() {
      total.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const MusculoskeletalPlant::Profile& after = plant.profile();
      total.stages.skeleton += after.skeleton - before.skeleton;
      total.stages.paths += after.paths - before.paths;
      total.stages.muscles += after.muscles - before.muscles;
    }
  };
  std::unique_ptr<Integrator> integrator;
  try {
    if (im.controller) im.controller->update(s.start_time, y0);
    integrator = im.makeIntegrator();
    integrator->integrate(s.start_time, y0, s.end_time, output_times, boundaries,
                          [&](double t, const VectorX& y) {
                            const OutputClock clock(im.plant, output_time);
                            im.calcRow(t, y, row);
                            requireFiniteRow(outcome.columns, t, row, [&] {
                              // one right-hand side names the first non-finite value
                              VectorX ydot(y.size());
                              im.plant.calcDerivative(t, y, ydot);
                              return im.plant.diagnoseFailure(t, y);
                            });
                            sink.addRow(t, row);
                            ++outcome.rows;
                            last_time = t;
                            if (progress) progress(t, s.end_time, wall());
                          },
                          on_boundary);
  } catch (const SimulationError& e) {
    outcome.complete = false;
    outcome.failure = e.what();
  }
  const IntegratorStatistics c = integrator ? integrator->getStatistics() : IntegratorStatistics{};
  RunStatistics& r = im.statistics;
  r.steps = c.steps;
  r.rhs_evaluations = c.rhs_evaluations;
  r.jacobian_evaluations = c.jacobian_evaluations;
  r.jacobian_rhs_evaluations = c.jacobian_rhs_evaluations + im.plant.jacobianRhsEvaluations();
  r.newton_iterations = c.newton_iterations;
  r.newton_convergence_failures = c.newton_convergence_failures;
  r.error_test_failures = c.error_test_failures;
  r.restarts = c.reinitializations;
  r.restarts_at_boundaries = s.integrator.method != "ros2";
  // the whole integration: its steps, the output rows and the controller updates between
  r.wall_seconds = wall();
  r.simulated_seconds = last_time - s.start_time;
  const MusculoskeletalPlant::Profile& p = im.plant.profile();
  r.skeleton_seconds = p.skeleton - output_time.stages.skeleton;
  r.paths_seconds = p.paths - output_time.stages.paths;
  r.muscles_seconds = p.muscles - output_time.stages.muscles;
  r.jacobian_seconds = p.jacobian;
  r.output_seconds = output_time.seconds;
  if (im.controller) {
    // every compute() of the controller: the updates of the run, and the few passes of a
    // settled start, which come before the wall clock starts (a small share, left in)
    const TaskController::Profile& cp = im.controller->profile();
    r.posture_gradient_seconds = cp.posture_gradient;
    r.operational_space_seconds = cp.operational_space;
    r.activation_solve_seconds = cp.activation;
    r.excitation_seconds = im.controller->excitationSeconds();
  }
  sink.end(outcome.complete, outcome.failure);
  return outcome;
}

// ---- stepping ----

void Simulation::begin() {
  Impl& im = *m_impl;
  const Scenario& s = im.scenario;
  Impl::Stepped& st = im.stepped;
  st = Impl::Stepped();
  st.y = im.initialState();
  st.t = s.start_time;
  st.columns = im.columns;
  st.forces = s.forces;
  im.plant.setExternalForces(st.forces);
  im.controller.reset();
  if (s.controller.enabled) {
    im.controller = std::make_unique<ScenarioController>(s.controller, im.plant, s.start_time, st.y);
    for (const std::string& c : im.controller->columns()) st.columns.push_back(c);
    requireUniqueColumns(st.columns, s);
    if (s.controller.settle) st.y = im.controller->settleActivations(s.start_time, st.y);
    im.controller->update(s.start_time, st.y);
  }
  im.plant.setProjectionUnit(s.integrator.absolute_tolerance);
  st.integrator = im.makeIntegrator();
  st.begun = true;
}

double Simulation::controlPeriod() const {
  const ControllerSpec& c = m_impl->scenario.controller;
  return c.enabled && c.rate > 0 ? 1.0 / c.rate : 0.0;
}

void Simulation::advanceTo(double t_to) {
  Impl& im = *m_impl;
  Impl::Stepped& st = im.stepped;
  MYO_DEMAND(st.begun, "Simulation::begin() before advanceTo()");
  if (!(t_to > st.t)) return;
  const double t0 = im.scenario.start_time;
  const double period = controlPeriod();
  // control updates in (t, t_to], and force window edges in (t, t_to)
  std::vector<double> boundaries;
  std::vector<double> updates;
  if (period > 0)
    for (long k = st.next_update;; ++k) {
      const double u = t0 + static_cast<double>(k) * period;
      if (u > t_to + 1e-12) break;
      updates.push_back(u);
    }
  for (double u : updates)
    if (u < t_to - 1e-12) boundaries.push_back(u);
  for (const ExternalForce& f : st.forces)
    for (double e : {f.start, f.end})
      if (e > st.t + 1e-12 && e < t_to - 1e-12) boundaries.push_back(e);
  std::sort(boundaries.begin(), boundaries.end());
  boundaries.erase(std::unique(boundaries.begin(), boundaries.end()), boundaries.end());
  auto isUpdate = [&](double b) {
    for (double u : updates)
      if (std::abs(u - b) <= 1e-12) return true;
    return false;
  };
  VectorX y_end = st.y;
  st.integrator->integrate(
      st.t, st.y, t_to, {t_to}, boundaries, [&](double, const VectorX& y) { y_end = y; },
      [&](double b, VectorX& y) {
        if (im.controller && isUpdate(b)) {
          im.controller->update(b, y);
          ++st.next_update;
        }
      });
  st.t = t_to;
  st.y = y_end;
  if (im.controller && !updates.empty() && std::abs(updates.back() - t_to) <= 1e-12) {
    im.controller->update(t_to, st.y);
    ++st.next_update;
  }
  // a control time that t_to stepped over without stopping cannot happen (all are boundaries)
  im.statistics.simulated_seconds = st.t - t0;
}

double Simulation::time() const { return m_impl->stepped.t; }

const std::vector<std::string>& Simulation::columns() const {
  return m_impl->stepped.begun ? m_impl->stepped.columns : m_impl->columns;
}

void Simulation::currentRow(std::vector<double>& row) {
  Impl& im = *m_impl;
  MYO_DEMAND(im.stepped.begun, "Simulation::begin() before currentRow()");
  im.calcRow(im.stepped.t, im.stepped.y, row);
}

VectorX Simulation::currentPositions() const {
  const Impl& im = *m_impl;
  MYO_DEMAND(im.stepped.begun, "Simulation::begin() before currentPositions()");
  const PlantLayout& L = im.plant.layout();
  return im.stepped.y.segment(L.q_begin(), L.nq);
}

void Simulation::setTaskGoal(const std::string& task, const std::vector<double>& value, double duration) {
  Impl& im = *m_impl;
  MYO_DEMAND(im.stepped.begun, "Simulation::begin() before setTaskGoal()");
  const int k = im.controller ? im.controller->findTask(task) : -1;
  if (k < 0) throw InputError("no task \"" + task + "\" in scenario \"" + im.scenario.name + "\"");
  const int m = im.controller->taskDimension(k);
  if (static_cast<int>(value.size()) != m)
    throw InputError("task \"" + task + "\" has " + std::to_string(m) + " coordinates; " +
                     std::to_string(value.size()) + " values given");
  for (double v : value)
    if (!std::isfinite(v)) throw InputError("task \"" + task + "\": goal value " + detail::formatNumber(v) + " is not finite");
  if (!(duration >= 0) || !std::isfinite(duration))
    throw InputError("task \"" + task + "\": duration " + detail::formatNumber(duration) + " s; must be >= 0");
  const VectorX goal = Eigen::Map<const VectorX>(value.data(), m);
  im.controller->setTaskGoal(k, im.stepped.t, goal, duration);
}

void Simulation::addExternalForce(const ExternalForce& force) {
  Impl& im = *m_impl;
  Impl::Stepped& st = im.stepped;
  MYO_DEMAND(st.begun, "Simulation::begin() before addExternalForce()");
  const std::string what = "force \"" + force.name + "\"";
  if (!(force.start >= st.t - 1e-12) || !(force.end > force.start) || !std::isfinite(force.end))
    throw InputError(what + ": window [" + detail::formatNumber(force.start) + ", " + detail::formatNumber(force.end) +
                     ") s must start at or after t = " + detail::formatNumber(st.t) + " s and be non-empty");
  for (const Signal* c : {&force.fx, &force.fy, &force.fz})
    if (c->kind != Signal::Kind::Constant || !std::isfinite(c->value))
      throw InputError(what + ": components must be finite constants");
  std::vector<ExternalForce> kept;
  for (const ExternalForce& f : st.forces)
    if (f.end > st.t) kept.push_back(f);
  kept.push_back(force);
  im.plant.setExternalForces(kept);  // throws for an unknown body or station (and keeps the old ones)
  st.forces = std::move(kept);
}

std::vector<Simulation::AppliedForce> Simulation::currentForces() const {
  const Impl& im = *m_impl;
  const Model& model = im.model;
  const double t = im.stepped.t;
  std::vector<AppliedForce> out;
  const std::vector<ExternalForce>& forces = im.stepped.begun ? im.stepped.forces : im.scenario.forces;
  for (const ExternalForce& f : forces) {
    if (!(t >= f.start && t < f.end)) continue;
    AppliedForce a;
    a.name = f.name;
    a.point = f.point;
    std::string body = f.body;
    if (!f.station.empty()) {
      const int s = model.findStationIndex(f.station);
      if (s < 0) continue;
      body = model.stations()[s].body;
      a.point = model.stations()[s].location;
    }
    a.body = model.findBodyIndex(body);
    if (a.body < 0) continue;
    a.force = Vec3(f.fx.calcValue(t), f.fy.calcValue(t), f.fz.calcValue(t));
    out.push_back(a);
  }
  return out;
}

}  // namespace myospace
