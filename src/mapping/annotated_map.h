// The annotated map handed to the judges beside the jury layer (RoboCup Rescue Virtual Robots
// mapping rules, 2006-2010): the map at 30 px/m (free white, unknown grey, obstacles black,
// cleared free space pale green), a 1 m grid, the robots' paths in distinct colours with their
// start (blue) and end (yellow) positions, victims as red crosses with their numbers, RFID tags
// (filled: found in the world, hollow: dropped by the team), a title (team, mission, time,
// counts), metre axes along the left and bottom edges, and a side panel with the legend, a
// north arrow (world +y is north) and a scale bar. Pure: values in, cv::Mat out.
#pragma once

#include <cstdint>
#include <span>

#include "grid/occupancy_grid.h"
#include "mapping/raster_frame.h"
#include "mapping/report_input.h"

namespace cv {
class Mat;
}

namespace manifold::mapping {

struct AnnotatedMapOptions {
  double pixels_per_m = 30.0;
  double grid_spacing_m = 1.0;  // 0 = no grid
};

// Draws the picture into `out` (CV_8UC3, BGR) and returns where it lies: the frame of the whole
// picture, margins and panel included, so that the map part of it is geo-referenced exactly (a
// GeoTIFF of the picture places the map right; the margins merely reach past it).
// `cleared` is empty or has one entry per grid cell (cleared_area.h).
RasterFrame RenderAnnotatedMap(const grid::OccupancyGrid& grid,
                               std::span<const std::uint8_t> cleared, const ReportInput& input,
                               cv::Mat& out, const AnnotatedMapOptions& options = {});

// The colour (RGB) of the i-th robot's path: distinct from one another and from the markers'
// blue, yellow, red and orange.
Rgb PathColourOf(std::size_t i);

}  // namespace manifold::mapping
