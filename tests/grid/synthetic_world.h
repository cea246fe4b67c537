// Test helper: a world made of wall segments and an ideal laser that ray-casts against it,
// for tests that need scans taken from known poses in a known world.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::testing {

struct Segment {
  geometry::Point2 a;
  geometry::Point2 b;
};

inline std::vector<Segment> Rectangle(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

// Distance along the ray o + t d (|d| = 1) to the segment, or +inf when it misses.
inline double RayHit(geometry::Point2 o, geometry::Point2 d, const Segment& s) {
  const geometry::Point2 e = s.b - s.a;
  const double denom = d.Cross(e);
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const geometry::Point2 w = s.a - o;
  const double t = w.Cross(e) / denom;
  const double u = w.Cross(d) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return t;
}

inline double DistanceToSegment(geometry::Point2 p, const Segment& s) {
  const geometry::Point2 e = s.b - s.a;
  const double t = std::clamp((p - s.a).Dot(e) / e.SquaredNorm(), 0.0, 1.0);
  return (p - (s.a + e * t)).Norm();
}

inline double DistanceToWalls(geometry::Point2 p, const std::vector<Segment>& walls) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : walls) best = std::min(best, DistanceToSegment(p, s));
  return best;
}

// An ideal scan of `walls` from world_T_robot; no echo reads range_max_m.
inline scan::LaserScan SimulateScan(const std::vector<Segment>& walls,
                                    const geometry::SE2& world_T_robot, int beams = 361,
                                    double fov_rad = std::numbers::pi, double range_max_m = 20.0,
                                    const geometry::SE2& robot_T_laser = {}) {
  scan::LaserScan s;
  s.angle_min_rad = -fov_rad / 2;
  s.angle_increment_rad = fov_rad / (beams - 1);
  s.range_min_m = 0.1;
  s.range_max_m = range_max_m;
  s.robot_T_laser = robot_T_laser;
  const geometry::SE2 world_T_laser = world_T_robot * robot_T_laser;
  for (int i = 0; i < beams; ++i) {
    const double a = world_T_laser.theta() + s.BeamAngle(i);
    double r = std::numeric_limits<double>::infinity();
    for (const Segment& w : walls) {
      r = std::min(r, RayHit(world_T_laser.translation(), {std::cos(a), std::sin(a)}, w));
    }
    s.ranges_m.push_back(static_cast<float>(std::min(r, range_max_m)));
  }
  return s;
}

}  // namespace manifold::testing
