// Map quality against ground truth, in the spirit of the RoboCup Rescue Virtual Robots map
// metrics (coverage and accuracy; Balaguer, Balakirsky, Carpin, Visser, "Evaluating maps
// produced by urban search and rescue robots", 2009) and Schwertfeger's map-evaluation work:
// - coverage: of the true free space reachable from the robots' start points, the fraction
//   the estimate calls free;
// - precision: of the estimate's occupied cells, the fraction within wall_tolerance_m of a
//   true wall;
// - wall recall: of the true walls that border reachable free space, the fraction with an
//   estimated wall within wall_tolerance_m.
// Grids are compared in world coordinates, so resolutions and origins may differ.
#pragma once

#include <cstddef>
#include <span>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::evaluation {

struct MapQuality {
  double coverage = 0.0;
  double precision = 0.0;
  double wall_recall = 0.0;
  std::size_t reachable_free_cells = 0;  // truth cells
  std::size_t covered_free_cells = 0;    // truth cells the estimate calls free
  std::size_t estimate_occupied_cells = 0;
  std::size_t estimate_occupied_near_wall = 0;
  std::size_t visible_wall_cells = 0;  // truth walls bordering reachable free space
  std::size_t visible_walls_found = 0;
};

// `truth` is read by CellState (a map_server world read by io::ReadMapServer qualifies).
// Reachable free space is the 4-connected free space of the truth that contains a start point;
// with no start points, all truth free space counts. A start point in a wall or outside the
// truth is ignored. Ratios with an empty denominator are 0.
MapQuality CompareMaps(const grid::OccupancyGrid& estimate, const grid::OccupancyGrid& truth,
                   std::span<const geometry::Point2> start_points_world,
                   double wall_tolerance_m = 0.10);

}  // namespace manifold::evaluation
