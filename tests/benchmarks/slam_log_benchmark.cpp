// The SLAM on the public logs, with the default settings (or a --config), one table row per log:
//  - a log with relations (LOG:RELATIONS, MIT CSAIL): the Kümmerle relation error without and
//    with loop closing;
//  - a GMapping-corrected keyframe log: the aligned ATE of the trajectory against the log's own
//    corrected poses, paired by scan order (the logs' stamps may be unusable), the components,
//    the accepted loop closures and how many are false: more than 0.3 m from the relative pose
//    of the two nodes' scans in the reference; and, since a GMapping pose is a good reference
//    but not ground truth (it can be a metre off in large open spaces), a measure that needs no
//    reference: how sharp the scans' endpoints fall, placed by the trajectory and by the
//    reference (the distinct 0.1 m cells they hit, ours over the reference's: above 1 ours is
//    blurrier), over the whole log and summed over windows of 20 consecutive scans (local
//    consistency: the front end's steps) - so that a large ATE can be told apart as our global
//    error, our local error, or the reference's.
// Times are wall clock of the whole replay (reading, SLAM, loop closing, outputs), median of
// --runs; the real-time factor is the log's duration over it ("-" when its stamps are unusable).
//   build/benchmarks/slam_log_benchmark [--runs N] [--out DIR] [--config FILE] [--list-false]
//     LOG[:RELATIONS]...   (--list-false: print each false closure of a keyframe log)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/carmen_log.h"
#include "io/carmen_profile.h"
#include "io/relations.h"
#include "config/slam_config.h"
#include "io/tum.h"
#include "scan/laser_scan.h"
#include "evaluation/map_sharpness.h"
#include "evaluation/trajectory_metrics.h"
#include "station/replay.h"

namespace {

using namespace manifold;
using geometry::SE2;

struct Reference {
  std::vector<SE2> poses;               // per scan, in order
  std::vector<std::vector<geometry::Point2>> points;  // per scan: its echoes, robot frame
  std::map<double, std::size_t> index;  // scan stamp (as the replay sees it) -> scan
};

Reference ReadReference(const std::string& path) {
  Reference r;
  auto log = io::ReadCarmenLog(path);
  if (!log) return r;
  const bool usable = io::MeasureCarmenLog(*log).times == io::TimeQuality::kUsable;
  for (const auto& record : log->records) {
    const auto* laser = std::get_if<io::LaserRecord>(&record);
    if (laser == nullptr) continue;
    const double stamp = usable ? laser->scan.timestamp_s : static_cast<double>(r.poses.size());
    r.index.emplace(stamp, r.poses.size());
    r.poses.push_back(laser->laser_pose * laser->scan.robot_T_laser.Inverse());
    // Up to the map's 30 m: beyond it lie the logs' no-echo placeholders (50, 51.1, 81.9 m).
    scan::PointFilterOptions filter;
    filter.max_usable_range_m = 30.0;
    std::vector<geometry::Point2> pts;
    for (const scan::ScanPoint& p : scan::ToPoints(laser->scan, filter)) pts.push_back(p.p);
    r.points.push_back(std::move(pts));
  }
  return r;
}

struct Row {
  double wall_s = 0.0, rtf = 0.0;
  bool times_usable = true;
  std::size_t scans = 0, nodes = 0, components = 0, closures = 0, false_closures = 0;
  double ate_rmse_m = -1.0, ate_max_m = 0.0;
  double cells_ratio = 0.0, local_cells_ratio = 0.0;  // Sharpness, ours over the reference's
  double trans_m = 0.0, rot_deg = 0.0;  // relations
  std::shared_ptr<const graph::GraphData> graph;
};

// Aligned ATE of the trajectory against the reference, pose k with scan k.
void ScoreTrajectory(const std::string& tum, const Reference& ref, Row& row) {
  auto traj = io::ReadTum(tum);
  if (!traj || traj->size() != ref.poses.size() || traj->empty()) return;
  std::vector<geometry::Point2> a, b;
  for (std::size_t k = 0; k < traj->size(); ++k) {
    a.push_back((*traj)[k].pose.translation());
    b.push_back(ref.poses[k].translation());
  }
  const SE2 t = evaluation::AlignPoints(a, b);
  double sum = 0.0;
  row.ate_max_m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double e = (t * a[k] - b[k]).Norm();
    sum += e * e;
    row.ate_max_m = std::max(row.ate_max_m, e);
  }
  row.ate_rmse_m = std::sqrt(sum / static_cast<double>(a.size()));
  std::vector<SE2> ours;
  for (const auto& p : *traj) ours.push_back(p.pose);
  const evaluation::Sharpness mine = evaluation::MapSharpness(ref.points, ours);
  const evaluation::Sharpness theirs = evaluation::MapSharpness(ref.points, ref.poses);
  if (theirs.cells > 0 && theirs.window_cells > 0) {
    row.cells_ratio = static_cast<double>(mine.cells) / static_cast<double>(theirs.cells);
    row.local_cells_ratio =
        static_cast<double>(mine.window_cells) / static_cast<double>(theirs.window_cells);
  }
}

