// The myospace command: a thin dispatcher over lib/. Each subcommand lives in its own
// file (inspect_command.cpp, ...) and registers its options here.
//
// Exit status: 0 success, 1 usage error, 2 bad input (InputError), 3 numerical failure
// (SimulationError), 4 other failure.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <functional>

#include "common/error.h"
#include "tools/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "myospace: muscle-driven simulation and task-level control of human motion.\n"
      "Models are native XML (docs/model-format.md); scenarios are XML "
      "(docs/scenario-format.md).",
      "myospace"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "myospace 0.1.0");

  std::function<int()> action;
  myospace::tools::registerInspectCommand(app, action);
  myospace::tools::registerRunCommand(app, action);
  myospace::tools::registerConvertCommand(app, action);
  myospace::tools::registerValidateCommand(app, action);
  myospace::tools::registerSweepCommand(app, action);
  myospace::tools::registerViewCommand(app, action);
  myospace::tools::registerInteractiveCommand(app, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return action();
  } catch (const myospace::InputError& e) {
    std::fprintf(stderr, "myospace: error: %s\n", e.what());
    return 2;
  } catch (const myospace::SimulationError& e) {
    std::fprintf(stderr, "myospace: simulation failed: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "myospace: failed: %s\n", e.what());
    return 4;
  }
}
