// The map as the web page gets it: one byte per cell (unknown / free / occupied), made from an
// occupancy grid in one pass, and reduced to fit a pixel budget before it is sent. Pure.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::web {

enum MapCell : std::uint8_t { kMapUnknown = 0, kMapFree = 1, kMapOccupied = 2 };

struct MapImage {
  std::uint64_t revision = 0;     // the publisher changes it whenever the cells change
  double resolution_m = 0.05;     // cell side
  geometry::Point2 origin_world;  // lower-left corner of cell (0, 0)
  int width = 0, height = 0;
  std::vector<std::uint8_t> cells;  // MapCell, row-major, row 0 = lowest y (as the grid)

  bool empty() const { return width <= 0 || height <= 0; }
};

// The grid's trinary states (grid::OccupancyGrid::State) as a MapImage.
MapImage MapImageFromGrid(const grid::OccupancyGrid& grid, std::uint64_t revision);

// Each factor x factor block becomes one cell: occupied when any cell in it is, else free when
// any is, else unknown, so thin walls survive. factor <= 1 returns a copy.
MapImage Downscale(const MapImage& image, int factor);

// The smallest factor that makes both sides at most max_side_px (1 when it fits).
int DownscaleFactor(const MapImage& image, int max_side_px);

}  // namespace manifold::web
