#include "grid/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace manifold::grid {
namespace {

TEST(DistanceField, MatchesBruteForceOnARandomRaster) {
  const int w = 37, h = 23;
  const double res = 0.1;
  std::mt19937 rng(3);
  std::bernoulli_distribution occ(0.03);
  std::vector<bool> raster(w * h);
  for (std::size_t i = 0; i < raster.size(); ++i) raster[i] = occ(rng);
  raster[5 * w + 9] = true;
  const auto field = DistanceField::FromRaster(raster, w, h, {-1.0, 2.0}, res, 100.0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double best = 1e9;
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (raster[j * w + i]) best = std::min(best, std::hypot(i - x, j - y) * res);
      ASSERT_NEAR(field.Distance({x, y}), best, 1e-5) << x << "," << y;
    }
  }
}

TEST(DistanceField, CapsAtMaxDistanceAndLooksUpWorldPoints) {
  GridOptions o;
  OccupancyGrid grid(o, {-1.0, -1.0}, 40, 40);
  grid.SetLogOdds(grid.WorldToCell({0.0, 0.0}), o.clamp_max);
  const auto field = DistanceField::FromOccupied(grid, 0.5);
  EXPECT_NEAR(field.DistanceAt({0.01, 0.01}), 0.0, 1e-6);
  EXPECT_NEAR(field.DistanceAt({0.16, 0.21}), 0.25, 1e-5);  // 3, 4 cells away
  EXPECT_NEAR(field.DistanceAt({0.9, 0.9}), 0.5, 1e-6);     // capped
  EXPECT_NEAR(field.DistanceAt({5.0, 5.0}), 0.5, 1e-6);     // outside the raster
  const auto empty = DistanceField::FromOccupied(OccupancyGrid(o, {0, 0}, 5, 5), 2.0);
  EXPECT_NEAR(empty.Distance({2, 2}), 2.0, 1e-6);
}

}  // namespace
}  // namespace manifold::grid
