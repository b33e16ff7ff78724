// SweepRunner: parameter paths resolved against the base model and scenario, one run's
// values applied to copies of them, the run simulated and reduced to its metrics.

#include <fnmatch.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "io/model_xml.h"
#include "io/trajectory.h"
#include "sweep/sweep.h"

namespace myospace::sweep {

std::string formatValue(double value) { return detail::formatNumber(value); }

std::string csvField(const std::string& text) {
  std::string clean;
  for (char c : text) clean += (c == '\n' || c == '\r' || c == '\t') ? ' ' : c;
  if (clean.find_first_of(",\" ") == std::string::npos) return clean;
  std::string quoted = "\"";
  for (char c : clean) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

namespace {

// One segment of a parameter path: name or name[selector].
struct Segment {
  std::string name, selector;
  bool has_selector = false;
};

std::vector<Segment> splitPath(const std::string& path) {
  std::vector<Segment> out;
  size_t i = 0;
  while (i < path.size()) {
    Segment s;
    while (i < path.size() && path[i] != '.' && path[i] != '[') s.name += path[i++];
    if (i < path.size() && path[i] == '[') {
      size_t close = i + 1;  // the matching ']' (the reader checked there is one)
      for (size_t depth = 1; close < path.size(); ++close) {
        if (path[close] == '[') ++depth;
        if (path[close] == ']' && --depth == 0) break;
      }
      s.selector = path.substr(i + 1, close - i - 1);
      s.has_selector = true;
      i = close + 1;
    }
    if (i < path.size() && path[i] == '.') ++i;
    out.push_back(s);
  }
  return out;
}

bool globMatch(const std::string& pattern, const std::string& name) {
  return ::fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

// The quantities one parameter sets in a run's model and scenario.
using Ref = std::function<std::vector<double*>(ModelData&, Scenario&)>;
struct Target {
  std::string element;  // what the selector matched (for `each` names and messages)
  Ref ref;
  bool model = false;   // changes the model (so the run's Model is rebuilt and validated)
};

struct ResolvedParameter {
  ParameterSpec spec;
  std::vector<Target> targets;
};


const char* kindName(Signal::Kind k) {
  switch (k) {
    case Signal::Kind::Constant: return "constant";
    case Signal::Kind::Step: return "step";
    case Signal::Kind::PiecewiseLinear: return "piecewise_linear";
    case Signal::Kind::Sine: return "sine";
    case Signal::Kind::Table: return "table";
  }
  return "?";
}

class Resolver {
 public:
  Resolver(const Model& model, const Scenario& scenario) : m_model(model), m_scenario(scenario) {}

  std::vector<Target> resolve(const ParameterSpec& p) const {
    m_spec = &p;
    const std::vector<Segment> seg = splitPath(p.path);
    const std::string& head = seg[0].name;
    std::vector<Target> t;
    if (head == "muscle") t = muscleField(seg);
    else if (head == "body") t = bodyField(seg);
    else if (head == "gravity") t = gravity(seg);
    else if (head == "initial") t = initial(seg);
    else if (head == "initial_activation") t = initialActivation(seg);
    else if (head == "excitation") t = signalField(seg, true);
    else if (head == "control") t = signalField(seg, false);
    else if (head == "force") t = forceField(seg);
    else if (head == "task") t = taskField(seg);
    else if (head == "posture") t = postureField(seg);
    else if (head == "effort_weight") t = effortWeight(seg);
    else if (head == "integrator") t = integratorField(seg);
    else
      fail("\"" + head + "\" is not a parameter kind; allowed: muscle, body, gravity, initial, initial_activation, "
           "excitation, control, force, task, posture, effort_weight, integrator (docs/sweep-format.md)");
    return t;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(m_spec->source, "<parameter path=\"" + m_spec->path + "\">", why);
  }
  void requireLength(const std::vector<Segment>& seg, size_t n, const char* form) const {
    if (seg.size() != n) fail(std::string("a ") + seg[0].name + " path has the form " + form);
  }
  void requireSelector(const Segment& s, const char* form) const {
    if (!s.has_selector) fail(std::string("\"") + s.name + "\" needs a selector: " + form);
  }
  void requireNoSelector(const Segment& s) const {
    if (s.has_selector) fail("\"" + s.name + "[" + s.selector + "]\": " + s.name + " takes no selector");
  }
  // names matching a selector (a glob pattern), in the order given; none is an error
  std::vector<std::string> match(const std::string& selector, const std::vector<std::string>& names,
                                 const char* what) const {
    std::vector<std::string> out;
    for (const std::string& n : names)
      if (globMatch(selector, n)) out.push_back(n);
    if (out.empty()) {
      std::string all;
      for (size_t i = 0; i < names.size() && i < 12; ++i) all += (i ? ", " : "") + names[i];
      if (names.size() > 12) all += ", ...";
      fail("[" + selector + "] matches no " + what + (names.empty() ? std::string(" (there are none)") : " (" + all + ")"));
    }
    return out;
  }
  std::vector<std::string> muscleNames() const {
    std::vector<std::string> n;
    for (const Muscle& m : m_model.muscles()) n.push_back(m.name);
    return n;
  }

  std::vector<Target> muscleField(const std::vector<Segment>& seg) const {
    const char* form = "muscle[NAME or PATTERN].FIELD";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    double MuscleParameters::*field = nullptr;
    std::string allowed;
    for (const MuscleNumberAttribute& a : muscleNumberAttributes()) {  // io/model_xml.h
      if (seg[1].name == a.attribute) field = a.member;
      allowed += std::string(allowed.empty() ? "" : ", ") + a.attribute;
    }
    if (!field) fail("\"" + seg[1].name + "\" is not a muscle parameter; allowed: " + allowed);
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, muscleNames(), "muscle")) {
      const int i = m_model.findMuscleIndex(name);
      out.push_back({name, [i, field](ModelData& d, Scenario&) {
                       return std::vector<double*>{&(d.muscles[static_cast<size_t>(i)].parameters.*field)};
                     }, true});
    }
    return out;
  }

  std::vector<Target> bodyField(const std::vector<Segment>& seg) const {
    const char* form = "body[NAME or PATTERN].mass";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    if (seg[1].name != "mass") fail("\"" + seg[1].name + "\" is not a body parameter; allowed: mass");
    std::vector<std::string> names;
    for (const Body& b : m_model.bodies()) names.push_back(b.name);
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, names, "body")) {
      const size_t i = static_cast<size_t>(m_model.findBodyIndex(name) - 1);
      out.push_back({name, [i](ModelData& d, Scenario&) { return std::vector<double*>{&d.bodies[i].mass}; }, true});
    }
    return out;
  }

