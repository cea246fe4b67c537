#include "slam/robot_slam.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <tuple>

#include "support/synthetic_world.h"

namespace manifold::slam {
namespace {

using geometry::SE2;
namespace synth = manifold::testing;

// Poses every 0.1 m / 3 degrees around the block, counter-clockwise, `laps` times.
std::vector<SE2> LoopPath(int laps) {
  return synth::PolygonLaps({{-2, -2}, {10, -2}, {10, 8}, {-2, 8}}, laps);
}

std::shared_ptr<const scan::LaserScan> ScanAt(const synth::World& w, const SE2& pose, int i,
                                             double t) {
  auto s = synth::Cast(w, pose, synth::LaserSpec{}, 1000 + static_cast<std::uint64_t>(i));
  s.timestamp_s = t;
  return std::make_shared<const scan::LaserScan>(std::move(s));
}

double MaxError(const std::vector<std::pair<double, SE2>>& est, const std::vector<SE2>& truth) {
  double worst = 0;
  for (std::size_t i = 0; i < est.size(); ++i)
    worst = std::max(worst, (est[i].second.translation() - truth[i].translation()).Norm());
  return worst;
}

TEST(RobotSlam, TracksALapFromTheStartPoseWithFewNodes) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  graph::Graph graph;
  RobotSlam slam(RobotId{0}, &graph, SlamOptions{}, path.front());
  for (std::size_t i = 0; i < path.size(); ++i) slam.AddScan(ScanAt(world, path[i], i, 0.2 * i));
  const auto snap = graph.Snapshot();
  const auto est = WorldTrajectory(slam.trajectory(), *snap);
  ASSERT_EQ(est.size(), path.size());
  // Laser-only odometry over a 44 m lap: within 0.25 m everywhere (no loop closing yet).
  EXPECT_LT(MaxError(est, path), 0.25);
  EXPECT_LT((est[path.size() / 4].second.translation() - path[path.size() / 4].translation()).Norm(), 0.05);
  // Nodes are made only when the match against the current node grows weak.
  EXPECT_LT(snap->num_nodes(), path.size() / 2);
  EXPECT_GT(snap->num_nodes(), 10u);
  EXPECT_EQ(snap->components().size(), 1u);
  EXPECT_EQ(slam.stats().failures, 0u);
}

// A node the graph refuses (here: a non-finite start pose, as a corrupt spawn would give) is an
// outcome the caller sees and counts, not an assertion: no node, no empty component, and why.
TEST(RobotSlam, ANodeTheGraphRefusesIsAnOutcomeNotACrash) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  graph::Graph graph;
  RobotSlam slam(RobotId{0}, &graph, SlamOptions{}, SE2(std::nan(""), 0.0, 0.0));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(slam.AddScan(ScanAt(world, path[i], i, 0.2 * i)), ScanEvent::kRefused);
  }
  EXPECT_EQ(slam.stats().refused, 3u);
  EXPECT_NE(slam.last_error().find("non-finite"), std::string::npos) << slam.last_error();
  EXPECT_STREQ(ToString(ScanEvent::kRefused), "refused");
  const auto snap = graph.Snapshot();
  EXPECT_EQ(snap->num_nodes(), 0u);
  EXPECT_TRUE(snap->components().empty());
  EXPECT_TRUE(slam.trajectory().empty());
}

TEST(RobotSlam, RelocalizesOnItsOwnNodesInsteadOfPilingUpNew) {
  const auto world = synth::OfficeLoop();
  const auto one = LoopPath(1);
  const auto three = LoopPath(3);
  graph::Graph g1, g3;
  RobotSlam s1(RobotId{0}, &g1, SlamOptions{}, one.front());
  RobotSlam s3(RobotId{0}, &g3, SlamOptions{}, three.front());
  for (std::size_t i = 0; i < one.size(); ++i) s1.AddScan(ScanAt(world, one[i], i, 0.2 * i));
  for (std::size_t i = 0; i < three.size(); ++i) s3.AddScan(ScanAt(world, three[i], i, 0.2 * i));
  // Laps two and three run over nodes of lap one: few new nodes, many relocalisations.
  EXPECT_GT(s3.stats().relocalizations, 50u);
  EXPECT_LT(g3.Snapshot()->num_nodes(), g1.Snapshot()->num_nodes() * 6 / 5);
  const auto est = WorldTrajectory(s3.trajectory(), *g3.Snapshot());
  EXPECT_LT(MaxError(est, three), 0.3);
  // Relocalisation keeps the end of lap three as close to the truth as the end of lap one.
  EXPECT_LT((est.back().second.translation() - three.back().translation()).Norm(), 0.15);
}

