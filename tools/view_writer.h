#pragma once
// Writing a viewer page (docs/viewer.md) from a trajectory file: `myospace view` and
// `myospace run --view` share it.

#include <string>
#include <vector>

#include "model/model.h"
#include "model/scenario.h"

namespace myospace::tools {

/// The trajectory's path with its extension replaced by .html (s.csv -> s.html).
std::string defaultViewPath(const std::string& trajectory);

/// Reads the trajectory table and writes the page atomically to `output`. `scenario`
/// (may be null) gives the tasks' targets and the external forces. `plot`: columns to
/// plot (empty: defaults); `max_rate`: frames per second kept at most (0: all).
/// @throws InputError for a bad table, an unknown plot column or a missing three.js.
void writeView(const Model& model, const Scenario* scenario, const std::string& trajectory, const std::string& output,
               const std::vector<std::string>& plot, double max_rate, bool quiet);

}  // namespace myospace::tools
