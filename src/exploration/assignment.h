// Assigning robots to frontiers (Burgard, Moors, Stachniss, Schneider, "Coordinated Multi-Robot
// Exploration", IEEE T-RO 21(3), 2005): each robot's cost of a frontier is its path cost there
// minus a gain for the frontier's size; a frontier near a goal already given to another robot
// costs more, so the team spreads out. Greedy: repeatedly the cheapest (robot, frontier) pair,
// ties broken by robot then frontier index, so the result is deterministic.
#pragma once

#include <optional>
#include <vector>

#include "geometry/se2.h"

namespace manifold::exploration {

struct AssignmentOptions {
  // Gain of a frontier: gain_per_m * its size in metres, capped at max_gain_m (in cost metres).
  double gain_per_m = 1.0;
  double max_gain_m = 5.0;
  // Extra cost of a frontier whose goal lies within spread_radius_m of a goal already taken:
  // spread_penalty_m at distance 0, falling linearly to 0 at the radius.
  double spread_radius_m = 4.0;
  double spread_penalty_m = 10.0;
  // A robot that can reach no unused frontier may share a used one (with the penalty).
  bool share_frontiers = true;
};

struct FrontierCandidate {
  geometry::Point2 goal_world;
  double size_m = 0.0;
};

struct Assignment {
  std::vector<int> frontier_of_robot;  // index into the candidates, -1 for none
  std::vector<double> cost;            // the cost each robot was assigned at
};

// path_cost_m[r][f]: robot r's path cost to candidate f (+infinity when unreachable).
// taken_goals: goals of robots outside this assignment, which also repel.
Assignment AssignFrontiers(const std::vector<std::vector<double>>& path_cost_m,
                           const std::vector<FrontierCandidate>& candidates,
                           const AssignmentOptions& options = {},
                           const std::vector<geometry::Point2>& taken_goals = {});

}  // namespace manifold::exploration
