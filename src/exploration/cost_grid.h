// The planning view of an occupancy grid: the live map downsampled to a planning resolution
// (a coarse cell is occupied when any of its map cells is, else free when any is free, else
// unknown), with obstacles inflated by the robot radius plus a margin through the Euclidean
// distance transform (grid/distance_field.h) and a step-cost factor that grows near obstacles,
// as in the costmaps of the ROS navigation stack (Marder-Eppstein et al., "The Office Marathon",
// ICRA 2010). Frontier detection, A* and Dijkstra all work on this one raster.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::exploration {

struct CostGridOptions {
  // Planning resolution; rounded to a whole multiple of the map resolution (at least 1).
  double resolution_m = 0.1;
  double robot_radius_m = 0.3;
  double inflation_margin_m = 0.05;
  // Beyond the inflated zone the step cost is multiplied by 1 + penalty_weight, falling
  // linearly to 1 at penalty_distance_m more clearance, so paths keep off the walls.
  double penalty_distance_m = 0.5;
  double penalty_weight = 3.0;
  // Whether unknown cells may be planned through (they are never frontier goals).
  bool unknown_is_traversable = false;
};

class CostGrid {
 public:
  CostGrid() = default;
  static CostGrid Build(const grid::OccupancyGrid& map, const CostGridOptions& options = {});
  // The same in place, reusing this grid's buffers (a replan loop then allocates nothing).
  void Rebuild(const grid::OccupancyGrid& map, const CostGridOptions& options = {});

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  geometry::Point2 origin() const { return origin_; }
  double inflation_radius_m() const { return inflation_radius_m_; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  bool Contains(grid::CellIndex c) const {
    return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_;
  }
  std::size_t Linear(grid::CellIndex c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  grid::CellIndex FromLinear(std::size_t i) const {
    return {static_cast<int>(i % static_cast<std::size_t>(width_)),
            static_cast<int>(i / static_cast<std::size_t>(width_))};
  }
  grid::CellIndex WorldToCell(geometry::Point2 p) const;
  geometry::Point2 CellCenter(grid::CellIndex c) const;

  // Coarse state; kUnknown outside the raster.
  grid::CellState State(grid::CellIndex c) const {
    return Contains(c) ? state_[Linear(c)] : grid::CellState::kUnknown;
  }
  // Distance from the cell centre to the nearest occupied cell centre, capped at
  // inflation_radius_m + penalty_distance_m; 0 outside the raster.
  double ClearanceM(grid::CellIndex c) const { return Contains(c) ? clearance_m_[Linear(c)] : 0.0; }
  // Free (or unknown when allowed), outside the inflated zone and not on the raster's border
  // (so that every traversable cell has 8 neighbours).
  bool Traversable(grid::CellIndex c) const { return Contains(c) && factor_[Linear(c)] > 0.0f; }
  // Step-cost multiplier (>= 1) of a traversable cell, 0 for a blocked one.
  float StepFactor(std::size_t linear) const { return factor_[linear]; }

  // The traversable cell nearest to c within max_radius_m (c itself when traversable).
  std::optional<grid::CellIndex> NearestTraversable(grid::CellIndex c, double max_radius_m) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.1;
  double inflation_radius_m_ = 0.0;
  geometry::Point2 origin_;
  std::vector<grid::CellState> state_;
  std::vector<float> clearance_m_;
  std::vector<float> factor_;
};

}  // namespace manifold::exploration
