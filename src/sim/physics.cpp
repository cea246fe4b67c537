#include "sim/physics.h"

#include <algorithm>
#include <cmath>

namespace manifold::sim {

using geometry::Point2;
using geometry::SE2;
using geometry::Twist2;

bool DiscBlocked(const OccupancyMap& map, const std::vector<RobotState>& robots, std::size_t self,
                 Point2 centre, double radius_m) {
  if (map.DiscCollides(centre, radius_m)) return true;
  const double min_d2 = 4.0 * radius_m * radius_m;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j != self && (robots[j].pose.translation() - centre).SquaredNorm() < min_d2) return true;
  }
  return false;
}

namespace {

// Odometry: wheel travels with slip noise of variance sigma^2 |d|, re-integrated as an arc.
// INS: the true motion with translation noise, a per-robot gyro bias and a yaw random walk.
void IntegrateDeadReckoning(const SimOptions& options, RobotState& rb, const SE2& delta, double h) {
  // Round-off of a standing robot's pose is no motion (and so no slip noise).
  auto zeroed = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };
  const double ds = zeroed(delta.Log().vx);
  const double dtheta = zeroed(delta.theta());
  const double half_b = 0.5 * options.robot.wheel_separation_m;
  const double slip = options.odometry.slip_sigma_sqrt_m;
  double dl = ds - dtheta * half_b;
  double dr = ds + dtheta * half_b;
  if (dl != 0.0) dl += rb.rng.Gaussian(slip * std::sqrt(std::abs(dl)));
  if (dr != 0.0) dr += rb.rng.Gaussian(slip * std::sqrt(std::abs(dr)));
  rb.odom = rb.odom * SE2::Exp(Twist2{0.5 * (dl + dr), 0.0, (dr - dl) / (2.0 * half_b)});

  const InsOptions& ins = options.ins;
  double ins_ds = ds;
  if (ds != 0.0) ins_ds += rb.rng.Gaussian(ins.translation_sigma_sqrt_m * std::sqrt(std::abs(ds)));
  const double ins_dtheta =
      dtheta + rb.ins_yaw_bias_rad_s * h + rb.rng.Gaussian(ins.yaw_sigma_sqrt_s * std::sqrt(h));
  rb.ins = rb.ins * SE2::Exp(Twist2{ins_ds, 0.0, ins_dtheta});
}

}  // namespace

void MoveRobot(const OccupancyMap& map, const SimOptions& options, std::vector<RobotState>& robots,
               std::size_t i, double h, bool powered) {
  RobotState& rb = robots[i];
  const RobotOptions& ro = options.robot;
  const double wl = powered ? rb.left_rad_s : 0.0;
  const double wr = powered ? rb.right_rad_s : 0.0;
  const double v = ro.wheel_radius_m * (wr + wl) / 2.0;
  const double w = ro.wheel_radius_m * (wr - wl) / ro.wheel_separation_m;
  const SE2 start = rb.pose;
  // Sub-steps of at most a quarter cell: the disc check at each one cannot skip a wall.
  const double max_sub_m = std::min(0.25 * map.resolution_m(), 0.5 * ro.radius_m);
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(v) * h / max_sub_m)));
  const Twist2 sub{v * h / n, 0.0, w * h / n};
  const SE2 sub_motion = SE2::Exp(sub);
  for (int k = 0; k < n; ++k) {
    const SE2 next = rb.pose * sub_motion;
    if (sub.vx == 0.0 || !DiscBlocked(map, robots, i, next.translation(), ro.radius_m)) {
      rb.pose = next;
      continue;
    }
    // Contact inside this sub-step: go to the furthest free fraction, then only turn.
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 14; ++it) {
      const double mid = 0.5 * (lo + hi);
      const SE2 c = rb.pose * SE2::Exp(Twist2{sub.vx * mid, 0.0, sub.omega * mid});
      (DiscBlocked(map, robots, i, c.translation(), ro.radius_m) ? hi : lo) = mid;
    }
    const SE2 reached = rb.pose * SE2::Exp(Twist2{sub.vx * lo, 0.0, sub.omega * lo});
    rb.pose = SE2(reached.x(), reached.y(), start.theta() + w * h);
    break;
  }
  IntegrateDeadReckoning(options, rb, geometry::Between(start, rb.pose), h);
}

}  // namespace manifold::sim
