#include "exploration/assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manifold::exploration {
namespace {

double SpreadPenalty(geometry::Point2 goal, const std::vector<geometry::Point2>& taken,
                     const AssignmentOptions& options) {
  double penalty = 0.0;
  if (options.spread_radius_m <= 0.0) return penalty;
  for (const auto& t : taken) {
    const double d = (goal - t).Norm();
    penalty += options.spread_penalty_m * std::max(0.0, 1.0 - d / options.spread_radius_m);
  }
  return penalty;
}

}  // namespace

Assignment AssignFrontiers(const std::vector<std::vector<double>>& path_cost_m,
                           const std::vector<FrontierCandidate>& candidates,
                           const AssignmentOptions& options,
                           const std::vector<geometry::Point2>& taken_goals) {
  const std::size_t robots = path_cost_m.size();
  Assignment result;
  result.frontier_of_robot.assign(robots, -1);
  result.cost.assign(robots, std::numeric_limits<double>::infinity());
  std::vector<geometry::Point2> taken = taken_goals;
  std::vector<bool> used(candidates.size(), false);
  for (std::size_t round = 0; round < robots; ++round) {
    double best = std::numeric_limits<double>::infinity();
    int best_r = -1, best_f = -1;
    for (std::size_t r = 0; r < robots; ++r) {
      if (result.frontier_of_robot[r] >= 0) continue;
      // A robot shares a frontier only when it can reach no unused one.
      bool has_unused = false;
      for (std::size_t f = 0; f < candidates.size() && f < path_cost_m[r].size(); ++f) {
        has_unused = has_unused || (!used[f] && std::isfinite(path_cost_m[r][f]));
      }
      for (std::size_t f = 0; f < candidates.size(); ++f) {
        const double path =
            f < path_cost_m[r].size() ? path_cost_m[r][f] : std::numeric_limits<double>::infinity();
        if (!std::isfinite(path)) continue;
        if (used[f] && (has_unused || !options.share_frontiers)) continue;
        const double gain = std::min(options.max_gain_m, options.gain_per_m * candidates[f].size_m);
        const double cost = path - gain + SpreadPenalty(candidates[f].goal_world, taken, options);
        if (cost < best) {
          best = cost;
          best_r = static_cast<int>(r);
          best_f = static_cast<int>(f);
        }
      }
    }
    if (best_r < 0) break;
    result.frontier_of_robot[best_r] = best_f;
    result.cost[best_r] = best;
    used[best_f] = true;
    taken.push_back(candidates[best_f].goal_world);
  }
  return result;
}

}  // namespace manifold::exploration
