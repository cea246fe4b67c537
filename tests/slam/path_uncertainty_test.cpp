// The uncertainty of two nodes' relative pose, composed along the links between them.
#include "slam/path_uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>

#include "graph/graph.h"

namespace manifold::slam {
namespace {

using geometry::SE2;

// Three links of 0.5 m along x; the middle one a degenerate match: 1 m sigma along x.
std::shared_ptr<const graph::GraphData> TrackWithADegenerateLink() {
  graph::Graph g;
  const Eigen::Matrix3d good = Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal();
  const Eigen::Matrix3d degenerate = Eigen::Vector3d(1.0, 1e-6, 1e-8).asDiagonal();
  NodeId prev = *g.AddNode({RobotId{0}, 0.0, SE2(), nullptr, std::nullopt});
  for (int i = 1; i <= 3; ++i) {
    prev = *g.AddLinkedNode({RobotId{0}, 1.0 * i, SE2(0.5 * i, 0, 0), nullptr, {}}, prev,
                            SE2(0.5, 0, 0), i == 2 ? degenerate : good);
  }
  return g.Snapshot();
}

TEST(PathUncertainty, ALinkIsNoMoreUncertainThanItsLengthAllows) {
  const auto data = TrackWithADegenerateLink();
  const NodeId from{RobotId{0}, 0}, to{RobotId{0}, 3};
  PathUncertaintyOptions o;
  o.floor_m = 0.0;
  o.floor_rad = 0.0;
  const auto bounded = PathUncertainty(*data, from, {to}, o);
  ASSERT_EQ(bounded.count(to), 1u);
  // The degenerate link counts as ceiling_m + ceiling_per_m * 0.5 m = 0.2 m; the others ~1 mm.
  const double cap = o.ceiling_m + o.ceiling_per_m * 0.5;
  EXPECT_NEAR(std::sqrt(bounded.at(to)(0, 0)), cap, 0.01);
  EXPECT_LT(std::sqrt(bounded.at(to)(1, 1)), 0.01);
  // Without the ceiling the matcher's 1 m stands.
  o.ceiling_m = 0.0;
  const auto raw = PathUncertainty(*data, from, {to}, o);
  EXPECT_NEAR(std::sqrt(raw.at(to)(0, 0)), 1.0, 0.01);
}

TEST(PathUncertainty, GrowsAlongThePathAndStopsAtTheTargets) {
  const auto data = TrackWithADegenerateLink();
  PathUncertaintyOptions o;
  const NodeId from{RobotId{0}, 0};
  const auto near = PathUncertainty(*data, from, {NodeId{RobotId{0}, 1}}, o);
  const auto far = PathUncertainty(*data, from, {NodeId{RobotId{0}, 3}}, o);
  EXPECT_LT(near.at(NodeId{RobotId{0}, 1}).trace(), far.at(NodeId{RobotId{0}, 3}).trace());
  EXPECT_EQ(PathUncertainty(*data, from, {NodeId{RobotId{7}, 0}}, o).size(), 0u);
}

}  // namespace
}  // namespace manifold::slam