TEST(RobotSlam, RidesOutABlindLaserAndStartsANewComponentWhenLost) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  graph::Graph graph;
  SlamOptions options;
  options.lost_after_failures = 3;
  RobotSlam slam(RobotId{0}, &graph, options, path.front());
  for (int i = 0; i < 20; ++i) slam.AddScan(ScanAt(world, path[i], i, 0.2 * i));
  // The laser goes blind (every beam without echo): failures, but nothing to anchor a new
  // component on, so the robot stays on its node and picks up again afterwards.
  auto blind = std::make_shared<scan::LaserScan>(*ScanAt(world, path[20], 20, 4.0));
  for (auto& r : blind->ranges_m) r = static_cast<float>(blind->range_max_m);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(slam.AddScan(blind), ScanEvent::kMatchFailed);
  EXPECT_EQ(slam.AddScan(ScanAt(world, path[21], 21, 5.0)), ScanEvent::kTracked);
  EXPECT_EQ(graph.Snapshot()->components().size(), 1u);
  // Kidnapped: the scans now come from the far side of the block and match nothing nearby.
  const SE2 far(10.0, 8.0, -2.0);
  ScanEvent last = ScanEvent::kTracked;
  for (int i = 0; i < 3; ++i) last = slam.AddScan(ScanAt(world, far, 100 + i, 6.0 + 0.2 * i));
  EXPECT_EQ(last, ScanEvent::kLost);
  EXPECT_EQ(slam.stats().lost, 1u);
  EXPECT_EQ(graph.Snapshot()->components().size(), 2u);
  // The new component tracks on.
  EXPECT_EQ(slam.AddScan(ScanAt(world, far, 200, 7.0)), ScanEvent::kTracked);
}

TEST(RobotSlam, OdometryPriorSeedsTheMatch) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  graph::Graph graph;
  SlamOptions options;
  options.motion_prior = MotionPrior::kOdometry;
  RobotSlam slam(RobotId{0}, &graph, options, path.front());
  // Odometry in its own frame (starting at the origin), exact here.
  for (std::size_t i = 0; i < path.size(); i += 3) {
    slam.AddScan(ScanAt(world, path[i], i, 0.2 * i), Between(path.front(), path[i]));
  }
  const auto est = WorldTrajectory(slam.trajectory(), *graph.Snapshot());
  double worst = 0;
  for (std::size_t k = 0; k < est.size(); ++k)
    worst = std::max(worst, (est[k].second.translation() - path[3 * k].translation()).Norm());
  EXPECT_LT(worst, 0.25);
  EXPECT_EQ(slam.stats().failures, 0u);
}

// Along a featureless corridor every match is degenerate (WSM widens its variance along the
// corridor to the sliding range). When the odometry's prediction is kept along that direction,
// that variance is not the match's: nodes come every new_node_distance_m, not at every scan,
// and each link is as sure along the corridor as the odometry over its 0.6 m (0.03 + 0.1 * 0.6
// = 0.09 m), not the matcher's widened sigma: a chain along a corridor does not slide.
TEST(RobotSlam, APredictionKeptAlongACorridorDoesNotMakeANodePerScan) {
  const synth::World world = synth::Corridor();
  auto run = [&](bool keeps_prediction, double* worst, double* widest_sigma_m) {
    graph::Graph graph;
    SlamOptions options;
    options.motion_prior = MotionPrior::kOdometry;
    options.degenerate_keeps_prediction = keeps_prediction;
    RobotSlam slam(RobotId{0}, &graph, options, SE2());
    *worst = 0.0;
    for (int i = 0; i <= 30; ++i) {
      const SE2 truth(0.1 * i, 0.0, 0.0);
      slam.AddScan(ScanAt(world, truth, i, 0.2 * i), truth);  // exact odometry
      *worst = std::max(*worst, (slam.world_T_robot().translation() - truth.translation()).Norm());
    }
    EXPECT_EQ(slam.stats().failures, 0u);
    const auto snap = graph.Snapshot();
    *widest_sigma_m = 0.0;
    for (std::size_t k = 0; k < snap->links().size(); ++k) {
      *widest_sigma_m = std::max(*widest_sigma_m, std::sqrt(snap->links()[k].covariance(0, 0)));
    }
    return snap->num_nodes();
  };
  double worst = 0.0, widest = 0.0;
  // 3 m at 0.5 m per node: the first node and 6 more (7, at most one early).
  EXPECT_LE(run(true, &worst, &widest), 8u);
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(widest, 0.095);
  // Counting the widened variance, each scan becomes a node, linked by the widened variance.
  EXPECT_GE(run(false, &worst, &widest), 25u);
  EXPECT_GT(widest, 0.3);
}

