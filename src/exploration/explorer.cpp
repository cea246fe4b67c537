#include "exploration/explorer.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace manifold::exploration {
namespace {

using geometry::Point2;

constexpr double kNoteS = 5.0;  // how long RobotCommand::note tells of an operator goal's end

}  // namespace

ExplorationPlanner::ExplorationPlanner(std::size_t robots, const ExplorerOptions& options)
    : options_(options), robots_(robots, Robot(options.controller)) {}

void ExplorationPlanner::SetHeld(std::size_t robot, bool held) {
  Robot& r = robots_[robot];
  if (r.held == held) return;
  r.held = held;
  r.goal.reset();
  r.frontier = -1;
  r.scan_until_s = -1.0;
  r.follower.Stop();
  replan_now_ = true;
}

void ExplorationPlanner::SetOperatorGoal(std::size_t robot, Point2 goal_world) {
  Robot& r = robots_[robot];
  r.held = false;
  r.operator_goal = goal_world;
  r.goal.reset();
  r.frontier = -1;
  r.scan_until_s = -1.0;
  r.done = false;
  r.goal_recoveries = 0;
  r.follower.Stop();
  replan_now_ = true;
}

void ExplorationPlanner::EndOperatorGoal(Robot& robot, const char* note, double time_s) {
  robot.operator_goal.reset();
  robot.goal.reset();
  robot.note = note;
  robot.note_until_s = time_s + kNoteS;
}

// Whether a robot with an operator goal needs planning: not planned yet, or there.
bool ExplorationPlanner::OperatorGoalEnded(Robot& robot, double time_s) {
  if (!robot.goal) return true;
  if (robot.follower.state() != FollowState::kArrived) return false;
  EndOperatorGoal(robot, "operator goal reached", time_s);
  return true;
}

void ExplorationPlanner::PlanOperatorGoal(Robot& robot, Point2 position, double time_s) {
  auto path = PlanPath(cost_, position, *robot.operator_goal, options_.plan);
  if (!path) {
    EndOperatorGoal(robot, "operator goal unreachable", time_s);
    robot.follower.Stop();
    replan_now_ = true;  // a frontier at the next update
    return;
  }
  robot.done = false;
  robot.frontier = -1;
  robot.goal = robot.operator_goal;
  robot.follower.SetPath(SimplifyPath(cost_, *path));
}

bool ExplorationPlanner::done() const {
  if (replans_ == 0) return false;
  for (const Robot& r : robots_) {
    if (!r.done) return false;
  }
  return true;
}

bool ExplorationPlanner::Blacklisted(Point2 p) const {
  for (const Point2& b : blacklist_) {
    if ((b - p).Norm() < options_.blacklist_radius_m) return true;
  }
  return false;
}

bool ExplorationPlanner::GoalStillOpen(const grid::OccupancyGrid& map, Point2 goal) const {
  // Open while some unknown cell is near it and no wall has appeared within the robot's reach.
  const double inflation =
      options_.cost_grid.robot_radius_m + options_.cost_grid.inflation_margin_m;
  const double radius = std::max(options_.goal_explored_radius_m, inflation);
  const int r = static_cast<int>(std::ceil(radius / map.resolution_m()));
  const grid::CellIndex c = map.WorldToCell(goal);
  bool unknown_near = false;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const grid::CellIndex q{c.x + dx, c.y + dy};
      const double d = std::hypot(dx, dy) * map.resolution_m();
      const grid::CellState s = map.State(q);
      if (s == grid::CellState::kOccupied && d < inflation - map.resolution_m()) return false;
      if (s == grid::CellState::kUnknown && d <= options_.goal_explored_radius_m)
        unknown_near = true;
    }
  }
  return unknown_near;
}

bool ExplorationPlanner::NeedsReplan(const grid::OccupancyGrid& map, double time_s) {
  bool needed = replan_now_ || time_s - last_replan_s_ >= options_.replan_period_s;
  for (Robot& r : robots_) {
    if (r.held || r.follower.state() == FollowState::kRecovering || time_s < r.scan_until_s) {
      continue;
    }
    if (r.follower.recoveries() != r.recoveries_seen) {
      r.recoveries_seen = r.follower.recoveries();
      needed = true;
      if (r.goal && ++r.goal_recoveries >= options_.max_recoveries_per_goal) {
        // Stuck on the way there again: give it up.
        if (r.operator_goal) {
          EndOperatorGoal(r, "operator goal given up", time_s);
        } else {
          blacklist_.push_back(*r.goal);
          r.goal.reset();
        }
      }
    }
    if (r.operator_goal) {
      needed = OperatorGoalEnded(r, time_s) || needed;
      continue;
    }
    if (!r.goal) {
      // A robot without a goal (none could be planned) retries, but not at every update.
      needed = needed || (!r.done && time_s - last_replan_s_ >= options_.retry_period_s);
      continue;
    }
    if (r.follower.state() == FollowState::kArrived) {
      blacklist_.push_back(*r.goal);
      r.goal.reset();
      needed = true;
    } else if (!GoalStillOpen(map, *r.goal)) {
      needed = true;
    }
  }
  return needed;
}

