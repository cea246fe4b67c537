#include "evaluation/scoring.h"

#include <algorithm>
#include <filesystem>

#include "io/map_server.h"
#include "io/tum.h"
#include "config/world_config.h"

namespace manifold::evaluation {

namespace {

std::vector<TimedPose> ToTimed(const std::vector<io::StampedPose>& poses) {
  std::vector<TimedPose> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back({p.timestamp_s, p.pose});
  return out;
}

}  // namespace

Result<std::vector<std::string>> TrajectoryFiles(const std::string& path_text) {
  namespace fs = std::filesystem;
  const fs::path path(path_text);
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return std::vector<std::string>{path.string()};
  if (!fs::is_directory(path, ec)) return Error{"no such file or folder", path.string()};
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".tum") {
      files.push_back(entry.path().string());
    }
  }
  if (ec) return Error{"cannot list the folder: " + ec.message(), path.string()};
  if (files.empty() && fs::is_directory(path / "trajectories", ec)) {
    return TrajectoryFiles((path / "trajectories").string());
  }
  if (files.empty()) return Error{"no .tum files in the folder", path.string()};
  std::sort(files.begin(), files.end());
  return files;
}

Result<RobotScore> ScoreTrajectory(const std::string& file, const std::string& truth_dir,
                                   double max_time_diff_s, bool align) {
  namespace fs = std::filesystem;
  RobotScore r;
  r.name = fs::path(file).stem().string();
  const fs::path truth_file = fs::path(truth_dir) / fs::path(file).filename();
  std::error_code ec;
  if (!fs::exists(truth_file, ec)) return r;
  auto est = io::ReadTum(file);
  if (!est) return Error{"cannot read trajectory: " + est.error().what, est.error().where};
  auto ref = io::ReadTum(truth_file.string());
  if (!ref) return Error{"cannot read truth: " + ref.error().what, ref.error().where};
  r.has_truth = true;
  r.truth_poses = ref->size();
  const auto estimate = ToTimed(*est), reference = ToTimed(*ref);
  r.agreement = ComparePoses(estimate, reference, {max_time_diff_s, false});
  if (align) r.aligned = ComparePoses(estimate, reference, {max_time_diff_s, true});
  return r;
}

Result<MapQuality> ScoreMap(const std::string& map_yaml, const std::string& world_yaml,
                                     double wall_tolerance_m) {
  auto world = config::LoadWorld(world_yaml);
  if (!world) return Error{"cannot read world: " + world.error().what, world.error().where};
  auto truth = io::ReadMapServer(world_yaml);
  if (!truth) return Error{"cannot read world map: " + truth.error().what, truth.error().where};
  auto map = io::ReadMapServer(map_yaml);
  if (!map) return Error{"cannot read map: " + map.error().what, map.error().where};
  std::vector<geometry::Point2> starts;
  for (const auto& s : world->start_poses) starts.push_back(s.pose.translation());
  return CompareMaps(map->grid, truth->grid, starts, wall_tolerance_m);
}

Result<MissionScore> ScoreMission(const std::string& out_dir, const std::string& world_yaml,
                                  const std::string& truth_dir, double wall_tolerance_m) {
  MissionScore score;
  auto map = ScoreMap(out_dir + "/map.yaml", world_yaml, wall_tolerance_m);
  if (!map) return map.error();
  score.map = *map;

  auto files = TrajectoryFiles(out_dir + "/trajectories");
  if (!files) return files.error();
  for (const auto& f : *files) {
    auto r = ScoreTrajectory(f, truth_dir);
    if (!r) return r.error();
    if (r->has_truth) score.worst_rmse_m = std::max(score.worst_rmse_m, r->agreement.ate_rmse_m);
    score.robots.push_back(std::move(*r));
  }
  return score;
}

}  // namespace manifold::evaluation