// A relocalisation onto an old node in a featureless corridor knows the robot's offset across
// the corridor and its heading, not where along it the robot is. Whatever the correlative search
// returns along it is an artefact: the overlap with the node's scan is largest at the node
// itself, so the search pulls the robot towards the node (here 1.1 m at the first old node
// without the fix; office seed 3 went 2.9 m off live through the same pull, relocalisation
// after relocalisation). The tracked estimate must stand along the corridor, as it does in
// tracking. The robot drives 6 m east, turns, drives 9 m back, turns and drives east again,
// onto its first pass's nodes (the second pass's face the other way).
TEST(RobotSlam, ARelocalisationInACorridorDoesNotMoveTheRobotAlongIt) {
  const synth::World world = synth::Corridor();
  std::vector<SE2> path{SE2()};
  auto drive = [&](int steps) {
    for (int k = 0; k < steps; ++k) path.push_back(path.back() * SE2(0.1, 0.0, 0.0));
  };
  auto turn_around = [&] {
    for (int k = 0; k < 30; ++k) path.push_back(path.back() * SE2(0.0, 0.0, std::numbers::pi / 30));
  };
  drive(60);  // east to x = 6
  turn_around();
  drive(90);  // west, past the start to x = -3
  turn_around();
  drive(90);  // east again, onto the first pass's nodes
  graph::Graph graph;
  SlamOptions options;
  options.motion_prior = MotionPrior::kOdometry;
  // As in live missions: the prediction stands along a weak direction. (Without it every
  // match here is as uncertain along the corridor as the matcher allows: each scan makes a node
  // and no relocalisation passes NeedsNewNode.)
  options.degenerate_keeps_prediction = true;
  options.reloc_old_node_gap = 5;  // the first pass's nodes are old by the third
  RobotSlam slam(RobotId{0}, &graph, options, path.front());
  double worst = 0.0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    slam.AddScan(ScanAt(world, path[i], i, 0.2 * i), path[i]);  // exact odometry
    worst = std::max(worst, (slam.world_T_robot().translation() - path[i].translation()).Norm());
  }
  std::printf("corridor: %zu nodes, %zu relocalisations, %zu old-node searches, worst %.3f m\n",
              graph.Snapshot()->num_nodes(), slam.stats().relocalizations,
              slam.stats().reloc_searches, worst);
  EXPECT_GT(slam.stats().reloc_searches, 0u);
  EXPECT_GT(slam.stats().relocalizations, 0u);
  EXPECT_EQ(slam.stats().failures, 0u);
  // Exact odometry along the corridor, 1 cm range noise across it.
  EXPECT_LT(worst, 0.05);
}

