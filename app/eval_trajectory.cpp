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
  std::string trajectories, truth;
  double max_time_diff_s = 0.1;
  bool align = false;
};

// The worst RMSE so far and whose it is.
struct Worst {
  double rmse_m = -1.0;
  std::string robot;
  void Update(const std::string& name, double rmse) {
    if (rmse > rmse_m) {
      rmse_m = rmse;
      robot = name;
    }
  }
};

// One robot's line(s); kExitFailure when it has no truth or no matched pose.
int ScoreRobot(const Args& a, const std::string& file, Worst* worst, Worst* worst_aligned) {
  auto r = evaluation::ScoreTrajectory(file, a.truth, a.max_time_diff_s, a.align);
  if (!r.ok()) {
    spdlog::error("{}", r.error().Message());
    return kExitBadInput;
  }
  if (!r->has_truth) {
    const auto truth_file = std::filesystem::path(a.truth) / std::filesystem::path(file).filename();
    std::printf("%-10s no truth (%s missing)\n", r->name.c_str(), truth_file.string().c_str());
    return kExitFailure;
  }
  if (r->agreement.matched == 0) {
    std::printf("%-10s no pose within %.3f s of a truth pose (same time base?)\n",
                r->name.c_str(), a.max_time_diff_s);
    return kExitFailure;
  }
  PrintAgreement(r->name, r->agreement,
                 "; " + std::to_string(r->agreement.matched) + " of " +
                     std::to_string(r->truth_poses) + " truth poses matched");
  worst->Update(r->name, r->agreement.ate_rmse_m);
  if (r->aligned) {
    PrintAgreement(r->name + " aligned", *r->aligned);
    worst_aligned->Update(r->name, r->aligned->ate_rmse_m);
  }
  return kExitOk;
}

int Run(const Args& a) {
  auto files = evaluation::TrajectoryFiles(a.trajectories);
  if (!files.ok()) {
    spdlog::error("cannot read trajectories: {}", files.error().Message());
    return kExitBadInput;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(a.truth, ec)) {
    spdlog::error("cannot read truth: {}: not a folder (manifold sim --truth-out DIR)", a.truth);
    return kExitBadInput;
  }
  std::printf("trajectories %s (%zu robots)\ntruth        %s\n", a.trajectories.c_str(),
              files->size(), a.truth.c_str());
  int exit_code = kExitOk;
  Worst worst, worst_aligned;
  for (const auto& file : *files) {
    const int code = ScoreRobot(a, file, &worst, &worst_aligned);
    if (code == kExitBadInput) return code;
    if (code != kExitOk) exit_code = code;
  }
  if (worst.rmse_m >= 0.0) {
    std::printf("worst ATE RMSE %.5f m (%s)\n", worst.rmse_m, worst.robot.c_str());
  }
  if (worst_aligned.rmse_m >= 0.0) {
    std::printf("worst aligned ATE RMSE %.5f m (%s)\n", worst_aligned.rmse_m,
                worst_aligned.robot.c_str());
  }
  return exit_code;
}

void Add(CLI::App& sub, Args& a) {
         
         sub.add_option("--trajectories", a.trajectories,
                        "a folder of <robot>.tum (a mission's trajectories/) or one TUM file")
             ->required();
         sub.add_option("--truth", a.truth,
                        "the folder of `manifold sim --truth-out`, holding <robot>.tum")
             ->required();
         sub.add_option("--max-time-diff", a.max_time_diff_s,
                        "largest stamp difference (s) when matching poses")
             ->check(CLI::NonNegativeNumber)
             ->capture_default_str();
         sub.add_flag("--align", a.align, "also report the ATE after a rigid SE(2) alignment");
}

}  // namespace

EvalCommand EvalTrajectory() { return {"trajectory", "ATE of each robot's trajectory against the simulator's truth files", WithArgs(Add, Run)}; }

}  // namespace manifold::app
