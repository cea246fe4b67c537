// Replanning cost on a 40 x 30 m office-sized map at 0.05 m (800 x 600 cells), half explored.
#include <benchmark/benchmark.h>

#include <cmath>

#include "exploration/cost_grid.h"
#include "exploration/explorer.h"
#include "exploration/frontier.h"
#include "exploration/planner.h"
#include "test_world.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;

// Rooms of 5 x 5 m with 1 m doors in a 40 x 30 m floor; x > 25 m unknown.
grid::OccupancyGrid Office() {
  return testing::MakeGrid({0.0, 0.0}, 40.0, 30.0, [](Point2 p) {
    if (p.x > 25.0) return grid::CellState::kUnknown;
    const double fx = std::fmod(p.x, 5.0), fy = std::fmod(p.y, 5.0);
    const bool wall_x = fx < 0.1 && std::abs(fy - 2.5) > 0.5;
    const bool wall_y = fy < 0.1 && std::abs(fx - 2.5) > 0.5;
    return wall_x || wall_y ? grid::CellState::kOccupied : grid::CellState::kFree;
  });
}

void BM_BuildCostGrid(benchmark::State& state) {
  const auto map = Office();
  for (auto _ : state) benchmark::DoNotOptimize(CostGrid::Build(map));
}
BENCHMARK(BM_BuildCostGrid)->Unit(benchmark::kMillisecond);

void BM_FindFrontiers(benchmark::State& state) {
  const auto cost = CostGrid::Build(Office());
  for (auto _ : state) benchmark::DoNotOptimize(FindFrontiers(cost));
}
BENCHMARK(BM_FindFrontiers)->Unit(benchmark::kMillisecond);

void BM_Dijkstra(benchmark::State& state) {
  const auto cost = CostGrid::Build(Office());
  for (auto _ : state) benchmark::DoNotOptimize(CostMap::Compute(cost, {2.5, 2.5}));
}
BENCHMARK(BM_Dijkstra)->Unit(benchmark::kMillisecond);

void BM_AStarAcross(benchmark::State& state) {
  const auto cost = CostGrid::Build(Office());
  for (auto _ : state) benchmark::DoNotOptimize(PlanPath(cost, {2.5, 2.5}, {22.5, 27.5}));
}
BENCHMARK(BM_AStarAcross)->Unit(benchmark::kMillisecond);

// A whole team replan (cost grid, frontiers, one Dijkstra per robot, assignment, paths) for
// state.range(0) robots: every update is a replan because time jumps past the period.
void BM_TeamReplan(benchmark::State& state) {
  const auto map = Office();
  const std::size_t robots = static_cast<std::size_t>(state.range(0));
  std::vector<geometry::SE2> poses;
  for (std::size_t r = 0; r < robots; ++r) poses.emplace_back(2.5 + 5.0 * r, 2.5, 0.0);
  const std::vector<const scan::LaserScan*> scans(robots, nullptr);
  ExplorationPlanner planner(robots);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(planner.Update(map, poses, scans, t));
    t += 10.0;
  }
  state.counters["replans"] = planner.replans();
}
// One control step with obstacle avoidance against a 181-beam scan of a 1.6 m corridor with a
// box ahead, so that the arc search runs.
void BM_FollowerUpdateAvoiding(benchmark::State& state) {
  testing::World world;
  world.segments.push_back({{-5.0, -0.8}, {20.0, -0.8}});
  world.segments.push_back({{-5.0, 0.8}, {20.0, 0.8}});
  world.AddBox(0.9, -0.1, 1.1, 0.3);
  const geometry::SE2 pose(0.0, 0.0, 0.0);
  const auto scan = testing::SimulateScan(world, pose);
  PathFollower follower;
  follower.SetPath({{0.0, 0.0}, {10.0, 0.0}});
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(follower.Update(pose, &scan, t));
    t += 0.001;  // never long enough to look stuck
  }
}
BENCHMARK(BM_FollowerUpdateAvoiding)->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_TeamReplan)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace manifold::exploration

BENCHMARK_MAIN();
