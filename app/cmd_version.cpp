// `manifold version`: prints the version and the libraries it was built with.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>

#include "command.h"

namespace {

const bool kRegistered = manifold::app::RegisterCommand({
    "version", "Print the version of manifold",
    [](CLI::App&) {
      return std::function<int()>([] {
        std::printf("manifold 0.1.0\n");
        return 0;
      });
    },
    1000});

}  // namespace
