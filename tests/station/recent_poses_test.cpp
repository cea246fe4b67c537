// The pose at a reading's time: interpolated between the scans around it, relative to the
// nearer scan's node, clamped outside the kept scans, following a refit.
#include "station/recent_poses.h"

#include <gtest/gtest.h>

#include "graph/graph.h"

namespace manifold::station {
namespace {

using geometry::SE2;

// Two nodes 1 m apart (the second turned by 0.2 rad); a scan at each node at t = 10 and 10.2.
struct TwoScans {
  graph::Graph graph;
  NodeId a, b;
  RecentPoses poses;
  TwoScans() {
    a = *graph.AddNode({RobotId{0}, 10.0, SE2(0, 0, 0), nullptr, std::nullopt});
    b = *graph.AddLinkedNode({RobotId{0}, 10.2, SE2(1, 0, 0.2), nullptr, std::nullopt}, a,
                             SE2(1, 0, 0.2), Eigen::Matrix3d::Identity());
    poses.Add({10.0, a, SE2()}, SE2(0, 0, 0));
    poses.Add({10.2, b, SE2()}, SE2(1, 0, 0.2));
  }
  // The world pose of an entry at the graph's current node poses.
  SE2 World(const slam::TrajectoryEntry& e) const {
    return graph.Snapshot()->FindNode(e.node)->world_T_node * e.node_T_robot;
  }
};

TEST(RecentPoses, AReadingBetweenTwoScansGetsThePoseOfItsTimeOnTheNearerNode) {
  TwoScans s;
  const auto early = s.poses.At(10.05);  // a quarter of the way
  ASSERT_TRUE(early);
  EXPECT_EQ(early->node, s.a);
  EXPECT_NEAR(early->timestamp_s, 10.05, 1e-12);
  const SE2 e = s.World(*early);
  const SE2 expected_e = InterpolatePose(SE2(0, 0, 0), SE2(1, 0, 0.2), 0.25);
  EXPECT_NEAR(e.x(), expected_e.x(), 1e-9);
  EXPECT_NEAR(e.y(), expected_e.y(), 1e-9);
  EXPECT_NEAR(e.theta(), 0.05, 1e-9);
  const auto late = s.poses.At(10.15);  // three quarters: on the second node
  ASSERT_TRUE(late);
  EXPECT_EQ(late->node, s.b);
  const SE2 l = s.World(*late);
  const SE2 expected_l = InterpolatePose(SE2(0, 0, 0), SE2(1, 0, 0.2), 0.75);
  EXPECT_NEAR(l.x(), expected_l.x(), 1e-9);
  EXPECT_NEAR(l.y(), expected_l.y(), 1e-9);
  EXPECT_NEAR(l.theta(), 0.15, 1e-9);
  // The interpolation moves along the straight motion between the scans.
  EXPECT_GT(expected_l.x(), 0.7);
  EXPECT_LT(expected_l.x(), 0.8);
}

TEST(RecentPoses, OutsideTheKeptScansThePoseIsTheFirstOrTheLast) {
  TwoScans s;
  const auto before = s.poses.At(9.0);
  const auto after = s.poses.At(11.0);
  ASSERT_TRUE(before && after);
  EXPECT_EQ(before->node, s.a);
  EXPECT_NEAR(s.World(*before).x(), 0.0, 1e-12);
  EXPECT_EQ(after->node, s.b);
  EXPECT_NEAR(s.World(*after).x(), 1.0, 1e-12);
  EXPECT_NEAR(after->timestamp_s, 11.0, 1e-12);
  EXPECT_FALSE(RecentPoses().At(10.0));
}

TEST(RecentPoses, ARefitMovesTheInterpolationWithTheNodes) {
  TwoScans s;
  // The second node refitted 0.5 m up: a reading at the middle is half-way there.
  ASSERT_TRUE(s.graph.SetPoses({{s.b, SE2(1, 0.5, 0.2)}}));
  s.poses.Resync(*s.graph.Snapshot());
  const auto mid = s.poses.At(10.1);
  ASSERT_TRUE(mid);
  EXPECT_NEAR(s.World(*mid).y(), InterpolatePose(SE2(), SE2(1, 0.5, 0.2), 0.5).y(), 1e-9);
  EXPECT_GT(s.World(*mid).y(), 0.2);
}

TEST(RecentPoses, KeepsOnlyTheLastScans) {
  RecentPoses p;
  const NodeId n{RobotId{0}, 0};
  for (std::size_t i = 0; i < RecentPoses::kKept + 10; ++i) {
    p.Add({static_cast<double>(i), n, SE2()}, SE2(static_cast<double>(i), 0, 0));
  }
  EXPECT_NEAR(p.first_time_s(), 10.0, 1e-12);
  EXPECT_NEAR(p.last_time_s(), static_cast<double>(RecentPoses::kKept + 9), 1e-12);
}

}  // namespace
}  // namespace manifold::station
