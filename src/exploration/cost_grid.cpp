#include "exploration/cost_grid.h"

#include <algorithm>
#include <cmath>

#include "grid/distance_field.h"

namespace manifold::exploration {
namespace {

using grid::CellIndex;
using grid::CellState;

// Coarse state of the k x k block of map cells starting at (x0, y0), read straight from the
// log-odds with the grid's own thresholds (the same test as OccupancyGrid::State).
CellState BlockState(const grid::OccupancyGrid& map, int x0, int y0, int k, float occupied_l,
                     float free_l) {
  bool any_free = false;
  const int x1 = std::min(x0 + k, map.width()), y1 = std::min(y0 + k, map.height());
  const auto& cells = map.cells();
  for (int y = y0; y < y1; ++y) {
    const float* row = cells.data() + static_cast<std::size_t>(y) * map.width();
    for (int x = x0; x < x1; ++x) {
      if (row[x] >= occupied_l) return CellState::kOccupied;
      any_free = any_free || row[x] <= free_l;
    }
  }
  return any_free ? CellState::kFree : CellState::kUnknown;
}

}  // namespace

CostGrid CostGrid::Build(const grid::OccupancyGrid& map, const CostGridOptions& options) {
  CostGrid g;
  g.Rebuild(map, options);
  return g;
}

void CostGrid::Rebuild(const grid::OccupancyGrid& map, const CostGridOptions& options) {
  CostGrid& g = *this;
  if (map.empty()) {
    width_ = height_ = 0;
    state_.clear();
    clearance_m_.clear();
    factor_.clear();
    return;
  }
  const int k =
      std::max(1, static_cast<int>(std::lround(options.resolution_m / map.resolution_m())));
  g.resolution_m_ = k * map.resolution_m();
  g.origin_ = map.origin();
  g.width_ = (map.width() + k - 1) / k;
  g.height_ = (map.height() + k - 1) / k;
  g.inflation_radius_m_ = options.robot_radius_m + options.inflation_margin_m;
  const std::size_t n = static_cast<std::size_t>(g.width_) * g.height_;
  g.state_.resize(n);
  std::vector<bool> occupied(n);
  const float occupied_l = grid::ProbabilityToLogOdds(map.options().occupied_probability);
  const float free_l = grid::ProbabilityToLogOdds(map.options().free_probability);
  for (int y = 0; y < g.height_; ++y) {
    for (int x = 0; x < g.width_; ++x) {
      const std::size_t i = g.Linear({x, y});
      g.state_[i] = BlockState(map, x * k, y * k, k, occupied_l, free_l);
      occupied[i] = g.state_[i] == CellState::kOccupied;
    }
  }
  const double cap_m = g.inflation_radius_m_ + options.penalty_distance_m;
  const auto field = grid::DistanceField::FromRaster(occupied, g.width_, g.height_, g.origin_,
                                                     g.resolution_m_, cap_m);
  g.clearance_m_.resize(n);
  g.factor_.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = field.Distance(g.FromLinear(i));
    g.clearance_m_[i] = static_cast<float>(d);
    const CellState s = g.state_[i];
    const bool passable =
        s == CellState::kFree || (s == CellState::kUnknown && options.unknown_is_traversable);
    const CellIndex c = g.FromLinear(i);
    const bool border = c.x == 0 || c.y == 0 || c.x == g.width_ - 1 || c.y == g.height_ - 1;
    if (!passable || border || d < g.inflation_radius_m_) continue;
    double closeness = 0.0;
    if (options.penalty_distance_m > 0.0) {
      closeness =
          std::clamp(1.0 - (d - g.inflation_radius_m_) / options.penalty_distance_m, 0.0, 1.0);
    }
    g.factor_[i] = static_cast<float>(1.0 + options.penalty_weight * closeness);
  }
}

CellIndex CostGrid::WorldToCell(geometry::Point2 p) const {
  return {static_cast<int>(std::floor((p.x - origin_.x) / resolution_m_)),
          static_cast<int>(std::floor((p.y - origin_.y) / resolution_m_))};
}

geometry::Point2 CostGrid::CellCenter(CellIndex c) const {
  return {origin_.x + (c.x + 0.5) * resolution_m_, origin_.y + (c.y + 0.5) * resolution_m_};
}

std::optional<CellIndex> CostGrid::NearestTraversable(CellIndex c, double max_radius_m) const {
  if (Traversable(c)) return c;
  const int r = static_cast<int>(std::ceil(max_radius_m / resolution_m_));
  std::optional<CellIndex> best;
  int best_d2 = r * r + 1;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int d2 = dx * dx + dy * dy;
      const CellIndex q{c.x + dx, c.y + dy};
      if (d2 < best_d2 && Traversable(q)) {
        best = q;
        best_d2 = d2;
      }
    }
  }
  return best;
}

}  // namespace manifold::exploration
