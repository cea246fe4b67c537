#include "graph/pose_graph.h"

#include <gtest/gtest.h>

#include <numbers>

#include "graph/graph.h"

namespace manifold::graph {
namespace {

using geometry::SE2;
constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = kPi / 2;

TEST(EdgeResidual, ZeroWhenPosesAgreeAndAngleWraps) {
  const SE2 a(1.0, 2.0, 3.0), b(-2.0, 0.5, -3.0);
  EXPECT_NEAR(EdgeResidual(a, b, a.Inverse() * b).norm(), 0.0, 1e-12);
  // The pose turned 0.1 further than measured, across the +-pi seam: the residual angle is 0.1,
  // not 0.1 - 2 pi.
  const SE2 meas(0.0, 0.0, kPi - 0.05);
  const Eigen::Vector3d r = EdgeResidual(SE2(), SE2(0.0, 0.0, -kPi + 0.05), meas);
  EXPECT_NEAR(r.z(), 0.1, 1e-12);
  // Translation error is expressed in the measurement's frame.
  const Eigen::Vector3d t = EdgeResidual(SE2(), SE2(1.0, 1.0, kPi / 2), SE2(1.0, 0.0, kPi / 2));
  EXPECT_NEAR(t.x(), 1.0, 1e-12);
  EXPECT_NEAR(t.y(), 0.0, 1e-12);
  EXPECT_NEAR(t.z(), 0.0, 1e-12);
}

TEST(Chi2, SumsWeightedSquaredResiduals) {
  PoseGraph g;
  g.vertices = {{0, SE2()}, {1, SE2(1.0, 0.0, 0.0)}, {2, SE2(2.0, 0.0, 0.0)}};
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  info.diagonal() << 4.0, 9.0, 100.0;
  g.edges = {{0, 1, SE2(1.0, 0.0, 0.0), info},   // exact: 0
             {1, 2, SE2(1.0, 0.5, 0.0), info},   // y off by -0.5: 9 * 0.25
             {0, 2, SE2(2.0, 0.0, 0.1), info}};  // angle off by -0.1, t rotated
  const SE2 e = SE2(2.0, 0.0, 0.1).Inverse() * SE2(2.0, 0.0, 0.0);
  const double expected = 9.0 * 0.25 + 4.0 * e.x() * e.x() + 9.0 * e.y() * e.y() + 100.0 * 0.01;
  const auto chi2 = Chi2(g);
  ASSERT_TRUE(chi2.ok());
  EXPECT_NEAR(*chi2, expected, 1e-12);
  EXPECT_FALSE(Chi2(g, {SE2()}).ok());
}

TEST(ResolveEdges, RejectsDuplicateAndUnknownVertices) {
  PoseGraph g;
  g.vertices = {{0, SE2()}, {5, SE2()}};
  g.edges = {{5, 0, SE2(), Eigen::Matrix3d::Identity()}};
  const auto ends = ResolveEdges(g);
  ASSERT_TRUE(ends.ok());
  EXPECT_EQ((*ends)[0].from, 1u);
  EXPECT_EQ((*ends)[0].to, 0u);
  g.edges.push_back({0, 6, SE2(), Eigen::Matrix3d::Identity()});
  EXPECT_FALSE(ResolveEdges(g).ok());
  g.edges.pop_back();
  g.vertices.push_back({5, SE2()});
  EXPECT_FALSE(ResolveEdges(g).ok());
}

TEST(ToPoseGraph, ConvertsOneComponentWithInverseCovariances) {
  Graph graph;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.diagonal() << 0.01, 0.04, 0.0025;
  const NodeId a0 = *graph.AddNode({RobotId{0}, 0.0, SE2(), nullptr, {}});
  const NodeId a1 =
      *graph.AddLinkedNode({RobotId{0}, 0.0, SE2(1, 0, 0), nullptr, {}}, a0, SE2(1, 0, 0), cov);
  const NodeId b0 = *graph.AddNode({RobotId{1}, 0.0, SE2(5, 5, 0), nullptr, {}});
  ASSERT_TRUE(
      graph.AddLinkedNode({RobotId{1}, 0.0, SE2(6, 5, 0), nullptr, {}}, b0, SE2(1, 0, 0), cov)
          .ok());
  const auto snap = graph.Snapshot();
  const auto pg = ToPoseGraph(*snap, snap->FindNode(a0)->component);
  ASSERT_TRUE(pg.ok());
  ASSERT_EQ(pg->node_ids.size(), 2u);
  EXPECT_EQ(pg->node_ids[1], a1);
  ASSERT_EQ(pg->graph.edges.size(), 1u);
  EXPECT_EQ(pg->graph.edges[0].from, 0);
  EXPECT_EQ(pg->graph.edges[0].to, 1);
  EXPECT_NEAR(pg->graph.edges[0].information(0, 0), 100.0, 1e-9);
  EXPECT_NEAR(pg->graph.edges[0].information(2, 2), 400.0, 1e-9);
  const auto all = ToPoseGraph(*snap);
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->graph.vertices.size(), 4u);
  EXPECT_EQ(all->graph.edges.size(), 2u);

