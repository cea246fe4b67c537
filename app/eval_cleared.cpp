// `manifold eval cleared --jury J --world W --truth T`: how much of the area a jury layer marks
// cleared truly was in the victim sensor's view (evaluation/cleared_truth.h).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "command.h"
#include "eval_common.h"
#include "evaluation/cleared_truth.h"

namespace manifold::app {

namespace {

struct Args {
  std::string jury, world, truth;
};

int Run(const Args& a) {
  const auto truth = evaluation::LoadClearedTruth(a.world, a.truth);
  if (!truth) {
    spdlog::error("{}", truth.error().Message());
    return kExitBadInput;
  }
  const auto s = evaluation::ScoreJuryLayer(a.jury, *truth);
  if (!s) {
    spdlog::error("{}", s.error().Message());
    return kExitBadInput;
  }
  std::printf(
      "jury  %s\nworld %s, truth %s (%zu victim-sensor poses, range %.2f m, fov %.4f rad)\n",
      a.jury.c_str(), a.world.c_str(), a.truth.c_str(), truth->poses, truth->range_m,
      truth->fov_rad);
  std::printf("marked cleared %.1f m², truly in view %.1f m²\n", s->estimate_m2, s->truth_m2);
  std::printf("precision %.4f  (of the marked area, the share truly in view)\n", s->precision);
  std::printf("recall    %.4f  (of the area truly in view, the share marked)\n", s->recall);
  return kExitOk;
}

void Add(CLI::App& sub, Args& a) {
  sub.add_option("--jury", a.jury, "the jury layer (a report's jury.tif, with jury.tfw beside it)")
      ->required();
  sub.add_option("--world", a.world, "the world the mission ran in (maps/<name>/world.yaml)")
      ->required();
  sub.add_option("--truth", a.truth,
                 "the simulator's truth folder (`manifold sim --truth-out DIR`), with "
                 "victim_sensor/<robot>.tum")
      ->required();
  sub.footer(
      "The truth: the area the simulator's VictRFID (range and field of view of the world's sim\n"
      "options) saw from its true poses, ray-cast through the world's true map. The estimate:\n"
      "the jury layer's pure green pixels, placed by its world file.");
}

}  // namespace

EvalCommand EvalCleared() {
  return {"cleared",
          "How much of a jury layer's cleared area truly was in the victim sensor's view",
          WithArgs(Add, Run)};
}

}  // namespace manifold::app
