#include "mapping/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "../grid/synthetic_world.h"
#include "mapping/map_image.h"
#include "mapping/map_quality.h"

namespace manifold::mapping {
namespace {

using geometry::Point2;
using geometry::SE2;

// A 10 m x 8 m room with a 1 m square pillar, and a loop of poses around the pillar.
struct World {
  std::vector<testing::Segment> walls;
  std::vector<SE2> poses;
  std::vector<scan::LaserScan> scans;

  bool InFreeSpace(Point2 p, double clearance) const {
    const bool in_room = p.x > -4.0 && p.x < 6.0 && p.y > -3.0 && p.y < 5.0;
    const bool in_pillar = p.x > 1.0 && p.x < 2.0 && p.y > 0.5 && p.y < 1.5;
    return in_room && !in_pillar && testing::DistanceToWalls(p, walls) > clearance;
  }
  std::vector<PosedScan> Posed(const SE2& offset = {}) const {
    std::vector<PosedScan> out;
    for (std::size_t i = 0; i < scans.size(); ++i) out.push_back({offset * poses[i], &scans[i]});
    return out;
  }
};

World MakeWorld() {
  World w;
  w.walls = testing::Rectangle(-4.0, -3.0, 6.0, 5.0);
  for (const auto& s : testing::Rectangle(1.0, 0.5, 2.0, 1.5)) w.walls.push_back(s);
  for (int i = 0; i < 40; ++i) {  // an ellipse around the pillar, heading along it
    const double a = 2 * std::numbers::pi * i / 40;
    w.poses.emplace_back(1.5 + 3.5 * std::cos(a), 1.0 + 2.5 * std::sin(a),
                         a + std::numbers::pi / 2);
    w.scans.push_back(testing::SimulateScan(w.walls, w.poses.back(), 361, std::numbers::pi, 20.0,
                                            SE2(0.1, 0.0, 0.0)));
  }
  return w;
}

TEST(RenderGrid, OccupiedCellsLieOnTheTrueWallsAndTheInteriorIsFree) {
  const World world = MakeWorld();
  const auto posed = world.Posed();
  const grid::OccupancyGrid grid = RenderGrid(posed);
  int occupied = 0, near_wall = 0, interior = 0, interior_free = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Point2 c = grid.CellCenter({x, y});
      if (grid.State({x, y}) == grid::CellState::kOccupied) {
        ++occupied;
        near_wall += testing::DistanceToWalls(c, world.walls) <= 0.10 ? 1 : 0;
      }
      if (world.InFreeSpace(c, 0.15)) {
        ++interior;
        interior_free += grid.State({x, y}) == grid::CellState::kFree ? 1 : 0;
      }
    }
  }
  EXPECT_GT(occupied, 600);  // 36 m + 4 m of wall at 5 cm
  EXPECT_GE(near_wall, 0.95 * occupied);
  EXPECT_GE(interior_free, 0.95 * interior);
  const grid::Bounds b = grid.WorldBounds();
  EXPECT_LE(b.min.x, -4.0);
  EXPECT_LE(b.min.y, -3.0);
  EXPECT_GE(b.max.x, 6.0);
  EXPECT_GE(b.max.y, 5.0);
  EXPECT_FALSE(grid.growable());
  if (const char* dir = std::getenv("MANIFOLD_RENDER_DIR")) {  // for a person to look at
    Annotations a;
    a.trajectories.push_back({"robot1", {}});
    for (const auto& p : world.poses) a.trajectories[0].points_world.push_back(p.translation());
    a.landmarks.push_back({LandmarkKind::kVictim, "victim1", {-3.0, 4.0}});
    a.landmarks.push_back({LandmarkKind::kRfidTag, "3", {5.0, -2.0}});
    a.title = "synthetic room";
    cv::imwrite(std::string(dir) + "/room.png", RenderAnnotated(grid, a));
    cv::imwrite(std::string(dir) + "/room_trinary.png", ToTrinaryImage(grid));
  }
}

TEST(RenderGrid, BoundsHoldEveryBeamEndAndSkipNullScans) {
  const World world = MakeWorld();
  auto posed = world.Posed();
  posed.push_back({SE2(50.0, 50.0, 0.0), nullptr});
  const grid::GridOptions options;
  const grid::Bounds b = ScansBounds(std::span(posed).first(posed.size() - 1), options, 0.5);
  EXPECT_NEAR(b.min.x, -4.5, 0.01);
  EXPECT_NEAR(b.max.y, 5.5, 0.01);
  const grid::OccupancyGrid grid = RenderGrid(posed, options, 0.5);
  EXPECT_GE(grid.WorldBounds().max.x, 50.0);  // the null scan's pose is still inside
  EXPECT_EQ(grid.StateAt({50.0, 50.0}), grid::CellState::kUnknown);
  EXPECT_TRUE(RenderGrid({}).WorldBounds().max.x > RenderGrid({}).WorldBounds().min.x);
}

// Truth raster of the world: wall cells occupied, free space free, the rest unknown.
grid::OccupancyGrid Truth(const World& world) {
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
  const World world = MakeWorld();
  const auto posed = world.Posed();
  const Point2 start[] = {{-2.0, 1.0}};
  const MapQuality q = Compare(RenderGrid(posed), Truth(world), start, 0.10);
  EXPECT_GT(q.coverage, 0.9);
  EXPECT_GT(q.precision, 0.95);
  EXPECT_GT(q.wall_recall, 0.9);
  EXPECT_GT(q.reachable_free_cells, 30000u);  // 80 m^2 - 1 m^2 at 400 cells per m^2
  EXPECT_LT(q.reachable_free_cells, 31600u);
}

TEST(MapQuality, AShiftedMapLosesPrecisionAndAnEmptyOneScoresZero) {
  const World world = MakeWorld();
  const grid::OccupancyGrid truth = Truth(world);
  const auto shifted = world.Posed(SE2(0.3, -0.2, 0.0));
  const MapQuality bad = Compare(RenderGrid(shifted), truth, {}, 0.10);
  EXPECT_LT(bad.precision, 0.5);
  const MapQuality none = Compare(grid::OccupancyGrid(), truth, {}, 0.10);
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
  const MapQuality q = Compare(estimate, truth, left, 0.10);
  EXPECT_EQ(q.reachable_free_cells, 150u);
  EXPECT_EQ(q.covered_free_cells, 100u);
  EXPECT_NEAR(q.coverage, 100.0 / 150.0, 1e-9);
  EXPECT_EQ(q.visible_wall_cells, 10u);
  EXPECT_EQ(q.visible_walls_found, 0u);
  const Point2 in_wall[] = {{1.55, 0.55}};
  EXPECT_EQ(Compare(estimate, truth, in_wall, 0.10).reachable_free_cells, 0u);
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
  const MapQuality q = Compare(estimate, truth, {}, 0.10);
  EXPECT_EQ(q.estimate_occupied_cells, 30u);
  EXPECT_EQ(q.estimate_occupied_near_wall, 10u);
}

}  // namespace
}  // namespace manifold::mapping
