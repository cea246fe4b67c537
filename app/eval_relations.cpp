#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "command.h"
#include "eval_common.h"
#include "io/relations.h"

namespace manifold::app {

namespace {

void PrintRow(const char* label, const evaluation::MeanStd& a, const evaluation::MeanStd& b) {
  std::printf("%-24s %12.5f +/- %-12.5f %12.5f +/- %-12.5f\n", label, a.mean, a.std, b.mean, b.std);
}

struct Args {
  std::string relations, trajectory, format = "auto";
  double max_time_diff_s = 0.1;
  double time_offset_s = 0.0;
};

int Run(const Args& a) {
  auto rels = io::ReadRelations(a.relations);
  if (!rels.ok()) {
    spdlog::error("cannot read relations: {}", rels.error().Message());
    return kExitBadInput;
  }
  auto traj = LoadTrajectory(a.trajectory, a.format);
  if (!traj.ok()) {
    spdlog::error("cannot read trajectory: {}", traj.error().Message());
    return kExitBadInput;
  }
  for (auto& p : *traj) p.timestamp_s += a.time_offset_s;
  std::vector<evaluation::PoseRelation> relations;
  for (const auto& r : *rels) relations.push_back({r.t1_s, r.t2_s, r.t1_T_t2});
  const auto result = evaluation::EvaluateRelations(*traj, relations, {a.max_time_diff_s});
  std::printf("relations  %s (%zu)\ntrajectory %s (%zu poses)\n", a.relations.c_str(),
              relations.size(), a.trajectory.c_str(), traj->size());
  std::printf("relations used %zu, skipped %zu (no pose within %.3f s)\n", result.used,
              result.skipped, a.max_time_diff_s);
  if (result.used == 0) {
    spdlog::error("no relation matched the trajectory's timestamps (same time base?)");
    return kExitFailure;
  }
  std::printf("%-24s %-30s %-30s\n", "error (mean +/- std)", "   metricEvaluator (Kummerle)",
              "   Cartographer");
  const auto& k = result.kummerle;
  const auto& c = result.cartographer;
  PrintRow("abs trans error (m)", k.trans_m, c.trans_m);
  PrintRow("sqr trans error (m^2)", k.trans_sq_m2, c.trans_sq_m2);
  PrintRow("abs rot error (deg)", k.rot_deg, c.rot_deg);
  PrintRow("sqr rot error (deg^2)", k.rot_sq_deg2, c.rot_sq_deg2);
  return kExitOk;
}

void Add(CLI::App& sub, Args& a) {
         
         sub.add_option("--relations", a.relations, "relations file: t1 t2 x y z roll pitch yaw")
             ->required();
         sub.add_option("--trajectory", a.trajectory, "TUM trajectory or CARMEN log")->required();
         AddFormat(sub, "--trajectory-format", a.format);
         sub.add_option("--max-time-diff", a.max_time_diff_s,
                        "largest stamp difference (s) when matching a relation to a pose")
             ->check(CLI::NonNegativeNumber)
             ->capture_default_str();
         sub.add_option("--trajectory-time-offset", a.time_offset_s,
                        "seconds added to the trajectory stamps (e.g. 976052857.337 for the "
                        "log-relative intel-corrected stamps)")
             ->capture_default_str();
}

}  // namespace

EvalCommand EvalRelations() { return {"relations", "Relation-based error (Kummerle et al. 2009) of a trajectory", WithArgs(Add, Run)}; }

}  // namespace manifold::app
