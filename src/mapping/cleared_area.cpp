#include "mapping/cleared_area.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manifold::mapping {
namespace {

using geometry::Point2;

// The grid's cell states, looked up once instead of once per ray step.
std::vector<grid::CellState> States(const grid::OccupancyGrid& grid) {
  std::vector<grid::CellState> s(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) s[grid.Linear({x, y})] = grid.State({x, y});
  }
  return s;
}

// A cell counts as seen when its centre lies in the sensor's cone: within range of the sensor
// and within half the field of view of its axis (continuous grid coordinates).
struct Cone {
  Point2 origin;
  Point2 axis;  // unit
  double range = 0.0;
  double cos_half_fov = 1.0;

  bool Holds(Point2 p) const {
    const Point2 v = p - origin;
    const double d2 = v.SquaredNorm();
    if (d2 > range * range) return false;
    // v.axis >= |v| cos(fov/2), squared without a root (cos_half_fov >= 0 for fov <= pi).
    const double along = v.Dot(axis);
    if (cos_half_fov >= 0.0)
      return along >= 0.0 && along * along >= d2 * cos_half_fov * cos_half_fov;
    return along >= -std::sqrt(d2) * -cos_half_fov;
  }
};

struct Caster {
  const grid::OccupancyGrid& grid;
  const std::vector<grid::CellState>& states;
  int max_unknown_run;
  std::vector<std::uint8_t>& cleared;
  Cone cone;

  // Walks the cells from g0 (continuous grid coordinates) along the unit direction d for
  // length cells (Amanatides & Woo), marking the free cells in the cone, until a wall, a long
  // unknown run or the grid's edge.
  void Cast(Point2 g0, Point2 d, double length) const {
    int ix = static_cast<int>(std::floor(g0.x));
    int iy = static_cast<int>(std::floor(g0.y));
    const int step_x = d.x > 0 ? 1 : -1;
    const int step_y = d.y > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double delta_x = d.x != 0.0 ? 1.0 / std::abs(d.x) : inf;
    const double delta_y = d.y != 0.0 ? 1.0 / std::abs(d.y) : inf;
    double next_x = d.x != 0.0 ? (d.x > 0 ? ix + 1 - g0.x : g0.x - ix) * delta_x : inf;
    double next_y = d.y != 0.0 ? (d.y > 0 ? iy + 1 - g0.y : g0.y - iy) * delta_y : inf;
    int unknown_run = 0;
    double t = 0.0;
    while (t <= length) {
      if (!grid.Contains({ix, iy})) return;
      const std::size_t i = grid.Linear({ix, iy});
      const grid::CellState s = states[i];
      if (s == grid::CellState::kOccupied) return;
      if (s == grid::CellState::kFree) {
        if (cone.Holds({ix + 0.5, iy + 0.5})) cleared[i] = 1;
        unknown_run = 0;
      } else if (++unknown_run > max_unknown_run) {
        return;
      }
      if (next_x < next_y) {
        t = next_x;
        next_x += delta_x;
        ix += step_x;
      } else {
        t = next_y;
        next_y += delta_y;
        iy += step_y;
      }
    }
  }
};

}  // namespace

ClearedArea ComputeClearedArea(const grid::OccupancyGrid& grid, const VictimSensorView& view,
                               std::span<const geometry::SE2> world_T_robot,
                               const ClearedOptions& options) {
  ClearedArea out;
  out.cells.assign(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  if (grid.empty() || !(view.range_m > 0.0) || !(view.fov_rad > 0.0)) return out;
  const std::vector<grid::CellState> states = States(grid);
  Caster caster{grid, states, std::max(0, options.max_unknown_run_cells), out.cells, {}};
  const double res = grid.resolution_m();
  const double step = options.ray_step_rad > 0.0 ? options.ray_step_rad : 0.5 * res / view.range_m;
  const int rays = std::max(1, static_cast<int>(std::ceil(view.fov_rad / step)) + 1);
  const double spacing = rays > 1 ? view.fov_rad / (rays - 1) : 0.0;
  for (const geometry::SE2& pose : world_T_robot) {
    const geometry::SE2 world_T_sensor = pose * view.robot_T_sensor;
    const Point2 g0 = grid.WorldToGrid(world_T_sensor.translation());
    caster.cone = {g0,
                   {std::cos(world_T_sensor.theta()), std::sin(world_T_sensor.theta())},
                   view.range_m / res,
                   std::cos(0.5 * view.fov_rad)};
    for (int k = 0; k < rays; ++k) {
      const double a = world_T_sensor.theta() - 0.5 * view.fov_rad + k * spacing;
      caster.Cast(g0, {std::cos(a), std::sin(a)}, view.range_m / res);
    }
  }
  for (std::uint8_t c : out.cells) out.cleared_cells += c;
  out.area_m2 = static_cast<double>(out.cleared_cells) * res * res;
  return out;
}

double FreeArea(const grid::OccupancyGrid& grid) {
  std::size_t n = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) n += grid.State({x, y}) == grid::CellState::kFree;
  }
  return static_cast<double>(n) * grid.resolution_m() * grid.resolution_m();
}

}  // namespace manifold::mapping
