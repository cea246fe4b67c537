#include "io/mission_folder.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include "io/landmarks_csv.h"
#include "io/map_server.h"
#include "io/tum.h"

namespace manifold::io {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> TrajectoryFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "trajectories", ec)) {
    if (e.path().extension() == ".tum") files.push_back(e.path());
  }
  if (files.empty() && fs::exists(dir / "trajectory.tum")) files.push_back(dir / "trajectory.tum");
  std::sort(files.begin(), files.end());
  return files;
}

Status ReadPaths(const fs::path& dir, MissionFolder& out) {
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const fs::path& f : TrajectoryFiles(dir)) {
    auto poses = ReadTum(f.string());
    if (!poses) return poses.error();
    mapping::RobotPath path{f.stem().string(), {}};
    for (const StampedPose& p : *poses) {
      path.poses.push_back({p.timestamp_s, p.pose});
      out.victim_sensor_poses.push_back(p.pose);
      t0 = std::min(t0, p.timestamp_s);
      t1 = std::max(t1, p.timestamp_s);
    }
    out.report.paths.push_back(std::move(path));
  }
  out.report.info.mission_time_s = t1 >= t0 ? t1 - t0 : 0.0;
  return OkStatus();
}

}  // namespace

Result<MissionFolder> ReadMissionFolder(const std::string& dir, const std::string& victim_method) {
  const fs::path d(dir);
  auto map = ReadMapServer((d / "map.yaml").string());
  if (!map) return map.error();
  MissionFolder out{std::move(map->grid), {}, {}};
  out.report.info.mission =
      d.filename().empty() ? d.parent_path().filename().string() : d.filename().string();
  if (Status s = ReadPaths(d, out); !s) return s.error();
  if (fs::exists(d / "landmarks.csv")) {
    auto rows = ReadLandmarksCsv((d / "landmarks.csv").string());
    if (!rows) return rows.error();
    for (const LandmarkRow& r : *rows) {
      if (r.type == "victim") {
        out.report.victims.push_back({r.id, "", "", victim_method, r.world_p, {}});
      } else {
        out.report.tags.push_back({r.id, r.world_p, 0, "", std::nullopt, std::nullopt});
      }
    }
  }
  return out;
}

}  // namespace manifold::io
