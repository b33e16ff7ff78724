// The sweep file reader (docs/sweep-format.md): strict like the model and scenario
// readers, every error names file, line, element and the bad value.

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

#include "io/xml_reader.h"
#include "sweep/sweep.h"

namespace myospace::sweep {
namespace {

std::string resolvePath(const std::string& base, const std::string& path) {
  if (path.empty() || path.front() == '/' || base.empty()) return path;
  return base + "/" + path;
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string num(double v) { return detail::formatNumber(v); }

std::uint64_t readSeed(const xml::Element& e) {
  const std::string text = e.requireString("seed");
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text.front() == '-' || text.front() == '+' || *end != '\0' || errno == ERANGE)
    e.fail("seed = \"" + text + "\" is not a whole number in [0, 2^64)");
  return static_cast<std::uint64_t>(v);
}

long readSamples(const xml::Element& e) {
  const double v = e.requireNumber("samples");
  if (!(v >= 1) || v != std::floor(v) || v > 1e12)
    e.fail("samples = " + e.requireString("samples") + "; must be a whole number in [1, 1e12]");
  return static_cast<long>(v);
}

const std::vector<std::pair<const char*, DesignKind>> kDesignWords = {
    {"grid", DesignKind::Grid},
    {"list", DesignKind::List},
    {"one_at_a_time", DesignKind::OneAtATime},
    {"random", DesignKind::Random},
    {"latin_hypercube", DesignKind::LatinHypercube}};

const std::vector<std::pair<const char*, ParameterMode>> kModeWords = {
    {"set", ParameterMode::Set}, {"scale", ParameterMode::Scale}, {"add", ParameterMode::Add}};

const std::vector<std::pair<const char*, Distribution>> kDistributionWords = {
    {"uniform", Distribution::Uniform}, {"normal", Distribution::Normal}, {"lognormal", Distribution::LogNormal}};

struct MetricWord {
  const char* word;
  MetricKind kind;
  bool column;  // needs column=
};
const std::vector<MetricWord> kMetricWords = {
    {"final", MetricKind::Final, true},
    {"initial", MetricKind::Initial, true},
    {"max", MetricKind::Max, true},
    {"min", MetricKind::Min, true},
    {"peak", MetricKind::Peak, true},
    {"mean", MetricKind::Mean, true},
    {"rms", MetricKind::Rms, true},
    {"rms_task_error", MetricKind::RmsTaskError, false},
    {"steps", MetricKind::Steps, false},
    {"rhs_evaluations", MetricKind::RhsEvaluations, false},
    {"jacobian_evaluations", MetricKind::JacobianEvaluations, false},
    {"newton_iterations", MetricKind::NewtonIterations, false},
    {"newton_convergence_failures", MetricKind::NewtonConvergenceFailures, false},
    {"error_test_failures", MetricKind::ErrorTestFailures, false},
    {"restarts", MetricKind::Restarts, false},
    {"simulated_time", MetricKind::SimulatedTime, false}};

// Names become CSV header fields: no separators, quotes or blanks.
void requireColumnName(const xml::Element& e, const char* attribute, const std::string& name) {
  if (name.empty()) e.fail(std::string(attribute) + " is empty");
  for (char c : name)
    if (c == ',' || c == '"' || c == '\'' || static_cast<unsigned char>(c) <= ' ' || c == 127)
      e.fail(std::string(attribute) + " = \"" + name +
             "\": a column name may not hold commas, quotes, blanks or control characters");
}

// The path's syntax: name[selector].name[selector]... (meaning is checked against the model)
void requirePathSyntax(const xml::Element& e, const std::string& path) {
  bool ok = !path.empty();
  bool segment_start = true;
  for (size_t i = 0; ok && i < path.size(); ++i) {
    const char c = path[i];
    if (c == '[') {
      // the matching ']' (a glob's own [...] may nest inside)
      size_t close = std::string::npos;
      for (size_t k = i + 1, depth = 1; k < path.size(); ++k) {
        if (path[k] == '[') ++depth;
        if (path[k] == ']' && --depth == 0) {
          close = k;
          break;
        }
      }
      if (segment_start || close == std::string::npos || close == i + 1) ok = false;
      else i = close;
      if (ok && i + 1 < path.size() && path[i + 1] != '.' && path[i + 1] != '[') ok = false;
    } else if (c == '.') {
      if (segment_start) ok = false;
      segment_start = true;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      segment_start = false;
    } else {
      ok = false;
    }
  }
  if (segment_start) ok = false;
  if (!ok)
    e.fail("path = \"" + path +
           "\" is not a parameter path (name[selector].name..., e.g. muscle[m1_*].max_isometric_force)");
}

ParameterSpec readParameter(const xml::Element& e, DesignKind design) {
  e.allowAttributes({"name", "path", "mode", "values", "from", "to", "count", "distribution", "low", "high",
                     "mean", "sd", "median", "log_sd", "nominal", "each"});
  ParameterSpec p;
  p.source = e.where();
  p.path = e.requireString("path");
  requirePathSyntax(e, p.path);
  p.name = e.string("name", p.path);
  requireColumnName(e, "name", p.name);
  p.mode = e.word("mode", "a parameter mode", kModeWords, ParameterMode::Set);
  const bool sampled = design == DesignKind::Random || design == DesignKind::LatinHypercube;
  const char* design_word = nullptr;
  for (const auto& [w, k] : kDesignWords)
    if (k == design) design_word = w;

  if (!sampled) {
    for (const char* a : {"distribution", "low", "high", "mean", "sd", "median", "log_sd"})
      if (e.has(a))
        e.fail(std::string(a) + " is for random and latin_hypercube designs; the design is " + design_word +
               " (give values=\"...\" or from/to/count)");
    if (e.has("values")) {
      for (const char* a : {"from", "to", "count"})
        if (e.has(a)) e.fail(std::string("give values or from/to/count, not both (") + a + ")");
      p.values = e.requireNumbers("values");
    } else if (e.has("from") || e.has("to") || e.has("count")) {
      const double from = e.requireNumber("from"), to = e.requireNumber("to");
      const double count = e.requireNumber("count");
      if (!(count >= 1) || count != std::floor(count) || count > 1e7)
        e.fail("count = " + e.requireString("count") + "; must be a whole number in [1, 1e7]");
      const long n = static_cast<long>(count);
      if (n == 1 && from != to) e.fail("count = 1 with from != to; give count >= 2 or values=\"...\"");
      for (long i = 0; i < n; ++i) p.values.push_back(n == 1 ? from : from + (to - from) * double(i) / double(n - 1));
      if (n > 1) p.values.back() = to;
    } else {
      e.fail(std::string("missing values=\"...\" (or from/to/count) for the ") + design_word + " design");
    }
  } else {
    for (const char* a : {"values", "from", "to", "count", "nominal"})
      if (e.has(a))
        e.fail(std::string(a) + " is not for the " + design_word + " design (give distribution=\"...\" and its parameters)");
    if (!e.has("distribution"))
      e.fail(std::string("missing distribution=\"uniform|normal|lognormal\" for the ") + design_word + " design");
    p.distribution = e.requireWord("distribution", "a distribution", kDistributionWords);
    auto only = [&](std::initializer_list<const char*> allowed) {
      for (const char* a : {"low", "high", "mean", "sd", "median", "log_sd"}) {
        bool ok = false;
        for (const char* b : allowed) ok = ok || std::string(a) == b;
        if (!ok && e.has(a)) e.fail(std::string(a) + " is not a parameter of distribution = \"" + e.requireString("distribution") + "\"");
      }
    };
    if (p.distribution == Distribution::Uniform) {
      only({"low", "high"});
      p.a = e.requireNumber("low");
      p.b = e.requireNumber("high");
      if (!(p.a < p.b)) e.fail("low = " + num(p.a) + ", high = " + num(p.b) + "; must have low < high");
    } else if (p.distribution == Distribution::Normal) {
      only({"mean", "sd"});
      p.a = e.requireNumber("mean");
      p.b = e.requireNumber("sd");
      if (!(p.b > 0)) e.fail("sd = " + num(p.b) + "; must be > 0");
    } else {
      only({"median", "log_sd"});
      p.a = e.requireNumber("median");
      p.b = e.requireNumber("log_sd");
      if (!(p.a > 0)) e.fail("median = " + num(p.a) + "; must be > 0");
      if (!(p.b > 0)) e.fail("log_sd = " + num(p.b) + "; must be > 0");
    }
  }
  if (design == DesignKind::OneAtATime) {
    if (e.has("nominal")) p.nominal = e.requireNumber("nominal");
    else if (p.mode == ParameterMode::Scale) p.nominal = 1;
    else if (p.mode == ParameterMode::Add) p.nominal = 0;
    else e.fail("missing nominal=\"...\": the one_at_a_time design needs the value of the runs that do not vary a mode=\"set\" parameter");
  } else if (e.has("nominal")) {
    e.fail(std::string("nominal is for the one_at_a_time design; the design is ") + design_word);
  }
  return p;
}

MetricSpec readMetric(const xml::Element& e) {
  e.allowAttributes({"name", "kind", "column", "task"});
  MetricSpec m;
  m.source = e.where();
  const std::string kind = e.requireString("kind");
  const MetricWord* word = nullptr;
  for (const MetricWord& w : kMetricWords)
    if (kind == w.word) word = &w;
  if (!word) {
    std::string allowed;
    for (const MetricWord& w : kMetricWords) allowed += std::string(allowed.empty() ? "" : ", ") + w.word;
    e.fail("kind = \"" + kind + "\" is not a metric kind; allowed: " + allowed);
  }
  m.kind = word->kind;
  if (word->column) {
    if (e.has("task")) e.fail("task is for kind = \"rms_task_error\"; kind = \"" + kind + "\" takes column");
    m.column = e.requireString("column");
    m.name = m.column + "." + kind;
  } else if (m.kind == MetricKind::RmsTaskError) {
    if (e.has("column")) e.fail("kind = \"rms_task_error\" takes task=\"...\" (its <task>.error column), not column");
    const std::string task = e.requireString("task");
    m.column = task + ".error";
    m.name = task + ".rms_error";
  } else {
    for (const char* a : {"column", "task"})
      if (e.has(a)) e.fail(std::string(a) + " is not for kind = \"" + kind + "\" (an integrator counter)");
    m.name = kind;
  }
  if (e.has("name")) m.name = e.requireString("name");
  requireColumnName(e, "name", m.name);
  return m;
}

}  // namespace

Sweep parseSweepXml(const std::string& text, const std::string& file, const std::string& base) {
  xml::Document document(text, file);
  const xml::Element root = document.root("sweep");
  root.allowAttributes({"name", "version"});
  Sweep sweep;
  sweep.source = root.where();
  sweep.name = root.string("name", "");
  if (root.has("version") && root.requireNumber("version") != 1)
    root.fail("version = " + root.requireString("version") + "; this myospace reads version 1");
  // the children, in any order, each at most once
  root.children({"scenario", "design", "parameters", "metrics", "output"});

  const auto scenario = root.optionalChild("scenario");
  if (!scenario) root.fail("missing <scenario file=\"...\"/> (the base scenario)");
  scenario->allowAttributes({"file", "end", "rate"});
  sweep.scenario_file = resolvePath(base, scenario->requireString("file"));
  sweep.scenario_source = scenario->where();
  if (scenario->has("end")) {
    sweep.end_time = scenario->requireNumber("end");
    if (!(sweep.end_time > 0)) scenario->fail("end = " + num(sweep.end_time) + "; must be > 0");
  }
  if (scenario->has("rate")) {
    sweep.output_rate = scenario->requireNumber("rate");
    if (!(sweep.output_rate > 0)) scenario->fail("rate = " + num(sweep.output_rate) + "; must be > 0");
  }

  const auto design = root.optionalChild("design");
  if (!design) root.fail("missing <design kind=\"grid|list|one_at_a_time|random|latin_hypercube\"/>");
  design->allowAttributes({"kind", "samples", "seed"});
  sweep.design = design->requireWord("kind", "a design", kDesignWords);
  const bool sampled = sweep.design == DesignKind::Random || sweep.design == DesignKind::LatinHypercube;
  if (sampled) {
    sweep.samples = readSamples(*design);
    if (design->has("seed")) sweep.seed = readSeed(*design);
  } else {
    for (const char* a : {"samples", "seed"})
      if (design->has(a))
        design->fail(std::string(a) + " is for random and latin_hypercube designs, not kind = \"" +
                     design->requireString("kind") + "\"");
  }

  const auto parameters = root.optionalChild("parameters");
  if (!parameters) root.fail("missing <parameters> (at least one <parameter path=\"...\"/>)");
  parameters->allowAttributes(std::initializer_list<const char*>{});
  std::set<std::string> names;
  for (const xml::Element& e : parameters->children({"parameter"})) {
    ParameterSpec p = readParameter(e, sweep.design);
    p.each = e.boolean("each", false);
    if (!names.insert(p.name).second) e.fail("name = \"" + p.name + "\" is given twice (give a name=\"...\")");
    sweep.parameters.push_back(p);
  }
  if (sweep.parameters.empty()) parameters->fail("no <parameter> (give at least one)");
  if (sweep.design == DesignKind::List) {
    const size_t n = sweep.parameters.front().values.size();
    for (const ParameterSpec& p : sweep.parameters)
      if (p.values.size() != n)
        throw InputError(p.source, "<parameter name=\"" + p.name + "\">",
                         std::to_string(p.values.size()) + " values; the list design needs as many as the first parameter's (" +
                             std::to_string(n) + ")");
  }

  if (const auto metrics = root.optionalChild("metrics")) {
    metrics->allowAttributes(std::initializer_list<const char*>{});
    std::set<std::string> metric_names;
    for (const xml::Element& e : metrics->children({"metric"})) {
      MetricSpec m = readMetric(e);
      if (!metric_names.insert(m.name).second || names.count(m.name) || m.name == "run" || m.name == "status" ||
          m.name == "failure")
        e.fail("name = \"" + m.name + "\" is already a column of summary.csv (give another name=\"...\")");
      sweep.metrics.push_back(m);
    }
  }

  if (const auto output = root.optionalChild("output")) {
    output->allowAttributes({"trajectories"});
    sweep.trajectories = output->boolean("trajectories", false);
  }
  return sweep;
}

Sweep readSweepXml(const std::string& path) {
  const std::string text = xml::readTextFile(path, "sweep");
  Sweep sweep = parseSweepXml(text, path, directoryOf(path));
  if (sweep.name.empty()) {  // the file's name without directory and .xml
    std::string stem = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".xml") == 0) stem.resize(stem.size() - 4);
    sweep.name = stem;
  }
  return sweep;
}

}  // namespace myospace::sweep
