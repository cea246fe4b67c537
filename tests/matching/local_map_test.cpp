#include "matching/local_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "matching/weighted_scan_matcher.h"
#include "support/synthetic_world.h"

namespace manifold::matching {
namespace {

using geometry::SE2;

// Two scans of the room placed at their true poses in the first one's frame: the map holds
// both scans' surfaces once each (thinned to its voxels), every point with its normal and
// covariance in the map frame, and finds nearest points like a brute-force search.
TEST(LocalMap, HoldsSeveralScansInOneFrameAndFindsNearestPoints) {
  const testing::World world = testing::RoomWithBoxes();
  const WeightedScanMatcher wsm;
  const SE2 a(0.0, 0.0, 0.0), b(1.5, 0.8, 2.0);
  const PreparedScan sa = wsm.Prepare(testing::Cast(world, a, {}, 1));
  const PreparedScan sb = wsm.Prepare(testing::Cast(world, b, {}, 2));
  LocalMap map;
  map.Add(sa, SE2());
  map.Add(sb, a.Inverse() * b);
  map.Build();
  EXPECT_EQ(map.scans(), 2u);
  EXPECT_LT(map.points().size(), sa.points.size() + sb.points.size());
  EXPECT_GT(map.points().size(), sa.points.size());
  // Every point lies on a wall of the world (scan noise 1 cm), normals rotated into the frame.
  std::size_t with_normal = 0;
  for (const PreparedPoint& p : map.points()) {
    double best = 1e9;
    for (const auto& s : world.segments) {
      const geometry::Point2 e = s.b - s.a;
      const double t = std::clamp((p.p - s.a).Dot(e) / e.SquaredNorm(), 0.0, 1.0);
      best = std::min(best, (p.p - (s.a + e * t)).Norm());
    }
    EXPECT_LT(best, 0.05);
    if (p.has_normal) ++with_normal;
    EXPECT_GT(p.cov_xx * p.cov_yy - p.cov_xy * p.cov_xy, 0.0);
  }
  EXPECT_GT(with_normal, map.points().size() / 2);
  for (double x = -3.5; x < 3.5; x += 0.37) {
    for (double y = -2.5; y < 2.5; y += 0.41) {
      const geometry::Point2 q{x, y};
      int brute = -1;
      double best = 0.3 * 0.3;
      for (std::size_t i = 0; i < map.points().size(); ++i) {
        const double d2 = (map.points()[i].p - q).SquaredNorm();
        if (d2 < best) best = d2, brute = static_cast<int>(i);
      }
      EXPECT_EQ(map.FindNearest(q, 0.3), brute) << x << " " << y;
    }
  }
}

// WSM against the local map of two nodes recovers a third pose, as against one scan.
TEST(LocalMap, WeightedScanMatcherMatchesAgainstIt) {
  const testing::World world = testing::RoomWithBoxes();
  const WeightedScanMatcher wsm;
  const SE2 a(-1.0, 0.0, 0.0), b(1.0, 0.5, 1.2), truth_world(0.3, -0.6, 0.5);
  LocalMap map;
  map.Add(wsm.Prepare(testing::Cast(world, a, {}, 1)), SE2());
  map.Add(wsm.Prepare(testing::Cast(world, b, {}, 2)), a.Inverse() * b);
  map.Build();
  const PreparedScan cur = wsm.Prepare(testing::Cast(world, truth_world, {}, 3));
  const SE2 truth = a.Inverse() * truth_world;
  const MatchResult r = wsm.Match(map, cur, truth * SE2(0.1, -0.08, 0.05));
  ASSERT_TRUE(r.ok()) << ToString(r.status);
  EXPECT_LT((r.reference_T_current.translation() - truth.translation()).Norm(), 0.01);
  EXPECT_LT(std::abs(geometry::AngleDiff(r.reference_T_current.theta(), truth.theta())), 0.003);
  EXPECT_GT(r.quality.overlap_ratio, 0.9);
}

}  // namespace
}  // namespace manifold::matching
