// Rendering the manifold into an occupancy grid (Pfingsthorn, Slamet, Visser, "A Scalable
// Hybrid Multi-Robot SLAM Method for Highly Detailed Maps", RoboCup 2007, sec. 3): a node keeps
// its raw scan, so a map is made on demand by inserting every node's scan at the node's current
// pose. Moving nodes never invalidates scans; rendering again gives the corrected map.
#pragma once

#include <span>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"
#include "scan/laser_scan.h"

namespace manifold::mapping {

// One scan placed in the world: a graph node's raw scan at the node's current pose.
// The scan is borrowed and must outlive the call it is passed to.
struct PosedScan {
  geometry::SE2 world_T_robot;
  const scan::LaserScan* scan = nullptr;
};

// Union of the rectangles the scans' beams touch, grown by margin_m on every side.
// An empty list (or only null scans) gives the poses' box, or a zero box at the origin.
grid::Bounds ScansBounds(std::span<const PosedScan> scans, const grid::GridOptions& options,
                         double margin_m = 1.0);

// The resolution at which `bounds` takes at most max_cells cells: resolution_m itself, or the
// smallest doubling of it (2x, 4x, ...) that fits. max_cells <= 0 means no limit.
double ResolutionWithin(const grid::Bounds& bounds, double resolution_m, double max_cells);

// A fixed-size grid covering ScansBounds(), with every scan inserted in order. Null scans
// are skipped.
grid::OccupancyGrid RenderGrid(std::span<const PosedScan> scans,
                               const grid::GridOptions& options = {}, double margin_m = 1.0);
// The same over `bounds`, the scans' ScansBounds() computed once by a caller that needs them
// too.
grid::OccupancyGrid RenderGrid(std::span<const PosedScan> scans, const grid::Bounds& bounds,
                               const grid::GridOptions& options);

}  // namespace manifold::mapping
