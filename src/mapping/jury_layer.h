// The exported map rasters at the judges' resolution (30 px/m by default), sampled from the
// occupancy grid at each pixel's centre (nearest cell, no interpolation, no anti-aliasing):
// - the jury layer of the RoboCup Rescue Virtual Robots scoring tool, in exactly four pure
//   colours: unknown blue #0000FF, free white #FFFFFF, obstacles black #000000 and cleared
//   (free space the victim sensor saw, cleared_area.h) green #00FF00;
// - the plain map, in map_saver's trinary grey values (map_image.h), for GIS users.
// Pixels past the grid's edge are unknown. Pure: values in, cv::Mat out.
#pragma once

#include <cstdint>
#include <span>

#include "grid/occupancy_grid.h"
#include "mapping/raster_frame.h"

namespace cv {
class Mat;
}

namespace manifold::mapping {

inline constexpr Rgb kJuryUnknown{0, 0, 255};
inline constexpr Rgb kJuryFree{255, 255, 255};
inline constexpr Rgb kJuryOccupied{0, 0, 0};
inline constexpr Rgb kJuryCleared{0, 255, 0};

// CV_8UC3 (BGR) of frame's size. `cleared` is empty or has one entry per grid cell (the grid's
// layout, cleared_area.h); a free cell marked there is drawn cleared.
cv::Mat RenderJuryLayer(const grid::OccupancyGrid& grid, std::span<const std::uint8_t> cleared,
                        const RasterFrame& frame);

// CV_8UC1 of frame's size: 0 occupied, 254 free, 205 unknown.
cv::Mat RenderTrinaryMap(const grid::OccupancyGrid& grid, const RasterFrame& frame);

}  // namespace manifold::mapping
