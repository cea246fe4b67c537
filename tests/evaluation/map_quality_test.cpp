#include "evaluation/map_quality.h"

#include <gtest/gtest.h>

#include "mapping/render.h"
#include "support/synthetic_world.h"

namespace manifold::evaluation {
namespace {

using geometry::Point2;
using geometry::SE2;
using mapping::PosedScan;
using mapping::RenderGrid;
using testing::PillarRoom;

std::vector<PosedScan> Posed(const PillarRoom& w, const SE2& offset = {}) {
  std::vector<PosedScan> out;
  for (std::size_t i = 0; i < w.scans.size(); ++i) out.push_back({offset * w.poses[i], &w.scans[i]});
  return out;
}

// Truth raster of the world: wall cells occupied, free space free, the rest unknown.
grid::OccupancyGrid Truth(const PillarRoom& world) {
  const grid::GridOptions o;
  grid::OccupancyGrid truth = grid::OccupancyGrid::FromBounds({{-5.0, -4.0}, {7.0, 6.0}}, o);
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const Point2 c = truth.CellCenter({x, y});
      if (testing::DistanceToWalls(c, world.walls) <= 0.036) {
        truth.SetLogOdds({x, y}, o.clamp_max);
      } else if (world.InFreeSpace(c, 0.0)) {
        truth.SetLogOdds({x, y}, o.clamp_min);
      }
    }
  }
  return truth;
}

TEST(MapQuality, ARenderedMapCoversTheRoomAndItsWallsAreTrue) {
  const PillarRoom world = testing::MakePillarRoom();
  const auto posed = Posed(world);
  const Point2 start[] = {{-2.0, 1.0}};
  const MapQuality q = CompareMaps(RenderGrid(posed), Truth(world), start, 0.10);
  EXPECT_GT(q.coverage, 0.9);
  EXPECT_GT(q.precision, 0.95);
  EXPECT_GT(q.wall_recall, 0.9);
  EXPECT_GT(q.reachable_free_cells, 30000u);  // 80 m^2 - 1 m^2 at 400 cells per m^2
  EXPECT_LT(q.reachable_free_cells, 31600u);
}

TEST(MapQuality, AShiftedMapLosesPrecisionAndAnEmptyOneScoresZero) {
  const PillarRoom world = testing::MakePillarRoom();
  const grid::OccupancyGrid truth = Truth(world);
  const auto shifted = Posed(world, SE2(0.3, -0.2, 0.0));
  const MapQuality bad = CompareMaps(RenderGrid(shifted), truth, {}, 0.10);
  EXPECT_LT(bad.precision, 0.5);
  const MapQuality none = CompareMaps(grid::OccupancyGrid(), truth, {}, 0.10);
  EXPECT_NEAR(none.coverage, 0.0, 1e-12);
  EXPECT_NEAR(none.precision, 0.0, 1e-12);
  EXPECT_EQ(none.estimate_occupied_cells, 0u);
  EXPECT_GT(none.reachable_free_cells, 30000u);  // no start points: all free space
}

TEST(MapQuality, OnlyFreeSpaceReachableFromTheStartsCounts) {
  grid::GridOptions o;
  o.resolution_m = 0.1;
  grid::OccupancyGrid truth(o, {0.0, 0.0}, 30, 10);  // two rooms split by a wall at x = 1.5 m
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 30; ++x) truth.SetLogOdds({x, y}, x == 15 ? o.clamp_max : o.clamp_min);
  }
  grid::OccupancyGrid estimate(o, {0.0, 0.0}, 30, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) estimate.SetLogOdds({x, y}, o.clamp_min);
  }
  const Point2 left[] = {{0.55, 0.55}};
  const MapQuality q = CompareMaps(estimate, truth, left, 0.10);
  EXPECT_EQ(q.reachable_free_cells, 150u);
  EXPECT_EQ(q.covered_free_cells, 100u);
  EXPECT_NEAR(q.coverage, 100.0 / 150.0, 1e-9);
  EXPECT_EQ(q.visible_wall_cells, 10u);
  EXPECT_EQ(q.visible_walls_found, 0u);
  const Point2 in_wall[] = {{1.55, 0.55}};
  EXPECT_EQ(CompareMaps(estimate, truth, in_wall, 0.10).reachable_free_cells, 0u);
}

TEST(MapQuality, AWallExactlyAtTheToleranceCountsAsWithinIt) {
  // One true wall column at x = 1.025 m; estimated walls 2, 3 and 4 cells (0.10, 0.15, 0.20 m)
  // to its right, 5 cm cells: only the first lies within 0.10 m.
  grid::GridOptions o;
  grid::OccupancyGrid truth(o, {0.0, 0.0}, 60, 10);
  grid::OccupancyGrid estimate(o, {0.0, 0.0}, 60, 10);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 60; ++x) truth.SetLogOdds({x, y}, x == 20 ? o.clamp_max : o.clamp_min);
    for (int x : {22, 23, 24}) estimate.SetLogOdds({x, y}, o.clamp_max);
  }
  const MapQuality q = CompareMaps(estimate, truth, {}, 0.10);
  EXPECT_EQ(q.estimate_occupied_cells, 30u);
  EXPECT_EQ(q.estimate_occupied_near_wall, 10u);
}

}  // namespace
}  // namespace manifold::evaluation
