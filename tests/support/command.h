#pragma once
// Running a command line in a test: its exit status, its stdout and stderr together (through
// a file the caller names, inside its scratch directory) and its wall time.

#include <chrono>
#include <cstdlib>
#include <string>
#include <sys/wait.h>

#include "support/test_support.h"

namespace myospace::test {

struct CommandResult {
  int status = -1;      ///< exit status; -1 when the command did not exit normally
  std::string output;   ///< stdout and stderr
  double seconds = 0;   ///< wall time
};

/// A string in single quotes for the shell.
inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

/// Runs `command` with stdout and stderr sent to `output_file`, then reads it back.
inline CommandResult runCommand(const std::string& command, const std::string& output_file) {
  const auto start = std::chrono::steady_clock::now();
  const int raw = std::system((command + " > " + quoted(output_file) + " 2>&1").c_str());
  CommandResult r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = readFile(output_file);
  return r;
}

}  // namespace myospace::test
