// How true a cleared layer is (mapping/cleared_area.h): of the area an estimate marks cleared,
// the share that truly was in the victim sensor's view, and of the truly viewed area, the share
// the estimate marks. Both layers are compared in world coordinates (each estimated cell by its
// centre in the truth's grid, and back), so grids may differ in origin and resolution. The truth
// layer is the same computation on the true map from the true poses (or the simulator's own,
// when it records one).
#pragma once

#include <cstdint>
#include <span>

#include "grid/occupancy_grid.h"

namespace manifold::evaluation {

struct ClearedScore {
  double estimate_m2 = 0.0;  // marked cleared by the estimate
  double truth_m2 = 0.0;     // truly in view
  double precision = 0.0;    // of estimate_m2, the share truly in view (0 when nothing marked)
  double recall = 0.0;       // of truth_m2, the share marked (0 when nothing was in view)
};

ClearedScore ScoreCleared(const grid::OccupancyGrid& estimate_grid,
                          std::span<const std::uint8_t> estimate_cells,
                          const grid::OccupancyGrid& truth_grid,
                          std::span<const std::uint8_t> truth_cells);

}  // namespace manifold::evaluation
