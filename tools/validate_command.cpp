// myospace validate [CASE...] [-o DIR] [--root DIR] [--list]: run the validation cases
// (validation/cases/*.xml, or those named) and write DIR/index.html and DIR/summary.csv.
// Progress per case on stderr. Exit status 0 when every case passed (or is report-only),
// 1 when any case failed or could not be evaluated; 2 for bad arguments (no such case).

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "common/error.h"
#include "tools/commands.h"
#include "validate/computations.h"
#include "validate/html_report.h"
#include "validate/suite.h"

namespace myospace::tools {
namespace {

struct ValidateOptions {
  std::vector<std::string> cases;
  std::string output = "validation-report";
  std::string root;
  bool list = false;
};

std::string currentTime() {
  const std::time_t now = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  return buffer;
}

int runValidate(const ValidateOptions& options) {
  const std::string root = options.root.empty() ? validate::findRepositoryRoot(".", "") : options.root;
  if (root.empty())
    throw InputError("validate: no validation/cases/ here or in a parent directory; run from the repository or give --root");
  const std::vector<std::string> files = validate::findCaseFiles(root, options.cases);
  if (options.list) {
    for (const std::string& file : files) {
      const validate::CaseOutcome probe = [&] {
        validate::CaseOutcome o;
        o.spec = validate::readValidationCase(file, root);
        return o;
      }();
      std::printf("%-34s %-20s %s\n", probe.spec.name.c_str(), probe.spec.kind.c_str(), probe.spec.title.c_str());
    }
    return 0;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<validate::CaseOutcome> outcomes = validate::runSuite(
      files, root, [](size_t index, size_t count, const validate::CaseOutcome& outcome, bool done) {
        if (!done) {
          std::fprintf(stderr, "[%zu/%zu] %-34s ", index + 1, count, outcome.spec.name.c_str());
          std::fflush(stderr);
          return;
        }
        std::fprintf(stderr, "%s\n", validate::describeOutcome(outcome).c_str());
      });
  validate::ReportInfo info;
  info.version = "myospace 0.1.0";
  info.root = root;
  info.generated = currentTime();
  validate::writeReport(outcomes, info, options.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int passed = 0, failed = 0, reported = 0;
  std::string failures;
  for (const validate::CaseOutcome& o : outcomes) {
    if (o.status == validate::CaseStatus::Pass) ++passed;
    else if (o.status == validate::CaseStatus::Report) ++reported;
    else {
      ++failed;
      failures += (failures.empty() ? "" : ", ") + o.spec.name;
    }
  }
  std::fprintf(stderr, "myospace: validate: %d passed, %d failed, %d report-only in %.1f s; report: %s/index.html\n",
               passed, failed, reported, seconds, options.output.c_str());
  if (failed > 0) {
    std::fprintf(stderr, "myospace: validate: FAILED: %s\n", failures.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

void registerValidateCommand(CLI::App& app, std::function<int()>& action) {
  auto options = std::make_shared<ValidateOptions>();
  // the kinds belong to `validate --help` only: the top-level help lists each command in a line
  std::string kinds = "Computation kinds (<computation kind=\"...\"> of a case file):";
  for (const validate::ComputationKindInfo& k : validate::listComputationKinds())
    kinds += std::string("\n  ") + k.name + ": " + k.description;
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Run the validation cases (validation/cases/*.xml, docs/validation.md) against published data and "
      "reference simulators; write DIR/index.html (self-contained report with plots) and DIR/summary.csv. "
      "Exit status 1 if any case fails.");
  cmd->footer(kinds);
  cmd->add_option("cases", options->cases, "Case names (validation/cases/<name>.xml) or case files (*.xml); default: all");
  cmd->add_option("-o,--output", options->output, "Report directory (default: validation-report)");
  cmd->add_option("--root", options->root,
                  "Repository root holding validation/cases/ (default: the current directory or a parent)");
  cmd->add_flag("--list", options->list, "List the cases (name, kind, title) and exit");
  cmd->callback([&action, options] { action = [options] { return runValidate(*options); }; });
}

}  // namespace myospace::tools
