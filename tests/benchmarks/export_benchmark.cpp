// Speed and memory of the judges' export (issue 14: a 300 s office mission in <= 2 s and
// <= 500 MB). A program, not a test: it reads a mission's output folder (map.yaml, trajectories,
// landmarks.csv; io/mission_folder.h), writes the whole bundle (station/report_export.h) into OUT,
// and prints the time of each step (the median of the repeats) and the process's peak memory.
// With WORLD_YAML (the world the mission ran in) and MISSION_DIR/truth (the simulator's truth,
// as `manifold demo` writes it), it also scores the victims and tags (evaluation/landmark_score.h)
// and the cleared layer: the same computation on the true map from the true poses is taken as
// what was truly in view (evaluation/cleared_score.h).
// scripts/export_bench.sh makes the folder with `manifold demo` and runs this on it.
//
//   export_benchmark MISSION_DIR OUT_DIR [REPEATS=5] [WORLD_YAML]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "evaluation/cleared_score.h"
#include "evaluation/landmark_score.h"
#include "io/geotiff.h"
#include "io/image_file.h"
#include "io/landmarks_csv.h"
#include "io/map_server.h"
#include "io/mission_folder.h"
#include "io/tum.h"
#include "mapping/annotated_map.h"
#include "mapping/cleared_area.h"
#include "mapping/jury_layer.h"
#include "station/report_export.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace manifold;

struct Timing {
  double wall_ms = 0.0;  // median over the repeats
  double cpu_ms = 0.0;   // process CPU time, median (less sensitive to a busy machine)
};