// Loop closures of the graph against the reference's relative poses of their nodes' scans.
// With `list`, each false one is printed (its nodes, their scans, how far it is off).
void ScoreClosures(const graph::GraphData& g, const Reference& ref, bool list, Row& row) {
  g.links().ForEach([&](const graph::Link& l) {
    if (l.kind != graph::LinkKind::kLoopClosure) return;
    const graph::Node* a = g.FindNode(l.from);
    const graph::Node* b = g.FindNode(l.to);
    if (a == nullptr || b == nullptr) return;
    const auto ia = ref.index.find(a->timestamp_s), ib = ref.index.find(b->timestamp_s);
    if (ia == ref.index.end() || ib == ref.index.end()) return;
    ++row.closures;
    const SE2 truth = Between(ref.poses[ia->second], ref.poses[ib->second]);
    const SE2 error = Between(truth, l.from_T_to);
    if (error.translation().Norm() <= 0.3) return;
    ++row.false_closures;
    if (list) {
      std::printf(
          "  false closure %u:%u (scan %zu) -> %u:%u (scan %zu): %.2f m (%.2f, %.2f in the "
          "first node's frame), %.1f deg off; its sigma %.3f, %.3f m, %.2f deg\n",
          a->id.robot.value, a->id.index, ia->second, b->id.robot.value, b->id.index, ib->second,
          error.translation().Norm(), l.from_T_to.x() - truth.x(), l.from_T_to.y() - truth.y(),
          error.theta() * 180.0 / M_PI, std::sqrt(l.covariance(0, 0)),
          std::sqrt(l.covariance(1, 1)), std::sqrt(l.covariance(2, 2)) * 180.0 / M_PI);
    }
  });
}

void ScoreRelations(const std::string& tum, const std::string& relations, Row& row) {
  auto traj = io::ReadTum(tum);
  auto rel = io::ReadRelations(relations);
  if (!traj || !rel) return;
  std::vector<evaluation::TimedPose> t;
  for (const auto& p : *traj) t.push_back({p.timestamp_s, p.pose});
  std::vector<evaluation::PoseRelation> r;
  for (const auto& x : *rel) r.push_back({x.t1_s, x.t2_s, x.t1_T_t2});
  const auto result = evaluation::EvaluateRelations(t, r);
  row.trans_m = result.kummerle.trans_m.mean;
  row.rot_deg = result.kummerle.rot_deg.mean;
}

