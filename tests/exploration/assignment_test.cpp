#include "exploration/assignment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace manifold::exploration {
namespace {

using geometry::Point2;

// Path costs as straight-line distances from robot positions to the candidates' goals.
std::vector<std::vector<double>> Distances(const std::vector<Point2>& robots,
                                           const std::vector<FrontierCandidate>& candidates) {
  std::vector<std::vector<double>> cost(robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r) {
    for (const auto& c : candidates) cost[r].push_back((c.goal_world - robots[r]).Norm());
  }
  return cost;
}

TEST(AssignmentTest, TwoRobotsGoToTwoDifferentFrontiers) {
  // Frontier 0 is nearer to both robots; still one of them must take frontier 1.
  const std::vector<FrontierCandidate> frontiers{{{2.0, 0.0}, 1.0}, {{-6.0, 0.0}, 1.0}};
  const std::vector<Point2> robots{{0.0, 0.0}, {0.5, 0.0}};
  const Assignment a = AssignFrontiers(Distances(robots, frontiers), frontiers);
  ASSERT_EQ(a.frontier_of_robot.size(), 2u);
  EXPECT_EQ(a.frontier_of_robot[1], 0);  // the nearer robot takes the near frontier
  EXPECT_EQ(a.frontier_of_robot[0], 1);
  EXPECT_TRUE(std::isfinite(a.cost[0]) && std::isfinite(a.cost[1]));
}

TEST(AssignmentTest, NeighbouringFrontierOfATakenGoalIsAvoided) {
  // Frontiers 0 and 1 lie side by side; 2 is farther but elsewhere. The second robot should
  // spread to frontier 2 rather than crowd the first one.
  const std::vector<FrontierCandidate> frontiers{
      {{3.0, 0.0}, 1.0}, {{3.0, 0.8}, 1.0}, {{-4.0, 0.0}, 1.0}};
  const std::vector<Point2> robots{{0.0, 0.0}, {0.0, -0.5}};
  const Assignment spread = AssignFrontiers(Distances(robots, frontiers), frontiers);
  EXPECT_EQ(spread.frontier_of_robot[0], 0);
  EXPECT_EQ(spread.frontier_of_robot[1], 2);
  AssignmentOptions no_spread;
  no_spread.spread_penalty_m = 0.0;
  const Assignment crowd = AssignFrontiers(Distances(robots, frontiers), frontiers, no_spread);
  EXPECT_EQ(crowd.frontier_of_robot[1], 1);
}

TEST(AssignmentTest, LargerFrontiersWinWhenPathsAreSimilar) {
  const std::vector<FrontierCandidate> frontiers{{{3.0, 0.0}, 0.5}, {{-3.5, 0.0}, 4.0}};
  const Assignment a = AssignFrontiers(Distances({{0.0, 0.0}}, frontiers), frontiers);
  EXPECT_EQ(a.frontier_of_robot[0], 1);
}

TEST(AssignmentTest, UnreachableFrontiersAreNeverAssignedAndTheResultIsDeterministic) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<FrontierCandidate> frontiers{{{1.0, 0.0}, 1.0}, {{5.0, 0.0}, 1.0}};
  const std::vector<std::vector<double>> cost{{inf, 5.0}, {inf, inf}, {inf, 4.0}};
  const Assignment a = AssignFrontiers(cost, frontiers);
  EXPECT_EQ(a.frontier_of_robot[0], 1);   // shares frontier 1 once it is used
  EXPECT_EQ(a.frontier_of_robot[1], -1);  // nothing reachable
  EXPECT_EQ(a.frontier_of_robot[2], 1);
  const Assignment again = AssignFrontiers(cost, frontiers);
  EXPECT_EQ(again.frontier_of_robot, a.frontier_of_robot);
  AssignmentOptions exclusive;
  exclusive.share_frontiers = false;
  const Assignment b = AssignFrontiers(cost, frontiers, exclusive);
  EXPECT_EQ(b.frontier_of_robot[2], 1);
  EXPECT_EQ(b.frontier_of_robot[0], -1);
}

}  // namespace
}  // namespace manifold::exploration
