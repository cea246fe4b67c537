#include "synthetic_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace manifold::testing {

using geometry::Point2;
using geometry::SE2;

std::vector<Segment> Rectangle(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

double DistanceToSegment(Point2 p, const Segment& s) {
  const Point2 e = s.b - s.a;
  const double l2 = e.SquaredNorm();
  const double t = l2 < 1e-12 ? 0.0 : std::clamp((p - s.a).Dot(e) / l2, 0.0, 1.0);
  return (p - (s.a + e * t)).Norm();
}

double DistanceToWalls(Point2 p, const std::vector<Segment>& walls) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : walls) best = std::min(best, DistanceToSegment(p, s));
  return best;
}

double CastRay(const std::vector<Segment>& walls, Point2 o, double angle_rad) {
  const Point2 d{std::cos(angle_rad), std::sin(angle_rad)};
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& seg : walls) {
    const Point2 e = seg.b - seg.a;
    const double denom = d.Cross(e);
    if (std::abs(denom) < 1e-12) continue;
    const Point2 ao = seg.a - o;
    const double t = ao.Cross(e) / denom;
    const double u = ao.Cross(d) / denom;
    if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

void World::AddBox(double x0, double y0, double x1, double y1) {
  for (const Segment& s : Rectangle(x0, y0, x1, y1)) segments.push_back(s);
}

World RoomWithBoxes() {
  World w;
  w.AddBox(-4.0, -3.0, 4.0, 3.0);
  w.AddBox(1.5, 1.0, 2.3, 1.6);
  w.AddBox(-2.5, -2.2, -1.9, -1.0);
  w.AddBox(2.0, -2.0, 2.4, -1.6);
  return w;
}

World OfficeLoop() {
  World w;
  w.AddBox(-6, -5, 14, 11);  // outer wall
  w.AddBox(0, 0, 8, 6);      // the block the robot drives around
  w.AddBox(-4, 8, -3, 9);    // clutter
  w.AddBox(10, -3, 11, -2.5);
  w.AddBox(11, 8, 12.5, 9);
  w.AddBox(-4.5, -3.5, -3.5, -3);
  w.AddBox(4, -3.8, 4.6, -3.2);
  w.AddBox(4, 8.8, 4.5, 9.4);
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

scan::LaserScan EmptyScan(int beams, double fov_rad, double range_min_m, double range_max_m,
                          const SE2& robot_T_laser) {
  scan::LaserScan s;
  s.angle_min_rad = -0.5 * fov_rad;
  s.angle_increment_rad = fov_rad / (beams - 1);
  s.range_min_m = range_min_m;
  s.range_max_m = range_max_m;
  s.robot_T_laser = robot_T_laser;
  s.ranges_m.resize(beams);
  return s;
}

}  // namespace

scan::LaserScan Cast(const World& world, const SE2& world_T_robot, const LaserSpec& spec,
                     std::uint64_t seed, const SE2& robot_T_laser) {
  const SE2 pose = world_T_robot * robot_T_laser;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, spec.range_sigma_m);
  scan::LaserScan s =
      EmptyScan(spec.beams, spec.fov_rad, spec.range_min_m, spec.range_max_m, robot_T_laser);
  for (int i = 0; i < spec.beams; ++i) {
    const double r = world.Cast(pose.translation(), pose.theta() + s.BeamAngle(i)) + noise(rng);
    s.ranges_m[i] = static_cast<float>(r < spec.range_max_m ? r : spec.range_max_m);
  }
  return s;
}

scan::LaserScan SimulateScan(const std::vector<Segment>& walls, const SE2& world_T_robot,
                             int beams, double fov_rad, double range_max_m,
                             const SE2& robot_T_laser) {
  const SE2 pose = world_T_robot * robot_T_laser;
  scan::LaserScan s = EmptyScan(beams, fov_rad, 0.1, range_max_m, robot_T_laser);
  for (int i = 0; i < beams; ++i) {
    const double r = CastRay(walls, pose.translation(), pose.theta() + s.BeamAngle(i));
    s.ranges_m[i] = static_cast<float>(std::min(r, range_max_m));
  }
  return s;
}

bool PillarRoom::InFreeSpace(Point2 p, double clearance_m) const {
  const bool in_room = p.x > -4.0 && p.x < 6.0 && p.y > -3.0 && p.y < 5.0;
  const bool in_pillar = p.x > 1.0 && p.x < 2.0 && p.y > 0.5 && p.y < 1.5;
  return in_room && !in_pillar && DistanceToWalls(p, walls) > clearance_m;
}

PillarRoom MakePillarRoom() {
  PillarRoom w;
  w.walls = Rectangle(-4.0, -3.0, 6.0, 5.0);
  for (const auto& s : Rectangle(1.0, 0.5, 2.0, 1.5)) w.walls.push_back(s);
  for (int i = 0; i < 40; ++i) {
    const double a = 2 * std::numbers::pi * i / 40;
    w.poses.emplace_back(1.5 + 3.5 * std::cos(a), 1.0 + 2.5 * std::sin(a),
                         a + std::numbers::pi / 2);
    w.scans.push_back(SimulateScan(w.walls, w.poses.back(), 361, std::numbers::pi, 20.0,
                                   SE2(0.1, 0.0, 0.0)));
  }
  return w;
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

}  // namespace manifold::testing