void ExplorationPlanner::NoGoal(Robot& robot, Point2 position, double time_s) {
  robot.goal.reset();
  robot.frontier = -1;
  robot.follower.Stop();
  if (time_s < robot.scan_until_s) return;  // still looking around
  const bool scanned_here =
      robot.scan_position && (*robot.scan_position - position).Norm() < options_.blacklist_radius_m;
  if ((robot.no_path || !frontiers_.empty()) && !scanned_here) {
    robot.scan_until_s = time_s + 2.0 * std::numbers::pi / options_.scan_turn_radps;
    robot.scan_position = position;
    robot.done = false;
    return;
  }
  robot.done = !robot.no_path;
}

void ExplorationPlanner::Replan(const grid::OccupancyGrid& map,
                                const std::vector<geometry::SE2>& world_T_robots, double time_s) {
  ++replans_;
  replan_now_ = false;
  cost_.Rebuild(map, options_.cost_grid);
  const CostGrid& cost = cost_;
  frontiers_ = FindFrontiers(cost, options_.frontier);
  std::vector<int> index;  // candidate -> frontier
  std::vector<FrontierCandidate> candidates;
  for (std::size_t f = 0; f < frontiers_.size(); ++f) {
    if (!frontiers_[f].goal_cell || Blacklisted(frontiers_[f].goal_world)) continue;
    index.push_back(static_cast<int>(f));
    candidates.push_back({frontiers_[f].goal_world, frontiers_[f].size_m});
  }
  maps_.resize(robots_.size());
  std::vector<std::vector<double>> path_cost(
      robots_.size(),
      std::vector<double>(candidates.size(), std::numeric_limits<double>::infinity()));
  std::vector<Point2> operator_goals;  // teammates keep away from them
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    if (robots_[r].operator_goal) operator_goals.push_back(*robots_[r].operator_goal);
    if (robots_[r].held || robots_[r].operator_goal) continue;  // no frontier for it
    CostMap& m = maps_[r];
    robots_[r].no_path = !m.Recompute(cost, world_T_robots[r].translation(), options_.plan).ok();
    if (robots_[r].no_path) continue;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const auto& f = frontiers_[index[k]];
      double c = m.Cost(*f.goal_cell);
      if (robots_[r].goal && (f.goal_world - *robots_[r].goal).Norm() < 1.0) {
        c -= options_.current_goal_bonus_m;
      }
      path_cost[r][k] = c;
    }
  }
  const Assignment a = AssignFrontiers(path_cost, candidates, options_.assignment, operator_goals);
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    Robot& robot = robots_[r];
    if (robot.held) continue;
    if (robot.operator_goal) {
      PlanOperatorGoal(robot, world_T_robots[r].translation(), time_s);
      continue;
    }
    const int k = a.frontier_of_robot[r];
    auto path = k >= 0 ? maps_[r].PathTo(*frontiers_[index[k]].goal_cell) : Result<Path>(Error{});
    if (!path) {
      NoGoal(robot, world_T_robots[r].translation(), time_s);
      continue;
    }
    robot.done = false;
    robot.scan_until_s = -1.0;
    robot.frontier = index[k];
    const Point2 goal = frontiers_[index[k]].goal_world;
    if (!robot.goal || (goal - *robot.goal).Norm() > options_.blacklist_radius_m) {
      robot.goal_recoveries = 0;  // a new goal: its own count of recoveries
    }
    robot.goal = goal;
    robot.follower.SetPath(SimplifyPath(cost, *path));
  }
}

std::string ExplorationPlanner::StateText(const Robot& robot, FollowState follow,
                                          double time_s) const {
  if (robot.held) return "paused";
  if (follow == FollowState::kRecovering) return "recovering";
  if (time_s < robot.scan_until_s) return "scanning";
  if (robot.operator_goal && robot.goal) return "going to operator goal";
  if (robot.goal) return "going to frontier " + std::to_string(robot.frontier);
  if (robot.no_path) return "no path";
  return robot.done ? "done" : "exploring";
}

std::vector<RobotCommand> ExplorationPlanner::Update(
    const grid::OccupancyGrid& map, const std::vector<geometry::SE2>& world_T_robots,
    const std::vector<const scan::LaserScan*>& scans, double time_s) {
  std::vector<RobotCommand> out(robots_.size());
  if (map.empty() || world_T_robots.size() != robots_.size()) {
    for (auto& c : out) c.state = "waiting for map";
    return out;
  }
  if (NeedsReplan(map, time_s)) {
    Replan(map, world_T_robots, time_s);
    last_replan_s_ = time_s;
  }
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    Robot& robot = robots_[r];
    out[r].note = time_s < robot.note_until_s ? robot.note : "";
    if (robot.held) {
      out[r].state = StateText(robot, FollowState::kIdle, time_s);  // wheels stay zero
      continue;
    }
    const scan::LaserScan* scan = r < scans.size() ? scans[r] : nullptr;
    ControlOutput control = robot.follower.Update(world_T_robots[r], scan, time_s);
    if (time_s < robot.scan_until_s) {
      control.velocity = {0.0, options_.scan_turn_radps};
      control.wheels = ToWheelSpeeds(control.velocity, options_.controller);
    }
    out[r].wheels = control.wheels;
    out[r].follow_state = control.state;
    out[r].frontier = robot.frontier;
    out[r].goal_world = robot.goal;
    out[r].state = StateText(robot, control.state, time_s);
  }
  return out;
}

}  // namespace manifold::exploration