  std::vector<Target> gravity(const std::vector<Segment>& seg) const {
    const char* form = "gravity.x, gravity.y or gravity.z";
    requireLength(seg, 2, form);
    requireNoSelector(seg[0]);
    requireNoSelector(seg[1]);
    const std::string& a = seg[1].name;
    const int k = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
    if (k < 0) fail("\"" + a + "\": the gravity component is x, y or z");
    return {{"gravity", [k](ModelData& d, Scenario&) { return std::vector<double*>{&d.gravity[k]}; }, true}};
  }

  std::vector<Target> initial(const std::vector<Segment>& seg) const {
    const char* form = "initial[COORDINATE or PATTERN].value or .speed";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    const bool speed = seg[1].name == "speed";
    if (!speed && seg[1].name != "value") fail("\"" + seg[1].name + "\": an initial coordinate has value and speed");
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, m_model.coordinateNames(), "coordinate")) {
      const Coordinate& c = m_model.coordinate(m_model.findCoordinateIndex(name));
      const double fallback = speed ? c.default_speed : c.default_value;
      const SourceLocation where = m_spec->source;
      out.push_back({name, [name, speed, fallback, where](ModelData&, Scenario& s) {
                       auto& map = speed ? s.initial_speeds : s.initial_values;
                       s.initial_sources.emplace(name, where);
                       return std::vector<double*>{&map.emplace(name, fallback).first->second};
                     }});
    }
    return out;
  }

  std::vector<Target> initialActivation(const std::vector<Segment>& seg) const {
    const char* form = "initial_activation[MUSCLE or PATTERN].value";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    if (seg[1].name != "value") fail("\"" + seg[1].name + "\": an initial activation has value");
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, muscleNames(), "muscle")) {
      const auto e = m_scenario.excitations.find(name);
      const Signal& signal = e != m_scenario.excitations.end() ? e->second : m_scenario.default_excitation;
      const double fallback = signal.calcValue(m_scenario.start_time);
      const SourceLocation where = m_spec->source;
      out.push_back({name, [name, fallback, where](ModelData&, Scenario& s) {
                       s.initial_sources.emplace(name, where);
                       return std::vector<double*>{&s.initial_activations.emplace(name, fallback).first->second};
                     }});
    }
    return out;
  }

  // the field of a signal by name, when the signal is of the kind that has it
  static double* signalMember(Signal& s, const std::string& field) {
    if (field == "value" && s.kind == Signal::Kind::Constant) return &s.value;
    if (s.kind == Signal::Kind::Step) {
      if (field == "before") return &s.before;
      if (field == "after") return &s.after;
      if (field == "time") return &s.time;
    }
    if (s.kind == Signal::Kind::Sine) {
      if (field == "offset") return &s.offset;
      if (field == "amplitude") return &s.amplitude;
      if (field == "frequency") return &s.frequency;
      if (field == "phase") return &s.phase;
    }
    return nullptr;
  }
  void requireSignalField(const Signal& s, const std::string& field, const std::string& owner) const {
    Signal copy = s;
    if (!signalMember(copy, field))
      fail("the signal of " + owner + " is " + kindName(s.kind) + "; \"" + field +
           "\" is a field of constant (value), step (before, after, time) or sine (offset, amplitude, frequency, phase) signals");
  }

  std::vector<Target> signalField(const std::vector<Segment>& seg, bool excitation) const {
    const char* form = excitation ? "excitation[MUSCLE or PATTERN].FIELD" : "control[ACTUATOR or PATTERN].FIELD";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    std::vector<std::string> names;
    if (excitation) names = muscleNames();
    else
      for (const Actuator& a : m_model.actuators()) names.push_back(a.name);
    const std::string field = seg[1].name;
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, names, excitation ? "muscle" : "actuator")) {
      const auto& map = excitation ? m_scenario.excitations : m_scenario.controls;
      const auto it = map.find(name);
      const Signal fallback = it != map.end() ? it->second : excitation ? m_scenario.default_excitation : Signal::constant(0);
      requireSignalField(fallback, field, (excitation ? "muscle " : "actuator ") + name);
      out.push_back({name, [name, field, fallback, excitation](ModelData&, Scenario& s) {
                       auto& m = excitation ? s.excitations : s.controls;
                       return std::vector<double*>{signalMember(m.emplace(name, fallback).first->second, field)};
                     }});
    }
    return out;
  }

  std::vector<Target> forceField(const std::vector<Segment>& seg) const {
    const char* form = "force[NAME or PATTERN].fx, .fy, .fz, .start or .end";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    std::vector<std::string> names;
    for (const ExternalForce& f : m_scenario.forces) names.push_back(f.name);
    const std::string field = seg[1].name;
    if (field != "fx" && field != "fy" && field != "fz" && field != "start" && field != "end")
      fail("\"" + field + "\" is not a force field; allowed: fx, fy, fz, start, end");
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, names, "force of the scenario")) {
      size_t i = 0;
      while (m_scenario.forces[i].name != name) ++i;
      const ExternalForce& f = m_scenario.forces[i];
      if (field[0] == 'f') {
        const Signal& s = field == "fx" ? f.fx : field == "fy" ? f.fy : f.fz;
        if (s.kind != Signal::Kind::Constant) fail("force " + name + "'s " + field + " is not a constant");
      }
      out.push_back({name, [i, field](ModelData&, Scenario& s) {
                       ExternalForce& g = s.forces[i];
                       double* p = field == "fx" ? &g.fx.value : field == "fy" ? &g.fy.value : field == "fz" ? &g.fz.value
                                 : field == "start" ? &g.start : &g.end;
                       return std::vector<double*>{p};
                     }});
    }
    return out;
  }

  static bool indexSelector(const std::string& sel, size_t& index) {
    if (sel.empty() || sel.find_first_not_of("0123456789") != std::string::npos || sel.size() > 6) return false;
    index = static_cast<size_t>(std::stoul(sel));
    return true;
  }

  std::vector<Target> taskField(const std::vector<Segment>& seg) const {
    const char* form = "task[NAME or PATTERN].kx, .kv, or .target[K].value, .target[K].value[J], .target[K].start, .target[K].duration";
    if (seg.size() < 2) fail(std::string("a task path has the form ") + form);
    requireSelector(seg[0], form);
    std::vector<std::string> names;
    for (const TaskSpec& t : m_scenario.controller.tasks) names.push_back(t.name);
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, names, "task of the scenario's controller")) {
      size_t ti = 0;
      while (m_scenario.controller.tasks[ti].name != name) ++ti;
      const TaskSpec& task = m_scenario.controller.tasks[ti];
      if (seg[1].name == "kx" || seg[1].name == "kv") {
        requireLength(seg, 2, form);
        const bool kx = seg[1].name == "kx";
        size_t k = 0;
        const size_t n = (kx ? task.kx : task.kv).size();
        if (seg[1].has_selector && (!indexSelector(seg[1].selector, k) || k >= n))
          fail("[" + seg[1].selector + "]: task " + name + "'s " + seg[1].name + " has " + std::to_string(n) +
               " component(s), numbered from 0");
        const bool all = !seg[1].has_selector;
        out.push_back({name, [ti, kx, all, k](ModelData&, Scenario& s) {
                         auto& v = kx ? s.controller.tasks[ti].kx : s.controller.tasks[ti].kv;
                         std::vector<double*> p;
                         for (size_t j = 0; j < v.size(); ++j)
                           if (all || j == k) p.push_back(&v[j]);
                         return p;
                       }});
      } else if (seg[1].name == "target") {
        requireLength(seg, 3, form);
        size_t g = 0;
        if (!seg[1].has_selector || !indexSelector(seg[1].selector, g) || g >= task.goals.size())
          fail("target[" + seg[1].selector + "]: task " + name + " has " + std::to_string(task.goals.size()) +
               " target(s), numbered from 0");
        const std::string field = seg[2].name;
        if (field == "start" || field == "duration") {
          requireNoSelector(seg[2]);
          const bool start = field == "start";
          out.push_back({name, [ti, g, start](ModelData&, Scenario& s) {
                           auto& goal = s.controller.tasks[ti].goals[g];
                           return std::vector<double*>{start ? &goal.start : &goal.duration};
                         }});
        } else if (field == "value") {
          size_t k = 0;
          const size_t n = task.goals[g].value.size();
          if (seg[2].has_selector && (!indexSelector(seg[2].selector, k) || k >= n))
            fail("value[" + seg[2].selector + "]: the target has " + std::to_string(n) + " component(s), numbered from 0");
          const bool all = !seg[2].has_selector;
          out.push_back({name, [ti, g, all, k](ModelData&, Scenario& s) {
                           auto& v = s.controller.tasks[ti].goals[g].value;
                           std::vector<double*> p;
                           for (size_t j = 0; j < v.size(); ++j)
                             if (all || j == k) p.push_back(&v[j]);
                           return p;
                         }});
        } else {
          fail("\"" + field + "\" is not a target field; allowed: value, value[J], start, duration");
        }
      } else {
        fail("\"" + seg[1].name + "\" is not a task parameter; allowed: kx, kv, target[K]");
      }
    }
    return out;
  }

  std::vector<Target> postureField(const std::vector<Segment>& seg) const {
    requireLength(seg, 2, "posture.kp or posture.kd");
    requireNoSelector(seg[0]);
    requireNoSelector(seg[1]);
    if (!m_scenario.controller.enabled) fail("the base scenario has no controller");
    const bool kp = seg[1].name == "kp";
    if (!kp && seg[1].name != "kd") fail("\"" + seg[1].name + "\" is not a posture gain; allowed: kp, kd");
    return {{"posture", [kp](ModelData&, Scenario& s) {
               return std::vector<double*>{kp ? &s.controller.posture.kp : &s.controller.posture.kd};
             }}};
  }

  std::vector<Target> integratorField(const std::vector<Segment>& seg) const {
    requireLength(seg, 2, "integrator.relative_tolerance, .absolute_tolerance or .max_step");
    requireNoSelector(seg[0]);
    requireNoSelector(seg[1]);
    const std::string f = seg[1].name;
    if (f != "relative_tolerance" && f != "absolute_tolerance" && f != "max_step")
      fail("\"" + f + "\" is not an integrator setting; allowed: relative_tolerance, absolute_tolerance, max_step");
    return {{"integrator", [f](ModelData&, Scenario& s) {
               IntegratorSettings& i = s.integrator;
               return std::vector<double*>{f == "relative_tolerance" ? &i.relative_tolerance
                                           : f == "absolute_tolerance" ? &i.absolute_tolerance : &i.max_step};
             }}};
  }

  std::vector<Target> effortWeight(const std::vector<Segment>& seg) const {
    const char* form = "effort_weight[MUSCLE or PATTERN].value";
    requireLength(seg, 2, form);
    requireSelector(seg[0], form);
    requireNoSelector(seg[1]);
    if (seg[1].name != "value") fail("\"" + seg[1].name + "\": an effort weight has value");
    if (!m_scenario.controller.enabled) fail("the base scenario has no controller");
    std::vector<Target> out;
    for (const std::string& name : match(seg[0].selector, muscleNames(), "muscle"))
      out.push_back({name, [name](ModelData&, Scenario& s) {
                       return std::vector<double*>{&s.controller.effort_weights.emplace(name, 1.0).first->second};
                     }});
    return out;
  }

  const Model& m_model;
  const Scenario& m_scenario;
  mutable const ParameterSpec* m_spec = nullptr;
};

