// A north-up raster laid over the world frame, as the exported maps are (jury layer, annotated
// map, GeoTIFFs): square pixels of pixel_size_m, x (east) growing with the column, y (north)
// growing upwards, so row 0 is the northern edge. Pixel (col, row) covers
//   x in [left + col * s, left + (col + 1) * s),  y in (top - (row + 1) * s, top - row * s].
#pragma once

#include <cstdint>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::mapping {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct RasterFrame {
  geometry::Point2 top_left_world;  // corner of pixel (0, 0)
  double pixel_size_m = 1.0 / 30.0;
  int width_px = 0;
  int height_px = 0;

  // Continuous pixel coordinates (x = column, y = row) of a world point.
  geometry::Point2 ToPixel(geometry::Point2 p_world) const {
    return {(p_world.x - top_left_world.x) / pixel_size_m,
            (top_left_world.y - p_world.y) / pixel_size_m};
  }
  geometry::Point2 PixelCentre(int col, int row) const {
    return {top_left_world.x + (col + 0.5) * pixel_size_m,
            top_left_world.y - (row + 0.5) * pixel_size_m};
  }
  // The same pixels with `left`, `top`, `right`, `bottom` pixels added around them.
  RasterFrame Padded(int left, int top, int right, int bottom) const {
    return {{top_left_world.x - left * pixel_size_m, top_left_world.y + top * pixel_size_m},
            pixel_size_m,
            width_px + left + right,
            height_px + top + bottom};
  }
};

// The frame at pixels_per_m whose top-left corner is the grid's top-left corner and which covers
// the whole grid (the last column and row may reach past it).
RasterFrame FrameOverGrid(const grid::OccupancyGrid& grid, double pixels_per_m);

}  // namespace manifold::mapping
