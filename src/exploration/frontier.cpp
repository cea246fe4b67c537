#include "exploration/frontier.h"

#include <cmath>
#include <limits>

namespace manifold::exploration {
namespace {

using grid::CellIndex;
using grid::CellState;

// Connected frontier cells from `seed` (8-connected), marking them in `visited`.
std::vector<CellIndex> Region(const CostGrid& grid, const std::vector<bool>& is_frontier,
                              std::vector<bool>& visited, CellIndex seed) {
  std::vector<CellIndex> cells;
  std::vector<CellIndex> stack{seed};
  visited[grid.Linear(seed)] = true;
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    cells.push_back(c);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex q{c.x + dx, c.y + dy};
        if (!grid.Contains(q)) continue;
        const std::size_t qi = grid.Linear(q);
        if (is_frontier[qi] && !visited[qi]) {
          visited[qi] = true;
          stack.push_back(q);
        }
      }
    }
  }
  return cells;
}

// The candidate closest to the centroid among `cells` that are traversable; failing that,
// among traversable cells within radius_m of one of them.
void ChooseGoal(const CostGrid& grid, double radius_m, Frontier& f) {
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](CellIndex c) {
    if (!grid.Traversable(c) || grid.State(c) != CellState::kFree) return;
    const double d = (grid.CellCenter(c) - f.centroid_world).SquaredNorm();
    if (d < best) {
      best = d;
      f.goal_cell = c;
    }
  };
  for (const CellIndex& c : f.cells) consider(c);
  if (!f.goal_cell) {
    const int r = static_cast<int>(std::ceil(radius_m / grid.resolution_m()));
    for (const CellIndex& c : f.cells) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy <= r * r) consider({c.x + dx, c.y + dy});
        }
      }
    }
  }
  if (f.goal_cell) f.goal_world = grid.CellCenter(*f.goal_cell);
}

}  // namespace

bool IsFrontierCell(const CostGrid& grid, CellIndex c, bool eight_neighbour_unknown) {
  if (grid.State(c) != CellState::kFree) return false;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || (!eight_neighbour_unknown && dx != 0 && dy != 0)) continue;
      if (grid.State({c.x + dx, c.y + dy}) == CellState::kUnknown) return true;
    }
  }
  return false;
}

std::vector<Frontier> FindFrontiers(const CostGrid& grid, const FrontierOptions& options) {
  std::vector<Frontier> frontiers;
  if (grid.empty()) return frontiers;
  const std::size_t n = static_cast<std::size_t>(grid.width()) * grid.height();
  std::vector<bool> is_frontier(n, false), visited(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    is_frontier[i] = IsFrontierCell(grid, grid.FromLinear(i), options.eight_neighbour_unknown);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_frontier[i] || visited[i]) continue;
    Frontier f;
    f.cells = Region(grid, is_frontier, visited, grid.FromLinear(i));
    f.size_cells = static_cast<int>(f.cells.size());
    f.size_m = f.size_cells * grid.resolution_m();
    if (f.size_cells < options.min_size_cells || f.size_m < options.min_size_m) continue;
    geometry::Point2 sum;
    for (const CellIndex& c : f.cells) sum = sum + grid.CellCenter(c);
    f.centroid_world = sum * (1.0 / f.size_cells);
    ChooseGoal(grid, options.goal_search_radius_m, f);
    frontiers.push_back(std::move(f));
  }
  return frontiers;
}

}  // namespace manifold::exploration
