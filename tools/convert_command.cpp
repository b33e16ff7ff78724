// myospace convert INPUT... -o MODEL.xml [--lenient] [--ignore-wrapping]: a SIMM joint
// and muscle file, or an OpenSim .osim file, into a native model. Prints a summary of
// what was converted and every warning.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "convert/convert.h"
#include "io/model_xml.h"
#include "tools/commands.h"
#include "tools/output_guard.h"

namespace myospace::tools {
namespace {

struct ConvertCommandOptions {
  std::vector<std::string> inputs;
  std::string output;
  bool lenient = false;
  bool ignore_wrapping = false;
};

int runConvert(const ConvertCommandOptions& o) {
  ConvertOptions options;
  options.lenient = o.lenient;
  options.ignore_wrapping = o.ignore_wrapping;
  ConversionReport report;
  refuseOutputOntoInputs(o.output, o.inputs, "-o");
  const Model model = loadModelFiles(o.inputs, options, &report);
  writeModelXml(model, o.output);
  const ModelData& d = model.data();
  size_t wraps = 0;
  for (const Muscle& m : d.muscles) wraps += m.path.wraps.size();
  std::fprintf(stderr,
               "myospace: wrote %s: %zu bodies, %zu joints, %d coordinates, %zu constraints, %zu muscles, "
               "%zu stations, %zu wrap objects (%zu path wraps)\n",
               o.output.c_str(), d.bodies.size(), d.joints.size(), model.numCoordinates(),
               d.couplers.size() + d.welds.size() + d.points.size(), d.muscles.size(), d.stations.size(),
               d.wrap_objects.size(), wraps);
  for (const std::string& note : report.notes) std::fprintf(stderr, "myospace: note: %s\n", note.c_str());
  for (const std::string& warning : report.warnings)
    std::fprintf(stderr, "myospace: warning: %s\n", warning.c_str());
  if (!report.warnings.empty())
    std::fprintf(stderr, "myospace: %zu element(s) left out (--lenient); see the warnings above\n",
                 report.warnings.size());
  return 0;
}

}  // namespace

void registerConvertCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<ConvertCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert a SIMM joint file and optional muscle file (model.jnt model.msl, either order) or an "
      "OpenSim .osim file into a native model (docs/model-format.md). Anything that cannot be "
      "represented is an error naming file:line, or with --lenient a warning.");
  cmd->add_option("inputs", options->inputs, "model.jnt [model.msl] | model.osim")->required();
  cmd->add_option("-o,--output", options->output, "Native model file to write (.xml)")->required();
  cmd->add_flag("--lenient", options->lenient,
                "Leave out what cannot be represented, listing each as a warning");
  cmd->add_flag("--ignore-wrapping", options->ignore_wrapping,
                "Drop wrap objects and path wraps (warned); by default they are kept in the model");
  cmd->callback([&action, options] { action = [options] { return runConvert(*options); }; });
}

}  // namespace myospace::tools
