#pragma once
// Registration of the myospace subcommands. Each sets `action` to the function that
// runs it when its subcommand is chosen; the function returns the exit status.

#include <functional>

namespace CLI {
class App;
}

namespace myospace::tools {

void registerInspectCommand(CLI::App& app, std::function<int()>& action);
void registerRunCommand(CLI::App& app, std::function<int()>& action);
void registerConvertCommand(CLI::App& app, std::function<int()>& action);
void registerValidateCommand(CLI::App& app, std::function<int()>& action);
void registerSweepCommand(CLI::App& app, std::function<int()>& action);
void registerViewCommand(CLI::App& app, std::function<int()>& action);
void registerInteractiveCommand(CLI::App& app, std::function<int()>& action);

}  // namespace myospace::tools
