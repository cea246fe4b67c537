#include "grid/ray_insertion.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace manifold::grid {
namespace {

// Per-axis state of the traversal: the cell steps by `step`, and t (0 at from, 1 at to) at
// which the next cell boundary on this axis is crossed.
struct Axis {
  int step = 0;
  double t_max = std::numeric_limits<double>::infinity();
  double t_delta = std::numeric_limits<double>::infinity();
  int remaining = 0;
};

Axis MakeAxis(double from, double to, int cell, int end_cell) {
  Axis a;
  a.remaining = std::abs(end_cell - cell);
  const double d = to - from;
  if (d > 0.0) {
    a.step = 1;
    a.t_delta = 1.0 / d;
    a.t_max = (cell + 1 - from) * a.t_delta;
  } else if (d < 0.0) {
    a.step = -1;
    a.t_delta = -1.0 / d;
    a.t_max = (from - cell) * a.t_delta;
  }
  return a;
}

// Calls visit(cell) for every cell before the end cell, in order, and returns the end cell
// (a cell outside any grid, with no visits, for non-finite input).
// Exactly |dx| + |dy| steps are taken, so the walk always ends in the end cell even when
// rounding makes the boundary crossings disagree with the end point.
template <typename Visit>
CellIndex Traverse(const OccupancyGrid& grid, geometry::Point2 from_world,
                   geometry::Point2 to_world, Visit&& visit) {
  const geometry::Point2 g0 = grid.WorldToGrid(from_world);
  const geometry::Point2 g1 = grid.WorldToGrid(to_world);
  if (!std::isfinite(g0.x + g0.y + g1.x + g1.y)) return {std::numeric_limits<int>::min(), 0};
  CellIndex c{static_cast<int>(std::floor(g0.x)), static_cast<int>(std::floor(g0.y))};
  const CellIndex end{static_cast<int>(std::floor(g1.x)), static_cast<int>(std::floor(g1.y))};
  Axis ax = MakeAxis(g0.x, g1.x, c.x, end.x);
  Axis ay = MakeAxis(g0.y, g1.y, c.y, end.y);
  while (ax.remaining + ay.remaining > 0) {
    visit(c);
    const bool step_x = ax.remaining > 0 && (ay.remaining == 0 || ax.t_max < ay.t_max);
    Axis& a = step_x ? ax : ay;
    (step_x ? c.x : c.y) += a.step;
    a.t_max += a.t_delta;
    --a.remaining;
  }
  return end;
}

}  // namespace

std::vector<CellIndex> TraceCells(const OccupancyGrid& grid, geometry::Point2 from_world,
                                  geometry::Point2 to_world) {
  std::vector<CellIndex> cells;
  const CellIndex end =
      Traverse(grid, from_world, to_world, [&](CellIndex c) { cells.push_back(c); });
  cells.push_back(end);
  return cells;
}

Status InsertRay(OccupancyGrid& grid, geometry::Point2 from_world, geometry::Point2 to_world,
                 bool hit) {
  const GridOptions& o = grid.options();
  if (Status st = grid.EnsureContains(
          {{std::min(from_world.x, to_world.x), std::min(from_world.y, to_world.y)},
           {std::max(from_world.x, to_world.x), std::max(from_world.y, to_world.y)}});
      !st) {
    return st;
  }
  const CellIndex end =
      Traverse(grid, from_world, to_world, [&](CellIndex c) { grid.Update(c, o.log_odds_miss); });
  grid.Update(end, hit ? o.log_odds_hit : o.log_odds_miss);
  return OkStatus();
}

Beam ClassifyBeam(const scan::LaserScan& scan, std::size_t i, const GridOptions& o) {
  const double r = scan.ranges_m[i];
  const auto at = [&](double range) {
    const geometry::Point2& d = scan::BeamDirections(scan)[i];
    return geometry::Point2{range * d.x, range * d.y};
  };
  if (std::isnan(r) || r < 0.0 || r <= scan.range_min_m) return {};
  const bool no_echo = std::isinf(r) || (scan.range_max_m > 0.0 && r >= 0.999 * scan.range_max_m);
  if (no_echo) {
    if (!o.clear_no_echo_beams) return {};
    const double reach =
        scan.range_max_m > 0.0 ? std::min(o.max_range_m, scan.range_max_m) : o.max_range_m;
    return {BeamUse::kFreeOnly, at(reach)};
  }
  if (r > o.max_range_m) return {BeamUse::kFreeOnly, at(o.max_range_m)};
  return {BeamUse::kHit, at(r)};
}

Bounds ScanBounds(const scan::LaserScan& scan, const geometry::SE2& world_T_robot,
                  const GridOptions& options) {
  const geometry::SE2 world_T_laser = world_T_robot * scan.robot_T_laser;
  const geometry::Point2 o = world_T_laser.translation();
  Bounds b{o, o};
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const Beam beam = ClassifyBeam(scan, i, options);
    if (beam.use == BeamUse::kIgnore) continue;
    const geometry::Point2 p = world_T_laser * beam.end_laser;
    b.min = {std::min(b.min.x, p.x), std::min(b.min.y, p.y)};
    b.max = {std::max(b.max.x, p.x), std::max(b.max.y, p.y)};
  }
  return b;
}

Status InsertScan(OccupancyGrid& grid, const scan::LaserScan& scan,
                  const geometry::SE2& world_T_robot) {
  const GridOptions& o = grid.options();
  if (grid.growable()) {
    if (Status st = grid.EnsureContains(ScanBounds(scan, world_T_robot, o)); !st) return st;
  }
  const geometry::SE2 world_T_laser = world_T_robot * scan.robot_T_laser;
  const geometry::Point2 origin = world_T_laser.translation();
  std::vector<Beam> beams(scan.ranges_m.size());
  grid.BeginBatch();
  // Hits first, so that the misses of this scan skip the cells it saw as occupied.
  for (std::size_t i = 0; i < beams.size(); ++i) {
    beams[i] = ClassifyBeam(scan, i, o);
    if (beams[i].use == BeamUse::kIgnore) continue;
    beams[i].end_laser = world_T_laser * beams[i].end_laser;  // now in the world frame
    if (beams[i].use == BeamUse::kHit) {
      grid.UpdateOnce(grid.WorldToCell(beams[i].end_laser), o.log_odds_hit);
    }
  }
  const auto miss = [&](CellIndex c) { grid.UpdateOnce(c, o.log_odds_miss); };
  for (const Beam& beam : beams) {
    if (beam.use == BeamUse::kIgnore) continue;
    const CellIndex end = Traverse(grid, origin, beam.end_laser, miss);
    if (beam.use == BeamUse::kFreeOnly) miss(end);
  }
  return OkStatus();
}

}  // namespace manifold::grid