// Metrics reduced row by row; the rows go on to an optional file writer.
class MetricSink : public TrajectorySink {
 public:
  MetricSink(const std::vector<MetricSpec>& metrics, TrajectorySink* next, const std::function<void()>& progress)
      : m_metrics(metrics), m_next(next), m_progress(progress), m_acc(metrics.size()) {}

  void begin(const std::vector<std::string>& columns) override {
    m_index.assign(m_metrics.size(), -1);
    for (size_t i = 0; i < m_metrics.size(); ++i) {
      const MetricSpec& m = m_metrics[i];
      if (m.column.empty()) continue;
      for (size_t c = 0; c < columns.size(); ++c)
        if (columns[c] == m.column) m_index[i] = static_cast<int>(c);
      if (m_index[i] < 0) {
        std::string some;
        for (size_t c = 0; c < columns.size() && c < 16; ++c) some += (c ? ", " : "") + columns[c];
        if (columns.size() > 16) some += ", ... (" + std::to_string(columns.size()) + " in all)";
        throw SweepDefinitionError(m.source, "<metric name=\"" + m.name + "\">",
                                   "column \"" + m.column + "\" is not an output of the scenario (" + some + ")");
      }
    }
    if (m_next) m_next->begin(columns);
  }
  void addRow(double time, const std::vector<double>& values) override {
    for (size_t i = 0; i < m_metrics.size(); ++i) {
      if (m_index[i] < 0) continue;
      const double v = values[static_cast<size_t>(m_index[i])];
      Accumulator& a = m_acc[i];
      if (a.count == 0) a.first = v, a.max = v, a.min = v;
      a.last = v;
      a.max = std::max(a.max, v);
      a.min = std::min(a.min, v);
      a.sum += v;
      a.sum_squares += v * v;
      ++a.count;
    }
    if (m_next) m_next->addRow(time, values);
    if (m_progress) m_progress();
  }
  void end(bool complete, const std::string& failure) override {
    if (m_next) m_next->end(complete, failure);
  }

