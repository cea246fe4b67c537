// Loop-closure candidates sized by the drift: the consistency of far closures with their
// neighbours (ConsistentClosures), on hand-made closures over straight tracks.
#include "slam/closure_search.h"

#include <gtest/gtest.h>

#include "graph/graph.h"

namespace manifold::slam {
namespace {

using geometry::SE2;

// Robot 0 along y = 0 and robot 1 along y = 1, nodes 0.5 m apart, estimates exact.
std::shared_ptr<const graph::GraphData> TwoTracks(int nodes) {
  graph::Graph g;
  const Eigen::Matrix3d cov = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
  for (std::uint32_t r = 0; r < 2; ++r) {
    NodeId prev = *g.AddNode({RobotId{r}, 0.0, SE2(0, r, 0), nullptr, std::nullopt});
    for (int i = 1; i < nodes; ++i) {
      prev = *g.AddLinkedNode({RobotId{r}, 1.0 * i, SE2(0.5 * i, r, 0), nullptr, {}}, prev,
                              SE2(0.5, 0, 0), cov);
    }
  }
  return g.Snapshot();
}

// A closure robot 0's node i -> robot 1's node i, moving robot 1's node by `shift` in x.
FoundClosure Closure(std::uint32_t i, double shift_m) {
  return {NodeId{RobotId{0}, i}, NodeId{RobotId{1}, i}, SE2(shift_m, 1.0, 0.0),
          Eigen::Matrix3d::Identity() * 1e-4};
}

TEST(ConsistentClosures, ALoneJumpAmongClosuresThatKeepTheTrackIsRefused) {
  const auto data = TwoTracks(12);
  ClosureSearchOptions o;
  std::vector<FoundClosure> found;
  for (std::uint32_t i = 2; i <= 8; ++i) found.push_back(Closure(i, i == 5 ? 1.4 : 0.0));
  ClosureCandidateStats stats;
  const auto kept = ConsistentClosures(*data, found, o, &stats);
  EXPECT_EQ(kept.size(), 6u);
  EXPECT_EQ(stats.refused_without_consensus, 1u);
  for (const FoundClosure& f : kept) EXPECT_NE(f.b.index, 5u);
  // Off, every closure stands on its own checks.
  o.consensus = false;
  ClosureCandidateStats off;
  EXPECT_EQ(ConsistentClosures(*data, found, o, &off).size(), 7u);
}

TEST(ConsistentClosures, ARunOfClosuresThatMoveTheTrackAlikeIsKept) {
  const auto data = TwoTracks(12);
  const ClosureSearchOptions o;
  // Drift: from node 4 on, robot 1's track is 1.2 m ahead (its estimate), and three closures say
  // so (within consensus_m of each other); the two before find it in place.
  std::vector<FoundClosure> found{Closure(1, 0.0), Closure(2, 0.0), Closure(4, -1.2),
                                  Closure(5, -1.15), Closure(6, -1.25)};
  ClosureCandidateStats stats;
  EXPECT_EQ(ConsistentClosures(*data, found, o, &stats).size(), 5u);
  EXPECT_EQ(stats.refused_without_consensus, 0u);
}

TEST(ConsistentClosures, AFarClosureWithoutNeighboursAndClosuresOfAnotherRevisitStand) {
  const auto data = TwoTracks(40);
  const ClosureSearchOptions o;
  // One far closure at node 30 (a sparse revisit); the near ones are of another revisit: their
  // a's are more than consensus_nodes away from its a.
  std::vector<FoundClosure> found{Closure(30, 0.9)};
  for (std::uint32_t i = 25; i <= 29; ++i) {
    found.push_back({NodeId{RobotId{0}, i - 20}, NodeId{RobotId{1}, i},
                     SE2(0.5 * 20.0, 1.0, 0.0), Eigen::Matrix3d::Identity() * 1e-4});
  }
  ClosureCandidateStats stats;
  EXPECT_EQ(ConsistentClosures(*data, found, o, &stats).size(), 6u);
  EXPECT_EQ(stats.refused_without_consensus, 0u);
}

// A revisit after drift: robot 1's track is 1.4 m off from node 5 on. The closure of node 5 was
// searched widely (its path back is long) and finds it; the neighbours' closures were searched
// within +- 0.3 m (their windows could not hold a 1.4 m correction), so their finding the track
// in place says nothing against it. The same closures with unknown windows do outvote it.
TEST(ConsistentClosures, NeighboursSearchedTooNarrowlyToSeeACorrectionDoNotContradictIt) {
  const auto data = TwoTracks(12);
  const ClosureSearchOptions o;
  std::vector<FoundClosure> found;
  for (std::uint32_t i = 2; i <= 8; ++i) {
    FoundClosure f = Closure(i, i == 5 ? -1.4 : 0.0);
    f.window_m = i == 5 ? 2.0 : 0.3;
    f.window_rad = i == 5 ? 0.3 : 0.08;
    found.push_back(f);
  }
  ClosureCandidateStats stats;
  EXPECT_EQ(ConsistentClosures(*data, found, o, &stats).size(), 7u);
  EXPECT_EQ(stats.refused_without_consensus, 0u);
  // One neighbour whose window held the correction (1.5 m) and found the track in place
  // contradicts it, and none supports it: refused.
  found[0].window_m = 1.5;
  found[0].window_rad = 0.3;
  ClosureCandidateStats one;
  EXPECT_EQ(ConsistentClosures(*data, found, o, &one).size(), 6u);
  EXPECT_EQ(one.refused_without_consensus, 1u);
  for (auto& f : found) f.window_m = f.window_rad = std::numeric_limits<double>::infinity();
  ClosureCandidateStats unknown;
  EXPECT_EQ(ConsistentClosures(*data, found, o, &unknown).size(), 6u);
}

}  // namespace
}  // namespace manifold::slam
