#include "evaluation/map_sharpness.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace manifold::evaluation {

namespace {

std::size_t CellsHit(const std::vector<std::vector<geometry::Point2>>& points,
                     const std::vector<geometry::SE2>& poses, std::size_t begin, std::size_t end,
                     double cell_m) {
  std::unordered_set<std::int64_t> cells;
  for (std::size_t k = begin; k < end; ++k) {
    for (const geometry::Point2& p : points[k]) {
      const geometry::Point2 w = poses[k] * p;
      const auto ix = static_cast<std::int64_t>(std::floor(w.x / cell_m));
      const auto iy = static_cast<std::int64_t>(std::floor(w.y / cell_m));
      cells.insert((ix << 32) ^ (iy & 0xffffffff));
    }
  }
  return cells.size();
}

}  // namespace

Sharpness MapSharpness(const std::vector<std::vector<geometry::Point2>>& points,
                       const std::vector<geometry::SE2>& poses, double cell_m,
                       std::size_t window) {
  Sharpness s;
  const std::size_t n = std::min(points.size(), poses.size());
  if (n == 0 || cell_m <= 0.0) return s;
  s.cells = CellsHit(points, poses, 0, n, cell_m);
  if (window > 0) {
    for (std::size_t k = 0; k < n; k += window) {
      s.window_cells += CellsHit(points, poses, k, std::min(n, k + window), cell_m);
    }
  }
  return s;
}

}  // namespace manifold::evaluation