  double value(size_t i, const RunStatistics& st) const {
    const Accumulator& a = m_acc[i];
    const double n = static_cast<double>(a.count);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (m_metrics[i].kind) {
      case MetricKind::Final: return a.count ? a.last : nan;
      case MetricKind::Initial: return a.count ? a.first : nan;
      case MetricKind::Max: return a.count ? a.max : nan;
      case MetricKind::Min: return a.count ? a.min : nan;
      case MetricKind::Peak: return a.count ? std::max(std::fabs(a.max), std::fabs(a.min)) : nan;
      case MetricKind::Mean: return a.count ? a.sum / n : nan;
      case MetricKind::Rms:
      case MetricKind::RmsTaskError: return a.count ? std::sqrt(a.sum_squares / n) : nan;
      case MetricKind::Steps: return static_cast<double>(st.steps);
      case MetricKind::RhsEvaluations: return static_cast<double>(st.rhs_evaluations);
      case MetricKind::JacobianEvaluations: return static_cast<double>(st.jacobian_evaluations);
      case MetricKind::NewtonIterations: return static_cast<double>(st.newton_iterations);
      case MetricKind::NewtonConvergenceFailures: return static_cast<double>(st.newton_convergence_failures);
      case MetricKind::ErrorTestFailures: return static_cast<double>(st.error_test_failures);
      case MetricKind::Restarts: return static_cast<double>(st.restarts);
      case MetricKind::SimulatedTime: return st.simulated_seconds;
    }
    return nan;
  }