// A robot turns on the spot, stops, and its laser sees nothing for a while: the odometry repeats
// its reading, so the robot stays where it stopped, not turning on by its last step in the
// estimate (live maps/large seed 4: 61 deg in 1.6 s of failed matches, then lost at that
// heading). When the laser is back, the scan matches from there.
TEST(RobotSlam, ARobotThatStopsTurningStaysStillThroughFailedMatches) {
  const auto world = synth::OfficeLoop();
  const SE2 start(0.0, 0.0, 0.0);
  graph::Graph graph;
  SlamOptions options;
  options.motion_prior = MotionPrior::kOdometry;
  RobotSlam slam(RobotId{0}, &graph, options, start);
  const double step = 10.0 * std::numbers::pi / 180.0;
  SE2 pose = start;
  for (int i = 0; i < 10; ++i) {
    pose = start * SE2(0.0, 0.0, step * i);
    ASSERT_NE(slam.AddScan(ScanAt(world, pose, i, 0.2 * i), Between(start, pose)),
              ScanEvent::kMatchFailed);
  }
  const SE2 odom_at_stop = Between(start, pose);
  auto blind = std::make_shared<scan::LaserScan>(*ScanAt(world, pose, 10, 2.0));
  for (auto& r : blind->ranges_m) r = static_cast<float>(blind->range_max_m);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(slam.AddScan(blind, odom_at_stop), ScanEvent::kMatchFailed);
  }
  auto heading_error_deg = [&] {
    const auto est = WorldTrajectory(slam.trajectory(), *graph.Snapshot());
    return std::abs(geometry::NormalizeAngle(est.back().second.theta() - pose.theta())) * 180.0 /
           std::numbers::pi;
  };
  EXPECT_LT(heading_error_deg(), 1.0);
  EXPECT_NE(slam.AddScan(ScanAt(world, pose, 20, 3.2), odom_at_stop), ScanEvent::kMatchFailed);
  EXPECT_LT(heading_error_deg(), 1.0);
  const auto est = WorldTrajectory(slam.trajectory(), *graph.Snapshot());
  EXPECT_LT((est.back().second.translation() - pose.translation()).Norm(), 0.05);
}

// With odometry bridging, a scan that matches nothing (the robot kidnapped: its scans come
// from elsewhere while its odometry goes on) and that the odometry puts out of the current
// node's reach (1.2 m steps, as a keyframe log's) becomes a node linked by the odometry, and
// the scans after it track against that node: one component, never lost. Without bridging the
// same input loses the track; so does a kidnap in 0.1 m steps, which stays within the node's
// reach, where the next scan may match the node again.
TEST(RobotSlam, OdometryBridgesAScanThatDoesNotMatch) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  synth::World hall;
  hall.AddBox(-12.0, -8.0, 18.0, 12.0);
  hall.AddBox(-2.0, 1.0, -1.5, 1.5);
  hall.AddBox(3.0, 3.0, 3.5, 3.5);
  hall.AddBox(6.0, -5.0, 6.5, -4.5);
  hall.AddBox(9.0, 1.0, 9.5, 1.5);
  auto run = [&](bool bridge, int stride, graph::Graph* graph, std::vector<ScanEvent>* events) {
    SlamOptions options;
    options.motion_prior = MotionPrior::kOdometry;
    options.odometry_bridges_failures = bridge;
    options.lost_after_failures = 3;
    options.correlative_fallback = false;
    auto slam = std::make_unique<RobotSlam>(RobotId{0}, graph, options, path.front());
    for (int i = 0; i < 20; ++i) {
      slam->AddScan(ScanAt(world, path[i], i, 0.2 * i), Between(path.front(), path[i]));
    }
    // After scan 19, along the first straight side, the scans come from another place (a
    // hall with pillars) that nothing of the office matches, while the odometry goes on.
    for (int k = 0; k < 6; ++k) {
      const int i = 19 + stride * (k + 1);
      events->push_back(
          slam->AddScan(ScanAt(hall, path[i], i, 0.2 * i), Between(path.front(), path[i])));
    }
    return slam;
  };
  graph::Graph graph;
  std::vector<ScanEvent> events;
  const auto slam = run(true, 12, &graph, &events);
  EXPECT_EQ(events.front(), ScanEvent::kBridged);
  for (std::size_t k = 1; k < events.size(); ++k) {
    EXPECT_TRUE(events[k] == ScanEvent::kTracked || events[k] == ScanEvent::kNewNode)
        << k << ": " << ToString(events[k]);
  }
  EXPECT_EQ(slam->stats().bridges, 1u);
  EXPECT_EQ(slam->stats().lost, 0u);
  EXPECT_EQ(graph.Snapshot()->components().size(), 1u);
  // The bridge put the robot where the odometry said.
  const auto est = WorldTrajectory(slam->trajectory(), *graph.Snapshot());
  ASSERT_EQ(est.size(), 26u);
  EXPECT_LT((est[20].second.translation() - path[31].translation()).Norm(), 0.05);

  graph::Graph plain_graph;
  std::vector<ScanEvent> plain_events;
  const auto plain = run(false, 12, &plain_graph, &plain_events);
  EXPECT_EQ(plain->stats().bridges, 0u);
  EXPECT_EQ(plain->stats().lost, 1u);
  EXPECT_EQ(plain_graph.Snapshot()->components().size(), 2u);

  graph::Graph near_graph;
  std::vector<ScanEvent> near_events;
  const auto near = run(true, 1, &near_graph, &near_events);
  EXPECT_EQ(near->stats().bridges, 0u);
  EXPECT_EQ(near->stats().lost, 1u);
}

