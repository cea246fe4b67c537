// Grid path planning on the cost grid (cost_grid.h): A* (Hart, Nilsson, Raphael, "A Formal
// Basis for the Heuristic Determination of Minimum Cost Paths", 1968) from one cell to one goal,
// and Dijkstra from one start to every cell (the cost maps used to assign frontiers, as in
// Burgard et al., "Coordinated Multi-Robot Exploration", IEEE T-RO 2005). Both are 8-connected,
// never cut a blocked corner, and weight each step by the cell's near-obstacle factor. A path
// is then simplified into waypoints by line-of-sight shortcuts that never reduce its clearance.
#pragma once

#include <vector>

#include "common/result.h"
#include "exploration/cost_grid.h"
#include "geometry/se2.h"

namespace manifold::exploration {

struct PlanOptions {
  // A start inside the inflated zone (robot pushed near a wall) is moved to the nearest
  // traversable cell within this radius; likewise a goal.
  double snap_radius_m = 0.6;
};

struct Path {
  std::vector<geometry::Point2> points;  // cell centres, start to goal
  double length_m = 0.0;                 // geometric length of `points`
  double cost = 0.0;                     // weighted cost (>= length_m)
};

// A* from start to goal; an Error when either end is blocked or the goal cannot be reached.
Result<Path> PlanPath(const CostGrid& grid, geometry::Point2 start_world,
                      geometry::Point2 goal_world, const PlanOptions& options = {});

// Dijkstra from one start to all cells.
class CostMap {
 public:
  static Result<CostMap> Compute(const CostGrid& grid, geometry::Point2 start_world,
                                 const PlanOptions& options = {});
  // The same in place, reusing this map's buffers; on failure the map reaches nothing.
  Status Recompute(const CostGrid& grid, geometry::Point2 start_world,
                   const PlanOptions& options = {});

  // Weighted cost from the start; +infinity when unreachable or outside.
  double Cost(grid::CellIndex c) const;
  bool Reachable(grid::CellIndex c) const;
  // The cheapest path to a reachable goal cell.
  Result<Path> PathTo(grid::CellIndex goal) const;
  grid::CellIndex start() const { return start_; }

 private:
  geometry::Point2 origin_;
  double resolution_m_ = 0.1;
  int width_ = 0;
  int height_ = 0;
  grid::CellIndex start_;
  std::vector<float> cost_;
  std::vector<int> parent_;
};

// Waypoints for a path: its first point, line-of-sight shortcuts over traversable cells whose
// clearance is at least the least clearance of the stretch they replace, and its last point.
std::vector<geometry::Point2> SimplifyPath(const CostGrid& grid, const Path& path);

// Sum of segment lengths.
double PolylineLength(const std::vector<geometry::Point2>& points);

}  // namespace manifold::exploration
