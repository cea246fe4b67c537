#include "exploration/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manifold::exploration {
namespace {

using geometry::Point2;

// Distance from p to the nearest obstacle point.
double NearestDistance(Point2 p, const std::vector<Point2>& obstacles) {
  double best = std::numeric_limits<double>::infinity();
  for (const Point2& o : obstacles) best = std::min(best, (o - p).SquaredNorm());
  return std::sqrt(best);
}

double Sign(double x) { return x < 0.0 ? -1.0 : 1.0; }

}  // namespace

WheelCommand ToWheelSpeeds(const Velocity& velocity, const ControllerOptions& options) {
  const double half_b = 0.5 * options.wheel_separation_m;
  WheelCommand w{(velocity.v_mps - velocity.omega_radps * half_b) / options.wheel_radius_m,
                 (velocity.v_mps + velocity.omega_radps * half_b) / options.wheel_radius_m};
  const double biggest = std::max(std::abs(w.left_radps), std::abs(w.right_radps));
  if (biggest > options.max_wheel_speed_radps) {
    const double s = options.max_wheel_speed_radps / biggest;
    w.left_radps *= s;
    w.right_radps *= s;
  }
  return w;
}

Velocity FromWheelSpeeds(const WheelCommand& wheels, const ControllerOptions& options) {
  return {options.wheel_radius_m * 0.5 * (wheels.left_radps + wheels.right_radps),
          options.wheel_radius_m * (wheels.right_radps - wheels.left_radps) /
              options.wheel_separation_m};
}

Velocity PurePursuit(Point2 target_robot, double distance_to_end_m,
                     const ControllerOptions& options) {
  const double heading_error = std::atan2(target_robot.y, target_robot.x);
  if (std::abs(heading_error) > options.rotate_in_place_rad) {
    return {0.0, Sign(heading_error) * options.max_turn_radps};
  }
  const double l2 = std::max(target_robot.SquaredNorm(), 1e-6);
  const double curvature = 2.0 * target_robot.y / l2;  // Coulter, eq. for gamma = 2 x / l^2
  // Slow down for large heading errors and near the end of the path.
  double v =
      options.max_speed_mps * (1.0 - 0.6 * std::abs(heading_error) / options.rotate_in_place_rad);
  v = std::min(v, std::max(0.1, 1.2 * distance_to_end_m));
  double omega = v * curvature;
  if (std::abs(omega) > options.max_turn_radps) {
    v *= options.max_turn_radps / std::abs(omega);
    omega = Sign(omega) * options.max_turn_radps;
  }
  return {v, omega};
}

double ArcClearanceM(const Velocity& velocity, const std::vector<Point2>& obstacles_robot,
                     const ControllerOptions& options) {
  double clearance = NearestDistance({0.0, 0.0}, obstacles_robot) - options.robot_radius_m;
  const double speed = std::abs(velocity.v_mps);
  if (speed < 1e-6) return clearance;
  const double duration = std::max(options.arc_horizon_s, options.min_arc_length_m / speed);
  // Steps of at most 5 cm and 0.1 rad.
  const double dt = std::min(0.05 / speed, std::abs(velocity.omega_radps) > 1e-9
                                               ? 0.1 / std::abs(velocity.omega_radps)
                                               : duration);
  double x = 0.0, y = 0.0, theta = 0.0;
  for (double t = 0.0; t < duration; t += dt) {
    const double mid = theta + 0.5 * velocity.omega_radps * dt;
    x += velocity.v_mps * std::cos(mid) * dt;
    y += velocity.v_mps * std::sin(mid) * dt;
    theta += velocity.omega_radps * dt;
    clearance =
        std::min(clearance, NearestDistance({x, y}, obstacles_robot) - options.robot_radius_m);
  }
  return clearance;
}

AvoidanceResult AvoidObstacles(const Velocity& desired, const std::vector<Point2>& obstacles_robot,
                               const ControllerOptions& options) {
  AvoidanceResult out{desired, false, false};
  if (obstacles_robot.empty() || desired.v_mps <= 0.0) return out;
  const double now = ArcClearanceM({0.0, 0.0}, obstacles_robot, options);
  // Safe: keeps the safety distance, or (already closer) does not get any closer.
  const double floor_m = std::min(options.safety_distance_m, now) - 1e-3;
  const auto speed_factor = [&](double clearance) {
    return std::clamp(clearance / options.slow_distance_m, 0.3, 1.0);
  };
  const double desired_clearance = ArcClearanceM(desired, obstacles_robot, options);
  if (desired_clearance >= floor_m) {
    out.velocity.v_mps *= speed_factor(desired_clearance);
    out.velocity.omega_radps *= speed_factor(desired_clearance);
    out.adjusted = desired_clearance < options.slow_distance_m;
    return out;
  }
  out.adjusted = true;
  double best_score = -std::numeric_limits<double>::infinity();
  double left_space = 0.0, right_space = 0.0;
  for (int i = 0; i < options.num_arcs; ++i) {
    const double omega = options.max_turn_radps *
                         (options.num_arcs > 1 ? -1.0 + 2.0 * i / (options.num_arcs - 1) : 0.0);
    for (double scale : {1.0, 0.5, 0.25}) {
      const Velocity candidate{desired.v_mps * scale, omega};
      const double c = ArcClearanceM(candidate, obstacles_robot, options);
      (omega >= 0.0 ? left_space : right_space) += std::max(0.0, c);
      if (c < floor_m) continue;
      const double score = -2.0 * std::abs(omega - desired.omega_radps) / options.max_turn_radps +
                           scale +
                           0.5 * std::min(c, options.slow_distance_m) / options.slow_distance_m;
      if (score > best_score) {
        best_score = score;
        out.velocity = {candidate.v_mps * speed_factor(c), omega};
      }
    }
  }
  if (best_score == -std::numeric_limits<double>::infinity()) {
    out.blocked = true;
    const double side = std::abs(left_space - right_space) > 1e-6 ? Sign(left_space - right_space)
                                                                  : Sign(desired.omega_radps);
    out.velocity = {0.0, side * options.max_turn_radps};
  }
  return out;
}

std::vector<Point2> ObstaclePoints(const scan::LaserScan& scan, const ControllerOptions& options) {
  std::vector<Point2> points;
  for (const auto& sp : scan::ToPoints(scan, {}, true)) {
    if (sp.p.Norm() <= options.obstacle_range_m) points.push_back(sp.p);
  }
  return points;
}

}  // namespace manifold::exploration
