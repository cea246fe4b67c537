#include "evaluation/cleared_score.h"

#include <cassert>

namespace manifold::evaluation {
namespace {

// Cells marked in `a`, and how many of them have their centre on a cell marked in `b`.
std::pair<std::size_t, std::size_t> Overlap(const grid::OccupancyGrid& a_grid,
                                            std::span<const std::uint8_t> a,
                                            const grid::OccupancyGrid& b_grid,
                                            std::span<const std::uint8_t> b) {
  std::size_t marked = 0, inside = 0;
  for (int y = 0; y < a_grid.height(); ++y) {
    for (int x = 0; x < a_grid.width(); ++x) {
      if (a[a_grid.Linear({x, y})] == 0) continue;
      ++marked;
      const grid::CellIndex c = b_grid.WorldToCell(a_grid.CellCenter({x, y}));
      if (b_grid.Contains(c) && b[b_grid.Linear(c)] != 0) ++inside;
    }
  }
  return {marked, inside};
}

}  // namespace

ClearedScore ScoreCleared(const grid::OccupancyGrid& estimate_grid,
                          std::span<const std::uint8_t> estimate_cells,
                          const grid::OccupancyGrid& truth_grid,
                          std::span<const std::uint8_t> truth_cells) {
  assert(estimate_cells.size() == estimate_grid.cells().size());
  assert(truth_cells.size() == truth_grid.cells().size());
  ClearedScore s;
  const auto [est_marked, est_inside] =
      Overlap(estimate_grid, estimate_cells, truth_grid, truth_cells);
  const auto [truth_marked, truth_inside] =
      Overlap(truth_grid, truth_cells, estimate_grid, estimate_cells);
  const double er = estimate_grid.resolution_m(), tr = truth_grid.resolution_m();
  s.estimate_m2 = static_cast<double>(est_marked) * er * er;
  s.truth_m2 = static_cast<double>(truth_marked) * tr * tr;
  s.precision = est_marked > 0 ? static_cast<double>(est_inside) / est_marked : 0.0;
  s.recall = truth_marked > 0 ? static_cast<double>(truth_inside) / truth_marked : 0.0;
  return s;
}

}  // namespace manifold::evaluation
