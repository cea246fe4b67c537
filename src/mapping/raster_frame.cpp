#include "mapping/raster_frame.h"

#include <cmath>

namespace manifold::mapping {

RasterFrame FrameOverGrid(const grid::OccupancyGrid& grid, double pixels_per_m) {
  const grid::Bounds b = grid.WorldBounds();
  RasterFrame f;
  f.pixel_size_m = 1.0 / pixels_per_m;
  f.top_left_world = {b.min.x, b.max.y};
  // A hair below a whole number of pixels is that number (0.05 m cells at 30 px/m: 1.5 px each).
  const auto count = [&](double length_m) {
    return static_cast<int>(std::ceil(length_m * pixels_per_m - 1e-6));
  };
  f.width_px = grid.empty() ? 0 : count(b.max.x - b.min.x);
  f.height_px = grid.empty() ? 0 : count(b.max.y - b.min.y);
  return f;
}

}  // namespace manifold::mapping
