#include "exploration/planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.h"

namespace manifold::exploration {
namespace {

using geometry::Point2;
using grid::CellState;
using testing::MakeGrid;

// A 10 x 6 m room with a 0.1 m wall at x = 5 from the floor up to y = 4, optionally with a box
// of walls around `boxed` (a closed 1 x 1 m cell).
grid::OccupancyGrid WallRoom(bool box_around_goal) {
  return MakeGrid({-0.5, -0.5}, 11.0, 7.0, [&](Point2 p) {
    const bool inside = p.x > 0.0 && p.x < 10.0 && p.y > 0.0 && p.y < 6.0;
    if (!inside) return CellState::kOccupied;
    if (p.x > 4.95 && p.x < 5.05 && p.y < 4.0) return CellState::kOccupied;
    if (box_around_goal) {
      const double d = std::max(std::abs(p.x - 8.0), std::abs(p.y - 1.0));
      if (d > 0.7 && d < 0.8) return CellState::kOccupied;
    }
    return CellState::kFree;
  });
}

// Every point of the polyline (sampled every 2 cm) is traversable.
void ExpectTraversable(const CostGrid& cost, const std::vector<Point2>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point2 a = points[i - 1], b = points[i];
    const int n = static_cast<int>(std::ceil((b - a).Norm() / 0.02)) + 1;
    for (int k = 0; k <= n; ++k) {
      const Point2 p = a + (b - a) * (static_cast<double>(k) / n);
      ASSERT_TRUE(cost.Traversable(cost.WorldToCell(p))) << "at " << p.x << ", " << p.y;
      ASSERT_GE(cost.ClearanceM(cost.WorldToCell(p)), cost.inflation_radius_m() - 1e-9);
    }
  }
}

TEST(PlannerTest, AStarGoesAroundTheWallNeverThroughInflatedCells) {
  CostGridOptions options;
  options.penalty_weight = 0.0;  // pure shortest path
  const CostGrid cost = CostGrid::Build(WallRoom(false), options);
  const auto path = PlanPath(cost, {2.0, 1.0}, {8.0, 1.0});
  ASSERT_TRUE(path.ok()) << path.error().Message();
  // Shortest for a point kept 0.35 m off the wall end (5, 4): about 2 * hypot(3, 3.35) = 8.99 m;
  // an 8-connected path is at most 8.3 % longer than that.
  const double ideal = 2.0 * std::hypot(3.0, 3.35);
  EXPECT_GT(path->length_m, ideal - 0.15);
  EXPECT_LT(path->length_m, ideal * 1.083 + 0.2);
  double top = 0.0;
  for (const auto& p : path->points) top = std::max(top, p.y);
  EXPECT_GT(top, 4.3);
  ExpectTraversable(cost, path->points);
  const auto waypoints = SimplifyPath(cost, *path);
  EXPECT_LT(waypoints.size(), 8u);
  // Shortcuts get within 4 % of the Euclidean optimum (greedy line of sight on one grid path
  // is not the taut string), and never lengthen the path.
  EXPECT_LT(PolylineLength(waypoints), ideal * 1.04);
  EXPECT_LE(PolylineLength(waypoints), path->length_m + 1e-9);
  EXPECT_GT(PolylineLength(waypoints), ideal - 0.15);
  ExpectTraversable(cost, waypoints);
}

TEST(PlannerTest, NearObstaclePenaltyKeepsThePathOffTheWall) {
  const CostGrid cost = CostGrid::Build(WallRoom(false));
  const auto path = PlanPath(cost, {2.0, 1.0}, {8.0, 1.0});
  ASSERT_TRUE(path.ok());
  double top = 0.0;
  for (const auto& p : path->points) top = std::max(top, p.y);
  EXPECT_GT(top, 4.5);  // passes the wall end with more than the bare inflation
  EXPECT_GE(path->cost, path->length_m);
  ExpectTraversable(cost, SimplifyPath(cost, *path));
}

TEST(PlannerTest, EnclosedGoalFails) {
  const CostGrid cost = CostGrid::Build(WallRoom(true));
  const auto path = PlanPath(cost, {2.0, 1.0}, {8.0, 1.0});
  EXPECT_FALSE(path.ok());
  const auto map = CostMap::Compute(cost, {2.0, 1.0});
  ASSERT_TRUE(map.ok());
  EXPECT_FALSE(map->Reachable(cost.WorldToCell({8.0, 1.0})));
  EXPECT_TRUE(map->Reachable(cost.WorldToCell({8.0, 3.0})));
  EXPECT_FALSE(map->PathTo(cost.WorldToCell({8.0, 1.0})).ok());
}

TEST(PlannerTest, DijkstraAgreesWithAStar) {
  const CostGrid cost = CostGrid::Build(WallRoom(false));
  const auto map = CostMap::Compute(cost, {2.0, 1.0});
  ASSERT_TRUE(map.ok());
  for (const Point2 goal : {Point2{8.0, 1.0}, Point2{9.0, 5.0}, Point2{1.0, 5.5}}) {
    const auto a = PlanPath(cost, {2.0, 1.0}, goal);
    ASSERT_TRUE(a.ok());
    EXPECT_NEAR(map->Cost(cost.WorldToCell(goal)), a->cost, 1e-3 * a->cost);
    const auto d = map->PathTo(cost.WorldToCell(goal));
    ASSERT_TRUE(d.ok());
    EXPECT_NEAR(d->cost, a->cost, 1e-3 * a->cost);
  }
}

TEST(PlannerTest, StartInsideTheInflatedZoneIsSnappedOut) {
  const CostGrid cost = CostGrid::Build(WallRoom(false));
  // 0.2 m from the wall at x = 5: blocked, but a free cell lies within the snap radius.
  ASSERT_FALSE(cost.Traversable(cost.WorldToCell({4.75, 1.0})));
  const auto path = PlanPath(cost, {4.75, 1.0}, {2.0, 1.0});
  ASSERT_TRUE(path.ok());
  EXPECT_TRUE(cost.Traversable(cost.WorldToCell(path->points.front())));
  PlanOptions strict;
  strict.snap_radius_m = 0.0;
  EXPECT_FALSE(PlanPath(cost, {4.75, 1.0}, {2.0, 1.0}, strict).ok());
}

}  // namespace
}  // namespace manifold::exploration
