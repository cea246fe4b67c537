#include "evaluation/cleared_score.h"

#include <gtest/gtest.h>

namespace manifold::evaluation {
namespace {

// Marks the cells of g whose centre lies in [x0, x1) x [y0, y1).
std::vector<std::uint8_t> Box(const grid::OccupancyGrid& g, double x0, double x1, double y0,
                              double y1) {
  std::vector<std::uint8_t> cells(g.cells().size(), 0);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const geometry::Point2 c = g.CellCenter({x, y});
      if (c.x >= x0 && c.x < x1 && c.y >= y0 && c.y < y1) cells[g.Linear({x, y})] = 1;
    }
  }
  return cells;
}

TEST(ClearedScore, ComparesAreasInWorldCoordinates) {
  grid::GridOptions fine, coarse;
  fine.resolution_m = 0.05;
  coarse.resolution_m = 0.1;
  const grid::OccupancyGrid est(fine, {-1.0, -1.0}, 200, 200);  // 10 m, 0.05 m cells
  const grid::OccupancyGrid truth(coarse, {0.0, 0.0}, 50, 50);  // 5 m, 0.1 m cells
  // Estimate: 4 m x 2 m at [0, 4) x [0, 2); truth: 2 m x 2 m at [2, 4) x [0, 2) plus
  // 2 m x 1 m at [0, 2) x [3, 4).
  const auto e = Box(est, 0.0, 4.0, 0.0, 2.0);
  auto t = Box(truth, 2.0, 4.0, 0.0, 2.0);
  const auto t2 = Box(truth, 0.0, 2.0, 3.0, 4.0);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] |= t2[i];
  const ClearedScore s = ScoreCleared(est, e, truth, t);
  EXPECT_NEAR(s.estimate_m2, 8.0, 1e-6);
  EXPECT_NEAR(s.truth_m2, 6.0, 1e-6);
  EXPECT_NEAR(s.precision, 0.5, 1e-9);
  EXPECT_NEAR(s.recall, 4.0 / 6.0, 1e-9);
}

TEST(ClearedScore, NothingMarkedScoresZero) {
  const grid::OccupancyGrid g(grid::GridOptions{}, {0.0, 0.0}, 10, 10);
  const std::vector<std::uint8_t> none(100, 0);
  const ClearedScore s = ScoreCleared(g, none, g, none);
  EXPECT_NEAR(s.precision, 0.0, 1e-12);
  EXPECT_NEAR(s.recall, 0.0, 1e-12);
}

}  // namespace
}  // namespace manifold::evaluation
