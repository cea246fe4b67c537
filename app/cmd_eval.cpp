// `manifold eval <what>`: accuracy of trajectories.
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
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "command.h"
#include "io/carmen_log.h"
#include "evaluation/map_quality.h"
#include "io/relations.h"
#include "io/tum.h"
#include "evaluation/trajectory_metrics.h"
#include "evaluation/scoring.h"

namespace manifold::app {
namespace {

struct EvalChild {
  std::string name;
  std::string description;
  std::function<void(CLI::App&)> add;
  std::function<int()> run;
  CLI::App* sub = nullptr;
};

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Loads a trajectory: format "tum", "carmen" or "auto" (by the file name's ending).
Result<std::vector<evaluation::TimedPose>> LoadTrajectory(const std::string& path,
                                                    const std::string& format) {
  const bool carmen = format == "carmen" ||
                      (format == "auto" && (EndsWith(path, ".log") || EndsWith(path, ".clf") ||
                                            EndsWith(path, ".gfs") || EndsWith(path, ".gz")));
  std::vector<evaluation::TimedPose> out;
  if (carmen) {
    auto log = io::ReadCarmenLog(path);
    if (!log.ok()) return log.error();
    for (const auto& w : log->warnings) spdlog::warn("{}:{}: {}", path, w.line_no, w.what);
    for (const auto& r : log->records) {
      if (const auto* l = std::get_if<io::LaserRecord>(&r)) {
        out.push_back({l->scan.timestamp_s, l->laser_pose});
      }
    }
    if (out.empty()) return Error{"no FLASER or ROBOTLASER1 scans in the log", path};
    return out;
  }
  auto tum = io::ReadTum(path);
  if (!tum.ok()) return tum.error();
  for (const auto& p : *tum) out.push_back({p.timestamp_s, p.pose});
  if (out.empty()) return Error{"no poses in the trajectory", path};
  return out;
}

void PrintRow(const char* label, const evaluation::MeanStd& a, const evaluation::MeanStd& b) {
  std::printf("%-24s %12.5f +/- %-12.5f %12.5f +/- %-12.5f\n", label, a.mean, a.std, b.mean, b.std);
}

struct RelationsArgs {
  std::string relations, trajectory, format = "auto";
  double max_time_diff_s = 0.1;
  double time_offset_s = 0.0;
} relations_args;

int RunRelations() {
  const RelationsArgs& a = relations_args;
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

// One line of ATE figures, shared by `eval poses` and `eval trajectory`.
void PrintAgreement(const std::string& label, const evaluation::PoseAgreement& r,
                    const std::string& suffix = "") {
  std::printf("%-10s ATE RMSE %.5f m, mean %.5f m, max %.5f m; rotation RMSE %.5f deg%s\n",
              label.c_str(), r.ate_rmse_m, r.ate_mean_m, r.ate_max_m, r.rot_rmse_deg,
              suffix.c_str());
}

struct PosesArgs {
  std::string trajectory, reference, format = "auto", reference_format = "auto";
  double max_time_diff_s = 0.1;
  double reference_time_offset_s = 0.0;
  bool align = false;
} poses_args;

int RunPoses() {
  const PosesArgs& a = poses_args;
  auto est = LoadTrajectory(a.trajectory, a.format);
  if (!est.ok()) {
    spdlog::error("cannot read trajectory: {}", est.error().Message());
    return kExitBadInput;
  }
  auto ref = LoadTrajectory(a.reference, a.reference_format);
  if (!ref.ok()) {
    spdlog::error("cannot read reference: {}", ref.error().Message());
    return kExitBadInput;
  }
  for (auto& p : *ref) p.timestamp_s += a.reference_time_offset_s;
  std::printf("trajectory %s (%zu poses)\nreference  %s (%zu poses)\n", a.trajectory.c_str(),
              est->size(), a.reference.c_str(), ref->size());
  const auto raw = evaluation::ComparePoses(*est, *ref, {a.max_time_diff_s, false});
  std::printf("reference poses matched %zu, unmatched %zu (no pose within %.3f s)\n", raw.matched,
              raw.unmatched, a.max_time_diff_s);
  if (raw.matched == 0) {
    spdlog::error("no reference pose matched the trajectory's timestamps (same time base?)");
    return kExitFailure;
  }
  PrintAgreement("as given", raw);
  if (a.align) {
    const auto aligned = evaluation::ComparePoses(*est, *ref, {a.max_time_diff_s, true});
    PrintAgreement("aligned", aligned);
    const auto& t = aligned.reference_T_estimate;
    std::printf("alignment reference_T_trajectory: x %.5f m, y %.5f m, yaw %.5f deg\n", t.x(),
                t.y(), t.theta() * 180.0 / 3.14159265358979323846);
  }
  return kExitOk;
}

struct MapArgs {
  std::string map, world;
  double wall_tolerance_m = 0.10;
} map_args;

int RunMap() {
  const MapArgs& a = map_args;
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

struct TrajectoryArgs {
  std::string trajectories, truth;
  double max_time_diff_s = 0.1;
  bool align = false;
} trajectory_args;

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
int ScoreRobot(const std::string& file, Worst* worst, Worst* worst_aligned) {
  const TrajectoryArgs& a = trajectory_args;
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

int RunTrajectory() {
  const TrajectoryArgs& a = trajectory_args;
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
    const int code = ScoreRobot(file, &worst, &worst_aligned);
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

void AddFormat(CLI::App& sub, const std::string& flag, std::string& value) {
  sub.add_option(flag, value, "tum, carmen or auto (by file name: .log .clf .gfs .gz = carmen)")
      ->check(CLI::IsMember({"auto", "tum", "carmen"}))
      ->capture_default_str();
}

std::vector<EvalChild>& Children() {
  static std::vector<EvalChild> children = {
      {"relations", "Relation-based error (Kummerle et al. 2009) of a trajectory",
       [](CLI::App& sub) {
         auto& a = relations_args;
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
       },
       RunRelations},
      {"poses", "Agreement (ATE) of a trajectory with reference poses",
       [](CLI::App& sub) {
         auto& a = poses_args;
         sub.add_option("--trajectory", a.trajectory, "TUM trajectory or CARMEN log")->required();
         sub.add_option("--reference", a.reference,
                        "reference poses: TUM, or a CARMEN log (its FLASER laser poses)")
             ->required();
         AddFormat(sub, "--trajectory-format", a.format);
         AddFormat(sub, "--reference-format", a.reference_format);
         sub.add_option("--max-time-diff", a.max_time_diff_s,
                        "largest stamp difference (s) when matching poses")
             ->check(CLI::NonNegativeNumber)
             ->capture_default_str();
         sub.add_option("--reference-time-offset", a.reference_time_offset_s,
                        "seconds added to the reference stamps before matching")
             ->capture_default_str();
         sub.add_flag("--align", a.align, "also report the ATE after a rigid SE(2) alignment");
       },
       RunPoses},
      {"map", "Quality of a map against a simulator world (coverage, precision, wall recall)",
       [](CLI::App& sub) {
         auto& a = map_args;
         sub.add_option("--map", a.map, "map_server YAML of the map (e.g. out/map.yaml)")
             ->required();
         sub.add_option("--world", a.world, "the world it was made in (maps/<name>/world.yaml)")
             ->required();
         sub.add_option("--wall-tolerance", a.wall_tolerance_m,
                        "distance (m) within which an occupied cell counts as on a true wall")
             ->check(CLI::NonNegativeNumber)
             ->capture_default_str();
       },
       RunMap},
      {"trajectory", "ATE of each robot's trajectory against the simulator's truth files",
       [](CLI::App& sub) {
         auto& a = trajectory_args;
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
       },
       RunTrajectory},
  };
  return children;
}

const bool kRegistered = RegisterCommand(
    {"eval",
     "Evaluate trajectories and maps: relations metric, agreement with reference poses, "
     "map quality, ATE against simulator truth",
     [](CLI::App& eval) {
       eval.require_subcommand(1);
       for (auto& child : Children()) {
         child.sub = eval.add_subcommand(child.name, child.description);
         child.add(*child.sub);
       }
     },
     [] {
       for (const auto& child : Children()) {
         if (child.sub != nullptr && child.sub->parsed()) return child.run();
       }
       return kExitBadInput;
     },
     60});

}  // namespace
}  // namespace manifold::app