 private:
  struct Accumulator {
    long count = 0;
    double first = 0, last = 0, max = 0, min = 0, sum = 0, sum_squares = 0;
  };
  const std::vector<MetricSpec>& m_metrics;
  TrajectorySink* m_next;
  std::function<void()> m_progress;
  std::vector<Accumulator> m_acc;
  std::vector<int> m_index;
};

void applyMode(double& q, ParameterMode mode, double v) {
  switch (mode) {
    case ParameterMode::Set: q = v; break;
    case ParameterMode::Scale: q *= v; break;
    case ParameterMode::Add: q += v; break;
  }
}

std::string lastSegmentName(const std::string& path) {
  const std::vector<Segment> seg = splitPath(path);
  std::string s = seg.back().name;
  if (seg.back().has_selector) s += seg.back().selector;
  return s;
}

void hashBytes(std::uint64_t& h, const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001B3ull;
}
void hashText(std::uint64_t& h, const std::string& s) {
  hashBytes(h, s.data(), s.size());
  hashBytes(h, "\0", 1);
}
std::string fileContents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

struct SweepRunner::Impl {
  Sweep sweep;  // parameters expanded (`each`)
  Model base_model;
  Scenario base_scenario;
  std::vector<ResolvedParameter> parameters;
  std::unique_ptr<Design> design;
  bool changes_model = false;

