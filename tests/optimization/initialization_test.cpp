#include "optimization/initialization.h"

#include <gtest/gtest.h>

#include <numbers>

namespace manifold::optimization {
namespace {

using geometry::SE2;
constexpr double kPi = std::numbers::pi;

// A spiral that turns twice (angles pass +-pi four times), with exact edges between successive
// poses and a few chords; the vertices start at the origin.
graph::PoseGraph Spiral(std::vector<SE2>* truth) {
  graph::PoseGraph g;
  const int n = 48;
  for (int k = 0; k < n; ++k) {
    const double a = 4 * kPi * k / n;
    truth->emplace_back((5 + 0.1 * k) * std::cos(a), (5 + 0.1 * k) * std::sin(a), a + kPi / 2);
    g.vertices.push_back({100 + k, k == 0 ? truth->back() : SE2()});
  }
  Eigen::Matrix3d info = Eigen::Matrix3d::Identity();
  info(0, 1) = info(1, 0) = 0.3;
  for (int k = 0; k + 1 < n; ++k) {
    g.edges.push_back({100 + k, 101 + k, geometry::Between((*truth)[k], (*truth)[k + 1]), info});
  }
  for (int k = 0; k + 24 < n; k += 7) {
    g.edges.push_back(
        {100 + k + 24, 100 + k, geometry::Between((*truth)[k + 24], (*truth)[k]), info});
  }
  return g;
}

TEST(InitializeLinear, RecoversExactGraphAcrossTheAngleSeam) {
  std::vector<SE2> truth;
  const graph::PoseGraph g = Spiral(&truth);
  const auto poses = InitializeLinear(g, 0);
  ASSERT_TRUE(poses.ok()) << poses.error().Message();
  ASSERT_EQ(poses->size(), truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_NEAR((*poses)[k].x(), truth[k].x(), 1e-9) << k;
    EXPECT_NEAR((*poses)[k].y(), truth[k].y(), 1e-9) << k;
    EXPECT_NEAR(geometry::AngleDiff((*poses)[k].theta(), truth[k].theta()), 0.0, 1e-9) << k;
  }
}

TEST(InitializeLinear, KeepsFixedAndUnreachedVertices) {
  std::vector<SE2> truth;
  graph::PoseGraph g = Spiral(&truth);
  g.vertices.push_back({7, SE2(1.0, 2.0, 0.3)});  // no edges
  g.vertices[5].pose = truth[5];
  const auto poses = InitializeLinear(g, 5);
  ASSERT_TRUE(poses.ok());
  EXPECT_NEAR((*poses)[5].x(), truth[5].x(), 1e-12);
  EXPECT_NEAR((*poses)[5].theta(), truth[5].theta(), 1e-12);
  EXPECT_NEAR((*poses)[0].y(), truth[0].y(), 1e-9);
  EXPECT_NEAR(poses->back().x(), 1.0, 1e-12);
  EXPECT_NEAR(poses->back().theta(), 0.3, 1e-12);
  EXPECT_FALSE(InitializeLinear(g, g.vertices.size()).ok());
}

}  // namespace
}  // namespace manifold::optimization
