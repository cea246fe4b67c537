#include "evaluation/map_quality.h"

#include <vector>

#include "grid/distance_field.h"

namespace manifold::evaluation {
namespace {

using grid::CellIndex;
using grid::CellState;

// Truth cells reachable through free space from the start cells (all free cells if none).
std::vector<bool> ReachableFree(const grid::OccupancyGrid& truth,
                                std::span<const geometry::Point2> starts) {
  std::vector<bool> reached(truth.cells().size(), false);
  std::vector<CellIndex> stack;
  const auto push = [&](CellIndex c) {
    if (!truth.Contains(c) || reached[truth.Linear(c)]) return;
    if (truth.State(c) != CellState::kFree) return;
    reached[truth.Linear(c)] = true;
    stack.push_back(c);
  };
  if (starts.empty()) {
    for (int y = 0; y < truth.height(); ++y)
      for (int x = 0; x < truth.width(); ++x) push({x, y});
    return reached;
  }
  for (const auto& p : starts) push(truth.WorldToCell(p));
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    // 4-connected, so a one-cell diagonal wall does not leak.
    push({c.x + 1, c.y});
    push({c.x - 1, c.y});
    push({c.x, c.y + 1});
    push({c.x, c.y - 1});
  }
  return reached;
}

bool BordersReached(const grid::OccupancyGrid& truth, const std::vector<bool>& reached,
                    CellIndex c) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const CellIndex n{c.x + dx, c.y + dy};
      if (truth.Contains(n) && reached[truth.Linear(n)]) return true;
    }
  }
  return false;
}

double Ratio(std::size_t num, std::size_t den) {
  return den == 0 ? 0.0 : static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

MapQuality CompareMaps(const grid::OccupancyGrid& estimate, const grid::OccupancyGrid& truth,
                   std::span<const geometry::Point2> start_points_world, double wall_tolerance_m) {
  MapQuality q;
  const std::vector<bool> reached = ReachableFree(truth, start_points_world);
  const double cap = wall_tolerance_m + truth.resolution_m() + estimate.resolution_m();
  const auto truth_walls = grid::DistanceField::FromOccupied(truth, cap);
  const auto estimate_walls = grid::DistanceField::FromOccupied(estimate, cap);
  // The field stores floats: 0.1f > 0.1, so a wall exactly at the tolerance (two 5 cm cells)
  // would fail without this slack.
  const double within = wall_tolerance_m + 1e-6;
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const CellIndex c{x, y};
      const geometry::Point2 p = truth.CellCenter(c);
      if (reached[truth.Linear(c)]) {
        ++q.reachable_free_cells;
        q.covered_free_cells += estimate.StateAt(p) == CellState::kFree ? 1 : 0;
      } else if (truth.State(c) == CellState::kOccupied && BordersReached(truth, reached, c)) {
        ++q.visible_wall_cells;
        q.visible_walls_found += estimate_walls.DistanceAt(p) <= within ? 1 : 0;
      }
    }
  }
  for (int y = 0; y < estimate.height(); ++y) {
    for (int x = 0; x < estimate.width(); ++x) {
      if (estimate.State({x, y}) != CellState::kOccupied) continue;
      ++q.estimate_occupied_cells;
      const double d = truth_walls.DistanceAt(estimate.CellCenter({x, y}));
      q.estimate_occupied_near_wall += d <= within ? 1 : 0;
    }
  }
  q.coverage = Ratio(q.covered_free_cells, q.reachable_free_cells);
  q.precision = Ratio(q.estimate_occupied_near_wall, q.estimate_occupied_cells);
  q.wall_recall = Ratio(q.visible_walls_found, q.visible_wall_cells);
  return q;
}

}  // namespace manifold::evaluation
