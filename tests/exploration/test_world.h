// Test helpers for the exploration tests over the shared segment world (support/): synthetic
// grids, 180-degree scans and a P2AT skid-steer kinematic model.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "exploration/controller.h"
#include "geometry/se2.h"
#include "grid/occupancy_grid.h"
#include "scan/laser_scan.h"
#include "support/synthetic_world.h"

namespace manifold::exploration::testing {

using geometry::Point2;

using manifold::testing::World;

// Two 4 x 4 m rooms side by side, joined by a 1.2 m door in the middle wall, a crate in the
// right room.
inline World TwoRooms() {
  World w;
  w.AddBox(0.0, 0.0, 8.0, 4.0);
  w.segments.push_back({{4.0, 0.0}, {4.0, 1.4}});
  w.segments.push_back({{4.0, 2.6}, {4.0, 4.0}});
  w.AddBox(5.8, 0.8, 6.6, 1.6);
  return w;
}

// A 180-degree scan of the world from the pose (laser at the robot centre).
inline scan::LaserScan SimulateScan(const World& world, const geometry::SE2& world_T_robot,
                                    int beams = 181, double range_max_m = 8.0) {
  scan::LaserScan scan;
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / (beams - 1);
  scan.range_min_m = 0.05;
  scan.range_max_m = range_max_m;
  for (int i = 0; i < beams; ++i) {
    const double r =
        world.Cast(world_T_robot.translation(), world_T_robot.theta() + scan.BeamAngle(i));
    scan.ranges_m.push_back(static_cast<float>(r < range_max_m ? r : range_max_m));
  }
  return scan;
}

// A scan whose beams hit the given points (robot frame), all other beams without echo.
inline scan::LaserScan ScanOfPoints(const std::vector<Point2>& points_robot) {
  scan::LaserScan scan;
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / 180;
  scan.range_min_m = 0.05;
  scan.range_max_m = 8.0;
  scan.ranges_m.assign(181, 8.0f);
  for (const auto& p : points_robot) {
    const int i = static_cast<int>(
        std::lround((std::atan2(p.y, p.x) - scan.angle_min_rad) / scan.angle_increment_rad));
    if (i >= 0 && i < 181)
      scan.ranges_m[i] = std::min(scan.ranges_m[i], static_cast<float>(p.Norm()));
  }
  return scan;
}

// Integrates the skid-steer model for dt from wheel speeds (exact arc).
inline geometry::SE2 Drive(const geometry::SE2& pose, const WheelCommand& wheels, double dt,
                           const ControllerOptions& options = {}) {
  const Velocity v = FromWheelSpeeds(wheels, options);
  return pose * geometry::SE2::Exp({v.v_mps * dt, 0.0, v.omega_radps * dt});
}

// A grid with every cell set by `state(world point)`.
template <typename StateOf>
grid::OccupancyGrid MakeGrid(Point2 origin, double width_m, double height_m, StateOf&& state,
                             double resolution_m = 0.05) {
  grid::GridOptions options;
  options.resolution_m = resolution_m;
  grid::OccupancyGrid g(options, origin, static_cast<int>(std::lround(width_m / resolution_m)),
                        static_cast<int>(std::lround(height_m / resolution_m)));
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      switch (state(g.CellCenter({x, y}))) {
        case grid::CellState::kFree:
          g.SetLogOdds({x, y}, -2.0f);
          break;
        case grid::CellState::kOccupied:
          g.SetLogOdds({x, y}, 3.5f);
          break;
        case grid::CellState::kUnknown:
          break;
      }
    }
  }
  return g;
}

}  // namespace manifold::exploration::testing
