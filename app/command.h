// Subcommand registry of the manifold executable. A command file defines
//   static const bool kRegistered = manifold::app::RegisterCommand({"sim", Add, Run});
// where Add declares its options on a CLI11 subcommand and Run executes it and returns the
// process exit code (0 ok, 1 runtime failure, 2 bad input / configuration).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace manifold::app {

struct Command {
  std::string name;
  std::string description;
  // Declares options on `sub`; captured state lives in the command's own file.
  std::function<void(CLI::App& sub)> add;
  std::function<int()> run;
  int order = 100;  // position in --help
};

bool RegisterCommand(Command command);
std::vector<Command>& Commands();

// Exit codes shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace manifold::app
