// Rendering speed: a synthetic office (40 m x 30 m, inner walls) scanned from 2000 poses
// with 361 beams over 180 degrees, as in the MIT CSAIL log (1988 scans of 361 beams).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <random>

#include "support/synthetic_world.h"
#include "grid/ray_insertion.h"
#include "mapping/map_image.h"
#include "mapping/render.h"

namespace manifold::mapping {
namespace {

struct Office {
  std::vector<scan::LaserScan> scans;
  std::vector<PosedScan> posed;
};

const Office& TheOffice() {
  static const Office office = [] {
    Office o;
    auto walls = testing::Rectangle(0.0, 0.0, 40.0, 30.0);
    for (double x = 8.0; x < 40.0; x += 8.0) {  // inner walls with doors
      walls.push_back({{x, 0.0}, {x, 13.0}});
      walls.push_back({{x, 17.0}, {x, 30.0}});
    }
    std::vector<geometry::SE2> poses;
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.3);
    for (int i = 0; i < 2000; ++i) {  // back and forth along the corridor y = 15
      const double s = 38.0 * (0.5 - 0.5 * std::cos(2 * std::numbers::pi * i / 1000.0));
      const double heading = (i % 1000) < 500 ? 0.0 : std::numbers::pi;
      poses.emplace_back(1.0 + s, 15.0 + noise(rng), heading + 0.3 * noise(rng));
    }
    o.scans.reserve(poses.size());
    for (const auto& p : poses) o.scans.push_back(testing::SimulateScan(walls, p));
    for (std::size_t i = 0; i < poses.size(); ++i) o.posed.push_back({poses[i], &o.scans[i]});
    return o;
  }();
  return office;
}

void BM_RenderGrid2000Scans(benchmark::State& state) {
  const Office& office = TheOffice();
  for (auto _ : state) {
    grid::OccupancyGrid g = RenderGrid(office.posed);
    benchmark::DoNotOptimize(g.cells().data());
  }
  state.counters["scans"] = static_cast<double>(office.posed.size());
  state.counters["per_scan"] = benchmark::Counter(
      static_cast<double>(office.posed.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RenderGrid2000Scans)->Unit(benchmark::kMillisecond);

void BM_InsertScan(benchmark::State& state) {
  const Office& office = TheOffice();
  grid::OccupancyGrid g = RenderGrid(office.posed);
  std::size_t i = 0;
  for (auto _ : state) {
    const PosedScan& p = office.posed[i++ % office.posed.size()];
    benchmark::DoNotOptimize(grid::InsertScan(g, *p.scan, p.world_T_robot).ok());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_InsertScan)->Unit(benchmark::kMicrosecond);

void BM_RenderAnnotated(benchmark::State& state) {
  const Office& office = TheOffice();
  const grid::OccupancyGrid g = RenderGrid(office.posed);
  Annotations a;
  a.trajectories.push_back({"robot1", {}});
  for (const auto& p : office.posed)
    a.trajectories[0].points_world.push_back(p.world_T_robot.translation());
  for (auto _ : state) {
    cv::Mat img = RenderAnnotated(g, a);
    benchmark::DoNotOptimize(img.data);
  }
}
BENCHMARK(BM_RenderAnnotated)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace manifold::mapping

BENCHMARK_MAIN();
