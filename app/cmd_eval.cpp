// `manifold eval <what>`: accuracy of trajectories and maps; each subcommand in eval_<what>.cpp.
//   eval relations --relations R --trajectory T [--max-time-diff 0.1] [--trajectory-time-offset S]
//       Kümmerle et al. 2009 relation metric, in the metricEvaluator and Cartographer forms
//       (slam/evaluation.h says exactly how each is defined).
//   eval poses --trajectory T --reference R [--align] [--max-time-diff 0.1]
//       ATE of T against reference poses, e.g. the GMapping-corrected poses of a gfs log.
// A trajectory or reference is a TUM file, or a CARMEN log (.log, .clf, .gfs, .gz), whose
// FLASER / ROBOTLASER1 laser poses at their ipc timestamps are then the trajectory.
//   eval map --map M.yaml --world W.yaml [--wall-tolerance 0.10]
//       a map_server map against a simulator world: coverage of the free space reachable from
//       the world's start poses, precision of the occupied cells (within the tolerance of a
//       true wall) and wall recall (mapping/map_quality.h defines them).
//   eval trajectory --trajectories DIR_OR_TUM --truth TRUTH_DIR [--align] [--max-time-diff 0.1]
//       ATE of each robot's trajectory (DIR/<robot>.tum, e.g. a mission's trajectories/ folder,
//       or one TUM file) against the simulator's truth, TRUTH_DIR/<same file name> (written by
//       `manifold sim --truth-out TRUTH_DIR`): one line per robot and the worst RMSE. A robot
//       without truth (or without one matched pose) is reported and makes the exit code 1.
//   eval landmarks --landmarks L --truth T [--match-radius 2.0] [--victims-by-id]
//       victims and RFID tags of a report (or landmarks.csv) against the simulator's truth:
//       RMS and largest error, found, missed, false (evaluation/landmark_score.h).
//   eval cleared --jury J.tif --world W.yaml --truth TRUTH_DIR
//       of the area a jury layer marks cleared, the share truly in the victim sensor's view
//       (evaluation/cleared_truth.h).
#include <CLI/CLI.hpp>

#include "command.h"
#include "eval_common.h"

namespace manifold::app {
namespace {

std::function<int()> SetupEval(CLI::App& eval) {
  eval.require_subcommand(1);
  std::vector<std::pair<CLI::App*, std::function<int()>>> children;
  for (const EvalCommand& c : {EvalRelations(), EvalPoses(), EvalMap(), EvalTrajectory(), EvalLandmarks(),
                              EvalCleared()}) {
    CLI::App* sub = eval.add_subcommand(c.name, c.description);
    children.emplace_back(sub, c.setup(*sub));
  }
  return [children] {
    for (const auto& [sub, run] : children) {
      if (sub->parsed()) return run();
    }
    return kExitBadInput;
  };
}

const bool kRegistered = RegisterCommand(
    {"eval",
     "Evaluate trajectories, maps and reports: relations metric, agreement with reference "
     "poses, map quality, ATE, landmarks and cleared area against simulator truth",
     SetupEval, 60});

}  // namespace
}  // namespace manifold::app
