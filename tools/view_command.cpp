// myospace view TRAJECTORY (--model MODEL | --scenario SCENARIO) [-o view.html] [--plot a,b]
// [--rate HZ]: one self-contained HTML page that plays the motion in 3D (docs/viewer.md).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "io/scenario_xml.h"
#include "io/table.h"
#include "tools/commands.h"
#include "tools/model_loading.h"
#include "tools/output_guard.h"
#include "tools/view_writer.h"
#include "view/view_page.h"
#include "view/view_scene.h"

namespace myospace::tools {

std::string defaultViewPath(const std::string& trajectory) {
  const size_t slash = trajectory.find_last_of('/');
  const size_t dot = trajectory.find_last_of('.');
  const std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash) ? trajectory.substr(0, dot) : trajectory;
  return stem + ".html";
}

void writeView(const Model& model, const Scenario* scenario, const std::string& trajectory, const std::string& output,
               const std::vector<std::string>& plot, double max_rate, bool quiet) {
  const Table table = readTable(trajectory);
  ViewScene scene(model, scenario ? scenario->controller.tasks : std::vector<TaskSpec>{});
  RecordedViewOptions options;
  options.title = (scenario ? scenario->name : model.name()) + " - myospace view";
  options.plot_columns = plot;
  options.max_rate = max_rate;
  options.scenario = scenario;
  const std::string html = renderRecordedView(scene, table, options);
  writeFileAtomically(output, html);
  if (!quiet) std::fprintf(stderr, "myospace: wrote %s (%.1f MB)\n", output.c_str(), static_cast<double>(html.size()) / 1e6);
}

namespace {

struct ViewOptions {
  std::string trajectory, model, scenario, output;
  std::vector<std::string> plot;
  double rate = 60;
  bool ignore_wrapping = false;
  bool quiet = false;
};

int runView(const ViewOptions& o) {
  if (o.model.empty() == o.scenario.empty())
    throw InputError("give the model with --model MODEL, or --scenario SCENARIO (its model, tasks and forces), not both");
  const std::string output = o.output.empty() ? defaultViewPath(o.trajectory) : o.output;
  std::vector<std::string> inputs{o.trajectory};
  std::unique_ptr<Scenario> scenario;
  if (!o.scenario.empty()) {
    scenario = std::make_unique<Scenario>(readScenarioXml(o.scenario));
    for (const std::string& f : scenarioInputs(o.scenario, *scenario)) inputs.push_back(f);
  } else {
    inputs.push_back(o.model);
  }
  refuseOutputOntoInputs(output, inputs, "-o");
  const Model model = scenario ? loadScenarioModel(*scenario, o.ignore_wrapping)
                               : loadModel({o.model}, ConvertOptions{false, o.ignore_wrapping});
  writeView(model, scenario.get(), o.trajectory, output, o.plot, o.rate, o.quiet);
  return 0;
}

}  // namespace

void registerViewCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write a self-contained HTML page that plays a trajectory in 3D (bodies, muscle paths coloured by "
              "activation, stations, task targets, forces) beside linked plots (docs/viewer.md).");
  cmd->add_option("trajectory", options->trajectory, "Trajectory (.csv or .sto with <coordinate>.q columns)")->required();
  cmd->add_option("--model", options->model, "The model the trajectory is of (.xml, .osim, .jnt)");
  cmd->add_option("--scenario", options->scenario,
                  "Or the scenario that made it: its model, its tasks (targets) and its external forces");
  cmd->add_option("-o,--output", options->output, "Page to write (default: the trajectory's name with .html)");
  cmd->add_option("--plot", options->plot,
                  "Columns to plot beside the motion, comma separated (default: the task errors and the three "
                  "most active muscles' activations)")
      ->delimiter(',');
  cmd->add_option("--rate", options->rate, "Frames per second of motion kept at most (default 60; 0: every row)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping, "Drop the model's wrap objects (straight paths)");
  cmd->add_flag("-q,--quiet", options->quiet, "No line saying what was written");
  cmd->callback([&action, options] { action = [options] { return runView(*options); }; });
}

}  // namespace myospace::tools
