#include "grid/ray_insertion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>

#include "support/synthetic_world.h"

namespace manifold::grid {
namespace {

using geometry::Point2;
using geometry::SE2;

// True when the segment a-b passes through (or touches) the closed box of cell c.
bool SegmentTouchesCell(const OccupancyGrid& g, Point2 a, Point2 b, CellIndex c) {
  const double res = g.resolution_m();
  const Point2 lo{g.origin().x + c.x * res, g.origin().y + c.y * res};
  // Liang-Barsky clipping against the box grown by a hair.
  double t0 = 0.0, t1 = 1.0;
  const double eps = 1e-9;
  const double p[4] = {-(b.x - a.x), b.x - a.x, -(b.y - a.y), b.y - a.y};
  const double q[4] = {a.x - (lo.x - eps), lo.x + res + eps - a.x, a.y - (lo.y - eps),
                       lo.y + res + eps - a.y};
  for (int i = 0; i < 4; ++i) {
    if (std::abs(p[i]) < 1e-15) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

TEST(TraceCells, HorizontalRayVisitsEveryCellOnce) {
  OccupancyGrid grid(GridOptions{}, {0.0, 0.0}, 20, 20);
  const auto cells = TraceCells(grid, {0.025, 0.025}, {0.525, 0.025});
  ASSERT_EQ(cells.size(), 11u);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(cells[i], (CellIndex{i, 0}));
}

TEST(TraceCells, RandomRaysAreConnectedExactAndEndInTheEndCell) {
  OccupancyGrid grid(GridOptions{}, {-1.0, -1.0}, 40, 40);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Point2 a{u(rng), u(rng)}, b{u(rng), u(rng)};
    const auto cells = TraceCells(grid, a, b);
    ASSERT_FALSE(cells.empty());
    EXPECT_EQ(cells.front(), grid.WorldToCell(a));
    EXPECT_EQ(cells.back(), grid.WorldToCell(b));
    const CellIndex s = grid.WorldToCell(a), e = grid.WorldToCell(b);
    EXPECT_EQ(cells.size(),
              static_cast<std::size_t>(std::abs(e.x - s.x) + std::abs(e.y - s.y) + 1));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      EXPECT_TRUE(SegmentTouchesCell(grid, a, b, cells[i])) << "trial " << trial << " cell " << i;
      if (i > 0) {
        EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1);
      }
    }
  }
}

TEST(InsertRay, FreeCellsAlongTheBeamAndAHitAtTheEnd) {
  GridOptions o;
  OccupancyGrid grid(o, {-1.0, -1.0}, 60, 60);
  const Point2 from{-0.51, -0.32}, to{0.73, 0.44};
  EXPECT_TRUE(InsertRay(grid, from, to, true).ok());
  const auto cells = TraceCells(grid, from, to);
  for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
    EXPECT_NEAR(grid.LogOdds(cells[i]), o.log_odds_miss, 1e-6);
    EXPECT_EQ(grid.State(cells[i]), CellState::kFree);
  }
  EXPECT_NEAR(grid.LogOdds(cells.back()), o.log_odds_hit, 1e-6);
  EXPECT_EQ(grid.State(cells.back()), CellState::kOccupied);
  EXPECT_EQ(grid.StateAt({0.5, -0.5}), CellState::kUnknown);  // off the beam
  EXPECT_EQ(grid.StateAt({0.8, 0.49}), CellState::kUnknown);  // beyond the end
}

scan::LaserScan NoEchoScan(int beams, float value) {
  scan::LaserScan s;
  s.angle_min_rad = -0.1;
  s.angle_increment_rad = 0.2 / (beams - 1);
  s.range_min_m = 0.1;
  s.range_max_m = 20.0;
  s.ranges_m.assign(beams, value);
  return s;
}

TEST(InsertScan, NoEchoBeamsClearFreeSpaceUpToMaxRangeButMarkNoHit) {
  GridOptions o;
  o.max_range_m = 3.0;
  for (float value : {20.0f, std::numeric_limits<float>::infinity()}) {
    OccupancyGrid grid(o, {-1.0, -1.0}, 120, 40);
    EXPECT_TRUE(InsertScan(grid, NoEchoScan(5, value), SE2(0.0, 0.0, 0.0)).ok());
    EXPECT_EQ(grid.StateAt({1.0, 0.0}), CellState::kFree);
    EXPECT_EQ(grid.StateAt({2.95, 0.0}), CellState::kFree);
    EXPECT_EQ(grid.StateAt({3.2, 0.0}), CellState::kUnknown);
    for (float l : grid.cells()) EXPECT_LE(l, 0.0f);
  }
  o.clear_no_echo_beams = false;
  OccupancyGrid grid(o, {-1.0, -1.0}, 120, 40);
  EXPECT_TRUE(InsertScan(grid, NoEchoScan(5, 20.0f), SE2(0.0, 0.0, 0.0)).ok());
  for (float l : grid.cells()) EXPECT_NEAR(l, 0.0, 1e-9);
}

