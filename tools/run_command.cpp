// myospace run SCENARIO [-o OUT] [--format csv|sto] [--quiet]: simulate a scenario and
// write its trajectory. A progress bar on stderr when stderr is a terminal, one summary
// line otherwise; --quiet silences both.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <unistd.h>

#include "common/error.h"
#include "io/opensim_names.h"
#include "io/scenario_xml.h"
#include "io/trajectory.h"
#include "sim/simulation.h"
#include "tools/commands.h"
#include "tools/model_loading.h"

namespace myospace::tools {
namespace {

struct RunOptions {
  std::string scenario_path;
  std::string output;
  std::string format;
  bool quiet = false;
  bool ignore_wrapping = false;
};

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

int runScenario(const RunOptions& options) {
  Scenario scenario = readScenarioXml(options.scenario_path);
  if (!options.output.empty()) scenario.output.file = options.output;
  if (!options.format.empty()) scenario.output.format = options.format;
  const Model model = loadScenarioModel(scenario, options.ignore_wrapping);
  Simulation simulation(model, scenario);

  const bool terminal = !options.quiet && ::isatty(STDERR_FILENO);
  double last_draw = -1;
  ProgressCallback progress;
  if (terminal)
    progress = [&](double t, double t_end, double wall) {
      if (wall - last_draw < 0.1 && t < t_end) return;
      last_draw = wall;
      drawProgress(t, scenario.start_time, t_end, wall);
    };
  const Trajectory trajectory = simulation.run(progress);
  if (terminal) std::fprintf(stderr, "\n");
  // .sto is for OpenSim: its names for states and outputs (docs/cli.md); CSV keeps ours
  if (scenario.output.format == "sto")
    writeTrajectorySto(trajectory, scenario.output.file, scenario.name, openSimColumnNames(model, trajectory.columns));
  else
    writeTrajectory(trajectory, scenario.output.file, scenario.output.format, scenario.name);
  if (!trajectory.complete) {
    std::fprintf(stderr, "myospace: simulation failed: %s\nmyospace: the rows up to the failure are in %s (marked incomplete)\n",
                 trajectory.failure.c_str(), scenario.output.file.c_str());
    return 3;
  }
  if (!options.quiet)
    std::fprintf(stderr, "myospace: wrote %s (%zu rows, %zu columns); %s\n", scenario.output.file.c_str(),
                 trajectory.numRows(), trajectory.columns.size() + 1, simulation.statistics().summary().c_str());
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
                  "Output file (default: the scenario's <output file>, else <scenario>.csv)");
  cmd->add_option("--format", options->format,
                  "Output format: csv (default) or sto (OpenSim storage with OpenSim 4 column names)")
      ->check(CLI::IsMember({"csv", "sto"}));
  cmd->add_flag("-q,--quiet", options->quiet, "No progress bar and no summary line");
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping,
                "Drop the model's wrap objects (warned): muscle paths are the straight lines "
                "through their points (any model file type)");
  cmd->callback([&action, options] { action = [options] { return runScenario(*options); }; });
}

}  // namespace myospace::tools