bool Run(const std::string& log, const std::string& out, const config::SlamConfig& settings, int runs,
         Row& row) {
  std::vector<double> walls;
  station::ReplaySummary s;
  for (int k = 0; k < runs; ++k) {
    std::filesystem::remove_all(out);
    station::ReplayOptions options;
    options.config = settings;
    auto r = station::Replay(log, out, options);
    if (!r) {
      std::fprintf(stderr, "%s: %s\n", log.c_str(), r.error().Message().c_str());
      return false;
    }
    walls.push_back(r->wall_time_s);
    s = *r;
  }
  std::sort(walls.begin(), walls.end());
  row.wall_s = walls[walls.size() / 2];
  row.times_usable = s.times_usable;
  row.rtf = s.times_usable && row.wall_s > 0 ? s.data_duration_s / row.wall_s : 0.0;
  row.scans = s.scans;
  row.nodes = s.nodes;
  row.components = s.components;
  if (s.graph) row.graph = s.graph;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 1;
  std::string out_root = "out/slam_log_benchmark", config_path;
  bool list_false = false;
  std::vector<std::string> logs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--out" && i + 1 < argc) out_root = argv[++i];
    else if (a == "--config" && i + 1 < argc) config_path = argv[++i];
    else if (a == "--list-false") list_false = true;
    else logs.push_back(a);
  }
  config::SlamConfig settings = config::DefaultSlamConfig();
  if (!config_path.empty()) {
    auto c = config::LoadSlamConfig(config_path);
    if (!c) {
      std::fprintf(stderr, "%s\n", c.error().Message().c_str());
      return 2;
    }
    settings = *c;
  }
  std::printf("%-26s %-14s %6s %5s %5s %8s %7s %s\n", "log", "settings", "scans", "nodes",
              "comps", "wall (s)", "x real", "accuracy");
  for (const std::string& spec : logs) {
    const std::size_t colon = spec.find(':');
    const std::string log = spec.substr(0, colon);
    const std::string relations = colon == std::string::npos ? "" : spec.substr(colon + 1);
    const std::string name = std::filesystem::path(log).filename().string();
    if (!std::filesystem::exists(log)) {
      std::printf("%-26s skipped: %s is absent\n", name.c_str(), log.c_str());
      continue;
    }
    std::vector<std::pair<std::string, config::SlamConfig>> variants{{"defaults", settings}};
    if (!relations.empty()) {
      config::SlamConfig no_loops = settings;
      no_loops.close_loops = false;
      variants.insert(variants.begin(), {"no loop closing", no_loops});
    }
    const Reference ref = relations.empty() ? ReadReference(log) : Reference{};
    for (const auto& [label, cfg] : variants) {
      Row row;
      const std::string out = out_root + "/" + name + (label == "defaults" ? "" : "-noloops");
      if (!Run(log, out, cfg, runs, row)) continue;
      char rtf[32] = "-";
      if (row.times_usable) std::snprintf(rtf, sizeof rtf, "%.0f", row.rtf);
      char accuracy[160];
      if (!relations.empty()) {
        ScoreRelations(out + "/trajectory.tum", relations, row);
        std::snprintf(accuracy, sizeof accuracy, "relations %.4f m, %.3f deg (Kummerle)",
                      row.trans_m, row.rot_deg);
      } else {
        ScoreTrajectory(out + "/trajectory.tum", ref, row);
        if (row.graph) ScoreClosures(*row.graph, ref, list_false, row);
        std::snprintf(accuracy, sizeof accuracy,
                      "aligned ATE %.3f m (max %.2f); closures %zu, > 0.3 m off: %zu; "
                      "cells hit / reference's %.3f, per 20 scans %.3f",
                      row.ate_rmse_m, row.ate_max_m, row.closures, row.false_closures,
                      row.cells_ratio, row.local_cells_ratio);
      }
      std::printf("%-26s %-14s %6zu %5zu %5zu %8.2f %7s %s\n", name.c_str(), label.c_str(),
                  row.scans, row.nodes, row.components, row.wall_s, rtf, accuracy);
      std::fflush(stdout);
    }
  }
  return 0;
}
