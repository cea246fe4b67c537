#include <algorithm>
#include <cmath>

#include "exploration/controller.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;

// Closest point to p on segment a-b, as a fraction along it.
double Project(Point2 p, Point2 a, Point2 b) {
  const Point2 ab = b - a;
  const double l2 = ab.SquaredNorm();
  return l2 < 1e-12 ? 0.0 : std::clamp((p - a).Dot(ab) / l2, 0.0, 1.0);
}

}  // namespace

bool StuckDetector::Update(Point2 position, bool commanding_motion, double time_s) {
  if (!commanding_motion) {
    history_.clear();
    return false;
  }
  history_.emplace_back(time_s, position);
  while (history_.size() >= 2 && history_[1].first <= time_s - window_s_) history_.pop_front();
  if (time_s - history_.front().first < window_s_) return false;
  for (const auto& [t, p] : history_) {
    if ((p - position).Norm() >= min_progress_m_) return false;
  }
  return true;
}

const char* ToString(FollowState state) {
  switch (state) {
    case FollowState::kIdle:
      return "idle";
    case FollowState::kFollowing:
      return "following";
    case FollowState::kAvoiding:
      return "avoiding";
    case FollowState::kBlocked:
      return "blocked";
    case FollowState::kRecovering:
      return "recovering";
    case FollowState::kArrived:
      return "arrived";
  }
  return "unknown";
}

PathFollower::PathFollower(const ControllerOptions& options)
    : options_(options), stuck_(options.stuck_window_s, options.stuck_progress_m) {}

void PathFollower::SetPath(std::vector<Point2> waypoints_world) {
  path_ = std::move(waypoints_world);
  segment_ = 0;
  if (!recovering_) state_ = path_.empty() ? FollowState::kIdle : FollowState::kFollowing;
}

void PathFollower::Stop() {
  path_.clear();
  segment_ = 0;
  recovering_ = false;
  stuck_.Reset();
  state_ = FollowState::kIdle;
}

std::pair<Point2, double> PathFollower::Lookahead(Point2 position) {
  // Advance along the path while the next segment is at least as close (never go back).
  auto distance_to = [&](std::size_t s) {
    const double f = Project(position, path_[s], path_[s + 1]);
    return (path_[s] + (path_[s + 1] - path_[s]) * f - position).Norm();
  };
  while (segment_ + 2 < path_.size() && distance_to(segment_ + 1) <= distance_to(segment_))
    ++segment_;
  const Point2 a = path_[segment_], b = path_[segment_ + 1];
  const double f = Project(position, a, b);
  Point2 from = a + (b - a) * f;
  double remaining = (b - from).Norm();
  for (std::size_t s = segment_ + 2; s < path_.size(); ++s)
    remaining += (path_[s] - path_[s - 1]).Norm();
  double budget = options_.lookahead_m;
  for (std::size_t s = segment_ + 1; s < path_.size(); ++s) {
    const double d = (path_[s] - from).Norm();
    if (d >= budget) return {from + (path_[s] - from) * (budget / d), remaining};
    budget -= d;
    from = path_[s];
  }
  return {path_.back(), remaining};
}

ControlOutput PathFollower::Recover(double time_s) {
  ControlOutput out;
  out.state = FollowState::kRecovering;
  const double elapsed = time_s - recovery_start_s_;
  if (elapsed < options_.recovery_backup_s) {
    out.velocity = {-options_.recovery_backup_mps, 0.0};
  } else if (elapsed < options_.recovery_backup_s + options_.recovery_turn_s) {
    out.velocity = {0.0, recovery_turn_sign_ * options_.recovery_turn_radps};
  } else {
    recovering_ = false;
    stuck_.Reset();
    state_ = path_.empty() ? FollowState::kIdle : FollowState::kFollowing;
    out.state = state_;
    return out;
  }
  out.wheels = ToWheelSpeeds(out.velocity, options_);
  return out;
}

ControlOutput PathFollower::Update(const geometry::SE2& world_T_robot, const scan::LaserScan* scan,
                                   double time_s) {
  const std::vector<Point2> obstacles =
      scan ? ObstaclePoints(*scan, options_) : std::vector<Point2>{};
  if (recovering_) return Recover(time_s);
  ControlOutput out;
  if (path_.empty()) {
    state_ = FollowState::kIdle;
    out.state = state_;
    return out;
  }
  const Point2 position = world_T_robot.translation();
  if ((path_.back() - position).Norm() < options_.goal_tolerance_m) {
    state_ = FollowState::kArrived;
    out.state = state_;
    stuck_.Reset();
    return out;
  }
  if (path_.size() == 1) path_.insert(path_.begin(), position);
  const auto [target_world, remaining_m] = Lookahead(position);
  const Velocity desired =
      PurePursuit(world_T_robot.Inverse() * target_world, remaining_m, options_);
  const AvoidanceResult avoid = AvoidObstacles(desired, obstacles, options_);
  out.velocity = avoid.velocity;
  out.wheels = ToWheelSpeeds(out.velocity, options_);
  state_ = avoid.blocked ? FollowState::kBlocked
                         : (avoid.adjusted ? FollowState::kAvoiding : FollowState::kFollowing);
  const bool moving = std::abs(out.wheels.left_radps) + std::abs(out.wheels.right_radps) > 0.05;
  if (stuck_.Update(position, moving, time_s)) {
    recovering_ = true;
    ++recoveries_;
    recovery_start_s_ = time_s;
    // Turn afterwards towards the side with the farther obstacles.
    double left = 0.0, right = 0.0;
    for (const Point2& o : obstacles) (o.y >= 0.0 ? left : right) += 1.0 / (0.1 + o.Norm());
    recovery_turn_sign_ = left > right ? -1.0 : 1.0;
    return Recover(time_s);
  }
  out.state = state_;
  return out;
}

}  // namespace manifold::exploration
