#include "optimization/pose_graph_optimizer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <random>

#include "graph/graph.h"
#include "io/g2o.h"

namespace manifold::optimization {
namespace {

using geometry::SE2;
constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d Information(double sigma_xy, double sigma_theta) {
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  info.diagonal() << 1 / (sigma_xy * sigma_xy), 1 / (sigma_xy * sigma_xy),
      1 / (sigma_theta * sigma_theta);
  return info;
}

// A robot drives a circle of n poses; odometry carries seeded noise and the vertices start at
// the odometry chain; one loop closure (exact) joins the last pose to the first.
struct Loop {
  PoseGraph graph;
  std::vector<SE2> truth;
};
Loop MakeLoop(int n, double sigma_xy, double sigma_theta, unsigned seed) {
  Loop loop;
  const double radius = 10.0;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    loop.truth.emplace_back(radius * std::cos(a), radius * std::sin(a), a + kPi / 2);
  }
  std::mt19937 rng(seed);
  std::normal_distribution<double> nxy(0.0, sigma_xy), nth(0.0, sigma_theta);
  SE2 pose = loop.truth[0];
  for (int k = 0; k < n; ++k) {
    loop.graph.vertices.push_back({k, pose});
    if (k + 1 == n) break;
    const SE2 d = geometry::Between(loop.truth[k], loop.truth[k + 1]);
    const SE2 noisy(d.x() + nxy(rng), d.y() + nxy(rng), d.theta() + nth(rng));
    loop.graph.edges.push_back({k, k + 1, noisy, Information(sigma_xy, sigma_theta)});
    pose = pose * noisy;
  }
  loop.graph.edges.push_back({n - 1, 0, geometry::Between(loop.truth[n - 1], loop.truth[0]),
                              Information(sigma_xy, sigma_theta)});
  return loop;
}

double MaxPositionError(const std::vector<SE2>& poses, const std::vector<SE2>& truth) {
  double worst = 0.0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    worst = std::max(worst, (poses[k].translation() - truth[k].translation()).Norm());
  }
  return worst;
}

TEST(OptimizePoseGraph, RecoversANoisyLoopWithOneClosure) {
  const Loop loop = MakeLoop(60, 0.005, 0.004, 7);
  std::vector<SE2> start;
  for (const auto& v : loop.graph.vertices) start.push_back(v.pose);
  const double initial_error = MaxPositionError(start, loop.truth);
  for (Initialization init : {Initialization::kNone, Initialization::kLinear}) {
    OptimizerOptions options;
    options.initialization = init;
    const auto result = OptimizePoseGraph(loop.graph, options);
    ASSERT_TRUE(result.ok()) << result.error().Message();
    EXPECT_TRUE(result->summary.usable);
    EXPECT_LT(result->summary.chi2_final, result->summary.chi2_initial);
    // chi2 is 2 x the Ceres cost (no robust loss).
    EXPECT_NEAR(result->summary.chi2_final, 2 * result->summary.ceres_final_cost,
                1e-6 * result->summary.chi2_final + 1e-9);
    const double error = MaxPositionError(result->poses, loop.truth);
    EXPECT_GT(initial_error, 0.5) << "the drift is real";
    // Drift ~1 m before; the closure leaves the heading noise of ~n/4 steps at the far side of
    // the loop, 0.004 * sqrt(15) rad over a 10 m lever, ~0.15 m.
    EXPECT_LT(error, 0.2);
    EXPECT_LT(error, 0.25 * initial_error);
  }
}

