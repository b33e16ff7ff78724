#include "tools/output_guard.h"

#include <filesystem>
#include <system_error>

#include "common/error.h"

namespace myospace::tools {

namespace {

bool sameFile(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return !ca.empty() && ca == cb;
}

void addSignalTable(const Signal& s, std::vector<std::string>& files) {
  if (s.kind == Signal::Kind::Table && !s.table_file.empty()) files.push_back(s.table_file);
}

}  // namespace

void refuseOutputOntoInputs(const std::string& output, const std::vector<std::string>& inputs, const char* option) {
  if (output.empty()) throw InputError(std::string(option) + " \"\": the output path is empty");
  for (const std::string& input : inputs)
    if (!input.empty() && sameFile(output, input))
      throw InputError(std::string(option) + " \"" + output + "\" is the input file \"" + input +
                       "\"; writing it would destroy the input (nothing was written)");
}

std::vector<std::string> scenarioInputs(const std::string& scenario_path, const Scenario& scenario) {
  std::vector<std::string> files = {scenario_path, scenario.model_file, scenario.model_muscle_file};
  for (const auto& [muscle, signal] : scenario.excitations) addSignalTable(signal, files);
  addSignalTable(scenario.default_excitation, files);
  for (const ExternalForce& f : scenario.forces)
    for (const Signal* s : {&f.fx, &f.fy, &f.fz}) addSignalTable(*s, files);
  return files;
}

}  // namespace myospace::tools
