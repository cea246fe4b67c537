// The cleared area of a mission: the free space the victim sensor looked at, so searched for
// victims (RoboCup Rescue Virtual Robots, the "cleared" layer of the jury map, 2007-2010 rules).
// From every pose at which the sensor ran, rays fan over its field of view up to its range
// through the occupancy grid (Amanatides & Woo traversal, as grid/ray_insertion.h); a ray marks
// the free cells it crosses whose centre lies in the sensor's cone (within range and half the
// field of view), and stops at the first occupied cell, so walls hide what is behind them. Unknown
// cells are not marked; a ray crosses at most max_unknown_run_cells of them in a row (the holes
// between far laser beams) and stops at a longer run, since what lies there was never seen to be
// free. Pure: values in, a mask out.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::mapping {

// The victim sensor's view, as its GETCONF / GETGEO replies give it.
struct VictimSensorView {
  double range_m = 6.0;
  double fov_rad = 0.6981;       // full opening angle, centred on the sensor's x axis
  geometry::SE2 robot_T_sensor;  // mount on the robot
};

struct ClearedOptions {
  // Angle between rays; 0 = half a cell at full range (no cell within range is skipped).
  double ray_step_rad = 0.0;
  int max_unknown_run_cells = 2;
};

struct ClearedArea {
  std::vector<std::uint8_t> cells;  // the grid's layout (row 0 = lowest y); 1 = cleared
  std::size_t cleared_cells = 0;
  double area_m2 = 0.0;
};

// world_T_robot: every pose at which the sensor ran, in any order.
ClearedArea ComputeClearedArea(const grid::OccupancyGrid& grid, const VictimSensorView& view,
                               std::span<const geometry::SE2> world_T_robot,
                               const ClearedOptions& options = {});

// Area of the grid's free cells, m² (the explored area).
double FreeArea(const grid::OccupancyGrid& grid);

}  // namespace manifold::mapping
