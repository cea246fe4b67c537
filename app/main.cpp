// manifold: operator station for multi-robot rescue mapping (see README.md).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>

#include "command.h"

int main(int argc, char** argv) {
  using manifold::app::Commands;
  CLI::App app{
      "manifold: operator station for multi-robot rescue mapping (hybrid manifold SLAM,\n"
      "USARSim-compatible simulator, offline replay, map export)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "manifold 0.1.0");
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();

  auto& commands = Commands();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> subs;
  for (const auto& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.description);
    subs.emplace_back(sub, c.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : manifold::app::kExitBadInput;
  }
  spdlog::set_level(spdlog::level::from_str(log_level));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  for (auto& [sub, run] : subs) {
    if (sub->parsed()) return run();
  }
  return manifold::app::kExitBadInput;
}
