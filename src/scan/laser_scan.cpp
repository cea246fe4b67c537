#include "scan/laser_scan.h"

#include <cmath>

namespace manifold::scan {

bool LaserScan::Valid(std::size_t i) const {
  const float r = ranges_m[i];
  return std::isfinite(r) && r > range_min_m && r < range_max_m;
}

bool Usable(const LaserScan& scan, std::size_t i, const PointFilterOptions& o) {
  const double r = scan.ranges_m[i];
  if (!std::isfinite(r) || r <= 0.0) return false;
  if (r <= scan.range_min_m || r < o.min_range_m) return false;
  if (scan.range_max_m > 0.0 && r >= o.max_range_fraction * scan.range_max_m) return false;
  if (o.max_usable_range_m > 0.0 && r > o.max_usable_range_m) return false;
  return true;
}

const std::vector<geometry::Point2>& BeamDirections(const LaserScan& scan) {
  struct Table {
    double angle_min = 0.0, increment = 0.0;
    std::vector<geometry::Point2> directions;
  };
  thread_local Table table;
  if (table.directions.size() != scan.ranges_m.size() || table.angle_min != scan.angle_min_rad ||
      table.increment != scan.angle_increment_rad) {
    table.angle_min = scan.angle_min_rad;
    table.increment = scan.angle_increment_rad;
    table.directions.resize(scan.ranges_m.size());
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double a = scan.BeamAngle(i);
      table.directions[i] = {std::cos(a), std::sin(a)};
    }
  }
  return table.directions;
}

std::vector<ScanPoint> ToPoints(const LaserScan& scan, const PointFilterOptions& options,
                                bool in_robot_frame) {
  std::vector<ScanPoint> out;
  out.reserve(scan.ranges_m.size());
  const std::vector<geometry::Point2>& directions = BeamDirections(scan);
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (!Usable(scan, i, options)) continue;
    const double r = scan.ranges_m[i];
    geometry::Point2 p{r * directions[i].x, r * directions[i].y};
    if (in_robot_frame) p = scan.robot_T_laser * p;
    out.push_back({p, static_cast<std::uint32_t>(i)});
  }
  return out;
}

std::size_t CountValid(const LaserScan& scan, const PointFilterOptions& options) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) n += Usable(scan, i, options) ? 1 : 0;
  return n;
}

}  // namespace manifold::scan