// The loop without its closing edge, and two landmarks (the circle's centre, a post beside the
// start) seen exactly from the first three poses and the last three: the sightings alone close
// the loop (one point would leave the end free to swing about it), and the landmarks come out
// where they are.
TEST(OptimizePoseGraph, SightingsOfLandmarksCloseALoopAndPlaceThem) {
  Loop loop = MakeLoop(60, 0.005, 0.004, 7);
  loop.graph.edges.pop_back();  // no closure edge
  const std::vector<geometry::Point2> truth = {{0.0, 0.0}, {11.0, 2.0}};
  loop.graph.landmarks = {{0, {3.0, -2.0}}, {1, {8.0, 4.0}}};  // poor initial guesses
  const Eigen::Matrix2d info = Eigen::Matrix2d::Identity() / (0.02 * 0.02);
  for (int k : {0, 1, 2, 57, 58, 59}) {
    for (std::int64_t l : {0, 1}) {
      loop.graph.sightings.push_back({k, l, loop.truth[k].Inverse() * truth[l], info});
    }
  }
  PoseGraph chain = loop.graph;
  chain.landmarks.clear();
  chain.sightings.clear();
  const auto without = OptimizePoseGraph(chain, {});
  ASSERT_TRUE(without.ok());
  const auto result = OptimizePoseGraph(loop.graph, {});
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_TRUE(result->summary.usable);
  ASSERT_EQ(result->landmarks.size(), 2u);
  EXPECT_LT((result->landmarks[0] - truth[0]).Norm(), 0.1);
  EXPECT_LT((result->landmarks[1] - truth[1]).Norm(), 0.1);
  const double drift = MaxPositionError(without->poses, loop.truth);
  const double error = MaxPositionError(result->poses, loop.truth);
  EXPECT_GT(drift, 0.5) << "the drift is real";
  // As with an exact closure edge (RecoversANoisyLoopWithOneClosure): the heading noise of the
  // far side stays, ~0.15 m.
  EXPECT_LT(error, 0.25);
  EXPECT_LT(result->summary.chi2_final, result->summary.chi2_initial);
}

TEST(OptimizePoseGraph, RejectsASightingOfAnUnknownLandmark) {
  Loop loop = MakeLoop(10, 0.01, 0.01, 1);
  loop.graph.sightings.push_back({0, 5, {1.0, 0.0}, Eigen::Matrix2d::Identity()});
  EXPECT_FALSE(OptimizePoseGraph(loop.graph, {}).ok());
}

TEST(OptimizePoseGraph, KeepsTheChosenVertexFixed) {
  const Loop loop = MakeLoop(30, 0.05, 0.02, 3);
  OptimizerOptions options;
  options.fixed_vertex_id = 12;
  const auto result = OptimizePoseGraph(loop.graph, options);
  ASSERT_TRUE(result.ok());
  const SE2& before = loop.graph.vertices[12].pose;
  EXPECT_NEAR(result->poses[12].x(), before.x(), 1e-12);
  EXPECT_NEAR(result->poses[12].y(), before.y(), 1e-12);
  EXPECT_NEAR(geometry::AngleDiff(result->poses[12].theta(), before.theta()), 0.0, 1e-12);
  // Vertex 0 is free now and moves.
  EXPECT_GT((result->poses[0].translation() - loop.graph.vertices[0].pose.translation()).Norm(),
            1e-3);
}

TEST(OptimizePoseGraph, RobustLossDownweightsAWrongLoopClosure) {
  Loop loop = MakeLoop(40, 0.01, 0.005, 11);
  const auto clean = OptimizePoseGraph(loop.graph);
  ASSERT_TRUE(clean.ok());
  // A false closure: claims vertex 20 sits 3 m beside vertex 0.
  loop.graph.edges.push_back({0, 20, SE2(3.0, 0.0, 0.0), Information(0.01, 0.005)});
  OptimizerOptions plain;
  const auto bent = OptimizePoseGraph(loop.graph, plain);
  ASSERT_TRUE(bent.ok());
  OptimizerOptions robust;
  robust.loss = RobustLoss::kCauchy;
  robust.loss_scale = 3.0;
  robust.initialization = Initialization::kNone;  // the linear guess trusts the bad edge too
  const auto fixed = OptimizePoseGraph(loop.graph, robust);
  ASSERT_TRUE(fixed.ok());
  // Without the loss the false edge bends the loop by metres; with it the result stays within
  // 5 cm of the optimum without the false edge.
  EXPECT_GT(MaxPositionError(bent->poses, loop.truth), 1.0);
  EXPECT_LT(MaxPositionError(fixed->poses, clean->poses), 0.05);
}

