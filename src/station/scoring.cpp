#include "station/scoring.h"

#include <algorithm>
#include <filesystem>

#include "io/map_server.h"
#include "io/tum.h"
#include "io/world_file.h"

namespace manifold::station {

namespace {

std::vector<slam::TimedPose> ToTimed(const std::vector<io::StampedPose>& poses) {
  std::vector<slam::TimedPose> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back({p.timestamp_s, p.pose});
  return out;
}

}  // namespace

Result<MissionScore> ScoreMission(const std::string& out_dir, const std::string& world_yaml,
                                  const std::string& truth_dir, double wall_tolerance_m) {
  auto world = io::LoadWorld(world_yaml);
  if (!world) return world.error();
  auto truth_map = io::ReadMapServer(world_yaml);
  if (!truth_map) return truth_map.error();
  auto map = io::ReadMapServer(out_dir + "/map.yaml");
  if (!map) return map.error();
  std::vector<geometry::Point2> starts;
  for (const auto& s : world->start_poses) starts.push_back(s.pose.translation());
  MissionScore score;
  score.map = mapping::Compare(map->grid, truth_map->grid, starts, wall_tolerance_m);

  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(out_dir) / "trajectories", ec)) {
    if (e.path().extension() == ".tum") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    RobotScore r;
    r.name = f.stem().string();
    auto est = io::ReadTum(f.string());
    if (!est) return est.error();
    const fs::path truth_file = fs::path(truth_dir) / f.filename();
    if (fs::exists(truth_file)) {
      auto ref = io::ReadTum(truth_file.string());
      if (!ref) return ref.error();
      r.has_truth = true;
      r.agreement = slam::ComparePoses(ToTimed(*est), ToTimed(*ref), {0.05, false});
      score.worst_rmse_m = std::max(score.worst_rmse_m, r.agreement.ate_rmse_m);
    }
    score.robots.push_back(r);
  }
  return score;
}

}  // namespace manifold::station
