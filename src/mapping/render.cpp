#include "mapping/render.h"

#include <algorithm>

#include "grid/ray_insertion.h"

namespace manifold::mapping {

grid::Bounds ScansBounds(std::span<const PosedScan> scans, const grid::GridOptions& options,
                         double margin_m) {
  bool any = false;
  grid::Bounds b;
  const auto add = [&](const grid::Bounds& r) {
    b = any ? grid::Bounds{{std::min(b.min.x, r.min.x), std::min(b.min.y, r.min.y)},
                           {std::max(b.max.x, r.max.x), std::max(b.max.y, r.max.y)}}
            : r;
    any = true;
  };
  for (const PosedScan& s : scans) {
    if (s.scan != nullptr) {
      add(grid::ScanBounds(*s.scan, s.world_T_robot, options));
    } else {
      add({s.world_T_robot.translation(), s.world_T_robot.translation()});
    }
  }
  return {{b.min.x - margin_m, b.min.y - margin_m}, {b.max.x + margin_m, b.max.y + margin_m}};
}

double ResolutionWithin(const grid::Bounds& bounds, double resolution_m, double max_cells) {
  if (!(max_cells > 0.0)) return resolution_m;
  const double area_m2 = std::max(0.0, bounds.max.x - bounds.min.x) *
                         std::max(0.0, bounds.max.y - bounds.min.y);
  double r = resolution_m;
  while (area_m2 / (r * r) > max_cells) r *= 2.0;
  return r;
}

grid::OccupancyGrid RenderGrid(std::span<const PosedScan> scans, const grid::GridOptions& options,
                               double margin_m) {
  return RenderGrid(scans, ScansBounds(scans, options, margin_m), options);
}

grid::OccupancyGrid RenderGrid(std::span<const PosedScan> scans, const grid::Bounds& bounds,
                               const grid::GridOptions& options) {
  grid::OccupancyGrid grid = grid::OccupancyGrid::FromBounds(bounds, options);
  for (const PosedScan& s : scans) {
    // A fixed grid takes the part of each scan inside it: no error to handle.
    if (s.scan != nullptr) static_cast<void>(grid::InsertScan(grid, *s.scan, s.world_T_robot));
  }
  return grid;
}

}  // namespace manifold::mapping
