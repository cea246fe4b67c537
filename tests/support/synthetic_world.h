// Test support: a world of wall segments and a ray-casting laser (ideal, or with Gaussian range
// noise from a fixed seed), so tests can build scans from known poses and recover the truth.
// The one synthetic world of the tests (grid, matching, slam, mapping, exploration, station).
#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::testing {

struct Segment {
  geometry::Point2 a, b;
};

// The outline of the axis-aligned rectangle [x0, x1] x [y0, y1].
std::vector<Segment> Rectangle(double x0, double y0, double x1, double y1);
double DistanceToSegment(geometry::Point2 p, const Segment& s);
double DistanceToWalls(geometry::Point2 p, const std::vector<Segment>& walls);
// Distance along the ray from o at world angle angle_rad to the nearest segment, +inf if none.
double CastRay(const std::vector<Segment>& walls, geometry::Point2 o, double angle_rad);

struct World {
  std::vector<Segment> segments;
  void AddBox(double x0, double y0, double x1, double y1);  // axis-aligned rectangle outline
  double Clearance(geometry::Point2 p) const { return DistanceToWalls(p, segments); }
  double Cast(geometry::Point2 o, double angle_rad) const { return CastRay(segments, o, angle_rad); }
};

// An 8 x 6 m room with three boxes of different sizes (well constrained).
World RoomWithBoxes();
// Two parallel walls 2 m apart, 200 m long, nothing else (one free direction: x).
World Corridor();
// A loop of offices: a ring corridor 2-5 m wide inside [-6, 14] x [-5, 11] around an 8 x 6 m
// block ([0, 8] x [0, 6]), with clutter that makes every stretch constrained.
World OfficeLoop();
// A different room: a 3 x 3 m square far away from the origin (no overlap with the others).
World OtherRoom();

struct LaserSpec {
  int beams = 361;
  double fov_rad = std::numbers::pi;
  double range_max_m = 30.0;
  double range_sigma_m = 0.01;
  double range_min_m = 0.05;
};

// Scan taken from world_T_robot with the laser mounted at robot_T_laser; range noise from
// `seed` (one draw per beam); a beam without echo reads range_max_m.
scan::LaserScan Cast(const World& world, const geometry::SE2& world_T_robot, const LaserSpec& spec,
                     std::uint64_t seed, const geometry::SE2& robot_T_laser = {});

// An ideal (noise-free) scan of `walls`, range_min 0.1 m; no echo reads range_max_m.
scan::LaserScan SimulateScan(const std::vector<Segment>& walls, const geometry::SE2& world_T_robot,
                             int beams = 361, double fov_rad = std::numbers::pi,
                             double range_max_m = 20.0, const geometry::SE2& robot_T_laser = {});

// A 10 m x 8 m room ([-4, 6] x [-3, 5]) with a 1 m square pillar ([1, 2] x [0.5, 1.5]), and an
// ideal 361-beam scan (laser 0.1 m ahead of the robot) from each of 40 poses on an ellipse
// around the pillar, heading along it.
struct PillarRoom {
  std::vector<Segment> walls;
  std::vector<geometry::SE2> poses;
  std::vector<scan::LaserScan> scans;
  bool InFreeSpace(geometry::Point2 p, double clearance_m) const;
};
PillarRoom MakePillarRoom();

// Poses driving `laps` times around the polygon `corners` (counter-clockwise), one every step_m
// along each side, then turning on the spot at each corner in turn_step_rad steps.
std::vector<geometry::SE2> PolygonLaps(const std::vector<geometry::Point2>& corners, int laps,
                                       double step_m = 0.1, double turn_step_rad = 0.05);

}  // namespace manifold::testing
