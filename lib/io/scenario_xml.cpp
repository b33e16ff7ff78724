#include "io/scenario_xml.h"

#include <cmath>

#include "io/output_format.h"
#include "io/table.h"
#include "io/xml_reader.h"

namespace myospace {
namespace {

std::string resolvePath(const std::string& base, const std::string& path) {
  if (path.empty() || path.front() == '/' || base.empty()) return path;
  return base + "/" + path;
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

double requirePositive(const xml::Element& e, const char* attribute, double value) {
  if (!(value > 0)) e.fail(std::string(attribute) + " = " + detail::formatNumber(value) + "; must be > 0");
  return value;
}

// excitation values are neural inputs in [0, 1]
void requireUnitInterval(const xml::Element& e, const char* attribute, double value) {
  if (value < 0 || value > 1)
    e.fail(std::string(attribute) + " = " + detail::formatNumber(value) + "; must be in [0, 1]");
}

Signal readSignal(const xml::Element& e, const std::string& base, bool unit_interval) {
  Signal s;
  s.source = e.where();
  const std::string tag = e.tag();
  s.element = tag;
  if (tag == "constant") {
    e.allowAttributes({"muscle", "actuator", "value"});
    s.kind = Signal::Kind::Constant;
    s.value = e.requireNumber("value");
    if (unit_interval) requireUnitInterval(e, "value", s.value);
  } else if (tag == "step") {
    e.allowAttributes({"muscle", "actuator", "time", "before", "after"});
    s.kind = Signal::Kind::Step;
    s.time = e.requireNumber("time");
    s.before = e.requireNumber("before");
    s.after = e.requireNumber("after");
    if (unit_interval) {
      requireUnitInterval(e, "before", s.before);
      requireUnitInterval(e, "after", s.after);
    }
  } else if (tag == "piecewise_linear") {
    e.allowAttributes({"muscle", "actuator", "times", "values"});
    s.kind = Signal::Kind::PiecewiseLinear;
    s.times = e.requireNumbers("times");
    s.values = e.requireNumbers("values");
    if (s.times.size() != s.values.size())
      e.fail("times has " + std::to_string(s.times.size()) + " numbers but values has " +
             std::to_string(s.values.size()));
    for (size_t i = 1; i < s.times.size(); ++i)
      if (!(s.times[i] > s.times[i - 1]))
        e.fail("times must increase strictly; " + detail::formatNumber(s.times[i]) + " follows " +
               detail::formatNumber(s.times[i - 1]));
    if (unit_interval)
      for (double v : s.values) requireUnitInterval(e, "values", v);
  } else if (tag == "sine") {
    e.allowAttributes({"muscle", "actuator", "offset", "amplitude", "frequency", "phase"});
    s.kind = Signal::Kind::Sine;
    s.offset = e.requireNumber("offset");
    s.amplitude = e.requireNumber("amplitude");
    s.frequency = e.requireNumber("frequency");
    s.phase = e.number("phase", 0.0);
    if (s.frequency < 0) e.fail("frequency = " + detail::formatNumber(s.frequency) + "; must be >= 0");
    if (unit_interval &&
        (s.offset - std::abs(s.amplitude) < 0 || s.offset + std::abs(s.amplitude) > 1))
      e.fail("offset +- amplitude = [" + detail::formatNumber(s.offset - std::abs(s.amplitude)) +
             ", " + detail::formatNumber(s.offset + std::abs(s.amplitude)) +
             "]; an excitation must stay in [0, 1]");
  } else if (tag == "table") {
    e.allowAttributes({"muscle", "actuator", "file", "column"});
    s.kind = Signal::Kind::Table;
    s.table_file = resolvePath(base, e.requireString("file"));
    s.table_column = e.string("column", e.string("muscle", e.string("actuator", "")));
    Table table;
    try {
      table = readTable(s.table_file);
    } catch (const InputError& error) {
      e.fail(std::string("file = \"") + e.requireString("file") + "\": " + error.what());
    }
    const int time_column = table.findColumn("time");
    const int column = table.findColumn(s.table_column);
    if (time_column < 0) e.fail("table " + s.table_file + " has no \"time\" column");
    if (column < 0) e.fail("column = \"" + s.table_column + "\" is not a column of " + s.table_file);
    s.times = table.data[time_column];
    s.values = table.data[column];
    for (size_t i = 1; i < s.times.size(); ++i)
      if (!(s.times[i] > s.times[i - 1]))
        e.fail("table " + s.table_file + ": time must increase strictly (row " +
               std::to_string(i + 1) + ")");
    if (unit_interval)
      for (double v : s.values)
        if (v < 0 || v > 1)
          e.fail("table " + s.table_file + " column \"" + s.table_column + "\" has value " +
                 detail::formatNumber(v) + "; an excitation must be in [0, 1]");
  } else {
    e.fail("unknown signal");
  }
  return s;
}

void readInitialState(const xml::Element& e, Scenario& scenario) {
  e.allowAttributes({});
  for (const xml::Element& child : e.children({"coordinate", "activation"})) {
    if (std::string(child.tag()) == "coordinate") {
      child.allowAttributes({"name", "value", "speed"});
      const std::string name = child.requireString("name");
      if (child.has("value")) scenario.initial_values[name] = child.requireNumber("value");
      if (child.has("speed")) scenario.initial_speeds[name] = child.requireNumber("speed");
      scenario.initial_sources[name] = child.where();
    } else {
      child.allowAttributes({"muscle", "value"});
      const std::string name = child.requireString("muscle");
      const double value = child.requireNumber("value");
      requireUnitInterval(child, "value", value);
      scenario.initial_activations[name] = value;
      scenario.initial_sources[name] = child.where();
    }
  }
}

void readForces(const xml::Element& e, Scenario& scenario) {
  e.allowAttributes({});
  for (const xml::Element& child : e.children({"force"})) {
    child.allowAttributes({"name", "body", "station", "point", "value", "start", "end"});
    ExternalForce f;
    f.source = child.where();
    f.name = child.requireString("name");
    f.body = child.string("body", "");
    f.station = child.string("station", "");
    if (f.body.empty() == f.station.empty()) child.fail("give exactly one of body or station");
    if (!f.station.empty() && child.has("point")) child.fail("point goes with body, not station");
    f.point = child.vec3("point", Vec3::Zero());
    const Vec3 value = child.requireVec3("value");
    f.fx = Signal::constant(value.x());
    f.fy = Signal::constant(value.y());
    f.fz = Signal::constant(value.z());
    f.start = child.number("start", scenario.start_time);
    f.end = child.number("end", scenario.end_time);
    if (!(f.end > f.start))
      child.fail("end = " + detail::formatNumber(f.end) + "; must be > start = " +
                 detail::formatNumber(f.start));
    scenario.forces.push_back(f);
  }
}

// one number, or one per task coordinate (the controller checks the count against the task)
std::vector<double> readGain(const xml::Element& e, const char* attribute, double default_value) {
  if (!e.has(attribute)) return {default_value};
  std::vector<double> gain = e.requireNumbers(attribute);
  for (double g : gain)
    if (g < 0) e.fail(std::string(attribute) + " = " + detail::formatNumber(g) + "; gains must be >= 0");
  return gain;
}

// A task: name, kind, priority, gains and targets here; the kind's own attributes are kept
// as written for the kind to read (control/task_kinds.h), when the simulation is built.
void readTask(const xml::Element& e, ControllerSpec& controller) {
  TaskSpec t;
  t.source = e.where();
  t.name = e.requireString("name");
  for (const TaskSpec& other : controller.tasks)
    if (other.name == t.name) e.fail("name = \"" + t.name + "\": another task has this name");
  t.kind = e.requireString("kind");
  for (const auto& [name, value] : e.attributes())
    if (name != "name" && name != "kind" && name != "priority" && name != "kx" && name != "kv") t.attributes[name] = value;
  const double priority = e.number("priority", 0);
  if (priority < 0 || priority != std::floor(priority))
    e.fail("priority = " + detail::formatNumber(priority) + "; must be a whole number >= 0 (0 is the highest)");
  t.priority = static_cast<int>(priority);
  t.kx = readGain(e, "kx", 100.0);
  t.kv = readGain(e, "kv", 20.0);
  double previous_end = -1e300;
  for (const xml::Element& g : e.children({"target"})) {
    g.allowAttributes({"value", "start", "duration"});
    TaskSpec::Goal goal;
    goal.source = g.where();
    goal.value = g.requireNumbers("value");  // as many as the task has coordinates (checked with the task)
    goal.start = g.number("start", std::max(previous_end, 0.0));
    goal.duration = g.number("duration", 0.0);
    if (goal.duration < 0) g.fail("duration = " + detail::formatNumber(goal.duration) + "; must be >= 0");
    if (goal.start < previous_end)
      g.fail("start = " + detail::formatNumber(goal.start) + "; targets must follow each other (the previous move ends at " +
             detail::formatNumber(previous_end) + ")");
    previous_end = goal.start + goal.duration;
    t.goals.push_back(goal);
  }
  controller.tasks.push_back(t);
}

void readController(const xml::Element& e, Scenario& scenario) {
  e.allowAttributes({"actuation", "rate", "settle"});
  ControllerSpec& c = scenario.controller;
  c.enabled = true;
  c.source = e.where();
  c.actuation = e.word<ControllerSpec::Actuation>(
      "actuation", "an actuation mode",
      {{"muscles", ControllerSpec::Actuation::Muscles}, {"torques", ControllerSpec::Actuation::Torques}},
      ControllerSpec::Actuation::Muscles);
  c.rate = e.number("rate", c.rate);
  c.settle = e.boolean("settle", false);
  if (c.settle && c.actuation != ControllerSpec::Actuation::Muscles)
    e.fail("settle = \"true\" starts the muscles at the controller's activations; it needs actuation=\"muscles\"");
  if (c.settle && !scenario.initial_activations.empty())
    e.fail("settle = \"true\" sets every initial activation; the scenario's <initial_state> gives activations too "
           "(remove one of them)");
  if (c.rate < 0) e.fail("rate = " + detail::formatNumber(c.rate) + "; must be >= 0 (0: continuous, torques only)");
  if (c.rate == 0 && c.actuation == ControllerSpec::Actuation::Muscles)
    e.fail("rate = 0 (continuous control) needs actuation=\"torques\"; muscles are driven at a control rate");
  bool have_posture = false;
  for (const xml::Element& child : e.children({"task", "posture", "effort_weight", "reserve"})) {
    const std::string tag = child.tag();
    if (tag == "task") {
      readTask(child, c);
    } else if (tag == "posture") {
      if (have_posture) child.fail("a controller has one <posture>");
      have_posture = true;
      child.allowAttributes({"potential", "kp", "kd", "damping", "gradient_rate"});
      c.posture.source = child.where();
      c.posture.potential = child.word<PostureSpec::Potential>(
          "potential", "a posture potential",
          {{"none", PostureSpec::Potential::None},
           {"gravity_bounds", PostureSpec::Potential::GravityBounds},
           {"gravity_effort", PostureSpec::Potential::GravityEffort},
           {"joint_centering", PostureSpec::Potential::JointCentering}},
          c.posture.potential);
      c.posture.kp = child.number("kp", c.posture.kp);
      c.posture.kd = child.number("kd", c.posture.kd);
      c.posture.damping = child.word<PostureSpec::Damping>(
          "damping", "a posture damping", {{"joint", PostureSpec::Damping::Joint}, {"inertial", PostureSpec::Damping::Inertial}},
          PostureSpec::Damping::Joint);
      c.posture.gradient_rate = child.number("gradient_rate", 0.0);
      if (!(c.posture.gradient_rate >= 0) || !std::isfinite(c.posture.gradient_rate))
        child.fail("gradient_rate = " + detail::formatNumber(c.posture.gradient_rate) +
                   "; must be >= 0 Hz (0: at every control update)");
      if (c.posture.kp < 0) child.fail("kp = " + detail::formatNumber(c.posture.kp) + "; must be >= 0");
      if (c.posture.kd < 0) child.fail("kd = " + detail::formatNumber(c.posture.kd) + "; must be >= 0");
      const bool weighted = c.posture.potential == PostureSpec::Potential::GravityBounds ||
                            c.posture.potential == PostureSpec::Potential::JointCentering;
      for (const xml::Element& w : child.children({"weight"})) {
        w.allowAttributes({"coordinate", "value"});
        if (!weighted)
          w.fail("potential = \"" + child.string("potential", "gravity_effort") +
                 "\" has no per-coordinate weights; <weight> goes with gravity_bounds (Eq 32) or joint_centering");
        const std::string coordinate = w.requireString("coordinate");
        const double value = w.requireNumber("value");
        if (value < 0) w.fail("value = " + detail::formatNumber(value) + "; weights must be >= 0");
        if (!c.posture.weights.emplace(coordinate, value).second)
          w.fail("coordinate = \"" + coordinate + "\" already has a weight");
        c.posture.weight_sources[coordinate] = w.where();
      }
    } else if (tag == "reserve") {
      child.allowAttributes({"actuator", "weight"});
      if (c.actuation != ControllerSpec::Actuation::Muscles)
        child.fail("reserve actuators go with actuation=\"muscles\" (in torque mode the joint torques are applied directly)");
      ReserveSpec reserve;
      reserve.actuator = child.requireString("actuator");
      reserve.weight = child.number("weight", reserve.weight);
      reserve.source = child.where();
      if (!(reserve.weight > 0)) child.fail("weight = " + detail::formatNumber(reserve.weight) + "; must be > 0");
      for (const ReserveSpec& other : c.reserves)
        if (other.actuator == reserve.actuator) child.fail("actuator = \"" + reserve.actuator + "\" is already a reserve");
      c.reserves.push_back(reserve);
    } else {
      child.allowAttributes({"muscle", "value"});
      const double value = child.requireNumber("value");
      if (!(value > 0)) child.fail("value = " + detail::formatNumber(value) + "; effort weights must be > 0");
      c.effort_weights[child.requireString("muscle")] = value;
    }
  }
  if (c.tasks.empty()) e.fail("a controller needs at least one <task>");
}

}  // namespace

Scenario parseScenarioXml(const std::string& text, const std::string& file, const std::string& base) {
  xml::Document document(text, file);
  const xml::Element root = document.root("scenario");
  root.allowAttributes({"name", "version"});
  Scenario scenario;
  scenario.source = root.where();
  scenario.name = root.string("name", "");
  if (root.has("version") && root.requireNumber("version") != 1)
    root.fail("version = " + root.requireString("version") + "; this myospace reads version 1");

  const auto model = root.optionalChild("model");
  if (!model) root.fail("missing <model file=\"...\"/>");
  model->allowAttributes({"file", "muscle_file", "lenient", "ignore_wrapping"});
  scenario.model_file = resolvePath(base, model->requireString("file"));
  if (model->has("muscle_file")) scenario.model_muscle_file = resolvePath(base, model->requireString("muscle_file"));
  scenario.model_lenient = model->boolean("lenient", false);
  scenario.model_ignore_wrapping = model->boolean("ignore_wrapping", false);
  scenario.model_source = model->where();

  if (const auto time = root.optionalChild("time")) {
    time->allowAttributes({"start", "end"});
    scenario.start_time = time->number("start", 0.0);
    scenario.end_time = time->requireNumber("end");
    if (!(scenario.end_time > scenario.start_time))
      time->fail("end = " + detail::formatNumber(scenario.end_time) + "; must be > start = " +
                 detail::formatNumber(scenario.start_time) + " (the duration must be positive)");
  } else {
    root.fail("missing <time end=\"...\"/>");
  }

  int inputs_seen = 0;  // <excitations> or <controls>
  for (const xml::Element& child :
       root.children({"model", "time", "integrator", "output", "initial_state", "excitations", "controls",
                      "forces", "prescribed_motion", "controller"})) {
    const std::string tag = child.tag();
    if (tag == "integrator") {
      child.allowAttributes(
          {"relative_tolerance", "absolute_tolerance", "max_step", "jacobian", "max_steps", "reuse_jacobian", "method"});
      IntegratorSettings& s = scenario.integrator;
      s.relative_tolerance = child.number("relative_tolerance", s.relative_tolerance);
      s.absolute_tolerance = child.number("absolute_tolerance", s.absolute_tolerance);
      s.max_step = child.number("max_step", s.max_step);
      s.jacobian = child.string("jacobian", s.jacobian);
      s.method = child.string("method", s.method);
      s.reuse_jacobian = child.boolean("reuse_jacobian", s.reuse_jacobian);
      const double max_steps = child.number("max_steps", static_cast<double>(s.max_steps));
      if (max_steps < 1 || max_steps != std::floor(max_steps))
        child.fail("max_steps = " + detail::formatNumber(max_steps) + "; must be a whole number >= 1");
      s.max_steps = static_cast<long>(max_steps);
      requirePositive(child, "relative_tolerance", s.relative_tolerance);
      requirePositive(child, "absolute_tolerance", s.absolute_tolerance);
      if (s.max_step < 0) child.fail("max_step = " + detail::formatNumber(s.max_step) + "; must be >= 0");
      if (s.jacobian != "grouped" && s.jacobian != "dense")
        child.fail("jacobian = \"" + s.jacobian + "\" is not a Jacobian strategy; allowed: grouped, dense");
      const std::string method_problem = checkIntegratorMethod(s);
      if (!method_problem.empty()) child.fail(method_problem);
    } else if (tag == "output") {
      child.allowAttributes({"file", "format", "rate", "coordinates", "muscles", "stations", "actuators"});
      OutputSettings& o = scenario.output;
      if (child.has("file")) o.file = resolvePath(base, child.requireString("file"));
      o.format = child.string("format", o.format);
      if (!findOutputFormat(o.format))
        child.fail("format = \"" + o.format + "\" is not an output format; allowed: " + outputFormatList());
      o.rate = requirePositive(child, "rate", child.number("rate", o.rate));
      o.coordinates = child.boolean("coordinates", o.coordinates);
      o.muscles = child.boolean("muscles", o.muscles);
      o.stations = child.boolean("stations", o.stations);
      o.actuators = child.boolean("actuators", o.actuators);
    } else if (tag == "initial_state") {
      readInitialState(child, scenario);
    } else if (tag == "excitations" || tag == "controls") {
      // <controls> is <excitations> under another name: one of them, at most once
      if (inputs_seen++) child.fail("the scenario's inputs are given twice (<excitations> and <controls> are one element)");
      child.allowAttributes({"default"});
      if (child.has("default")) {
        scenario.default_excitation = Signal::constant(child.requireNumber("default"));
        requireUnitInterval(child, "default", scenario.default_excitation.value);
        scenario.default_excitation.source = child.where();
      }
      for (const xml::Element& signal :
           child.children({"constant", "step", "piecewise_linear", "sine", "table"})) {
        if (signal.has("muscle") == signal.has("actuator"))
          signal.fail("names a muscle (muscle=\"...\", an excitation in [0, 1]) or an actuator (actuator=\"...\", "
                      "a control), exactly one of them");
        if (signal.has("actuator")) {
          const std::string actuator = signal.requireString("actuator");
          if (scenario.controls.count(actuator))
            signal.fail("actuator = \"" + actuator + "\" already has a control");
          scenario.controls[actuator] = readSignal(signal, base, false);
          continue;
        }
        const std::string muscle = signal.requireString("muscle");
        if (scenario.excitations.count(muscle))
          signal.fail("muscle = \"" + muscle + "\" already has an excitation");
        scenario.excitations[muscle] = readSignal(signal, base, true);
      }
    } else if (tag == "forces") {
      readForces(child, scenario);
    } else if (tag == "controller") {
      readController(child, scenario);
    } else if (tag == "prescribed_motion") {
      child.allowAttributes({});
      for (const xml::Element& m : child.children({"sine", "constant"})) {
        PrescribedMotion p;
        p.source = m.where();
        if (std::string(m.tag()) == "sine") {
          m.allowAttributes({"coordinate", "offset", "amplitude", "frequency", "phase"});
          p.offset = m.requireNumber("offset");
          p.amplitude = m.requireNumber("amplitude");
          p.frequency = m.requireNumber("frequency");
          p.phase = m.number("phase", 0.0);
          if (p.frequency < 0) m.fail("frequency = " + detail::formatNumber(p.frequency) + "; must be >= 0");
        } else {
          m.allowAttributes({"coordinate", "value"});
          p.offset = m.requireNumber("value");
        }
        p.coordinate = m.requireString("coordinate");
        scenario.prescribed_motions.push_back(p);
      }
    }
  }
  if (scenario.output.file.empty()) {
    std::string stem = file;
    const auto dot = stem.find_last_of('.');
    if (dot != std::string::npos && stem.find('/', dot) == std::string::npos) stem = stem.substr(0, dot);
    scenario.output.file = stem + "." + scenario.output.format;
  }
  return scenario;
}

Scenario readScenarioXml(const std::string& path) {
  const std::string text = xml::readTextFile(path, "scenario");
  return parseScenarioXml(text, path, directoryOf(path));
}

}  // namespace myospace