  Impl(const Sweep& s, const Model& m, const Scenario& sc) : sweep(s), base_model(m), base_scenario(sc) {}
};

SweepRunner::SweepRunner(const Sweep& sweep, const Model& base_model, const Scenario& base_scenario)
    : m_impl(std::make_unique<Impl>(sweep, base_model, base_scenario)) {
  Impl& im = *m_impl;
  Scenario& sc = im.base_scenario;
  if (sweep.end_time > 0) {
    if (!(sweep.end_time > sc.start_time))
      throw InputError(sweep.scenario_source, "<scenario>",
                       "end = " + formatValue(sweep.end_time) + " is not after the scenario's start time " +
                           formatValue(sc.start_time));
    sc.end_time = sweep.end_time;
  }
  if (sweep.output_rate > 0) sc.output.rate = sweep.output_rate;

  const Resolver resolver(im.base_model, sc);
  std::set<std::string> names;
  im.sweep.parameters.clear();
  for (const ParameterSpec& p : sweep.parameters) {
    std::vector<Target> targets = resolver.resolve(p);
    std::vector<ResolvedParameter> expanded;
    if (p.each) {
      const std::string suffix = p.name == p.path ? lastSegmentName(p.path) : p.name;
      for (Target& t : targets) {
        ResolvedParameter r{p, {t}};
        r.spec.name = t.element + "." + suffix;
        expanded.push_back(std::move(r));
      }
    } else {
      expanded.push_back({p, std::move(targets)});
    }
    for (ResolvedParameter& r : expanded) {
      if (!names.insert(r.spec.name).second)
        throw InputError(p.source, "<parameter path=\"" + p.path + "\">",
                         "column \"" + r.spec.name + "\" is given twice (give a name=\"...\")");
      for (const Target& t : r.targets) im.changes_model = im.changes_model || t.model;
      im.sweep.parameters.push_back(r.spec);
      im.parameters.push_back(std::move(r));
    }
  }
  for (const MetricSpec& m : sweep.metrics)
    if (names.count(m.name))
      throw InputError(m.source, "<metric name=\"" + m.name + "\">", "name is already a parameter's column");
  im.design = std::make_unique<Design>(im.sweep);
}

SweepRunner::~SweepRunner() = default;

const Sweep& SweepRunner::sweep() const { return m_impl->sweep; }
const Design& SweepRunner::design() const { return *m_impl->design; }

std::string SweepRunner::header() const {
  std::string h = "run,status";
  for (const ParameterSpec& p : m_impl->sweep.parameters) h += "," + p.name;
  for (const MetricSpec& m : m_impl->sweep.metrics) h += "," + m.name;
  return h + ",failure";
}

