// myospace run SCENARIO [-o OUT] [--format csv|sto] [--quiet]: simulate a scenario and
// write its trajectory. A progress bar on stderr when stderr is a terminal, otherwise a
// progress line every 5 s of wall time; then a summary line; --quiet silences all.

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <unistd.h>

#include "common/error.h"
#include "io/output_format.h"
#include "io/scenario_xml.h"
#include "io/trajectory.h"
#include "sim/simulation.h"
#include "tools/commands.h"
#include "tools/model_loading.h"
#include "tools/output_guard.h"
#include "tools/view_writer.h"
#include "view/view_page.h"

namespace myospace::tools {
namespace {

struct RunOptions {
  std::string scenario_path;
  std::string output;
  std::string format;
  bool quiet = false;
  bool ignore_wrapping = false;
  double progress_interval = 5.0;  ///< s of wall time between progress lines in a log
  bool output_given = false;       ///< -o was on the command line (so "" is an error, not the default)
  bool view = false;               ///< --view: also write the viewer page next to the output
  bool check_accuracy = false;     ///< --check-accuracy: rerun at a tenth of the tolerances and compare
};

// Forwards the rows to the output's sink and, when `keep`, keeps the coordinate columns
// (<c>.q) for the accuracy check.
class CoordinateTee : public TrajectorySink {
 public:
  CoordinateTee(TrajectorySink& inner, bool keep) : m_inner(inner), m_keep(keep) {}
  void begin(const std::vector<std::string>& columns) override {
    for (size_t i = 0; m_keep && i < columns.size(); ++i)
      if (columns[i].size() > 2 && columns[i].compare(columns[i].size() - 2, 2, ".q") == 0) m_index.push_back(i);
    for (size_t i : m_index) m_names.push_back(columns[i]);
    m_inner.begin(columns);
  }
  void addRow(double time, const std::vector<double>& values) override {
    if (m_keep) m_times.push_back(time);
    for (size_t i : m_index) m_values.push_back(values[i]);
    m_inner.addRow(time, values);
  }
  void end(bool complete, const std::string& failure) override { m_inner.end(complete, failure); }
  const std::vector<std::string>& names() const { return m_names; }
  const std::vector<double>& times() const { return m_times; }
  double value(size_t row, size_t coordinate) const { return m_values[row * m_index.size() + coordinate]; }

