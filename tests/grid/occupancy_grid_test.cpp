#include "grid/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grid/ray_insertion.h"

namespace manifold::grid {
namespace {

using geometry::Point2;

TEST(OccupancyGrid, CellWorldRoundTripIncludingNegativeCoordinates) {
  OccupancyGrid grid(GridOptions{}, {-3.2, -1.05}, 100, 60);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 1000; ++i) {
    const Point2 p{u(rng), u(rng)};
    const CellIndex c = grid.WorldToCell(p);
    const Point2 centre = grid.CellCenter(c);
    EXPECT_LE(std::abs(centre.x - p.x), 0.025 + 1e-9);
    EXPECT_LE(std::abs(centre.y - p.y), 0.025 + 1e-9);
    EXPECT_EQ(grid.WorldToCell(centre), c);
  }
  // Floor, not truncation towards zero: just left of/below the origin is cell -1.
  EXPECT_EQ(grid.WorldToCell({-3.21, -1.06}), (CellIndex{-1, -1}));
  EXPECT_EQ(grid.WorldToCell({-3.19, -1.04}), (CellIndex{0, 0}));
  EXPECT_FALSE(grid.Contains({-1, 0}));
  EXPECT_TRUE(grid.Contains({99, 59}));
  EXPECT_FALSE(grid.Contains({100, 59}));
}

TEST(OccupancyGrid, FromBoundsCoversTheBoundsWithWholeCells) {
  GridOptions o;
  o.resolution_m = 0.1;
  const OccupancyGrid grid = OccupancyGrid::FromBounds({{-1.23, 0.51}, {2.0, 1.99}}, o);
  const Bounds b = grid.WorldBounds();
  EXPECT_LE(b.min.x, -1.23);
  EXPECT_LE(b.min.y, 0.51);
  EXPECT_GE(b.max.x, 2.0 - 1e-9);
  EXPECT_GE(b.max.y, 1.99);
  EXPECT_NEAR(b.min.x, -1.3, 1e-9);
  EXPECT_EQ(grid.width(), 33);
  EXPECT_EQ(grid.height(), 15);
  EXPECT_FALSE(grid.growable());
}

TEST(OccupancyGrid, LogOddsAndProbabilityAreInverse) {
  for (double p : {0.05, 0.2, 0.5, 0.65, 0.97}) {
    EXPECT_NEAR(LogOddsToProbability(ProbabilityToLogOdds(p)), p, 1e-6);
  }
  EXPECT_NEAR(ProbabilityToLogOdds(0.5), 0.0, 1e-7);
}

TEST(OccupancyGrid, UpdatesClampAndCellsCanChangeTheirMind) {
  GridOptions o;
  OccupancyGrid grid(o, {0.0, 0.0}, 4, 4);
  const CellIndex c{1, 2};
  EXPECT_EQ(grid.State(c), CellState::kUnknown);
  for (int i = 0; i < 20; ++i) grid.Update(c, o.log_odds_miss);
  EXPECT_NEAR(grid.LogOdds(c), o.clamp_min, 1e-6);
  EXPECT_EQ(grid.State(c), CellState::kFree);
  for (int i = 0; i < 3; ++i) grid.Update(c, o.log_odds_hit);
  EXPECT_EQ(grid.State(c), CellState::kOccupied);  // -2 + 3 * 0.9 = 0.7 > logit(0.65)
  for (int i = 0; i < 20; ++i) grid.Update(c, o.log_odds_hit);
  EXPECT_NEAR(grid.LogOdds(c), o.clamp_max, 1e-6);
  EXPECT_NEAR(grid.Probability(c), LogOddsToProbability(o.clamp_max), 1e-9);
  grid.Update({7, 7}, 1.0f);  // outside: ignored, no crash
  EXPECT_NEAR(grid.LogOdds({7, 7}), 0.0, 1e-9);
}

TEST(OccupancyGrid, UpdateOnceChangesACellOncePerBatch) {
  OccupancyGrid grid(GridOptions{}, {0.0, 0.0}, 4, 4);
  grid.BeginBatch();
  EXPECT_TRUE(grid.UpdateOnce({1, 1}, 0.9f));
  EXPECT_FALSE(grid.UpdateOnce({1, 1}, -0.7f));
  EXPECT_NEAR(grid.LogOdds({1, 1}), 0.9, 1e-6);
  grid.BeginBatch();
  EXPECT_TRUE(grid.UpdateOnce({1, 1}, -0.7f));
  EXPECT_NEAR(grid.LogOdds({1, 1}), 0.2, 1e-6);
}

// No input may make a grid exhaust memory (issue 13: a robot reported 1e6 m away aborted the
// station with bad_alloc): a growth beyond max_cells is an Error that leaves the grid as it was,
// FromBounds is cut to max_cells, and CheckSize says so first.
TEST(OccupancyGrid, GrowingBeyondMaxCellsIsRefusedAndLeavesTheGridAsItWas) {
  OccupancyGrid grid;  // the default cap
  ASSERT_TRUE(InsertRay(grid, {0.0, 0.0}, {1.0, 0.5}, true).ok());
  const int w = grid.width(), h = grid.height();
  const std::vector<float> before = grid.cells();
  const Status far = InsertRay(grid, {0.0, 0.0}, {1e6, 1e6}, true);
  ASSERT_FALSE(far.ok());
  EXPECT_NE(far.error().what.find("max_cells"), std::string::npos) << far.error().what;
  EXPECT_EQ(grid.width(), w);
  EXPECT_EQ(grid.height(), h);
  EXPECT_TRUE(grid.cells() == before);
  EXPECT_EQ(grid.StateAt({1.0, 0.5}), CellState::kOccupied);
  // A small cap: 100 x 100 cells of 5 cm hold 5 m, not 6.
  GridOptions small;
  small.max_cells = 10000;
  small.growth_margin_m = 0.0;
  OccupancyGrid g(small);
  EXPECT_TRUE(g.EnsureContains({{0.0, 0.0}, {4.9, 4.9}}).ok());
  EXPECT_FALSE(g.EnsureContains({{0.0, 0.0}, {6.0, 6.0}}).ok());
  EXPECT_LE(static_cast<std::size_t>(g.width()) * g.height(), small.max_cells);
  EXPECT_FALSE(g.EnsureContains({{0.0, 0.0}, {std::nan(""), 1.0}}).ok());
}

TEST(OccupancyGrid, FromBoundsBeyondMaxCellsIsCutAndCheckSizeSaysSoFirst) {
  GridOptions o;
  o.max_cells = 10000;
  const Bounds huge{{-1e6, -1e6}, {1e6, 1e6}};
  const Status st = OccupancyGrid::CheckSize(huge, o);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().what.find("40000000 x 40000000 cells"), std::string::npos)
      << st.error().what;
  const OccupancyGrid cut = OccupancyGrid::FromBounds(huge, o);
  EXPECT_GT(cut.width(), 0);
  EXPECT_LE(static_cast<std::size_t>(cut.width()) * cut.height(), o.max_cells);
  EXPECT_TRUE(OccupancyGrid::CheckSize({{0.0, 0.0}, {4.0, 4.0}}, o).ok());
  EXPECT_FALSE(OccupancyGrid::CheckSize({{0.0, 0.0}, {INFINITY, 4.0}}, o).ok());
  // A long thin strip keeps its length as far as the cap allows.
  const OccupancyGrid strip = OccupancyGrid::FromBounds({{0.0, 0.0}, {1000.0, 1.0}}, o);
  EXPECT_EQ(strip.height(), 20);
  EXPECT_EQ(strip.width(), 500);
}

