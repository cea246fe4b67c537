// Shared by the `manifold eval` subcommands: loading trajectories (TUM or CARMEN), printing ATE
// figures, the --*-format options, and the subcommands themselves, each in eval_<name>.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "common/result.h"
#include "evaluation/trajectory_metrics.h"

namespace CLI {
class App;
}

namespace manifold::app {

// Loads a trajectory: format "tum", "carmen" or "auto" (by the file name's ending).
Result<std::vector<evaluation::TimedPose>> LoadTrajectory(const std::string& path,
                                                          const std::string& format);

// One line of ATE figures, shared by `eval poses` and `eval trajectory`.
void PrintAgreement(const std::string& label, const evaluation::PoseAgreement& r,
                    const std::string& suffix = "");

// --trajectory-format / --reference-format: tum, carmen or auto.
void AddFormat(CLI::App& sub, const std::string& flag, std::string& value);

struct EvalCommand {
  std::string name;
  std::string description;
  std::function<std::function<int()>(CLI::App& sub)> setup;
};

EvalCommand EvalRelations();
EvalCommand EvalPoses();
EvalCommand EvalMap();
EvalCommand EvalTrajectory();
EvalCommand EvalLandmarks();
EvalCommand EvalCleared();

}  // namespace manifold::app
