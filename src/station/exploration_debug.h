// The exploration as the station sees it, for debugging a mission (MANIFOLD_DEBUG_EXPLORE=1):
// every frontier of the live map with each robot's path cost to its goal, and the planning
// grid as a picture. This is how corridors closed by debris were found.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "exploration/explorer.h"
#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::station {

// Says one line per frontier ("frontier k size s at x,y cost c1 c2 ..."; "-" where a robot has
// no pose or the frontier no goal) and writes <prefix>.png (planning grid, 4x: black occupied,
// white traversable, pink free but too close to a wall, grey unknown, green robots) and
// <prefix>.pgm/.yaml (the live map, map_server). Write errors are ignored: it is a debug aid.
void DebugExploration(const grid::OccupancyGrid& map, const exploration::ExplorerOptions& options,
                      const std::vector<std::optional<geometry::Point2>>& robots,
                      const std::string& prefix,
                      const std::function<void(const std::string&)>& say);

}  // namespace manifold::station
