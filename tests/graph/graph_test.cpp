#include "graph/graph.h"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

namespace manifold::graph {
namespace {

using geometry::SE2;

NewNode At(std::uint32_t robot, double x, double y = 0.0, std::optional<ComponentId> c = {}) {
  return NewNode{RobotId{robot}, 0.0, SE2(x, y, 0.0), nullptr, c};
}

Link MakeLink(NodeId from, NodeId to, LinkKind kind = LinkKind::kLoopClosure) {
  return Link{from, to, SE2(1.0, 0.0, 0.0), Eigen::Matrix3d::Identity() * 0.01, kind};
}

TEST(CowVector, CopiesShareButNeverSeeLaterWrites) {
  CowVector<int> a;
  for (int k = 0; k < 200; ++k) a.PushBack(k);
  const CowVector<int> b = a;
  a.Set(5, -5);
  a.PushBack(200);
  a.Update([](int& v) { return v == 100 ? (v = -100, true) : false; });
  ASSERT_EQ(b.size(), 200u);
  EXPECT_EQ(b[5], 5);
  EXPECT_EQ(b[100], 100);
  EXPECT_EQ(a[5], -5);
  EXPECT_EQ(a[100], -100);
  EXPECT_EQ(a[200], 200);
}

TEST(Graph, NodeIndicesAreSequentialPerRobotAndEachRobotStartsAComponent) {
  Graph g;
  const NodeId a0 = *g.AddNode(At(0, 0.0));
  const NodeId b0 = *g.AddNode(At(1, 5.0));
  const NodeId a1 = *g.AddLinkedNode(At(0, 1.0), a0, SE2(1, 0, 0), Eigen::Matrix3d::Identity());
  EXPECT_EQ(a0, (NodeId{RobotId{0}, 0}));
  EXPECT_EQ(a1, (NodeId{RobotId{0}, 1}));
  EXPECT_EQ(b0, (NodeId{RobotId{1}, 0}));
  const auto s = g.Snapshot();
  EXPECT_EQ(s->num_nodes(), 3u);
  ASSERT_EQ(s->components().size(), 2u);
  EXPECT_EQ(s->FindNode(a1)->component, s->FindNode(a0)->component);
  EXPECT_NE(s->FindNode(b0)->component, s->FindNode(a0)->component);
  EXPECT_EQ(s->LastNode(RobotId{0})->id, a1);
  EXPECT_EQ(s->links().size(), 1u);
  EXPECT_EQ(s->NodesOf(s->FindNode(a0)->component).size(), 2u);
  EXPECT_EQ(s->FindNode(NodeId{RobotId{0}, 2}), nullptr);
  EXPECT_EQ(s->FindNode(NodeId{RobotId{7}, 0}), nullptr);
}

TEST(Graph, RejectsLinksToUnknownNodesSelfLinksAndUnknownComponents) {
  Graph g;
  const NodeId a = *g.AddNode(At(0, 0.0));
  EXPECT_FALSE(g.AddLink(MakeLink(a, NodeId{RobotId{0}, 9})).ok());
  EXPECT_FALSE(g.AddLink(MakeLink(a, a)).ok());
  EXPECT_FALSE(g.AddNode(At(0, 1.0, 0.0, ComponentId{42})).ok());
  EXPECT_FALSE(
      g.AddLinkedNode(At(0, 1.0), NodeId{RobotId{3}, 0}, SE2(), Eigen::Matrix3d::Identity()).ok());
  EXPECT_FALSE(g.AddObservation({LandmarkId{}, NodeId{RobotId{0}, 5}, {}, {}, 0.0, ""}).ok());
  const auto s = g.Snapshot();
  EXPECT_EQ(s->num_nodes(), 1u);
  EXPECT_EQ(s->links().size(), 0u);
  EXPECT_EQ(s->observations().size(), 0u);
}

TEST(Graph, LinkAcrossComponentsMergesIntoTheLowerId) {
  Graph g;
  const NodeId a0 = *g.AddNode(At(0, 0.0));
  const NodeId a1 = *g.AddLinkedNode(At(0, 1.0), a0, SE2(1, 0, 0), Eigen::Matrix3d::Identity());
  const NodeId b0 = *g.AddNode(At(1, 5.0));
  const NodeId b1 = *g.AddLinkedNode(At(1, 6.0), b0, SE2(1, 0, 0), Eigen::Matrix3d::Identity());
  // Robot 0 loses track: its next node starts a third component.
  const NodeId a2 = *g.AddNode(At(0, 9.0));
  const auto before = g.Snapshot();
  ASSERT_EQ(before->components().size(), 3u);
  const ComponentId ca = before->FindNode(a0)->component, cb = before->FindNode(b0)->component;
  const ComponentId cl = before->FindNode(a2)->component;

  ASSERT_TRUE(g.AddLink(MakeLink(b1, a2, LinkKind::kReloc)).ok());
  ASSERT_TRUE(g.AddLink(MakeLink(a1, b0, LinkKind::kLandmarkMerge)).ok());
  const auto after = g.Snapshot();
  ASSERT_EQ(after->components().size(), 1u);
  EXPECT_EQ(after->components()[0].id, std::min({ca, cb, cl}));
  EXPECT_EQ(after->components()[0].num_nodes, 5u);
  for (NodeId id : {a0, a1, b0, b1, a2}) EXPECT_EQ(after->FindNode(id)->component, ca);
  EXPECT_EQ(after->LinksOf(ca).size(), 4u);
  // The earlier snapshot still shows three components.
  EXPECT_EQ(before->components().size(), 3u);
  EXPECT_EQ(before->FindNode(a2)->component, cl);
}

TEST(Graph, SnapshotsAreImmutableAndCachedWhileNothingChanges) {
  Graph g;
  const NodeId a = *g.AddNode(At(0, 1.0));
  const auto s1 = g.Snapshot();
  EXPECT_EQ(g.Snapshot().get(), s1.get());
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(g.AddNode(At(0, k)).ok());
  ASSERT_TRUE(g.SetPoses({{a, SE2(7.0, 8.0, 0.5)}}).ok());
  ASSERT_TRUE(
      g.AddObservation({LandmarkId{LandmarkType::kVictim, 3}, a, {1.0, 2.0}, {}, 0.0, "x"}).ok());
  const auto s2 = g.Snapshot();
  EXPECT_NE(s2.get(), s1.get());
  EXPECT_GT(s2->version(), s1->version());
  EXPECT_EQ(s1->num_nodes(), 1u);
  EXPECT_NEAR(s1->FindNode(a)->world_T_node.x(), 1.0, 1e-12);
  EXPECT_EQ(s1->observations().size(), 0u);
  EXPECT_NEAR(s2->FindNode(a)->world_T_node.x(), 7.0, 1e-12);
  EXPECT_NEAR(s2->FindNode(a)->world_T_node.theta(), 0.5, 1e-12);
  EXPECT_EQ(s2->num_nodes(), 101u);
  ASSERT_EQ(s2->observations().size(), 1u);
  EXPECT_EQ(s2->observations()[0].landmark.type, LandmarkType::kVictim);
  ASSERT_EQ(s2->ObservationsOf(LandmarkId{LandmarkType::kVictim, 3}).size(), 1u);
  EXPECT_NEAR(s2->ObservationsOf(LandmarkId{LandmarkType::kVictim, 3})[0]->node_p_landmark.y, 2.0,
              1e-12);
  EXPECT_TRUE(s2->ObservationsOf(LandmarkId{LandmarkType::kRfid, 3}).empty());
}

TEST(Graph, SetPosesWithAnUnknownIdChangesNothing) {
  Graph g;
  const NodeId a = *g.AddNode(At(0, 1.0));
  EXPECT_FALSE(g.SetPoses({{a, SE2(5, 5, 0)}, {NodeId{RobotId{0}, 3}, SE2()}}).ok());
  EXPECT_NEAR(g.Snapshot()->FindNode(a)->world_T_node.x(), 1.0, 1e-12);
}

TEST(Graph, NearestNodesAreSortedFilteredByComponentAndDistance) {
  Graph g;
  const NodeId a0 = *g.AddNode(At(0, 0.0));
  NodeId prev = a0;
  for (double x : {3.0, 1.0, 2.0, 10.0}) {
    prev = *g.AddLinkedNode(At(0, x), prev, SE2(), Eigen::Matrix3d::Identity());
  }
  ASSERT_TRUE(g.AddNode(At(1, 1.1)).ok());  // other component, nearer
  const auto s = g.Snapshot();
  const auto near = s->NearestNodes(s->FindNode(a0)->component, {1.2, 0.0}, 2.5, 3);
  ASSERT_EQ(near.size(), 3u);
  EXPECT_NEAR(near[0]->world_T_node.x(), 1.0, 1e-12);
  EXPECT_NEAR(near[1]->world_T_node.x(), 2.0, 1e-12);
  EXPECT_NEAR(near[2]->world_T_node.x(), 0.0, 1e-12);
  EXPECT_EQ(s->NearestNodes(s->FindNode(a0)->component, {1.2, 0.0}, 0.1, 3).size(), 0u);
}

// Every invariant a reader relies on, checked on one snapshot.
void ExpectConsistent(const GraphData& s) {
  std::size_t count = 0, in_components = 0;
  std::set<NodeId> ids;
  s.ForEachNode([&](const Node& n) {
    ++count;
    EXPECT_TRUE(ids.insert(n.id).second);
    EXPECT_NE(s.FindComponent(n.component), nullptr);
  });
  for (const auto& c : s.components()) in_components += c.num_nodes;
  EXPECT_EQ(count, s.num_nodes());
  EXPECT_EQ(in_components, s.num_nodes());
  s.links().ForEach([&](const Link& l) {
    const Node* from = s.FindNode(l.from);
    const Node* to = s.FindNode(l.to);
    ASSERT_NE(from, nullptr);
    ASSERT_NE(to, nullptr);
    EXPECT_EQ(from->component, to->component);
  });
  s.observations().ForEach(
      [&](const LandmarkObservation& o) { EXPECT_NE(s.FindNode(o.node), nullptr); });
}

TEST(Graph, ConcurrentWritersAndASnapshotReaderSeeConsistentStates) {
  Graph g;
  constexpr int kWriters = 4, kNodesEach = 300;
  std::atomic<int> done{0};
  std::atomic<bool> go{false};
  std::vector<NodeId> first;
  for (int w = 0; w < kWriters; ++w) first.push_back(*g.AddNode(At(w, 0.0, w)));
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&, w] {
      while (!go.load()) std::this_thread::yield();
      const auto robot = static_cast<std::uint32_t>(w);
      NodeId prev = first[w];
      for (int k = 1; k < kNodesEach; ++k) {
        prev = *g.AddLinkedNode(At(robot, k, w), prev, SE2(1, 0, 0), Eigen::Matrix3d::Identity());
        if (k % 50 == 0) {
          EXPECT_TRUE(
              g.AddObservation({LandmarkId{LandmarkType::kRfid, k}, prev, {}, {}, 0.0, ""}).ok());
          EXPECT_TRUE(g.SetPoses({{prev, SE2(k, w, 0.1)}}).ok());
        }
      }
      // Each writer joins its map to robot 0's: components merge while the reader reads.
      if (w > 0) {
        EXPECT_TRUE(g.AddLink(MakeLink(first[0], prev)).ok());
      }
      ++done;
    });
  }
  go = true;
  std::uint64_t last_version = 0;
  int snapshots = 0;
  do {  // at least once; usually many times while the writers run
    const auto s = g.Snapshot();
    EXPECT_GE(s->version(), last_version);
    last_version = s->version();
    ExpectConsistent(*s);
    ++snapshots;
  } while (done.load() < kWriters);
  for (auto& t : writers) t.join();
  const auto s = g.Snapshot();
  ExpectConsistent(*s);
  EXPECT_EQ(s->num_nodes(), static_cast<std::size_t>(kWriters * kNodesEach));
  EXPECT_EQ(s->links().size(),
            static_cast<std::size_t>(kWriters * (kNodesEach - 1) + kWriters - 1));
  EXPECT_EQ(s->observations().size(), static_cast<std::size_t>(kWriters * 5));
  EXPECT_EQ(s->components().size(), 1u);
  EXPECT_GT(snapshots, 0);
}

}  // namespace
}  // namespace manifold::graph
