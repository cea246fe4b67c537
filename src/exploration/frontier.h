// Frontier-based exploration (Yamauchi, "A Frontier-Based Approach for Autonomous
// Exploration", CIRA 1997): a frontier cell is a known-free cell next to unknown space; frontier
// cells are grouped into connected regions, and each region big enough to matter gets a goal
// the robot can stand on. Works on the planning raster (cost_grid.h), whose downsampling also
// closes the sub-cell gaps between distant beams that would otherwise look like tiny frontiers.
#pragma once

#include <optional>
#include <vector>

#include "exploration/cost_grid.h"
#include "geometry/se2.h"

namespace manifold::exploration {

struct FrontierOptions {
  // A free cell is a frontier cell when a 4-neighbour (or, when true, an 8-neighbour) is unknown.
  bool eight_neighbour_unknown = false;
  // Frontier cells are clustered 8-connected; regions smaller than this are ignored (in planning
  // cells, and in metres of cells * resolution).
  int min_size_cells = 4;
  double min_size_m = 0.4;
  // When no frontier cell of a region is traversable (a frontier hugging a wall), the goal may
  // be any traversable free cell within this distance of one of its cells.
  double goal_search_radius_m = 0.3;
};

struct Frontier {
  std::vector<grid::CellIndex> cells;  // planning cells, in raster order
  int size_cells = 0;
  double size_m = 0.0;  // size_cells * resolution: roughly the length of the opening
  geometry::Point2 centroid_world;
  // The traversable cell of the region (or near it) closest to the centroid; none when the
  // region cannot be stood at.
  std::optional<grid::CellIndex> goal_cell;
  geometry::Point2 goal_world;
};

// Whether c is a frontier cell of the grid.
bool IsFrontierCell(const CostGrid& grid, grid::CellIndex c, bool eight_neighbour_unknown = false);

// All frontier regions of at least the minimum size, ordered by their first cell in raster
// order (row 0 first), so the output is deterministic.
std::vector<Frontier> FindFrontiers(const CostGrid& grid, const FrontierOptions& options = {});

}  // namespace manifold::exploration