std::string SweepRunner::fingerprint() const {
  const Impl& im = *m_impl;
  std::uint64_t h = 0xCBF29CE484222325ull;
  hashText(h, "myospace sweep 1");
  hashText(h, header());
  for (const ParameterSpec& p : im.sweep.parameters) {
    hashText(h, p.path);
    hashText(h, std::to_string(static_cast<int>(p.mode)));
  }
  for (const MetricSpec& m : im.sweep.metrics) {
    hashText(h, std::to_string(static_cast<int>(m.kind)));
    hashText(h, m.column);
  }
  for (double v : {im.base_scenario.end_time, im.base_scenario.output.rate}) hashBytes(h, &v, sizeof v);
  const long runs = im.design->runCount();
  hashBytes(h, &runs, sizeof runs);
  for (long i = 0; i < runs; ++i)
    for (double v : im.design->values(i)) hashBytes(h, &v, sizeof v);
  hashText(h, fileContents(im.sweep.scenario_file));
  hashText(h, fileContents(im.base_scenario.model_file));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

namespace {
// Takes the column names and stops the run there.
struct ColumnsOnly : TrajectorySink {
  struct Stop {};
  std::vector<std::string> columns;
  void begin(const std::vector<std::string>& c) override {
    columns = c;
    throw Stop{};
  }
  void addRow(double, const std::vector<double>&) override {}
  void end(bool, const std::string&) override {}
};
}  // namespace

void SweepRunner::checkMetricColumns() const {
  const Impl& im = *m_impl;
  bool any = false;
  for (const MetricSpec& m : im.sweep.metrics) any = any || !m.column.empty();
  if (!any) return;
  ColumnsOnly sink;
  try {
    Simulation simulation(im.base_model, im.base_scenario);
    simulation.run(sink);
  } catch (const ColumnsOnly::Stop&) {
  } catch (const std::exception&) {
    return;  // the base cannot start: each run reports its own reason
  }
  MetricSink check(im.sweep.metrics, nullptr, nullptr);
  check.begin(sink.columns);  // throws for a missing column
}

void SweepRunner::buildRun(long index, Model& model, Scenario& scenario) const {
  const Impl& im = *m_impl;
  const std::vector<double> values = im.design->values(index);
  scenario = im.base_scenario;
  ModelData data;
  if (im.changes_model) data = im.base_model.data();
  for (size_t j = 0; j < im.parameters.size(); ++j)
    for (const Target& t : im.parameters[j].targets)
      for (double* q : t.ref(data, scenario)) applyMode(*q, im.parameters[j].spec.mode, values[j]);
  model = im.changes_model ? Model(std::move(data)) : im.base_model;
}

RunResult SweepRunner::run(long index, const std::string& trajectory_file, const std::function<void()>& progress) const {
  const Impl& im = *m_impl;
  const auto t0 = std::chrono::steady_clock::now();
  RunResult result;
  result.index = index;
  std::string status = "ok", failure;
  std::vector<double> metrics;
  try {
    Model model = im.base_model;
    Scenario scenario;
    try {
      buildRun(index, model, scenario);
    } catch (const InputError& e) {
      status = "invalid";
      failure = e.what();
    }
    if (status == "ok") {
      std::unique_ptr<TrajectorySink> writer;
      if (!trajectory_file.empty()) writer = makeTrajectoryWriter(trajectory_file, "csv", scenario.name);
      MetricSink sink(im.sweep.metrics, writer.get(), progress);
      std::unique_ptr<Simulation> simulation;
      try {
        simulation = std::make_unique<Simulation>(model, scenario);
      } catch (const InputError& e) {
        status = "invalid";
        failure = e.what();
      }
      if (simulation) {
        const RunOutcome outcome = simulation->run(sink);
        if (!outcome.complete) {
          status = "failed";
          failure = outcome.failure;
        } else {
          for (size_t i = 0; i < im.sweep.metrics.size(); ++i) metrics.push_back(sink.value(i, simulation->statistics()));
        }
      }
    }
  } catch (const SweepDefinitionError&) {
    throw;
  } catch (const SimulationError& e) {
    status = "failed";
    failure = e.what();
  } catch (const InputError& e) {
    status = "invalid";
    failure = e.what();
  } catch (const std::exception& e) {
    status = "failed";
    failure = e.what();
  }
  result.ok = status == "ok";
  result.row = row(index, status, metrics, failure);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string SweepRunner::row(long index, const std::string& status, const std::vector<double>& metrics,
                             const std::string& failure) const {
  const Impl& im = *m_impl;
  std::string row = std::to_string(index) + "," + status;
  for (double v : im.design->values(index)) row += "," + formatValue(v);
  const bool ok = status == "ok";
  for (size_t i = 0; i < im.sweep.metrics.size(); ++i)
    row += "," + (ok && i < metrics.size() ? formatValue(metrics[i]) : std::string());
  return row + "," + csvField(failure);
}

}  // namespace myospace::sweep