TEST(OccupancyGrid, GrowingKeepsWhatWasInsertedAtTheSameWorldPlace) {
  OccupancyGrid grid;
  EXPECT_TRUE(grid.empty());
  EXPECT_TRUE(InsertRay(grid, {0.0, 0.0}, {1.02, 0.51}, true).ok());
  const Point2 hit{1.02, 0.51};
  ASSERT_EQ(grid.StateAt(hit), CellState::kOccupied);
  EXPECT_TRUE(InsertRay(grid, {-30.0, -40.0}, {-31.0, -41.0}, true).ok());
  EXPECT_TRUE(InsertRay(grid, {30.0, 40.0}, {31.0, 41.0}, true).ok());
  EXPECT_EQ(grid.StateAt(hit), CellState::kOccupied);
  EXPECT_EQ(grid.StateAt({-31.0, -41.0}), CellState::kOccupied);
  EXPECT_EQ(grid.StateAt({31.0, 41.0}), CellState::kOccupied);
  EXPECT_EQ(grid.StateAt({0.5, 0.25}), CellState::kFree);
  EXPECT_EQ(grid.StateAt({10.0, -10.0}), CellState::kUnknown);
  const Bounds b = grid.WorldBounds();
  EXPECT_LE(b.min.x, -31.0);
  EXPECT_GE(b.max.y, 41.0);
}

}  // namespace
}  // namespace manifold::grid
