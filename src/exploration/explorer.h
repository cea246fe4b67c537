// Team exploration: each update decides, for every robot, where to go and how to drive there.
// Replanning (on a goal reached, explored or blocked, a recovery finished, or every
// replan_period_s) builds the cost grid, finds the frontiers (frontier.h), runs one Dijkstra per
// robot (planner.h) and assigns frontiers greedily (assignment.h, after Burgard et al. 2005);
// between replans each robot's PathFollower (controller.h) turns the path and its latest scan
// into wheel speeds. Pure: the map, poses, scans and time come in as arguments.
//
// The operator may step in (issue 16): a held robot stands still and takes no frontier; a robot
// sent to a point goes there (A* on the cost grid, planned again at every replan) instead of to
// a frontier, and explores on its own again once it is there or the point cannot be reached.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "exploration/assignment.h"
#include "exploration/controller.h"
#include "exploration/cost_grid.h"
#include "exploration/frontier.h"
#include "exploration/planner.h"
#include "geometry/se2.h"
#include "grid/occupancy_grid.h"
#include "scan/laser_scan.h"

namespace manifold::exploration {

struct ExplorerOptions {
  CostGridOptions cost_grid;
  FrontierOptions frontier;
  PlanOptions plan;
  AssignmentOptions assignment;
  ControllerOptions controller;
  double replan_period_s = 4.0;
  // A robot left without a goal (no path, nothing reachable yet) asks again this often.
  double retry_period_s = 1.0;
  // Goals reached (or unreachable) are not chosen again within this radius.
  double blacklist_radius_m = 0.5;
  // A goal the robot got stuck on this many times (each a back-up-and-turn recovery) is given
  // up and blacklisted like a reached one: its path leads through a gap the robot cannot pass.
  int max_recoveries_per_goal = 2;
  // Keeping one's current goal is cheaper by this much (hysteresis against flip-flopping).
  double current_goal_bonus_m = 1.5;
  // A goal with no unknown map cell within this radius is explored: replan.
  double goal_explored_radius_m = 0.3;
  // A robot with frontiers around but none reachable (or no plannable start) first turns once
  // on the spot at this rate to look around ("scanning") before it gives up ("done").
  double scan_turn_radps = 0.8;
};

struct RobotCommand {
  WheelCommand wheels;
  // "waiting for map", "going to frontier k", "going to operator goal", "recovering",
  // "scanning", "no path", "paused", "done".
  std::string state;
  // What became of the operator's last goal, for a few seconds after: "operator goal reached",
  // "operator goal unreachable", "operator goal given up" (stuck on the way); else empty.
  std::string note;
  FollowState follow_state = FollowState::kIdle;
  int frontier = -1;  // index into frontiers() of the last replan, -1 for none
  std::optional<geometry::Point2> goal_world;
};

class ExplorationPlanner {
 public:
  explicit ExplorationPlanner(std::size_t robots, const ExplorerOptions& options = {});

  // One step for the whole team. world_T_robots and scans have one entry per robot (a scan
  // may be null). Time must not go backwards.
  std::vector<RobotCommand> Update(const grid::OccupancyGrid& map,
                                   const std::vector<geometry::SE2>& world_T_robots,
                                   const std::vector<const scan::LaserScan*>& scans, double time_s);

  // The operator's say over one robot. Held: zero wheels, state "paused", no goal, no frontier
  // (its teammates may take them); released, it plans again at the next update.
  void SetHeld(std::size_t robot, bool held);
  // Sends the robot to goal_world (and releases it). Its teammates keep away from the point as
  // from an assigned frontier. Reached, unreachable or given up: RobotCommand::note says which.
  void SetOperatorGoal(std::size_t robot, geometry::Point2 goal_world);
  bool held(std::size_t robot) const { return robots_[robot].held; }
  const std::optional<geometry::Point2>& operator_goal(std::size_t robot) const {
    return robots_[robot].operator_goal;
  }

  // True when no robot has a reachable frontier left.
  bool done() const;
  // The frontiers found at the last replan.
  const std::vector<Frontier>& frontiers() const { return frontiers_; }
  int replans() const { return replans_; }
  const std::vector<geometry::Point2>& waypoints(std::size_t robot) const {
    return robots_[robot].follower.path();
  }

 private:
  struct Robot {
    explicit Robot(const ControllerOptions& options) : follower(options) {}
    PathFollower follower;
    std::optional<geometry::Point2> goal;
    int frontier = -1;
    bool done = false;
    bool no_path = false;
    int recoveries_seen = 0;
    int goal_recoveries = 0;  // recoveries since the current goal was set
    double scan_until_s = -1.0;
    std::optional<geometry::Point2> scan_position;
    bool held = false;
    std::optional<geometry::Point2> operator_goal;
    std::string note;
    double note_until_s = -1.0;
  };
  bool NeedsReplan(const grid::OccupancyGrid& map, double time_s);
  void Replan(const grid::OccupancyGrid& map, const std::vector<geometry::SE2>& world_T_robots,
              double time_s);
  // A robot left without a goal: scan once where it is, else it is done.
  void NoGoal(Robot& robot, geometry::Point2 position, double time_s);
  // The operator goals' part of NeedsReplan and Replan.
  bool OperatorGoalEnded(Robot& robot, double time_s);
  void PlanOperatorGoal(Robot& robot, geometry::Point2 position, double time_s);
  static void EndOperatorGoal(Robot& robot, const char* note, double time_s);
  bool Blacklisted(geometry::Point2 p) const;
  bool GoalStillOpen(const grid::OccupancyGrid& map, geometry::Point2 goal) const;
  std::string StateText(const Robot& robot, FollowState follow, double time_s) const;

  ExplorerOptions options_;
  std::vector<Robot> robots_;
  std::vector<Frontier> frontiers_;
  CostGrid cost_;              // kept between replans to reuse its buffers
  std::vector<CostMap> maps_;  // one per robot, likewise
  std::vector<geometry::Point2> blacklist_;
  double last_replan_s_ = -1e300;
  int replans_ = 0;
  bool replan_now_ = false;  // the operator changed something
};

}  // namespace manifold::exploration
