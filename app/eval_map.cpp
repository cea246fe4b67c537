#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "command.h"
#include "eval_common.h"
#include "evaluation/scoring.h"

namespace manifold::app {

namespace {

struct Args {
  std::string map, world;
  double wall_tolerance_m = 0.10;
};

int Run(const Args& a) {
  const auto quality = evaluation::ScoreMap(a.map, a.world, a.wall_tolerance_m);
  if (!quality.ok()) {
    spdlog::error("{}", quality.error().Message());
    return kExitBadInput;
  }
  const evaluation::MapQuality& q = *quality;
  std::printf("map   %s\nworld %s\n", a.map.c_str(), a.world.c_str());
  std::printf("coverage    %.4f  (%zu of %zu reachable free cells known free)\n", q.coverage,
              q.covered_free_cells, q.reachable_free_cells);
  std::printf("precision   %.4f  (%zu of %zu occupied cells within %.2f m of a true wall)\n",
              q.precision, q.estimate_occupied_near_wall, q.estimate_occupied_cells,
              a.wall_tolerance_m);
  std::printf("wall recall %.4f  (%zu of %zu visible wall cells found)\n", q.wall_recall,
              q.visible_walls_found, q.visible_wall_cells);
  return kExitOk;
}

void Add(CLI::App& sub, Args& a) {
         
         sub.add_option("--map", a.map, "map_server YAML of the map (e.g. out/map.yaml)")
             ->required();
         sub.add_option("--world", a.world, "the world it was made in (maps/<name>/world.yaml)")
             ->required();
         sub.add_option("--wall-tolerance", a.wall_tolerance_m,
                        "distance (m) within which an occupied cell counts as on a true wall")
             ->check(CLI::NonNegativeNumber)
             ->capture_default_str();
}

}  // namespace

EvalCommand EvalMap() { return {"map", "Quality of a map against a simulator world (coverage, precision, wall recall)", WithArgs(Add, Run)}; }

}  // namespace manifold::app