  Link bad{a0, a1, SE2(), -Eigen::Matrix3d::Identity(), LinkKind::kLoopClosure};
  ASSERT_TRUE(graph.AddLink(bad).ok());
  EXPECT_FALSE(ToPoseGraph(*graph.Snapshot()).ok());
}

// A link's covariance is written in i's frame (the Weighted Scan Matcher's, the closures'), the
// edge residual in the measured j's frame: the information must follow the covariance there.
// A link that turns 90 degrees, sure across i's x axis and unsure along it (a corridor along
// i's x): moving j along i's x costs little, across it much, whatever j's heading.
TEST(ToPoseGraph, ALinksCovarianceInIsFrameWeighsTheResidualInJsFrame) {
  Graph graph;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov.diagonal() << 1.0, 1e-4, 1e-4;  // sigma 1 m along i's x, 1 cm along i's y
  const SE2 i_T_j(1.0, 0.0, kHalfPi);
  const NodeId a = *graph.AddNode({RobotId{0}, 0.0, SE2(), nullptr, {}});
  ASSERT_TRUE(graph.AddLinkedNode({RobotId{0}, 0.0, i_T_j, nullptr, {}}, a, i_T_j, cov).ok());
  const auto pg = ToPoseGraph(*graph.Snapshot());
  ASSERT_TRUE(pg.ok());
  ASSERT_EQ(pg->graph.edges.size(), 1u);
  auto chi2_with_j_at = [&](const SE2& j) {
    const auto c = Chi2(pg->graph, {SE2(), j});
    return c.ok() ? *c : -1.0;
  };
  EXPECT_NEAR(chi2_with_j_at(i_T_j), 0.0, 1e-12);
  // 0.5 m along i's x: (0.5 / 1)^2.
  EXPECT_NEAR(chi2_with_j_at(SE2(1.5, 0.0, kHalfPi)), 0.25, 1e-9);
  // 1 cm along i's y: (0.01 / 0.01)^2.
  EXPECT_NEAR(chi2_with_j_at(SE2(1.0, 0.01, kHalfPi)), 1.0, 1e-9);
}

TEST(ToPoseGraph, EveryLandmarkSeenFromTheComponentIsAPointVertexWithItsSightings) {
  Graph g;
  const auto a = g.AddNode({RobotId{0}, 0.0, geometry::SE2(0, 0, 0), nullptr, std::nullopt});
  ASSERT_TRUE(a.ok());
  const auto b = g.AddLinkedNode({RobotId{0}, 1.0, geometry::SE2(1, 0, kHalfPi), nullptr,
                                  std::nullopt},
                                 *a, geometry::SE2(1, 0, kHalfPi), Eigen::Matrix3d::Identity());
  ASSERT_TRUE(b.ok());
  const auto other = g.AddNode({RobotId{1}, 0.0, geometry::SE2(9, 9, 0), nullptr, std::nullopt});
  ASSERT_TRUE(other.ok());
  const LandmarkId tag{LandmarkType::kRfid, 7};
  // The tag at world (2, 1): from a (0,0,0) at (2, 1); from b (1,0,90 deg) at (1, -1).
  ASSERT_TRUE(g.AddObservation({tag, *a, {2.0, 1.0}, std::nullopt, 0.0, ""}).ok());
  ASSERT_TRUE(g.AddObservation({tag, *b, {1.1, -1.0}, Eigen::Matrix2d::Identity() * 0.04, 1.0, ""})
                  .ok());
  ASSERT_TRUE(g.AddObservation({LandmarkId{LandmarkType::kVictim, 1}, *other, {1, 0},
                                std::nullopt, 0.0, ""})
                  .ok());
  const auto pg = ToPoseGraph(*g.Snapshot(), g.Snapshot()->FindNode(*a)->component,
                              {.sighting_sigma_m = 0.5});
  ASSERT_TRUE(pg.ok());
  ASSERT_EQ(pg->landmark_ids.size(), 1u);  // the victim is seen from the other component only
  EXPECT_EQ(pg->landmark_ids[0], tag);
  ASSERT_EQ(pg->graph.sightings.size(), 2u);
  EXPECT_NEAR(pg->graph.landmarks[0].position.x, 2.0, 1e-9);   // mean of (2, 1) and (2, 1.1)
  EXPECT_NEAR(pg->graph.landmarks[0].position.y, 1.05, 1e-9);
  EXPECT_NEAR(pg->graph.sightings[0].information(0, 0), 4.0, 1e-9);   // 1 / 0.5^2
  EXPECT_NEAR(pg->graph.sightings[1].information(0, 0), 25.0, 1e-9);  // its own 0.04 m^2
  EXPECT_TRUE(ResolveSightings(pg->graph).ok());
  const auto chi2 = Chi2(pg->graph);  // the two sightings disagree by 0.1 m
  ASSERT_TRUE(chi2.ok());
  EXPECT_GT(*chi2, 0.0);
}

}  // namespace
}  // namespace manifold::graph
