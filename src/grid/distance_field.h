// Distance from every cell of a grid to the nearest occupied cell: the exact Euclidean distance
// transform of Felzenszwalb & Huttenlocher ("Distance Transforms of Sampled Functions", Theory
// of Computing 8, 2012), one pass over columns and one over rows, O(cells). Scan matchers use
// it as a likelihood field (Thrun et al., "Probabilistic Robotics", 6.4); map evaluation uses
// it to ask how far an estimated wall is from a true one.
#pragma once

#include <vector>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::grid {

class DistanceField {
 public:
  // Distances between cell centres of `grid` and its nearest occupied cell (CellState
  // kOccupied), capped at max_distance_m (also the value when nothing is occupied).
  static DistanceField FromOccupied(const OccupancyGrid& grid, double max_distance_m);
  // The same for an explicit raster: occupied[y * width + x], row 0 = lowest y.
  static DistanceField FromRaster(const std::vector<bool>& occupied, int width, int height,
                                  geometry::Point2 origin_world, double resolution_m,
                                  double max_distance_m);

  // Distance in metres at the cell holding p; max_distance_m outside the raster.
  double DistanceAt(geometry::Point2 p_world) const;
  double Distance(CellIndex c) const;

  int width() const { return width_; }
  int height() const { return height_; }
  double max_distance_m() const { return max_distance_m_; }

 private:
  int width_ = 0;
  int height_ = 0;
  geometry::Point2 origin_;
  double resolution_m_ = 0.05;
  double max_distance_m_ = 0.0;
  std::vector<float> distance_m_;
};

}  // namespace manifold::grid
