// Synthetic worlds for the simulator tests: a walled rectangular room with optional boxes.
#pragma once

#include <cmath>

#include "sim/simulation.h"
#include "sim/world.h"

namespace manifold::sim::testing {

constexpr double kRes = 0.05;
constexpr int kWallCells = 3;  // walls 0.15 m thick

// Blocks every cell whose centre lies in [x0, x1) x [y0, y1).
inline void AddBox(World& w, double x0, double y0, double x1, double y1) {
  for (int r = 0; r < w.map.height(); ++r) {
    for (int c = 0; c < w.map.width(); ++c) {
      const double x = w.map.origin().x + (c + 0.5) * w.map.resolution_m();
      const double y = w.map.origin().y + (r + 0.5) * w.map.resolution_m();
      if (x >= x0 && x < x1 && y >= y0 && y < y1) w.map.SetBlocked(c, r, true);
    }
  }
}

// A width x height metre room with its lower-left corner at the origin; the inner faces of
// its walls are at x = 0.15, x = width - 0.15, y = 0.15, y = height - 0.15.
inline World MakeRoom(double width_m = 10.0, double height_m = 8.0) {
  World w;
  w.name = "TestRoom";
  const int cols = static_cast<int>(std::lround(width_m / kRes));
  const int rows = static_cast<int>(std::lround(height_m / kRes));
  w.map = OccupancyMap(cols, rows, kRes, {0.0, 0.0});
  const double t = kWallCells * kRes;
  AddBox(w, 0, 0, width_m, t);
  AddBox(w, 0, height_m - t, width_m, height_m);
  AddBox(w, 0, 0, t, height_m);
  AddBox(w, width_m - t, 0, width_m, height_m);
  return w;
}

// Options without any noise, for exact geometry checks.
inline SimOptions NoiseFree() {
  SimOptions o;
  o.laser.noise_sigma_m = 0.0;
  o.odometry.slip_sigma_sqrt_m = 0.0;
  o.ins.translation_sigma_sqrt_m = 0.0;
  o.ins.yaw_sigma_sqrt_s = 0.0;
  o.ins.yaw_bias_sigma_rad_s = 0.0;
  return o;
}

template <typename T>
std::vector<T> EventsOf(const std::vector<SensorEvent>& events, RobotHandle robot) {
  std::vector<T> out;
  for (const SensorEvent& e : events) {
    if (const T* t = std::get_if<T>(&e); t != nullptr && t->robot == robot) out.push_back(*t);
  }
  return out;
}

}  // namespace manifold::sim::testing
