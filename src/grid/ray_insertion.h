// Inserting laser beams into an occupancy grid. Cells along a beam are traversed exactly
// (Amanatides & Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing", Eurographics 1987):
// every cell the segment passes through is visited once, in order. The cells before the end
// are updated with log_odds_miss, the end cell with log_odds_hit. Within one scan each cell is
// updated at most once and hits take precedence (as Cartographer's probability grid range
// inserter does), so grazing beams do not erase a wall seen by their neighbours.
#pragma once

#include <vector>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"
#include "scan/laser_scan.h"

namespace manifold::grid {

// The cells the segment from -> to passes through, in order, starting with the cell of `from`
// and ending with the cell of `to`. Cells outside the grid are included (they may be).
std::vector<CellIndex> TraceCells(const OccupancyGrid& grid, geometry::Point2 from_world,
                                  geometry::Point2 to_world);

// Updates the cells of one beam: misses before the end cell, then a hit at the end cell when
// `hit`, or a miss there too when not. Grows a growable grid to hold the beam; when it may not
// grow (OccupancyGrid::EnsureContains) nothing changes and the Error is returned.
Status InsertRay(OccupancyGrid& grid, geometry::Point2 from_world, geometry::Point2 to_world,
                 bool hit);

// What a beam contributes: a hit at `end_laser`, free space up to it only, or nothing.
enum class BeamUse { kIgnore, kHit, kFreeOnly };
struct Beam {
  BeamUse use = BeamUse::kIgnore;
  geometry::Point2 end_laser;  // end point in the laser frame
};

// Classifies beam i: a valid echo within max_range_m is a hit; a longer echo is free space up
// to max_range_m; a no-echo beam (+inf or >= 0.999 range_max_m) is free space up to
// min(max_range_m, range_max_m) when clear_no_echo_beams; NaN, negative and too-short
// readings carry no information.
Beam ClassifyBeam(const scan::LaserScan& scan, std::size_t i, const GridOptions& options);

// World rectangle touched by the scan's beams from world_T_robot (uses scan.robot_T_laser).
Bounds ScanBounds(const scan::LaserScan& scan, const geometry::SE2& world_T_robot,
                  const GridOptions& options);

// Inserts a whole scan taken at world_T_robot, as one batch. Grows a growable grid first; when
// it may not grow, the scan is not inserted and the Error is returned (a fixed grid takes the
// part of the scan inside it).
Status InsertScan(OccupancyGrid& grid, const scan::LaserScan& scan,
                  const geometry::SE2& world_T_robot);

}  // namespace manifold::grid