TEST(OptimizePoseGraph, RefitsAManifoldComponentAndWritesBack) {
  // Two robots on a 10 m square, each with drifting odometry, joined by two links: after the
  // merge one component is optimised and written back.
  graph::Graph g;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.diagonal() << 1e-4, 1e-4, 1e-4;
  const SE2 drift(1.0, 0.0, 0.02);  // measured step; truth is (1, 0, 0)
  std::vector<NodeId> ids[2];
  for (std::uint32_t r = 0; r < 2; ++r) {
    ids[r].push_back(*g.AddNode({RobotId{r}, 0.0, SE2(0.0, 5.0 * r, 0.0), nullptr, {}}));
    SE2 pose(0.0, 5.0 * r, 0.0);
    for (int k = 1; k <= 10; ++k) {
      pose = pose * drift;
      ids[r].push_back(
          *g.AddLinkedNode({RobotId{r}, 0.0, pose, nullptr, {}}, ids[r].back(), drift, cov));
    }
  }
  // Truth: robot 1 runs 5 m to the left of robot 0, parallel.
  ASSERT_TRUE(
      g.AddLink({ids[0][0], ids[1][0], SE2(0, 5, 0), cov, graph::LinkKind::kLandmarkMerge}).ok());
  ASSERT_TRUE(
      g.AddLink({ids[0][10], ids[1][10], SE2(0, 5, 0), cov, graph::LinkKind::kLoopClosure}).ok());
  const auto snap = g.Snapshot();
  ASSERT_EQ(snap->components().size(), 1u);
  const auto converted = ToPoseGraph(*snap, snap->components()[0].id);
  ASSERT_TRUE(converted.ok());
  const auto result = OptimizePoseGraph(converted->graph);
  ASSERT_TRUE(result.ok());
  ASSERT_TRUE(g.SetPoses(ToNodePoses(*converted, result->poses)).ok());
  const auto after = g.Snapshot();
  // The closing link holds the end nodes 5 m apart side by side; from odometry alone their
  // relative pose is rotated by the drift (x ~ 1 m).
  const SE2 rel = geometry::Between(after->FindNode(ids[0][10])->world_T_node,
                                    after->FindNode(ids[1][10])->world_T_node);
  EXPECT_NEAR(rel.x(), 0.0, 0.05);
  EXPECT_NEAR(rel.y(), 5.0, 0.05);
  EXPECT_NEAR(after->FindNode(ids[0][0])->world_T_node.x(), 0.0, 1e-9);  // gauge: first node
  EXPECT_LT(result->summary.chi2_final, result->summary.chi2_initial);
}

TEST(OptimizePoseGraph, AGraphWithoutEdgesKeepsItsPoses) {
  PoseGraph g;
  g.vertices = {{3, SE2(1.0, 2.0, 0.5)}, {4, SE2(-1.0, 0.0, 0.0)}};
  const auto result = OptimizePoseGraph(g);
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(result->summary.usable);
  EXPECT_NEAR(result->poses[1].x(), -1.0, 1e-12);
  EXPECT_NEAR(result->poses[0].theta(), 0.5, 1e-12);
}

TEST(OptimizePoseGraph, RejectsBadInput) {
  EXPECT_FALSE(OptimizePoseGraph(PoseGraph{}).ok());
  Loop loop = MakeLoop(5, 0.1, 0.1, 1);
  OptimizerOptions options;
  options.fixed_vertex_id = 99;
  EXPECT_FALSE(OptimizePoseGraph(loop.graph, options).ok());
  options = {};
  options.loss_scale = 0.0;
  EXPECT_FALSE(OptimizePoseGraph(loop.graph, options).ok());
  loop.graph.edges[0].information = -Eigen::Matrix3d::Identity();
  EXPECT_FALSE(OptimizePoseGraph(loop.graph).ok());
  loop = MakeLoop(5, 0.1, 0.1, 1);
  loop.graph.edges[0].to = 42;
  EXPECT_FALSE(OptimizePoseGraph(loop.graph).ok());
}

// The standard datasets: chi2 reached from the linear initialisation. The references (Intel 216,
// MITb 41.2, M3500b 2990) are the good local minima reported for Ceres from a good start;
// on M3500b this implementation finds a lower one (~2055).
void ExpectDatasetChi2(const std::string& file, double reference) {
  const std::string path = std::string(MANIFOLD_DATASETS_DIR) + "/posegraphs/" + file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  const auto graph = io::ReadG2o(path);
  ASSERT_TRUE(graph.ok()) << graph.error().Message();
  const auto result = OptimizePoseGraph(*graph);
  ASSERT_TRUE(result.ok()) << result.error().Message();
  EXPECT_TRUE(result->summary.usable);
  EXPECT_LT(result->summary.chi2_final, 1.03 * reference) << result->summary.report;
  EXPECT_GT(result->summary.chi2_final, 0.5 * reference);
}

TEST(OptimizePoseGraphDatasets, MITb) { ExpectDatasetChi2("input_MITb_g2o.g2o", 41.2); }
TEST(OptimizePoseGraphDatasets, Intel) { ExpectDatasetChi2("input_INTEL_g2o.g2o", 216.0); }
TEST(OptimizePoseGraphDatasets, M3500b) { ExpectDatasetChi2("input_M3500b_g2o.g2o", 2990.0); }

}  // namespace
}  // namespace manifold::optimization
