// Loop closing through landmarks: two robots' tracks that drifted apart see the same RFID tag;
// the tag's guess plus scan matching links them and the refit puts the drifted node back.
#include "slam/loop_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "graph/graph.h"
#include "support/synthetic_world.h"

namespace manifold::slam {
namespace {

using geometry::SE2;
namespace synth = manifold::testing;

std::shared_ptr<const scan::LaserScan> ScanAt(const synth::World& w, const SE2& pose, int seed) {
  return std::make_shared<const scan::LaserScan>(synth::Cast(w, pose, synth::LaserSpec{}, seed));
}

// Robot 0 walks along x from its known start; robot 1 starts at a known pose too, walks the
// same stretch, but its estimate drifted by (0.4, -0.25) m by the time it sees the tag.
struct Scene {
  graph::Graph graph;
  SE2 truth_b;      // robot 1's last node, true pose
  NodeId a, b;      // the nodes that see the tag
};

std::unique_ptr<Scene> MakeScene(const synth::World& world) {
  auto s = std::make_unique<Scene>();
  const Eigen::Matrix3d cov = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
  // Robot 0: nodes at x = 0, 0.5, ..., 2.0 (estimates exact).
  NodeId prev = *s->graph.AddNode({RobotId{0}, 0.0, SE2(0, 0, 0), ScanAt(world, SE2(0, 0, 0), 1),
                                   std::nullopt});
  for (int i = 1; i <= 4; ++i) {
    const SE2 pose(0.5 * i, 0, 0);
    prev = *s->graph.AddLinkedNode({RobotId{0}, 1.0 * i, pose, ScanAt(world, pose, 1 + i), {}},
                                   prev, SE2(0.5, 0, 0), cov);
  }
  s->a = prev;  // at x = 2.0
  // Robot 1: starts at (0, 0.5), true path to (2.0, 0.5); its last estimate is off.
  NodeId p1 = *s->graph.AddNode({RobotId{1}, 0.0, SE2(0, 0.5, 0), ScanAt(world, SE2(0, 0.5, 0), 20),
                                 std::nullopt});
  for (int i = 1; i <= 4; ++i) {
    const SE2 truth(0.5 * i, 0.5, 0);
    const double drift = i / 4.0;
    const SE2 estimate(truth.x() + 0.4 * drift, truth.y() - 0.25 * drift, 0.0);
    p1 = *s->graph.AddLinkedNode({RobotId{1}, 1.0 * i, estimate, ScanAt(world, truth, 20 + i), {}},
                                 p1, SE2(0.5 + 0.1, -0.0625, 0), cov);
    s->truth_b = truth;
  }
  s->b = p1;
  // The tag at (2.5, 0.5): seen from a (robot frame) and from b (true relative position).
  const geometry::Point2 tag{2.5, 0.5};
  EXPECT_TRUE(s->graph.AddObservation({LandmarkId{LandmarkType::kRfid, 7}, s->a,
                                       SE2(2.0, 0, 0).Inverse() * tag, std::nullopt, 4.0, ""}).ok());
  EXPECT_TRUE(s->graph.AddObservation({LandmarkId{LandmarkType::kRfid, 7}, s->b,
                                       s->truth_b.Inverse() * tag, std::nullopt, 4.0, ""}).ok());
  return s;
}

TEST(LoopClosure, ATagSeenByTwoRobotsLinksAndRefitsTheDriftedTrack) {
  const synth::World world = synth::RoomWithBoxes();
  auto scene = MakeScene(world);
  const auto before = scene->graph.Snapshot();
  ASSERT_EQ(before->components().size(), 2u);
  const double error_before =
      (before->FindNode(scene->b)->world_T_node.translation() - scene->truth_b.translation()).Norm();
  EXPECT_GT(error_before, 0.4);

  auto closed = CloseLoops(*before);
  ASSERT_TRUE(closed.ok()) << closed.error().Message();
  EXPECT_EQ(closed->report.landmarks, 1u);
  EXPECT_EQ(closed->report.links, 1u);
  EXPECT_EQ(closed->graph->components().size(), 1u);  // the two robots' maps merged
  // The refit weighs the loop link against robot 1's four (biased) links by their covariances:
  // it must move the drifted node most of the way back, not necessarily all of it.
  const SE2 refit = closed->graph->FindNode(scene->b)->world_T_node;
  const double error_after = (refit.translation() - scene->truth_b.translation()).Norm();
  EXPECT_LT(error_after, 0.6 * error_before);
  EXPECT_GT(closed->report.chi2_before, closed->report.chi2_after);
  // Both robots' first nodes are known starts: they stay put.
  EXPECT_NEAR(closed->graph->FindNode(NodeId{RobotId{1}, 0})->world_T_node.y(), 0.5, 1e-9);
  EXPECT_NEAR(closed->graph->FindNode(NodeId{RobotId{0}, 0})->world_T_node.x(), 0.0, 1e-9);
  // The live graph is untouched.
  EXPECT_EQ(scene->graph.Snapshot()->links().size(), before->links().size());
}

TEST(LoopClosure, NeighboursOnOneTrackAndImplausibleCorrectionsAreNotLinked) {
  const synth::World world = synth::RoomWithBoxes();
  graph::Graph g;
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * 1e-4;
  NodeId n0 = *g.AddNode({RobotId{0}, 0.0, SE2(), ScanAt(world, SE2(), 1), std::nullopt});
  NodeId n1 = *g.AddLinkedNode({RobotId{0}, 1.0, SE2(0.5, 0, 0), ScanAt(world, SE2(0.5, 0, 0), 2), {}},
                               n0, SE2(0.5, 0, 0), cov);
  for (NodeId n : {n0, n1}) {
    ASSERT_TRUE(g.AddObservation({LandmarkId{LandmarkType::kRfid, 1}, n, {1, 0}, std::nullopt, 0, ""}).ok());
  }
  auto closed = CloseLoops(*g.Snapshot());
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(closed->report.landmarks, 0u);  // one track, 1 node apart: not a loop
  EXPECT_EQ(closed->report.links, 0u);

  // Two robots whose sightings disagree by 5 m: the landmark is not believed.
  NodeId m0 = *g.AddNode({RobotId{1}, 0.0, SE2(0, 1, 0), ScanAt(world, SE2(0, 1, 0), 3), std::nullopt});
  ASSERT_TRUE(g.AddObservation({LandmarkId{LandmarkType::kRfid, 1}, m0, {6, 0}, std::nullopt, 0, ""}).ok());
  closed = CloseLoops(*g.Snapshot());
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(closed->report.links, 0u);
}

// No landmark at all: robot 1 walks beside robot 0 (0.5 m apart) with a drifting estimate.
// Its nodes lie near robot 0's, so proximity matching links them and the refit corrects it.
TEST(LoopClosure, NearbyNodesOfTwoRobotsAreLinkedWithoutALandmark) {
  const synth::World world = synth::RoomWithBoxes();
  graph::Graph g;
  const Eigen::Matrix3d cov = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
  NodeId prev = *g.AddNode({RobotId{0}, 0.0, SE2(), ScanAt(world, SE2(), 1), std::nullopt});
  for (int i = 1; i <= 4; ++i) {
    const SE2 pose(0.5 * i, 0, 0);
    prev = *g.AddLinkedNode({RobotId{0}, 1.0 * i, pose, ScanAt(world, pose, 1 + i), {}}, prev,
                            SE2(0.5, 0, 0), cov);
  }
  // Robot 1's links each claim 0.55 m where it moved 0.5 m: 0.05 m of drift per node.
  NodeId p1 = *g.AddNode({RobotId{1}, 0.0, SE2(0, 0.5, 0), ScanAt(world, SE2(0, 0.5, 0), 20),
                          std::nullopt});
  for (int i = 1; i <= 4; ++i) {
    const SE2 truth(0.5 * i, 0.5, 0), estimate(0.55 * i, 0.5, 0);
    p1 = *g.AddLinkedNode({RobotId{1}, 1.0 * i, estimate, ScanAt(world, truth, 20 + i), {}}, p1,
                          SE2(0.55, 0, 0), cov);
  }
  const auto before = g.Snapshot();
  ASSERT_EQ(before->components().size(), 2u);
  ASSERT_TRUE(before->observations().empty());
  const double error_before = std::abs(before->FindNode(p1)->world_T_node.x() - 2.0);
  ASSERT_NEAR(error_before, 0.2, 1e-9);

  LoopClosureOptions options;
  options.proximity_stride = 1;
  auto closed = CloseLoops(*before, options);
  ASSERT_TRUE(closed.ok()) << closed.error().Message();
  EXPECT_EQ(closed->report.links, 0u);  // no landmark links
  EXPECT_GE(closed->report.proximity_links, 3u);
  EXPECT_LE(closed->report.proximity_links, closed->report.proximity_candidates);
  EXPECT_EQ(closed->graph->components().size(), 1u);
  // The closures are matched scans (good to millimetres here) against links off by 5 cm each:
  // with the covariance floor both weigh alike, so the last node comes well over half way back.
  const double error_after = std::abs(closed->graph->FindNode(p1)->world_T_node.x() - 2.0);
  EXPECT_LT(error_after, 0.5 * error_before);
  EXPECT_NEAR(closed->graph->FindNode(NodeId{RobotId{1}, 0})->world_T_node.y(), 0.5, 1e-9);

  // Components that do not share a frame (a log's lost tracks) are never linked by proximity.
  options.shares_world_frame = false;
  closed = CloseLoops(*before, options);
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(closed->report.proximity_candidates, 0u);
  EXPECT_EQ(closed->graph->components().size(), 2u);
  // Nor with proximity closing off.
  options.shares_world_frame = true;
  options.proximity = false;
  closed = CloseLoops(*before, options);
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(closed->report.proximity_candidates, 0u);
}

// Two robots cross a 30 x 20 m hall on parallel tracks 4 m apart; robot 1's links each claim
// 0.55 m where it moved 0.5 m. Nothing is within proximity_radius_m (2 m), but from the middle
// of a hall each scan sees walls and pillars metres away (median range well over 4 m): with
// proximity_radius_per_median_range 1 the tracks are candidates and the closures link them.
TEST(LoopClosure, InAHallTheCandidateRadiusGrowsWithWhatTheScanSees) {
  synth::World hall;
  hall.AddBox(-12.0, -8.0, 18.0, 12.0);
  hall.AddBox(-2.0, -1.5, -1.5, -1.0);  // pillars
  hall.AddBox(3.0, 6.0, 3.5, 6.5);
  hall.AddBox(6.0, -3.0, 6.5, -2.5);
  hall.AddBox(1.0, 9.0, 1.5, 9.5);
  hall.AddBox(9.0, 2.0, 9.5, 2.5);
  graph::Graph g;
  const Eigen::Matrix3d cov = Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal();
  NodeId prev = *g.AddNode({RobotId{0}, 0.0, SE2(-6, 0, 0), ScanAt(hall, SE2(-6, 0, 0), 1),
                            std::nullopt});
  for (int i = 1; i <= 4; ++i) {
    const SE2 pose(-6 + 0.5 * i, 0, 0);
    prev = *g.AddLinkedNode({RobotId{0}, 1.0 * i, pose, ScanAt(hall, pose, 1 + i), {}}, prev,
                            SE2(0.5, 0, 0), cov);
  }
  NodeId p1 = *g.AddNode({RobotId{1}, 0.0, SE2(-6, 4, 0), ScanAt(hall, SE2(-6, 4, 0), 20),
                          std::nullopt});
  for (int i = 1; i <= 4; ++i) {
    const SE2 truth(-6 + 0.5 * i, 4, 0), estimate(-6 + 0.55 * i, 4, 0);
    p1 = *g.AddLinkedNode({RobotId{1}, 1.0 * i, estimate, ScanAt(hall, truth, 20 + i), {}}, p1,
                          SE2(0.55, 0, 0), cov);
  }
  const auto before = g.Snapshot();
  const double error_before = std::abs(before->FindNode(p1)->world_T_node.x() - -4.0);
  ASSERT_NEAR(error_before, 0.2, 1e-9);

  LoopClosureOptions options;
  options.proximity_stride = 1;
  options.proximity_radius_m = 2.0;
  options.proximity_radius_per_median_range = 0.0;
  auto fixed = CloseLoops(*before, options);
  ASSERT_TRUE(fixed.ok()) << fixed.error().Message();
  EXPECT_EQ(fixed->report.proximity_candidates, 0u);
  EXPECT_EQ(fixed->graph->components().size(), 2u);

  options.proximity_radius_per_median_range = 1.0;
  auto grown = CloseLoops(*before, options);
  ASSERT_TRUE(grown.ok()) << grown.error().Message();
  EXPECT_GE(grown->report.proximity_links, 3u);
  EXPECT_EQ(grown->graph->components().size(), 1u);
  const double error_after = std::abs(grown->graph->FindNode(p1)->world_T_node.x() - -4.0);
  // Each closure is within 0.15 m of the truth (matched in a sparse hall against a's local
  // map, which the drift smears by 5 cm a node), and together they bring the track back.
  for (const auto& l : grown->added_links) {
    // Every closure links the two robots (5 nodes each: none of a track's own are far enough).
    const double true_y = l.from.robot.value == 0 ? 4.0 : -4.0;
    const double true_x =
        0.5 * (static_cast<double>(l.to.index) - static_cast<double>(l.from.index));
    EXPECT_LT(std::hypot(l.from_T_to.x() - true_x, l.from_T_to.y() - true_y), 0.15)
        << ToString(l.from) << " -> " << ToString(l.to);
  }
  EXPECT_LT(error_after, error_before);
}

// One robot's straight track, nodes 0.5 m apart, whose link 3 -> 4 claims 0.35 m too much. With
// proximity_min_node_gap 3 each node is matched with the node 3 back (1.5 m): 0 -> 3 agrees with
// the estimates; 1 -> 4 and 2 -> 5 land 0.35 m from them. Whether that is drift or an alias is
// decided by the uncertainty of the path between the two nodes: links that claim to be good to
// a millimetre cannot have drifted 0.35 m over three steps (the window holds no such match or
// the sanity test refuses it), links good to 10 cm can (the closures are taken and the refit mends the bad link).
TEST(LoopClosure, ProximityOnTheOwnRecentTrackIsGatedByThePathUncertainty) {
  const synth::World world = synth::RoomWithBoxes();
  auto make = [&](double link_sigma_m) {
    graph::Graph g;
    const double v = link_sigma_m * link_sigma_m;
    const Eigen::Matrix3d cov = Eigen::Vector3d(v, v, 1e-5).asDiagonal();
    NodeId prev = *g.AddNode({RobotId{0}, 0.0, SE2(-1.5, 0, 0), ScanAt(world, SE2(-1.5, 0, 0), 1),
                              std::nullopt});
    double estimate_x = -1.5;
    for (int i = 1; i <= 5; ++i) {
      const SE2 truth(-1.5 + 0.5 * i, 0, 0);
      const double step = i == 4 ? 0.85 : 0.5;
      estimate_x += step;
      prev = *g.AddLinkedNode(
          {RobotId{0}, 1.0 * i, SE2(estimate_x, 0, 0), ScanAt(world, truth, 1 + i), {}}, prev,
          SE2(step, 0, 0), cov);
    }
    return g.Snapshot();
  };
  const NodeId last{RobotId{0}, 5};
  LoopClosureOptions options;
  options.proximity_stride = 1;
  options.proximity_min_node_gap = 3;
  options.proximity_radius_m = 2.0;
  options.covariance_floor_m = 0.0;  // the links' own covariances decide
  options.covariance_floor_rad = 0.0;

  const auto tight = make(0.001);
  ASSERT_NEAR(tight->FindNode(last)->world_T_node.x() - 1.0, 0.35, 1e-9);
  auto refused = CloseLoops(*tight, options);
  ASSERT_TRUE(refused.ok()) << refused.error().Message();
  EXPECT_EQ(refused->report.proximity_candidates, 3u);  // 0-3, 1-4, 2-5
  EXPECT_EQ(refused->report.proximity_links, 1u);       // 0-3 only
  ASSERT_EQ(refused->added_links.size(), 1u);
  EXPECT_EQ(refused->added_links[0].from.index, 0u);
  EXPECT_EQ(refused->added_links[0].to.index, 3u);

  const auto loose = make(0.1);
  // 1 -> 4 and 2 -> 5 move their nodes 0.35 m, beyond the narrow window, and agree with each
  // other: the consistency check weighs them against 0 -> 3 (no correction, at node 3, within
  // 10 nodes): 1 agrees, 1 disagrees, kept. Without the agreeing one, 0 -> 3 would outvote it.
  auto taken = CloseLoops(*loose, options);
  ASSERT_TRUE(taken.ok()) << taken.error().Message();
  EXPECT_EQ(taken->report.proximity_links, 3u);
  EXPECT_EQ(taken->report.closures_dropped, 0u);
  // Three matched closures (good to millimetres) against links good to 10 cm: the last node
  // comes most of the way back to x = 1.0 (0.35 m off before). With the closures held, least
  // squares spreads the bad link's 0.35 m over the links they tie (1 -> 2, 2 -> 3, 3 -> 4, 4 ->
  // 5 and 0 -> 1): node 5 ends 0.0875 m off (u = x1 + 1 = 0.35 / (4 + 4/3), node 5 off by 2u/3).
  EXPECT_NEAR(taken->graph->FindNode(last)->world_T_node.x() - 1.0, 0.0875, 0.01);
}

// A track whose estimate puts nodes 3 and 4 0.8 m apart where their link measured 0.5 m (good
// to 2 cm: 13 sigmas with the 1 cm floor), and nodes 1 and 2 0.05 m off theirs (2 sigmas).
// Only the first is stretched; its segment reaches proximity_consensus_nodes either side, on
// that robot's track only. Nodes 0 and 1 are 0.8 m apart too, but node 0 is the robot's known
// start, held by the refit: its link does not count.
TEST(LoopClosure, AStretchedSequentialLinkMarksTheTrackAroundIt) {
  const synth::World world = synth::RoomWithBoxes();
  const Eigen::Matrix3d cov = Eigen::Vector3d(4e-4, 4e-4, 1e-5).asDiagonal();
  graph::Graph g;
  double x = -1.5;
  NodeId prev =
      *g.AddNode({RobotId{0}, 0.0, SE2(x, 0, 0), ScanAt(world, SE2(x, 0, 0), 1), std::nullopt});
  for (int i = 1; i <= 6; ++i) {
    x += i == 4 || i == 1 ? 0.8 : i == 2 ? 0.55 : 0.5;
    prev = *g.AddLinkedNode(
        {RobotId{0}, 1.0 * i, SE2(x, 0, 0), ScanAt(world, SE2(x, 0, 0), 1 + i), {}}, prev,
        SE2(0.5, 0, 0), cov);
  }
  NodeId other =
      *g.AddNode({RobotId{1}, 0.0, SE2(0, 1, 0), ScanAt(world, SE2(0, 1, 0), 9), std::nullopt});
  ASSERT_TRUE(
      g.AddLinkedNode({RobotId{1}, 1.0, SE2(0.5, 1, 0), ScanAt(world, SE2(0.5, 1, 0), 10), {}},
                      other, SE2(0.5, 0, 0), cov)
          .ok());
  const auto data = g.Snapshot();

  LoopClosureOptions options;
  options.proximity_consensus_nodes = 2;
  const std::vector<TrackSegment> stretched = StretchedSegments(*data, options);
  ASSERT_EQ(stretched.size(), 1u);
  EXPECT_EQ(stretched[0].robot, RobotId{0});
  EXPECT_EQ(stretched[0].first, 1u);  // link 3 -> 4, two nodes either side
  EXPECT_EQ(stretched[0].last, 6u);
  EXPECT_FALSE(stretched[0].Holds(NodeId{RobotId{0}, 0}));
  EXPECT_TRUE(stretched[0].Holds(NodeId{RobotId{0}, 6}));
  EXPECT_FALSE(stretched[0].Holds(NodeId{RobotId{1}, 1}));

  options.audit_max_sigma = 20.0;  // 13 sigmas is within it
  EXPECT_TRUE(StretchedSegments(*data, options).empty());
  options.audit_max_sigma = 0.0;  // no audit
  EXPECT_TRUE(StretchedSegments(*data, options).empty());
  options.audit_max_sigma = 1.5;  // now the 2-sigma link too
  EXPECT_EQ(StretchedSegments(*data, options).size(), 2u);
}

// A track squeezed a little at each of several links: nodes 4 -> 7 each 0.09 m short of their
// 0.5 m links (4 sigmas with the floor, within audit_max_sigma alone), so a run of two is
// 0.18 m short, 5.7 sigmas: stretched, the segment around the runs that are (4 -> 6, 5 -> 7:
// one stretch). The same residuals alternating in sign (noise, not a squeeze) cancel in every
// run and mark nothing. Nor does a squeeze within reach of the robot's held first node (1 -> 3),
// where closures mend a first link the start and the track disagree on.
TEST(LoopClosure, ATrackSqueezedAtSeveralLinksIsStretchedAsARun) {
  const synth::World world = synth::RoomWithBoxes();
  const Eigen::Matrix3d cov = Eigen::Vector3d(4e-4, 4e-4, 1e-5).asDiagonal();
  auto track = [&](int first_squeezed, int last_squeezed, bool alternate) {
    graph::Graph g;
    double x = -2.5;
    NodeId prev =
        *g.AddNode({RobotId{0}, 0.0, SE2(x, 0, 0), ScanAt(world, SE2(x, 0, 0), 1), std::nullopt});
    for (int i = 1; i <= 10; ++i) {
      const bool squeezed = i >= first_squeezed && i <= last_squeezed;
      const double short_m = alternate && (i - first_squeezed) % 2 == 1 ? -0.09 : 0.09;
      x += 0.5 - (squeezed ? short_m : 0.0);
      prev = *g.AddLinkedNode(
          {RobotId{0}, 1.0 * i, SE2(x, 0, 0), ScanAt(world, SE2(x, 0, 0), 1 + i), {}}, prev,
          SE2(0.5, 0, 0), cov);
    }
    return g.Snapshot();
  };
  LoopClosureOptions options;
  options.proximity_consensus_nodes = 2;
  const std::vector<TrackSegment> stretched = StretchedSegments(*track(5, 7, false), options);
  ASSERT_EQ(stretched.size(), 1u);
  EXPECT_EQ(stretched[0].first, 2u);  // run 4 -> 6 less two nodes
  EXPECT_EQ(stretched[0].last, 9u);   // run 5 -> 7 plus two
  EXPECT_TRUE(StretchedSegments(*track(5, 7, true), options).empty());
  EXPECT_TRUE(StretchedSegments(*track(2, 3, false), options).empty());
  options.proximity_consensus_nodes = 1;  // runs of one link only: each within the bound
  EXPECT_TRUE(StretchedSegments(*track(5, 7, false), options).empty());
}

}  // namespace
}  // namespace manifold::slam
