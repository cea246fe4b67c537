#include "mapping/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "support/synthetic_world.h"
#include "mapping/map_image.h"

namespace manifold::mapping {
namespace {

using geometry::Point2;
using geometry::SE2;

using testing::PillarRoom;

std::vector<PosedScan> Posed(const PillarRoom& w) {
  std::vector<PosedScan> out;
  for (std::size_t i = 0; i < w.scans.size(); ++i) out.push_back({w.poses[i], &w.scans[i]});
  return out;
}

TEST(RenderGrid, OccupiedCellsLieOnTheTrueWallsAndTheInteriorIsFree) {
  const PillarRoom world = testing::MakePillarRoom();
  const auto posed = Posed(world);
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
  const PillarRoom world = testing::MakePillarRoom();
  auto posed = Posed(world);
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

TEST(RenderGrid, ALargeMapDoublesItsResolutionUntilItFits) {
  const grid::Bounds big{{0.0, 0.0}, {1000.0, 500.0}};  // 200 Mpx at 5 cm
  EXPECT_NEAR(ResolutionWithin(big, 0.05, 0.0), 0.05, 1e-12);     // no limit
  EXPECT_NEAR(ResolutionWithin(big, 0.05, 200e6), 0.05, 1e-12);   // fits exactly
  EXPECT_NEAR(ResolutionWithin(big, 0.05, 50e6), 0.10, 1e-12);    // 50 Mpx at 10 cm
  EXPECT_NEAR(ResolutionWithin(big, 0.05, 49e6), 0.20, 1e-12);    // 12.5 Mpx at 20 cm
  const double r = ResolutionWithin(big, 0.05, 1e6);
  EXPECT_LE(500000.0 / (r * r), 1e6);
  EXPECT_GT(500000.0 / (r * r / 4.0), 1e6);  // the next finer one would not fit
}

}  // namespace
}  // namespace manifold::mapping