// The odometry prior with a translation gate of gate_m, no correlative fallback and no prior
// gate or scan-to-map search (the gate tests look at WSM's answer and this gate alone).
SlamOptions GatedOdometryOptions(double gate_m) {
  SlamOptions options;
  options.motion_prior = MotionPrior::kOdometry;
  options.correlative_fallback = false;
  options.odometry_gate_m = gate_m;
  options.prior_gate_chi2 = 0.0;
  options.scan_to_map = false;
  return options;
}

// The odometry gate: when the odometry jumps 0.45 m ahead of where the scans say the robot is,
// WSM still finds the true pose, 0.45 m from the odometry's prediction; with a 0.3 m gate that
// match is refused (the scan counts as failed), without the gate it is taken. A refused match
// is not bridged by the odometry even where bridging is on and the odometry puts the scan out
// of the node's reach: there the odometry's step is what is in doubt.
TEST(RobotSlam, OdometryGateRefusesAMatchFarFromTheOdometry) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  auto run = [&](double gate_m, bool bridge = false) {
    graph::Graph graph;
    SlamOptions options = GatedOdometryOptions(gate_m);
    options.odometry_bridges_failures = bridge;
    options.new_node_distance_m = 0.2;  // the reach: 0.4 m, short of the 0.45 m jump
    RobotSlam slam(RobotId{0}, &graph, options, path.front());
    for (int i = 0; i < 20; ++i) {
      slam.AddScan(ScanAt(world, path[i], i, 0.2 * i), Between(path.front(), path[i]));
    }
    const SE2 jumped = path[20] * SE2(0.45, 0.0, 0.0);
    const ScanEvent e = slam.AddScan(ScanAt(world, path[20], 20, 4.0), Between(path.front(), jumped));
    return std::make_tuple(e, slam.stats().odometry_rejections, slam.stats().bridges);
  };
  const auto [gated, rejections, no_bridges] = run(0.3);
  EXPECT_EQ(gated, ScanEvent::kMatchFailed);
  EXPECT_EQ(rejections, 1u);
  const auto [gated_bridging, rejections_bridging, bridges] = run(0.3, true);
  EXPECT_EQ(gated_bridging, ScanEvent::kMatchFailed);
  EXPECT_EQ(rejections_bridging, 1u);
  EXPECT_EQ(bridges, 0u);
  const auto [open, none, open_bridges] = run(0.0);
  EXPECT_NE(open, ScanEvent::kMatchFailed);
  EXPECT_EQ(none, 0u);
}

// The gate's "unsettled": WSM accepts a match whose iterations ran out while its steps were
// small (< 2 cm), which once let a nearly degenerate match creep 0.26 m. With one iteration
// allowed, no match settles (the outlier gate has not shrunk yet): refused with the option,
// taken without it.
TEST(RobotSlam, OdometryGateRefusesAMatchThatNeverSettled) {
  const auto world = synth::OfficeLoop();
  const auto path = LoopPath(1);
  auto run = [&](bool unsettled) {
    graph::Graph graph;
    SlamOptions options = GatedOdometryOptions(0.3);
    options.odometry_gate_unsettled = unsettled;
    options.matcher.max_iterations = 1;
    RobotSlam slam(RobotId{0}, &graph, options, path.front());
    slam.AddScan(ScanAt(world, path[0], 0, 0.0), SE2());
    const SE2 odom = Between(path.front(), path[1] * SE2(0.005, 0.0, 0.0));
    const ScanEvent e = slam.AddScan(ScanAt(world, path[1], 1, 0.2), odom);
    return std::make_pair(e, slam.stats().odometry_rejections);
  };
  const auto [refused, rejections] = run(true);
  EXPECT_EQ(refused, ScanEvent::kMatchFailed);
  EXPECT_EQ(rejections, 1u);
  const auto [taken, none] = run(false);
  EXPECT_NE(taken, ScanEvent::kMatchFailed);
  EXPECT_EQ(none, 0u);
}

}  // namespace
}  // namespace manifold::slam
