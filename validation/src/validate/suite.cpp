/// @file suite.cpp
/// Running the validation suite (see suite.h).

#include "validate/suite.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "common/error.h"
#include "validate/computations.h"
#include "validate/metric.h"
#include "validate/svg_plot.h"

namespace myospace::validate {

namespace fs = std::filesystem;

std::string findRepositoryRoot(const std::string& start, const std::string& fallback) {
  std::error_code error;
  fs::path dir = fs::absolute(start.empty() ? fs::path(".") : fs::path(start), error).lexically_normal();
  // a missing directory is an answer (false), not a reason to stop climbing
  std::error_code absent;
  while (!error && !dir.empty()) {
    if (fs::is_directory(dir / kCaseDirectory, absent)) return dir.string();
    if (dir == dir.root_path() || dir.parent_path() == dir) break;
    dir = dir.parent_path();
  }
  if (!fallback.empty() && fs::is_directory(fs::path(fallback) / kCaseDirectory, absent)) return fallback;
  return "";
}

std::vector<std::string> findCaseFiles(const std::string& root, const std::vector<std::string>& names) {
  const fs::path directory = fs::path(root) / kCaseDirectory;
  std::vector<std::string> known;
  std::error_code error;
  if (fs::is_directory(directory, error))
    for (const fs::directory_entry& entry : fs::directory_iterator(directory, error))
      if (entry.path().extension() == ".xml") known.push_back(entry.path().string());
  std::sort(known.begin(), known.end());
  if (names.empty()) {
    if (known.empty()) throw InputError(directory.string() + ": no case files (*.xml)");
    return known;
  }
  std::vector<std::string> files;
  for (const std::string& name : names) {
    if (name.size() > 4 && name.compare(name.size() - 4, 4, ".xml") == 0) {
      if (!fs::is_regular_file(name, error)) throw InputError(name + ": no such case file");
      files.push_back(name);
      continue;
    }
    const fs::path file = directory / (name + ".xml");
    if (!fs::is_regular_file(file, error)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + fs::path(k).stem().string();
      throw InputError("validate: no case \"" + name + "\" in " + directory.string() + "; cases: " +
                       (list.empty() ? "(none)" : list));
    }
    files.push_back(file.string());
  }
  return files;
}

CaseOutcome runCase(const std::string& case_file, const std::string& root) {
  CaseOutcome outcome;
  outcome.spec.file = case_file;
  outcome.spec.name = fs::path(case_file).stem().string();
  const auto start = std::chrono::steady_clock::now();
  try {
    outcome.spec = readValidationCase(case_file, root);
    outcome.result = runComputation(outcome.spec, root);
    if (!outcome.spec.reference.label.empty()) outcome.result.reference_label = outcome.spec.reference.label;
    evaluateMetric(outcome);
  } catch (const InputError& e) {
    outcome.status = CaseStatus::Error;
    outcome.error = std::string("bad input: ") + e.what();
  } catch (const SimulationError& e) {
    outcome.status = CaseStatus::Error;
    outcome.error = std::string("numerical failure: ") + e.what();
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

std::vector<CaseOutcome> runSuite(const std::vector<std::string>& case_files, const std::string& root,
                                  const SuiteProgress& progress) {
  std::vector<CaseOutcome> outcomes;
  for (size_t i = 0; i < case_files.size(); ++i) {
    if (progress) {
      CaseOutcome pending;
      pending.spec.file = case_files[i];
      pending.spec.name = fs::path(case_files[i]).stem().string();
      progress(i, case_files.size(), pending, false);
    }
    outcomes.push_back(runCase(case_files[i], root));
    if (progress) progress(i, case_files.size(), outcomes.back(), true);
  }
  return outcomes;
}

bool allPassed(const std::vector<CaseOutcome>& outcomes) {
  for (const CaseOutcome& o : outcomes)
    if (o.status == CaseStatus::Fail || o.status == CaseStatus::Error) return false;
  return true;
}

std::string describeOutcome(const CaseOutcome& o) {
  std::string line = caseStatusName(o.status);
  line.resize(7, ' ');
  if (o.status == CaseStatus::Error) return line + o.error + " (" + formatShort(o.seconds, 2) + " s)";
  const MetricSpec& m = o.spec.metric;
  const std::string unit = o.unit == "1" || o.unit.empty() ? "" : " " + o.unit;
  line += std::string(metricKindName(m.kind)) + " = " + formatShort(o.value, 3) + unit;
  if (o.status == CaseStatus::Report)
    line += m.has_tolerance ? " (report only; expected <= " + formatShort(m.tolerance, 3) + unit + ")" : " (report only)";
  else
    line += (o.status == CaseStatus::Fail ? " > " : " <= ") + formatShort(m.tolerance, 3) + unit;
  if (!o.worst_series.empty()) line += "; worst: " + o.worst_series;
  return line + " (" + formatShort(o.seconds, 2) + " s)";
}

}  // namespace myospace::validate
