#include "exploration/frontier.h"

#include <gtest/gtest.h>

#include "test_world.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;
using grid::CellState;
using testing::MakeGrid;

// A 6 x 4 m room (interior [0,6] x [0,4], 0.1 m walls) with only x < known_x_m known.
grid::OccupancyGrid HalfExploredRoom(double known_x_m) {
  return MakeGrid({-1.0, -1.0}, 8.0, 6.0, [&](Point2 p) {
    if (p.x >= known_x_m) return CellState::kUnknown;
    const bool inside = p.x > 0.0 && p.x < 6.0 && p.y > 0.0 && p.y < 4.0;
    const bool wall = !inside && p.x > -0.1 && p.x < 6.1 && p.y > -0.1 && p.y < 4.1;
    return inside ? CellState::kFree : (wall ? CellState::kOccupied : CellState::kUnknown);
  });
}

TEST(FrontierTest, HalfExploredRoomHasOneFrontierAtTheBoundary) {
  const CostGrid cost = CostGrid::Build(HalfExploredRoom(3.0));
  const auto frontiers = FindFrontiers(cost);
  ASSERT_EQ(frontiers.size(), 1u);
  const Frontier& f = frontiers[0];
  // The last known column of planning cells is [2.9, 3.0): 40 cells from y = 0 to 4.
  EXPECT_EQ(f.size_cells, 40);
  EXPECT_NEAR(f.size_m, 4.0, 1e-9);
  EXPECT_NEAR(f.centroid_world.x, 2.95, 1e-6);
  EXPECT_NEAR(f.centroid_world.y, 2.0, 1e-6);
  for (const auto& c : f.cells) EXPECT_NEAR(cost.CellCenter(c).x, 2.95, 1e-6);
  ASSERT_TRUE(f.goal_cell.has_value());
  EXPECT_TRUE(cost.Traversable(*f.goal_cell));
  EXPECT_GE(cost.ClearanceM(*f.goal_cell), cost.inflation_radius_m());
  EXPECT_NEAR(f.goal_world.x, 2.95, 1e-6);
  EXPECT_NEAR(f.goal_world.y, 2.0, 0.11);
}

TEST(FrontierTest, FullyKnownRoomHasNoFrontier) {
  EXPECT_TRUE(FindFrontiers(CostGrid::Build(HalfExploredRoom(100.0))).empty());
}

TEST(FrontierTest, TinyRegionsAreIgnored) {
  // Known: the room's left part (x < 2) except a one-planning-cell unknown hole at (1, 1).
  const auto map = MakeGrid({-1.0, -1.0}, 8.0, 6.0, [](Point2 p) {
    const bool inside = p.x > 0.0 && p.x < 6.0 && p.y > 0.0 && p.y < 4.0;
    const bool wall = !inside && p.x > -0.1 && p.x < 6.1 && p.y > -0.1 && p.y < 4.1;
    const bool hole = p.x > 1.0 && p.x < 1.1 && p.y > 1.0 && p.y < 1.1;
    if (hole) return CellState::kUnknown;
    if (wall) return CellState::kOccupied;
    if (inside && p.x < 2.0) return CellState::kFree;
    return CellState::kUnknown;
  });
  const CostGrid cost = CostGrid::Build(map);
  FrontierOptions options;
  options.min_size_cells = 6;
  EXPECT_EQ(FindFrontiers(cost, options).size(), 1u);
  options.min_size_cells = 1;
  options.min_size_m = 0.0;
  EXPECT_EQ(FindFrontiers(cost, options).size(), 2u);  // the hole's ring counts now
}

TEST(FrontierTest, IsFrontierCellNeedsFreeNextToUnknown) {
  const CostGrid cost = CostGrid::Build(HalfExploredRoom(3.0));
  EXPECT_TRUE(IsFrontierCell(cost, cost.WorldToCell({2.95, 2.0})));
  EXPECT_FALSE(IsFrontierCell(cost, cost.WorldToCell({2.85, 2.0})));   // free, all known around
  EXPECT_FALSE(IsFrontierCell(cost, cost.WorldToCell({3.05, 2.0})));   // unknown itself
  EXPECT_FALSE(IsFrontierCell(cost, cost.WorldToCell({1.0, -0.05})));  // wall
}

TEST(FrontierTest, FrontierHuggingAWallHasNoGoal) {
  // Known only a 0.2 m strip along the bottom wall: every frontier cell is inside the inflated
  // zone and so is every known cell near them, so the region has no goal.
  const auto map = MakeGrid({-1.0, -1.0}, 8.0, 6.0, [](Point2 p) {
    if (p.y < 0.0 && p.y > -0.1 && p.x > 0 && p.x < 6) return CellState::kOccupied;
    if (p.y > 0.0 && p.y < 0.2 && p.x > 0 && p.x < 6) return CellState::kFree;
    return CellState::kUnknown;
  });
  const auto frontiers = FindFrontiers(CostGrid::Build(map));
  ASSERT_FALSE(frontiers.empty());
  for (const auto& f : frontiers) EXPECT_FALSE(f.goal_cell.has_value());
}

}  // namespace
}  // namespace manifold::exploration
