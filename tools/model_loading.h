#pragma once
// Loading a model for the command line by file type, and the moment-arm table of
// `inspect --moment-arms`.

#include <string>
#include <vector>

#include "model/model.h"

namespace myospace::tools {

/// Reads a model: native .xml. @throws InputError for an unknown file type or bad model.
/// `named_at` is where the path was given (a scenario's <model> line), for messages.
Model loadModel(const std::string& path, const SourceLocation& named_at = {});

/// Writes the CSV of `inspect --moment-arms`: column `COORD`, then `M.length` and
/// `M.moment_arm` for every muscle M crossing it. `at` holds "coord=value" settings for
/// other coordinates; `points` <= 0 picks 1 degree (or 1 mm) steps. Returns the exit code.
int writeMomentArmTable(const Model& model, const std::string& coordinate,
                        const std::vector<std::string>& at, int points, const std::string& output);

}  // namespace myospace::tools
