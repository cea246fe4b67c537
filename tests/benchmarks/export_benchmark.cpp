// Speed and memory of the judges' export (issue 14: a 300 s office mission in <= 2 s and
// <= 500 MB). A program, not a test: it reads a mission's output folder (map.yaml, trajectories,
// landmarks.csv; io/mission_folder.h), writes the whole bundle (io/report_bundle.h) into OUT,
// and prints the time of each step (the median of the repeats) and the process's peak memory.
// scripts/export_bench.sh makes the folder with `manifold demo` and runs this on it.
//
//   export_benchmark MISSION_DIR OUT_DIR [REPEATS=5]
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

#include "io/geotiff.h"
#include "io/image_file.h"
#include "io/mission_folder.h"
#include "io/report_bundle.h"
#include "mapping/annotated_map.h"
#include "mapping/cleared_area.h"
#include "mapping/jury_layer.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace manifold;

double MedianMs(int repeats, const std::function<void()>& fn) {
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    fn();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

double PeakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s MISSION_DIR OUT_DIR [REPEATS=5]\n", argv[0]);
    return 2;
  }
  const std::string in_dir = argv[1], out_dir = argv[2];
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const io::BundleOptions options;
  std::vector<std::pair<std::string, double>> rows;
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
  rows.push_back({"read folder", MedianMs(repeats, [&] { (void)io::ReadMissionFolder(in_dir); })});
  const auto& grid = folder->grid;
  mapping::ClearedArea cleared;
  rows.push_back({"cleared area", MedianMs(repeats, [&] {
                    cleared = mapping::ComputeClearedArea(grid, options.victim_sensor,
                                                          folder->victim_sensor_poses);
                  })});
  const mapping::RasterFrame frame = mapping::FrameOverGrid(grid, options.pixels_per_m);
  cv::Mat jury, annotated;
  rows.push_back({"jury layer", MedianMs(repeats, [&] {
                    jury = mapping::RenderJuryLayer(grid, cleared.cells, frame);
                  })});
  rows.push_back({"trinary map", MedianMs(repeats, [&] {
                    (void)mapping::RenderTrinaryMap(grid, frame);
                  })});
  rows.push_back({"annotated map", MedianMs(repeats, [&] {
                    mapping::RenderAnnotatedMap(grid, cleared.cells, folder->report, annotated);
                  })});
  rows.push_back({"encode jury.tif", MedianMs(repeats, [&] {
                    (void)io::EncodeGeoTiff(jury, {frame.top_left_world, frame.pixel_size_m, 0});
                  })});
  rows.push_back({"encode annotated.png", MedianMs(repeats, [&] {
                    (void)io::EncodePng(annotated);
                  })});
  Result<io::ReportSummary> summary = Error{"not run", ""};
  rows.push_back({"whole bundle", MedianMs(repeats, [&] {
                    summary = io::WriteReportBundle(out_dir, grid, folder->report,
                                                    folder->victim_sensor_poses, options);
                  })});
  if (!summary) {
    std::fprintf(stderr, "%s\n", summary.error().Message().c_str());
    return 1;
  }
  std::printf("mission %s: grid %d x %d cells at %.3f m, %zu paths, %zu sensor poses, "
              "%zu victims, %zu tags; raster %d x %d px\n",
              in_dir.c_str(), grid.width(), grid.height(), grid.resolution_m(),
              folder->report.paths.size(), folder->victim_sensor_poses.size(),
              folder->report.victims.size(), folder->report.tags.size(), frame.width_px,
              frame.height_px);
  std::printf("%-24s %12s\n", "step", "median ms");
  for (const auto& [name, ms] : rows) std::printf("%-24s %12.1f\n", name.c_str(), ms);
  std::printf("explored %.1f m^2, cleared %.1f m^2, %zu victims after merging, %zu files\n",
              summary->explored_m2, summary->cleared_m2, summary->victims_found,
              summary->files.size());
  std::printf("peak memory (max RSS) %.1f MB\n", PeakRssMb());
  return 0;
}
