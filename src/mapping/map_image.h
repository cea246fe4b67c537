// Pictures of an occupancy grid. ToTrinaryImage() gives the ROS map_server/map_saver trinary
// raster; RenderAnnotated() the colour picture a RoboCup Rescue judge or a first responder
// reads (free white, unknown grey, walls black, metric scale bar and 1 m grid, robot paths,
// RFID tags and victims; cf. the RoboCup Rescue Virtual Robots mapping rules, 2006-2009).
// Renderers return images and never write files (io/ writes them).
//
// cv::Mat is only forward-declared here; callers that use the result include
// <opencv2/core.hpp>.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace cv {
class Mat;
}

namespace manifold::mapping {

// map_saver's trinary values.
inline constexpr std::uint8_t kTrinaryOccupied = 0;
inline constexpr std::uint8_t kTrinaryFree = 254;
inline constexpr std::uint8_t kTrinaryUnknown = 205;

// CV_8UC1, width x height of the grid; pixel (row r, column c) shows cell (c, height-1-r),
// so row 0 is the top = highest y, as map_saver writes it.
cv::Mat ToTrinaryImage(const grid::OccupancyGrid& grid);

struct Trajectory {
  std::string label;  // e.g. the robot's name, drawn at the end
  std::vector<geometry::Point2> points_world;
};

enum class LandmarkKind : std::uint8_t { kRfidTag, kVictim };

struct Landmark {
  LandmarkKind kind = LandmarkKind::kRfidTag;
  std::string label;  // tag id or victim name
  geometry::Point2 position_world;
};

struct Annotations {
  std::vector<Trajectory> trajectories;  // one colour each, in order
  std::vector<Landmark> landmarks;
  std::string title;  // drawn in the footer when not empty
};

struct RenderStyle {
  int pixels_per_cell = 2;      // integer upscaling, so labels are legible
  double grid_spacing_m = 1.0;  // faint grid lines on world multiples; 0 = none
  bool scale_bar = true;
};

// CV_8UC3 (BGR) picture of the grid with the annotations: the map in the top
// height * pixels_per_cell rows, a white footer strip with the scale bar and title below it.
cv::Mat RenderAnnotated(const grid::OccupancyGrid& grid, const Annotations& annotations = {},
                        const RenderStyle& style = {});

// Pixel coordinates (x = column, y = row, continuous) of a world point in a picture rendered
// with `pixels_per_cell`.
geometry::Point2 WorldToPixel(const grid::OccupancyGrid& grid, geometry::Point2 p_world,
                              int pixels_per_cell);

}  // namespace manifold::mapping
