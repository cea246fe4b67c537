// Test support: a polygon world of line segments and a ray-casting laser with Gaussian range
// noise, so matcher tests can build scans from known poses with a fixed seed.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::matching::testing {

struct Segment {
  geometry::Point2 a, b;
};

struct World {
  std::vector<Segment> segments;
  void AddBox(double x0, double y0, double x1, double y1);  // axis-aligned rectangle outline
};

// An 8 x 6 m room with three boxes of different sizes (well constrained).
World RoomWithBoxes();
// Two parallel walls 2 m apart, 200 m long, nothing else (one free direction: x).
World Corridor();
// A different room: a 3 x 3 m square far away from the origin (no overlap with the others).
World OtherRoom();

struct LaserSpec {
  int beams = 361;
  double fov_rad = 3.141592653589793;
  double range_max_m = 30.0;
  double range_sigma_m = 0.01;
};

// Poses driving `laps` times around the polygon `corners` (counter-clockwise), one every step_m
// along each side, then turning on the spot at each corner in turn_step_rad steps.
std::vector<geometry::SE2> PolygonLaps(const std::vector<geometry::Point2>& corners, int laps,
                                       double step_m = 0.1, double turn_step_rad = 0.05);

// Scan taken from world_T_robot with the laser mounted at robot_T_laser; noise from `seed`.
scan::LaserScan Cast(const World& world, const geometry::SE2& world_T_robot, const LaserSpec& spec,
                     std::uint64_t seed, const geometry::SE2& robot_T_laser = {});

}  // namespace manifold::matching::testing
