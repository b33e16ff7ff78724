#pragma once
// Loading a model for the command line by file type (native .xml, OpenSim .osim, SIMM
// .jnt with an optional .msl), and the moment-arm table of `inspect --moment-arms`.

#include <ostream>
#include <string>
#include <vector>

#include "convert/convert.h"
#include "model/model.h"
#include "model/scenario.h"

namespace myospace::tools {

/// Reads or converts a model from its file(s); conversion warnings go to stderr.
/// `named_at` is where the files were named (a scenario's <model> line), for messages.
/// @throws InputError for an unknown file type or a bad model.
Model loadModel(const std::vector<std::string>& files, const ConvertOptions& options,
                const SourceLocation& named_at = {});

/// The model a scenario names, converted in memory when it is not native; its wrapping
/// is dropped (warned) when the scenario or `ignore_wrapping` says so.
Model loadScenarioModel(const Scenario& scenario, bool ignore_wrapping);

/// Writes the current path of one muscle (`inspect --path`) at the default pose with
/// `at` (coord=value) settings: every node (active points and wrap tangent points) in
/// ground, the length, and each wrap's state. @throws InputError for an unknown muscle.
int writePathReport(const Model& model, const std::string& muscle, const std::vector<std::string>& at,
                    std::ostream& out);

/// Writes the CSV of `inspect --moment-arms`: column `COORD`, then `M.length` and
/// `M.moment_arm` for every muscle M crossing it. `at` holds "coord=value" settings for
/// other coordinates; `points` <= 0 picks 1 degree (or 1 mm) steps. Returns the exit code.
int writeMomentArmTable(const Model& model, const std::string& coordinate,
                        const std::vector<std::string>& at, int points, const std::string& output);

}  // namespace myospace::tools
