// Subcommand registry of the manifold executable. A command file defines
//   struct Args {...};                      // its options, no global state
//   void Add(CLI::App& sub, Args& args);    // declares them on the CLI11 subcommand
//   int Run(const Args& args);              // runs it: the process exit code
//   const bool kRegistered = RegisterCommand({"sim", "...", WithArgs(Add, Run)});
// (0 ok, 1 runtime failure, 2 bad input / configuration).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace manifold::app {

struct Command {
  std::string name;
  std::string description;
  // Declares the options on `sub`, bound to state the returned function owns, and returns the
  // function that runs the command once the command line is parsed.
  std::function<std::function<int()>(CLI::App& sub)> setup;
  int order = 100;  // position in --help
};

// The setup of a command whose options live in an Args value of its own.
template <typename Args>
std::function<std::function<int()>(CLI::App&)> WithArgs(void (*add)(CLI::App&, Args&),
                                                        int (*run)(const Args&)) {
  return [add, run](CLI::App& sub) {
    auto args = std::make_shared<Args>();
    add(sub, *args);
    return std::function<int()>([args, run] { return run(*args); });
  };
}

bool RegisterCommand(Command command);
std::vector<Command>& Commands();

// Exit codes shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
// A second stop signal gave the mission up at once (128 + SIGINT, as a shell reports it).
inline constexpr int kExitAborted = 130;

}  // namespace manifold::app
