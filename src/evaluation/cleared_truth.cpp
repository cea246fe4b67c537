#include "evaluation/cleared_truth.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "config/world_config.h"
#include "io/map_server.h"
#include "io/tum.h"
#include "mapping/cleared_area.h"
#include "sim/sim_options.h"

namespace manifold::evaluation {
namespace {

namespace fs = std::filesystem;

// Every true victim-sensor pose of the truth folder (all robots).
Result<std::vector<geometry::SE2>> TruePoses(const std::string& truth_dir) {
  std::vector<geometry::SE2> poses;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(truth_dir) / "victim_sensor", ec)) {
    if (e.path().extension() != ".tum") continue;
    auto tum = io::ReadTum(e.path().string());
    if (!tum) return tum.error();
    for (const auto& p : *tum) poses.push_back(p.pose);
  }
  if (poses.empty()) {
    return Error{"no victim-sensor poses (victim_sensor/<robot>.tum) in the truth", truth_dir};
  }
  return poses;
}

bool InView(const sim::World& world, const geometry::SE2& pose, geometry::Point2 target,
            double range_m, double fov_rad) {
  const geometry::Point2 rel = pose.Inverse() * target;
  if (rel.SquaredNorm() > range_m * range_m) return false;
  if (std::abs(std::atan2(rel.y, rel.x)) > 0.5 * fov_rad) return false;
  return world.LineOfSight(pose.translation(), target);
}

}  // namespace

MarkedCells ClearedOfJury(const io::GeoRaster& jury) {
  grid::GridOptions o;
  o.resolution_m = jury.ref.pixel_size_m;
  const int w = jury.image.cols, h = jury.image.rows;
  const geometry::Point2 origin{jury.ref.top_left_world.x,
                                jury.ref.top_left_world.y - h * jury.ref.pixel_size_m};
  MarkedCells out{grid::OccupancyGrid(o, origin, w, h), {}};
  out.cells.assign(static_cast<std::size_t>(w) * h, 0);
  if (jury.image.type() != CV_8UC3) return out;
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const cv::Vec3b px = jury.image.at<cv::Vec3b>(r, c);  // BGR
      out.cells[out.grid.Linear({c, h - 1 - r})] = px == cv::Vec3b(0, 255, 0) ? 1 : 0;
    }
  }
  return out;
}

Result<ClearedTruth> LoadClearedTruth(const std::string& world_yaml, const std::string& truth_dir) {
  sim::SimOptions sim_options;
  auto world = config::LoadWorld(world_yaml, &sim_options);
  if (!world) return world.error();
  auto map = io::ReadMapServer(world_yaml);
  if (!map) return map.error();
  auto poses = TruePoses(truth_dir);
  if (!poses) return poses.error();
  // The simulator's victim sensors sit at the robot's centre: its VictRFID's view, or its
  // VictSensor's when only that one runs.
  mapping::VictimSensorView view;
  const bool parts = !sim_options.victim.enabled && sim_options.victim_parts.enabled;
  view.range_m = parts ? sim_options.victim_parts.range_m : sim_options.victim.range_m;
  view.fov_rad = parts ? sim_options.victim_parts.fov_rad : sim_options.victim.fov_rad;
  mapping::ClearedArea in_view = mapping::ComputeClearedArea(map->grid, view, *poses);
  ClearedTruth t{{std::move(map->grid), std::move(in_view.cells)},
                 poses->size(),
                 {},
                 view.range_m,
                 view.fov_rad};
  for (const sim::Victim& v : world->victims) {
    const bool seen = std::any_of(poses->begin(), poses->end(), [&](const geometry::SE2& p) {
      return InView(*world, p, v.position, view.range_m, view.fov_rad);
    });
    if (seen) t.victims_in_view.push_back(v.id);
  }
  std::sort(t.victims_in_view.begin(), t.victims_in_view.end());
  return t;
}

Result<ClearedScore> ScoreJuryLayer(const std::string& jury_tif, const ClearedTruth& truth) {
  auto jury = io::ReadGeoRaster(jury_tif);
  if (!jury) return jury.error();
  if (jury->image.type() != CV_8UC3) return Error{"a jury layer is an RGB image", jury_tif};
  const MarkedCells marked = ClearedOfJury(*jury);
  return ScoreCleared(marked.grid, marked.cells, truth.in_view.grid, truth.in_view.cells);
}

}  // namespace manifold::evaluation