TEST(InsertScan, EchoesBeyondMaxRangeAndJunkReadingsAddNoHit) {
  GridOptions o;
  o.max_range_m = 2.0;
  OccupancyGrid grid(o, {-1.0, -1.0}, 120, 40);
  scan::LaserScan s = NoEchoScan(4, 5.0f);  // valid echoes, but beyond max_range_m
  s.ranges_m[1] = std::numeric_limits<float>::quiet_NaN();
  s.ranges_m[2] = -1.0f;
  EXPECT_TRUE(InsertScan(grid, s, SE2(0.0, 0.0, 0.0)).ok());
  for (float l : grid.cells()) EXPECT_LE(l, 0.0f);
  EXPECT_EQ(grid.StateAt({1.5 * std::cos(0.1), -1.5 * std::sin(0.1)}), CellState::kFree);
}

TEST(InsertScan, ANonFinitePoseChangesNothing) {
  OccupancyGrid grid;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(InsertScan(grid, NoEchoScan(5, 3.0f), SE2(nan, 0.0, 0.0)).ok());
  EXPECT_TRUE(grid.empty());
  OccupancyGrid fixed(GridOptions{}, {-1.0, -1.0}, 40, 40);
  EXPECT_TRUE(InsertRay(fixed, {nan, 0.0}, {0.5, 0.5}, true).ok());  // fixed: nothing to grow
  for (float l : fixed.cells()) EXPECT_NEAR(l, 0.0, 1e-9);
}

// A square room seen from a known pose, with the laser mounted ahead of the robot centre.
TEST(InsertScan, SquareRoomWallsAreRecoveredWithinOneCell) {
  const auto walls = testing::Rectangle(-2.0, -1.5, 3.0, 2.5);
  const SE2 world_T_robot(0.3, 0.2, 0.4);
  const SE2 robot_T_laser(0.2, 0.05, 0.0);
  const auto scan =
      testing::SimulateScan(walls, world_T_robot, 720, 2 * std::numbers::pi, 20.0, robot_T_laser);
  OccupancyGrid grid;  // growable
  EXPECT_TRUE(InsertScan(grid, scan, world_T_robot).ok());
  const double res = grid.resolution_m();
  int occupied = 0, occupied_near_wall = 0, interior = 0, interior_free = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Point2 c = grid.CellCenter({x, y});
      const double d = testing::DistanceToWalls(c, walls);
      const CellState state = grid.State({x, y});
      if (state == CellState::kOccupied) {
        ++occupied;
        occupied_near_wall += d <= res ? 1 : 0;
      }
      const bool inside = c.x > -2.0 && c.x < 3.0 && c.y > -1.5 && c.y < 2.5;
      if (inside && d > 2 * res) {
        ++interior;
        interior_free += state == CellState::kFree ? 1 : 0;
      }
      if (!inside && d > 2 * res) {
        EXPECT_EQ(state, CellState::kUnknown);
      }
    }
  }
  EXPECT_GT(occupied, 300);  // perimeter 18 m / 0.05 m = 360 cells
  EXPECT_EQ(occupied_near_wall, occupied);
  EXPECT_GE(interior_free, 0.99 * interior);
  // Every 5 cm of wall has an occupied cell within one cell.
  int samples = 0, seen = 0;
  for (const auto& w : walls) {
    const double len = (w.b - w.a).Norm();
    for (double t = 0.0; t <= len; t += 0.05) {
      const CellIndex c = grid.WorldToCell(w.a + (w.b - w.a) * (t / len));
      bool found = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          found |= grid.State({c.x + dx, c.y + dy}) == CellState::kOccupied;
      ++samples;
      seen += found ? 1 : 0;
    }
  }
  EXPECT_GE(seen, 0.98 * samples);
}

}  // namespace
}  // namespace manifold::grid