Timing Median(int repeats, const std::function<void()>& fn) {
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    fn();
    cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The score against the truth, when there is one.
int ScoreAgainstTruth(const std::string& in_dir, const std::string& world_yaml,
                      const io::MissionFolder& folder, const mapping::ClearedArea& cleared,
                      const station::BundleOptions& options) {
  auto landmarks =
      evaluation::ScoreLandmarkFiles(in_dir + "/landmarks.csv", in_dir + "/truth/landmarks.csv");
  if (!landmarks) {
    std::fprintf(stderr, "%s\n", landmarks.error().Message().c_str());
    return 1;
  }
  std::printf("landmarks against the truth (victims paired by position within 2 m):\n%s",
              evaluation::FormatLandmarkScore(*landmarks).c_str());
  auto world = io::ReadMapServer(world_yaml);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().Message().c_str());
    return 1;
  }
  std::vector<geometry::SE2> true_poses;
  for (const auto& path : folder.report.paths) {
    auto tum = io::ReadTum(in_dir + "/truth/" + path.name + ".tum");
    if (!tum) continue;
    for (const auto& p : *tum) true_poses.push_back(p.pose);
  }
  const mapping::ClearedArea truth = mapping::ComputeClearedArea(
      world->grid, options.default_victim_sensor, true_poses, options.cleared);
  const auto s = evaluation::ScoreCleared(folder.grid, cleared.cells, world->grid, truth.cells);
  std::printf(
      "cleared layer: marked %.1f m^2, truly in view %.1f m^2 (%zu true poses); "
      "precision %.4f, recall %.4f\n",
      s.estimate_m2, s.truth_m2, true_poses.size(), s.precision, s.recall);
  // A missed victim that stood in a truly viewed cell was in the sensor's range and view.
  auto truth_rows = io::ReadLandmarksCsv(in_dir + "/truth/landmarks.csv");
  if (!truth_rows) return 1;
  int missed_in_view = 0;
  for (const LandmarkId& id : landmarks->victims.missed_ids) {
    for (const auto& r : *truth_rows) {
      const grid::CellIndex c = world->grid.WorldToCell(r.world_p);
      if (r.type != "victim" || r.id != id.id || !world->grid.Contains(c)) continue;
      const bool seen = truth.cells[world->grid.Linear(c)] != 0;
      missed_in_view += seen;
      std::printf("missed victim %lld at (%.2f, %.2f): %s\n", static_cast<long long>(id.id),
                  r.world_p.x, r.world_p.y, seen ? "IN VIEW of a true pose" : "never in view");
    }
  }
  std::printf("missed victims that were in view: %d\n", missed_in_view);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MISSION_DIR OUT_DIR [REPEATS=5]\n", argv[0]);
    return 2;
  }
  const std::string in_dir = argv[1], out_dir = argv[2];
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const station::BundleOptions options;
  std::vector<std::pair<std::string, Timing>> rows;
  auto folder = io::ReadMissionFolder(in_dir);
  if (!folder) {
    std::fprintf(stderr, "%s\n", folder.error().Message().c_str());
    return 1;
  }
  {
    const std::time_t now = std::time(nullptr);
    char when[64];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    folder->report.info.date_time = when;
  }
  rows.push_back({"read folder", Median(repeats, [&] { (void)io::ReadMissionFolder(in_dir); })});
  const auto& grid = folder->grid;
  mapping::ClearedArea cleared;
  rows.push_back({"cleared area", Median(repeats, [&] {
                    cleared = mapping::ComputeClearedArea(grid, options.default_victim_sensor,
                                                          folder->victim_sensor_poses);
                  })});
  const mapping::RasterFrame frame = mapping::FrameOverGrid(grid, options.pixels_per_m);
  cv::Mat jury, annotated;
  rows.push_back({"jury layer", Median(repeats, [&] {
                    jury = mapping::RenderJuryLayer(grid, cleared.cells, frame);
                  })});
  rows.push_back(
      {"trinary map", Median(repeats, [&] { (void)mapping::RenderTrinaryMap(grid, frame); })});
  rows.push_back({"annotated map", Median(repeats, [&] {
                    mapping::RenderAnnotatedMap(grid, cleared.cells, folder->report, annotated);
                  })});
  rows.push_back({"encode jury.tif", Median(repeats, [&] {
                    (void)io::EncodeGeoTiff(jury, {frame.top_left_world, frame.pixel_size_m, 0});
                  })});
  rows.push_back(
      {"encode annotated.png", Median(repeats, [&] { (void)io::EncodePng(annotated); })});
  Result<io::ReportSummary> summary = Error{"not run", ""};
  const std::vector<station::VictimSensorSweep> sweeps = {
      {options.default_victim_sensor, folder->victim_sensor_poses}};
  rows.push_back({"whole bundle", Median(repeats, [&] {
                    summary =
                        station::WriteReportBundle(out_dir, grid, folder->report, sweeps, options);
                  })});
  if (!summary) {
    std::fprintf(stderr, "%s\n", summary.error().Message().c_str());
    return 1;
  }
  std::printf(
      "mission %s: grid %d x %d cells at %.3f m, %zu paths, %zu sensor poses, "
      "%zu victims, %zu tags; raster %d x %d px\n",
      in_dir.c_str(), grid.width(), grid.height(), grid.resolution_m(), folder->report.paths.size(),
      folder->victim_sensor_poses.size(), folder->report.victims.size(), folder->report.tags.size(),
      frame.width_px, frame.height_px);
  std::printf("%-24s %14s %14s\n", "step", "wall ms (med)", "cpu ms (med)");
  for (const auto& [name, t] : rows) {
    std::printf("%-24s %14.1f %14.1f\n", name.c_str(), t.wall_ms, t.cpu_ms);
  }
  std::printf("explored %.1f m^2, cleared %.1f m^2, %zu victims after merging, %zu files\n",
              summary->explored_m2, summary->cleared_m2, summary->victims_found,
              summary->files.size());
  std::printf("peak memory (max RSS) %.1f MB\n", PeakRssMb());
  if (argc > 4) return ScoreAgainstTruth(in_dir, argv[4], *folder, cleared, options);
  return 0;
}