 private:
  TrajectorySink& m_inner;
  bool m_keep;
  std::vector<size_t> m_index;
  std::vector<std::string> m_names;
  std::vector<double> m_times, m_values;
};

// The global error of the run, estimated against the same scenario at a tenth of its
// tolerances: with an error that shrinks with the tolerance, the difference is ~0.9 of the
// run's own error. Reports the largest coordinate difference and warns (with the reason)
// where it exceeds the bound a run that meets its tolerance keeps: kAccuracyFactor times
// relative_tolerance, in the coordinates' units (rad, m; O(1) quantities), and never more
// than kAccuracyCap. Measured global errors of runs that converge: 5-30 x rtol (the reach,
// the feed-forward arm, gait10dof18musc from 1e-3 to 1e-6); gait2354's toes (mtp) 5000 x
// rtol and more, at every tolerance to 1e-7: the check flags it. The cap: past 1 cm or
// 0.6 deg a run is not accurate whatever tolerance it asked for (rtol 1e-2 and 1e-1 on the
// arm: 0.05 and 2.7 rad).
constexpr double kAccuracyFactor = 100;
constexpr double kAccuracyCap = 1e-2;

bool checkAccuracy(const Model& model, const Scenario& scenario, const CoordinateTee& run, bool quiet) {
  Scenario fine = scenario;
  fine.integrator.relative_tolerance /= 10;
  fine.integrator.absolute_tolerance /= 10;
  Simulation simulation(model, fine);
  const Trajectory reference = simulation.run();
  if (!reference.complete) {
    std::fprintf(stderr, "myospace: accuracy check: the run at a tenth of the tolerances failed: %s\n", reference.failure.c_str());
    return false;
  }
  double worst = 0, worst_time = 0;
  std::string worst_name;
  for (size_t c = 0; c < run.names().size(); ++c) {
    const std::vector<double> q = reference.column(run.names()[c]);
    for (size_t r = 0; r < run.times().size() && r < q.size(); ++r) {
      const double d = std::abs(run.value(r, c) - q[r]);
      if (d > worst) {
        worst = d;
        worst_time = run.times()[r];
        worst_name = run.names()[c];
      }
    }
  }
  const double rtol = scenario.integrator.relative_tolerance, bound = std::min(kAccuracyFactor * rtol, kAccuracyCap);
  const bool met = worst <= bound;
  if (!quiet || !met)
    std::fprintf(stderr,
                 "myospace: accuracy check (rerun at relative_tolerance %g, %s): largest coordinate difference %.3g "
                 "(%s at t = %.4g s)%s\n",
                 rtol / 10, simulation.statistics().summary().c_str(), worst, worst_name.empty() ? "-" : worst_name.c_str(),
                 worst_time, met ? ": within its tolerance" : "");
  if (!met)
    std::fprintf(stderr,
                 "myospace: warning: the run does not meet its tolerance: its global error is about %.3g (rad or m), "
                 "more than min(%g x relative_tolerance, %g) = %.3g; tighten <integrator relative_tolerance> (and "
                 "absolute_tolerance) until the check passes\n",
                 worst, kAccuracyFactor, kAccuracyCap, bound);
  return met;
}

// one progress line, redrawn in place
void drawProgress(double t, double t0, double t_end, double wall) {
  const double done = (t - t0) / (t_end - t0);
  const int width = 30;
  const int filled = static_cast<int>(done * width + 0.5);
  const double factor = wall > 0 ? (t - t0) / wall : 0;
  const double left = done > 0 ? wall * (1 - done) / done : 0;
  std::fprintf(stderr, "\r[%.*s%*s] t = %.3f / %.3f s  wall %.1f s  %.2fx real time  ~%.0f s left ",
               filled, "##############################", width - filled, "", t, t_end, wall, factor, left);
  std::fflush(stderr);
}

// The output format: --format, else the output file's extension (io/output_format.h), else
// the scenario's. A file whose extension names another format is refused.
void chooseFormat(const RunOptions& options, Scenario& scenario) {
  const std::string& file = scenario.output.file;
  const OutputFormat* by_extension = outputFormatForFile(file);
  if (!options.format.empty())
    scenario.output.format = options.format;
  else if (by_extension && !options.output.empty())
    scenario.output.format = by_extension->word;
  if (by_extension && scenario.output.format != by_extension->word)
    throw InputError("output file \"" + file + "\" has the extension of " + by_extension->word + " but the format is " +
                     scenario.output.format + " (give --format " + by_extension->word + ", or a file with the " +
                     scenario.output.format + " format's extension)");
}

int runScenario(const RunOptions& options) {
  Scenario scenario = readScenarioXml(options.scenario_path);
  if (options.output_given) refuseOutputOntoInputs(options.output, {}, "-o");
  if (!options.output.empty()) scenario.output.file = options.output;
  chooseFormat(options, scenario);
  const OutputFormat* format = findOutputFormat(scenario.output.format);
  if (!format)
    throw InputError("output format \"" + scenario.output.format + "\" is not one of " + outputFormatList());
  const std::vector<std::string> inputs = scenarioInputs(options.scenario_path, scenario);
  const std::vector<std::string> files = outputFilesOf(*format, scenario.output.file);
  for (size_t i = 0; i < files.size(); ++i) refuseOutputOntoInputs(files[i], inputs, i == 0 ? "output" : "output's companion file");
  if (options.view) {
    if (scenario.output.format != "csv")
      throw InputError("--view reads a CSV trajectory; the output format is " + scenario.output.format +
                       " (give --format csv, or view a CSV with myospace view)");
    refuseOutputOntoInputs(defaultViewPath(scenario.output.file), inputs, "--view page");
    loadThreeJs();  // a missing three.js fails now, not after the run
  }
  const Model model = loadScenarioModel(scenario, options.ignore_wrapping);
  Simulation simulation(model, scenario);

  const bool terminal = !options.quiet && ::isatty(STDERR_FILENO);
  double last_draw = -1;
  ProgressCallback progress;
  if (terminal) {
    progress = [&](double t, double t_end, double wall) {
      if (wall - last_draw < 0.1 && t < t_end) return;
      last_draw = wall;
      drawProgress(t, scenario.start_time, t_end, wall);
    };
  } else if (!options.quiet) {
    // a log (not a terminal): one line every progress_interval of wall time
    last_draw = 0;
    progress = [&](double t, double t_end, double wall) {
      if (wall - last_draw < options.progress_interval || t >= t_end) return;
      last_draw = wall;
      std::fprintf(stderr, "myospace: t = %.4g / %.4g s, wall %.1f s, %.3gx real time\n", t, t_end, wall,
                   wall > 0 ? (t - scenario.start_time) / wall : 0.0);
    };
  }
  // the format's sink (io/output_format.h; .sto for OpenSim: a states file and an outputs
  // file with its names, docs/cli.md), made before the run (an unwritable directory fails
  // now, not after it); it gets each row as it is computed
  const std::unique_ptr<TrajectorySink> writer =
      format->make_sink(OutputTarget{scenario.output.file, scenario.name, &model});
  CoordinateTee tee(*writer, options.check_accuracy);
  const RunOutcome outcome = simulation.run(tee, progress);
  if (terminal) std::fprintf(stderr, "\n");
  std::string written = files[0];
  for (size_t i = 1; i < files.size(); ++i) written += (i + 1 == files.size() ? " and " : ", ") + files[i];
  if (!outcome.complete) {
    std::fprintf(stderr, "myospace: simulation failed: %s\nmyospace: the rows up to the failure are in %s (marked incomplete)\n",
                 outcome.failure.c_str(), written.c_str());
    return 3;
  }
  if (!options.quiet)
    std::fprintf(stderr, "myospace: wrote %s (%zu rows, %zu columns); %s\n", written.c_str(), outcome.rows,
                 outcome.columns.size() + 1, (simulation.statistics().summary() + "; " + simulation.statistics().profile()).c_str());
  if (options.view) {
    // the page reads the CSV trajectory just written (checked to be CSV before the run)
    const std::string page = defaultViewPath(scenario.output.file);
    writeView(model, &scenario, scenario.output.file, page, {}, 60, options.quiet);
  }
  if (options.check_accuracy) checkAccuracy(model, scenario, tee, options.quiet);
  return 0;
}

}  // namespace

void registerRunCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Simulate a scenario (docs/scenario-format.md) and write its trajectory: time, then "
             "<element>.<quantity> columns in SI units.");
  cmd->add_option("scenario", options->scenario_path, "Scenario file (.xml)")->required();
  cmd->add_option("-o,--output", options->output,
                  "Output file (default: the scenario's <output file>, else <scenario>.csv); never one of "
                  "the run's inputs")
      ->each([options](const std::string&) { options->output_given = true; });
  std::string formats;
  for (const std::string& word : outputFormatWords())
    formats += (formats.empty() ? "" : "; ") + word + " (" + findOutputFormat(word)->description + ")";
  cmd->add_option("--format", options->format,
                  "Output format: " + formats + "; default: from the -o file's extension, else the scenario's (csv)")
      ->check(CLI::IsMember(outputFormatWords()));
  cmd->add_flag("-q,--quiet", options->quiet, "No progress bar and no summary line");
  cmd->add_option("--progress-interval", options->progress_interval,
                  "When stderr is not a terminal: seconds of wall time between progress lines (default 5)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--view", options->view,
                "Also write the viewer page (docs/viewer.md) next to the output: <output>.html");
  cmd->add_flag("--check-accuracy", options->check_accuracy,
                "After the run, run the scenario again at a tenth of its tolerances and report the largest "
                "coordinate difference, an estimate of the run's global error; warn where it exceeds "
                "min(100 x relative_tolerance, 0.01) (the written file is the first run's)");
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping,
                "Drop the model's wrap objects (warned): muscle paths are the straight lines "
                "through their points (any model file type)");
  cmd->callback([&action, options] { action = [options] { return runScenario(*options); }; });
}

}  // namespace myospace::tools
