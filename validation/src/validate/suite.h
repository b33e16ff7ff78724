#pragma once
/// @file suite.h
/// The validation suite: finding case files, running each case (computation, then
/// metric), and the summary that `myospace validate` reports.

#include <functional>
#include <string>
#include <vector>

#include "validate/case_result.h"

namespace myospace::validate {

/// The directory holding the case files, relative to the repository root.
constexpr const char* kCaseDirectory = "validation/cases";

/// The repository root: the first of `start` and its parents that has validation/cases/,
/// else `fallback` (e.g. the source tree the tool was built from), else "".
std::string findRepositoryRoot(const std::string& start, const std::string& fallback);

/// Case files to run: every validation/cases/*.xml under `root` (sorted by name) when
/// `names` is empty; else each name as a case name (validation/cases/<name>.xml) or, if
/// it ends in ".xml", as a path (relative to the current directory).
/// @throws InputError naming a case that does not exist (listing the known ones).
std::vector<std::string> findCaseFiles(const std::string& root, const std::vector<std::string>& names);

/// Reads and runs one case. Never throws for a bad case: an InputError or
/// SimulationError becomes status Error with the message (so one broken case does not
/// hide the others' results). A case file that cannot be read at all gets the file stem
/// as its name.
CaseOutcome runCase(const std::string& case_file, const std::string& root);

/// Called before (done = false) and after (done = true) each case.
using SuiteProgress = std::function<void(size_t index, size_t count, const CaseOutcome& outcome, bool done)>;

/// Runs the cases in order.
std::vector<CaseOutcome> runSuite(const std::vector<std::string>& case_files, const std::string& root,
                                  const SuiteProgress& progress = nullptr);

/// True if every case passed or is report-only.
bool allPassed(const std::vector<CaseOutcome>& outcomes);

/// One line for the terminal: "pass   rms = 2.1e-07 N <= 0.01 N   worst: ...   (0.8 s)".
std::string describeOutcome(const CaseOutcome& outcome);

}  // namespace myospace::validate
