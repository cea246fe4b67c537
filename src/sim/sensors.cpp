#include "sim/sensors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace manifold::sim {

using geometry::Point2;
using geometry::SE2;

double RayDisc(Point2 o, Point2 dir, Point2 centre, double radius_m, double max_range_m) {
  const Point2 f = o - centre;
  const double b = f.Dot(dir);
  const double c = f.SquaredNorm() - radius_m * radius_m;
  const double disc = b * b - c;
  if (disc < 0.0) return max_range_m;
  const double sq = std::sqrt(disc);
  double t = -b - sq;
  if (t < 0.0) t = -b + sq;  // starting inside the disc: its far side
  if (t < 0.0) return max_range_m;
  return std::min(t, max_range_m);
}

scan::LaserScan SimulateLaser(const World& world, const SimOptions& options,
                              const std::vector<RobotState>& robots, std::size_t i, double time_s,
                              Rng& rng) {
  const LaserOptions& lo = options.laser;
  scan::LaserScan s;
  s.timestamp_s = time_s;
  s.angle_min_rad = -0.5 * lo.fov_rad;
  // N = floor(FOV / Res) + 1 beams spread evenly over the FOV: the wire's Resolution is the
  // step truncated to 4 decimals (0.0174 for 1 degree), so FOV / (N - 1) is the true step; the
  // codec's ToLaserScan (usarsim/laser.h) reads it back the same way.
  const int beams = options.LaserBeams();
  s.angle_increment_rad = beams > 1 ? lo.fov_rad / (beams - 1) : 0.0;
  s.range_min_m = lo.min_range_m;
  s.range_max_m = lo.max_range_m;
  s.robot_T_laser = SE2(lo.mount_x_m, lo.mount_y_m, lo.mount_yaw_rad);
  const SE2 world_T_laser = robots[i].pose * s.robot_T_laser;
  const Point2 o = world_T_laser.translation();
  const double radius = options.robot.radius_m;
  // Only robots that a beam could reach.
  std::vector<Point2> discs;
  const double reach = lo.max_range_m + radius;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    const Point2 c = robots[j].pose.translation();
    if (j != i && (c - o).SquaredNorm() < reach * reach) discs.push_back(c);
  }
  const int n = options.LaserBeams();
  s.ranges_m.resize(static_cast<std::size_t>(std::max(0, n)));
  for (int b = 0; b < n; ++b) {
    const double angle = world_T_laser.theta() + s.BeamAngle(static_cast<std::size_t>(b));
    double r = world.map.CastRay(o, angle, lo.max_range_m);
    if (!discs.empty()) {
      const Point2 dir{std::cos(angle), std::sin(angle)};
      for (const Point2& c : discs) r = RayDisc(o, dir, c, radius, r);
    }
    if (r < lo.max_range_m) r = std::clamp(r + rng.Gaussian(lo.noise_sigma_m), 0.0, lo.max_range_m);
    s.ranges_m[static_cast<std::size_t>(b)] = static_cast<float>(r);
  }
  return s;
}

namespace {

Point2 Noisy(Point2 p, double sigma, Rng& rng) {
  if (sigma <= 0.0) return p;
  const double nx = rng.Gaussian(sigma);
  return {p.x + nx, p.y + rng.Gaussian(sigma)};
}

// In range, inside the cone ahead, in line of sight from the robot centre.
bool InCone(const World& world, const SE2& pose, Point2 target, double range_m, double fov_rad,
            Point2* rel) {
  *rel = pose.Inverse() * target;
  if (rel->SquaredNorm() > range_m * range_m) return false;
  if (std::abs(std::atan2(rel->y, rel->x)) > 0.5 * fov_rad) return false;
  return world.LineOfSight(pose.translation(), target);
}

}  // namespace

std::vector<RfidDetection> SenseRfid(const World& world, const RfidOptions& options,
                                     const std::vector<TagInfo>& tags, const SE2& pose, Rng& rng) {
  std::vector<RfidDetection> out;
  const Point2 p = pose.translation();
  for (const TagInfo& tag : tags) {
    if ((tag.position - p).SquaredNorm() > options.range_m * options.range_m) continue;
    if (!world.LineOfSight(p, tag.position)) continue;
    out.push_back({tag.id, Noisy(pose.Inverse() * tag.position, options.location_sigma_m, rng)});
  }
  return out;
}

std::vector<VictimDetection> SenseVictims(const World& world, const VictimOptions& options,
                                          const SE2& pose, Rng& rng) {
  std::vector<VictimDetection> out;
  for (const Victim& v : world.victims) {
    Point2 rel;
    if (!InCone(world, pose, v.position, options.range_m, options.fov_rad, &rel)) continue;
    out.push_back({v.id, v.name, v.status, Noisy(rel, options.location_sigma_m, rng)});
  }
  return out;
}

namespace {

struct BodyPart {
  const char* name;
  double along_m;  // from the pelvis towards the head
  double across_m;
};

// A victim lying on the floor, its body axis at a yaw fixed by its id.
constexpr std::array<BodyPart, 11> kBody = {{{"Head", 0.75, 0.0},
                                             {"Chest", 0.45, 0.0},
                                             {"Arm", 0.45, 0.25},
                                             {"Arm", 0.45, -0.25},
                                             {"Hand", 0.15, 0.3},
                                             {"Hand", 0.15, -0.3},
                                             {"Pelvis", 0.0, 0.0},
                                             {"Leg", -0.4, 0.12},
                                             {"Leg", -0.4, -0.12},
                                             {"Foot", -0.8, 0.12},
                                             {"Foot", -0.8, -0.12}}};

}  // namespace

std::vector<VictimPart> SenseVictimParts(const World& world, const VictimPartsOptions& options,
                                         const SE2& pose, Rng& rng) {
  std::vector<VictimPart> out;
  for (const Victim& v : world.victims) {
    if ((v.position - pose.translation()).Norm() > options.range_m + 1.0) continue;
    const double yaw = static_cast<double>(Mix64(static_cast<std::uint64_t>(v.id)) >> 11) *
                       0x1.0p-53 * 2.0 * std::numbers::pi;
    const SE2 world_T_body(v.position.x, v.position.y, yaw);
    for (const BodyPart& part : kBody) {
      const Point2 target = world_T_body * Point2{part.along_m, part.across_m};
      Point2 rel;
      if (!InCone(world, pose, target, options.range_m, options.fov_rad, &rel)) continue;
      out.push_back({part.name, Noisy(rel, options.noise_sigma_per_m * rel.Norm(), rng)});
    }
  }
  return out;
}

}  // namespace manifold::sim
