#include "synthetic_world.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace manifold::matching::testing {

using geometry::Point2;
using geometry::SE2;

void World::AddBox(double x0, double y0, double x1, double y1) {
  segments.push_back({{x0, y0}, {x1, y0}});
  segments.push_back({{x1, y0}, {x1, y1}});
  segments.push_back({{x1, y1}, {x0, y1}});
  segments.push_back({{x0, y1}, {x0, y0}});
}

World RoomWithBoxes() {
  World w;
  w.AddBox(-4.0, -3.0, 4.0, 3.0);
  w.AddBox(1.5, 1.0, 2.3, 1.6);
  w.AddBox(-2.5, -2.2, -1.9, -1.0);
  w.AddBox(2.0, -2.0, 2.4, -1.6);
  return w;
}

World Corridor() {
  World w;
  w.segments.push_back({{-100.0, -1.0}, {100.0, -1.0}});
  w.segments.push_back({{-100.0, 1.0}, {100.0, 1.0}});
  return w;
}

World OtherRoom() {
  World w;
  w.AddBox(50.0, 50.0, 53.0, 53.0);
  return w;
}

namespace {

// Distance along the ray o + s*d to segment ab, or infinity.
double Intersect(const Point2& o, const Point2& d, const Segment& seg) {
  const Point2 e = seg.b - seg.a;
  const double denom = d.Cross(e);
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const Point2 ao = seg.a - o;
  const double s = ao.Cross(e) / denom;
  const double u = ao.Cross(d) / denom;
  if (s <= 0.0 || u < 0.0 || u > 1.0) return std::numeric_limits<double>::infinity();
  return s;
}

}  // namespace

scan::LaserScan Cast(const World& world, const geometry::SE2& world_T_robot, const LaserSpec& spec,
                     std::uint64_t seed, const geometry::SE2& robot_T_laser) {
  const geometry::SE2 pose = world_T_robot * robot_T_laser;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, spec.range_sigma_m);
  scan::LaserScan s;
  s.angle_min_rad = -0.5 * spec.fov_rad;
  s.angle_increment_rad = spec.fov_rad / (spec.beams - 1);
  s.range_min_m = 0.05;
  s.range_max_m = spec.range_max_m;
  s.robot_T_laser = robot_T_laser;
  s.ranges_m.resize(spec.beams);
  for (int i = 0; i < spec.beams; ++i) {
    const double a = pose.theta() + s.BeamAngle(i);
    const Point2 d{std::cos(a), std::sin(a)};
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& seg : world.segments)
      best = std::min(best, Intersect(pose.translation(), d, seg));
    const double r = best + noise(rng);
    s.ranges_m[i] =
        r < spec.range_max_m ? static_cast<float>(r) : static_cast<float>(spec.range_max_m);
  }
  return s;
}

std::vector<SE2> PolygonLaps(const std::vector<Point2>& corners, int laps, double step_m,
                             double turn_step_rad) {
  std::vector<SE2> out;
  for (int lap = 0; lap < laps; ++lap) {
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const Point2 a = corners[c], b = corners[(c + 1) % corners.size()];
      const double heading = std::atan2(b.y - a.y, b.x - a.x);
      const double len = (b - a).Norm();
      for (double s = 0; s < len; s += step_m) {
        out.emplace_back(a.x + (b.x - a.x) * s / len, a.y + (b.y - a.y) * s / len, heading);
      }
      for (double t = 0; t < std::numbers::pi / 2; t += turn_step_rad) {
        out.emplace_back(b.x, b.y, heading + t);
      }
    }
  }
  return out;
}

}  // namespace manifold::matching::testing
