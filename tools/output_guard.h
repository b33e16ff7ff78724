#pragma once
// Output paths of the command line checked before anything is read or written: not empty,
// and not one of the command's inputs (`run s.xml -o s.xml`, `convert m.osim -o m.osim`,
// `inspect --moment-arms -o` onto the model), which would destroy the input.

#include <string>
#include <vector>

#include "model/scenario.h"

namespace myospace::tools {

/// @throws InputError naming `option`, the output and the input it would overwrite, when
///         `output` is empty or names the same file as one of `inputs` (the same path after
///         resolving ".", ".." and symbolic links, or the same file through a hard link).
void refuseOutputOntoInputs(const std::string& output, const std::vector<std::string>& inputs, const char* option);

/// A scenario's input files: the scenario, its model file(s) and the tables its signals read.
std::vector<std::string> scenarioInputs(const std::string& scenario_path, const Scenario& scenario);

}  // namespace myospace::tools
