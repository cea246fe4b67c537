#include "station/online_closer.h"

#include <gtest/gtest.h>

#include "fake_robot.h"

namespace manifold::station {
namespace {

using geometry::SE2;
using testing::FakeRobot;

// Robot r's chain of n nodes along x (no scans: nothing to close, the refit keeps the poses).
void Grow(graph::Graph& g, std::uint32_t robot, int n) {
  const auto s = g.Snapshot();
  const graph::Node* last = s->LastNode(RobotId{robot});
  for (int k = 0; k < n; ++k) {
    const double x = last != nullptr ? last->world_T_node.x() + 1.0 + k : 1.0 * k;
    graph::NewNode node{RobotId{robot}, 0.0, SE2(x, robot * 5.0, 0.0), nullptr, std::nullopt};
    if (last == nullptr && k == 0) {
      ASSERT_TRUE(g.AddNode(node));
    } else {
      const NodeId from = g.Snapshot()->LastNode(RobotId{robot})->id;
      ASSERT_TRUE(g.AddLinkedNode(node, from, SE2(1, 0, 0), Eigen::Matrix3d::Identity() * 0.01));
    }
  }
}

struct Team {
  graph::Graph graph;
  std::vector<std::uint32_t> park_log;
  std::vector<std::unique_ptr<LiveRobot>> robots;
  Team() {
    // Listed out of id order: the closer parks them in id order all the same.
    for (std::uint32_t id : {1u, 0u}) {
      auto r = std::make_unique<FakeRobot>("Robot" + std::to_string(id), RobotId{id});
      r->park_log = &park_log;
      robots.push_back(std::move(r));
    }
  }
  FakeRobot& robot(std::size_t i) { return static_cast<FakeRobot&>(*robots[i]); }
};

TEST(OnlineCloser, ClosesEveryPeriodNodesParkingEveryRobotInIdOrder) {
  Team team;
  config::SlamConfig config;
  config.online_every_nodes = 10;
  OnlineCloser closer(&team.graph, &team.robots, config);
  EXPECT_EQ(closer.period(), 10);
  Grow(team.graph, 0, 6);
  Grow(team.graph, 1, 3);
  EXPECT_FALSE(closer.MaybeStart());  // 9 nodes: not yet
  Grow(team.graph, 1, 1);
  EXPECT_TRUE(closer.MaybeStart());
  closer.Join();
  EXPECT_EQ(team.park_log, (std::vector<std::uint32_t>{0, 1}));
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(team.robot(i).resynced_nodes, (std::vector<std::size_t>{10}));
  }
  OnlineClosingStats s = closer.stats();
  EXPECT_EQ(s.passes, 1u);
  EXPECT_EQ(s.failed, 0u);
  EXPECT_EQ(s.links, 0u);  // no scans: nothing to close
  // The refit of two unlinked chains of odometry links keeps every pose.
  EXPECT_NEAR(team.graph.Snapshot()->LastNode(RobotId{0})->world_T_node.x(), 5.0, 1e-6);
  EXPECT_NEAR(team.graph.Snapshot()->LastNode(RobotId{1})->world_T_node.y(), 5.0, 1e-6);
  // The next pass waits for 10 more nodes.
  Grow(team.graph, 0, 9);
  EXPECT_FALSE(closer.MaybeStart());
  Grow(team.graph, 1, 1);
  EXPECT_TRUE(closer.MaybeStart());
  closer.Join();
  EXPECT_EQ(closer.stats().passes, 2u);
  EXPECT_EQ(team.robot(0).resynced_nodes.back(), 20u);
}

TEST(OnlineCloser, APeriodOfZeroOrLoopClosingOffNeverStarts) {
  Team team;
  Grow(team.graph, 0, 40);
  config::SlamConfig config;
  config.online_every_nodes = 0;
  OnlineCloser none(&team.graph, &team.robots, config);
  EXPECT_FALSE(none.MaybeStart());
  config.online_every_nodes = -1;
  config.close_loops = false;
  OnlineCloser off(&team.graph, &team.robots, config);
  EXPECT_FALSE(off.MaybeStart());
  config.close_loops = true;
  EXPECT_EQ(config::OnlinePeriodNodes(config), config::kAutoOnlineEveryNodes);
  EXPECT_TRUE(team.park_log.empty());
}

}  // namespace
}  // namespace manifold::station
