#include "slam/online_refit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace manifold::slam {
namespace {

using geometry::SE2;
constexpr double kTol = 1e-9;

graph::NewNode At(std::uint32_t robot, double x, double y, double theta = 0.0) {
  return graph::NewNode{RobotId{robot}, 0.0, SE2(x, y, theta), nullptr, std::nullopt};
}

NodeId N(std::uint32_t robot, std::uint32_t index) { return NodeId{RobotId{robot}, index}; }

void ExpectPose(const SE2& got, double x, double y, double theta) {
  EXPECT_NEAR(got.x(), x, kTol);
  EXPECT_NEAR(got.y(), y, kTol);
  EXPECT_NEAR(geometry::AngleDiff(got.theta(), theta), 0.0, kTol);
}

// Robot 0: a0 (0,0,0) -> a1 (1,0,0); robot 1: b0 (0,5,0). The snapshot `before` is taken then.
struct Fixture {
  graph::Graph live;
  std::shared_ptr<const graph::GraphData> before;
  Fixture() {
    const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.01;
    const NodeId a0 = *live.AddNode(At(0, 0, 0));
    static_cast<void>(*live.AddLinkedNode(At(0, 1, 0), a0, SE2(1, 0, 0), cov));
    static_cast<void>(*live.AddNode(At(1, 0, 5)));
    before = live.Snapshot();
  }
  // The refit of `before`: a0 held, a1 at (1, 0.2, 0.1), b0 at (0.1, 5, 0).
  std::shared_ptr<const graph::GraphData> Refitted() const {
    graph::Graph copy(*before);
    EXPECT_TRUE(copy.SetPoses({{N(0, 1), SE2(1, 0.2, 0.1)}, {N(1, 0), SE2(0.1, 5, 0)}}).ok());
    return copy.Snapshot();
  }
  // What the SLAM threads added meanwhile: a2 from a1 (1 m ahead), b1 from b0 (1 m ahead),
  // robot 0's fresh track a3 at a known start (9, 9), robot 2's first node c0 at (3, 3).
  void Grow() {
    const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 0.01;
    ASSERT_TRUE(live.AddLinkedNode(At(0, 2, 0), N(0, 1), SE2(1, 0, 0), cov));
    ASSERT_TRUE(live.AddLinkedNode(At(1, 1, 5), N(1, 0), SE2(1, 0, 0), cov));
    ASSERT_TRUE(live.AddNode(At(0, 9, 9)));
    ASSERT_TRUE(live.AddNode(At(2, 3, 3)));
  }
};

TEST(PosesAfterRefit, NodesAddedAfterTheSnapshotFollowTheirRobotsCorrection) {
  Fixture f;
  f.Grow();
  const auto refitted = f.Refitted();
  const auto poses = PosesAfterRefit(*f.before, *refitted, *f.live.Snapshot());
  // The snapshot's nodes at their refitted poses.
  ASSERT_EQ(poses.count(N(0, 0)), 1u);
  ExpectPose(poses.at(N(0, 0)), 0, 0, 0);
  ExpectPose(poses.at(N(0, 1)), 1, 0.2, 0.1);
  ExpectPose(poses.at(N(1, 0)), 0.1, 5, 0);
  // a2 = a1' * (a1^-1 * a2) = (1, 0.2, 0.1) * (1, 0, 0), by hand.
  ASSERT_EQ(poses.count(N(0, 2)), 1u);
  ExpectPose(poses.at(N(0, 2)), 1 + std::cos(0.1), 0.2 + std::sin(0.1), 0.1);
  // b1 = b0's shift of 0.1 m in x.
  ASSERT_EQ(poses.count(N(1, 1)), 1u);
  ExpectPose(poses.at(N(1, 1)), 1.1, 5, 0);
  // A fresh track of robot 0 (its own component) and a robot new since the snapshot keep theirs.
  EXPECT_EQ(poses.count(N(0, 3)), 0u);
  EXPECT_EQ(poses.count(N(2, 0)), 0u);
}

TEST(PosesAfterRefit, AGraphThatDidNotGrowTakesTheRefitAsItIs) {
  Fixture f;
  const auto refitted = f.Refitted();
  const auto poses = PosesAfterRefit(*f.before, *refitted, *f.live.Snapshot());
  EXPECT_EQ(poses.size(), 3u);
  ExpectPose(poses.at(N(0, 1)), 1, 0.2, 0.1);
}

TEST(ApplyRefit, AddsTheClosuresAndKeepsTheGrownChainOnItsLinks) {
  Fixture f;
  f.Grow();
  LoopClosureResult closed;
  closed.graph = f.Refitted();
  // A closure between the two robots: their components merge in the live graph.
  closed.added_links.push_back({N(0, 1), N(1, 0), SE2(-0.9, 4.8, -0.1),
                                Eigen::Matrix3d::Identity() * 0.01, graph::LinkKind::kLoopClosure});
  auto added = ApplyRefit(f.live, *f.before, closed);
  ASSERT_TRUE(added.ok()) << added.error().Message();
  EXPECT_EQ(*added, 1u);
  const auto now = f.live.Snapshot();
  EXPECT_EQ(now->links().size(), 4u);  // 3 odometry + the closure
  EXPECT_EQ(now->FindNode(N(0, 1))->component, now->FindNode(N(1, 1))->component);
  // Each grown node still lies on its odometry link from the refitted node it grew from.
  for (auto [from, to] : {std::pair{N(0, 1), N(0, 2)}, std::pair{N(1, 0), N(1, 1)}}) {
    const SE2 rel = geometry::Between(now->FindNode(from)->world_T_node,
                                      now->FindNode(to)->world_T_node);
    ExpectPose(rel, 1, 0, 0);
  }
  ExpectPose(now->FindNode(N(0, 2))->world_T_node, 1 + std::cos(0.1), 0.2 + std::sin(0.1), 0.1);
  ExpectPose(now->FindNode(N(0, 3))->world_T_node, 9, 9, 0);  // the fresh track, unmoved
  ExpectPose(now->FindNode(N(2, 0))->world_T_node, 3, 3, 0);
}

}  // namespace
}  // namespace manifold::slam
