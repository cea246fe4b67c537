// How sharply a trajectory places its scans, with no reference needed: the number of distinct
// grid cells that the scans' endpoints hit when each scan is placed at its pose. A trajectory
// that misplaces scans smears each wall over more cells, so fewer cells is sharper. Compared
// between two trajectories of the same scans (ours and a reference's), the ratio tells whose
// map is sharper; summed over short windows of consecutive scans it measures local consistency
// (the front end's steps), over the whole log the global consistency (loop closing). This is the
// idea of map-entropy measures (Droeschel et al.), reduced to a count of occupied cells.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/se2.h"

namespace manifold::evaluation {

struct Sharpness {
  std::size_t cells = 0;          // distinct cells hit by all scans together
  std::size_t window_cells = 0;   // summed over windows of `window` consecutive scans
};

// `points[k]`: scan k's endpoints in its robot frame; `poses[k]`: its world_T_robot. Scans
// beyond the shorter of the two are ignored. `window` 0 leaves window_cells 0.
Sharpness MapSharpness(const std::vector<std::vector<geometry::Point2>>& points,
                       const std::vector<geometry::SE2>& poses, double cell_m = 0.1,
                       std::size_t window = 20);

}  // namespace manifold::evaluation
