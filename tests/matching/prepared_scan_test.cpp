#include "matching/prepared_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/synthetic_world.h"

namespace manifold::matching {
namespace {

using geometry::SE2;

// In the 8 x 6 m room seen from the centre, beam 180 hits the wall x = 4 head-on.
TEST(PrepareTest, WallNormalFacesSensorAndIsPerpendicular) {
  const scan::LaserScan s = testing::Cast(testing::RoomWithBoxes(), SE2(0, 0, 0), {}, 1);
  const PreparedScan p = Prepare(s);
  ASSERT_GE(p.points.size(), 300u);
  const int k = p.point_of_beam[180];
  ASSERT_GE(k, 0);
  const PreparedPoint& pt = p.points[k];
  ASSERT_TRUE(pt.has_normal);
  EXPECT_NEAR(pt.normal.x, -1.0, 0.02);
  EXPECT_NEAR(pt.normal.y, 0.0, 0.05);
  // Head-on: the covariance along the beam (x) is the range noise.
  EXPECT_NEAR(std::sqrt(pt.cov_xx), 0.01, 0.002);
}

// The correspondence term grows with the incidence angle (Pfister et al.: spacing / cos).
TEST(PrepareTest, CorrespondenceTermGrowsWithIncidence) {
  const scan::LaserScan s = testing::Cast(testing::Corridor(), SE2(0, 0, 0), {}, 2);
  const PreparedScan p = Prepare(s);
  // Beam 0 looks at -90 deg (wall y = -1 head-on), beam 60 at -60 deg, beam 120 at -30 deg.
  const PreparedPoint& head_on = p.points[p.point_of_beam[0]];
  const PreparedPoint& oblique = p.points[p.point_of_beam[120]];
  ASSERT_TRUE(head_on.has_normal);
  ASSERT_TRUE(oblique.has_normal);
  // Along the wall (x) the variance is the correspondence term.
  EXPECT_GT(oblique.cov_xx, 10.0 * head_on.cov_xx);
  EXPECT_NEAR(head_on.normal.y, 1.0, 0.01);
  EXPECT_NEAR(oblique.normal.y, 1.0, 0.01);
}

// The beam-window search finds the same nearest point as brute force, for query points near
// the scanned surfaces (where the matcher asks), and nothing beyond the gate.
TEST(PrepareTest, FindNearestAgreesWithBruteForce) {
  const SE2 mount(0.2, 0.0, 0.05);
  const scan::LaserScan s =
      testing::Cast(testing::RoomWithBoxes(), SE2(0.3, 0.1, 0.5), {}, 3, mount);
  const PreparedScan p = Prepare(s);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, p.points.size() - 1);
  std::normal_distribution<double> jitter(0.0, 0.08);
  constexpr double kGate = 0.3;
  int found = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const geometry::Point2 base = p.points[pick(rng)].p;
    const geometry::Point2 q{base.x + jitter(rng), base.y + jitter(rng)};
    int brute = -1;
    double best = kGate * kGate;
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const double d2 = (p.points[k].p - q).SquaredNorm();
      if (d2 < best) best = d2, brute = static_cast<int>(k);
    }
    const int fast = FindNearest(p, q, kGate, 64);
    ASSERT_EQ(fast, brute) << "trial " << trial;
    found += fast >= 0;
  }
  EXPECT_GT(found, 450);
}

TEST(PrepareTest, EmptyScanGivesNoPoints) {
  scan::LaserScan s;
  s.angle_min_rad = -1.57;
  s.angle_increment_rad = 0.01;
  s.range_max_m = 30.0;
  s.ranges_m.assign(315, 30.0f);
  const PreparedScan p = Prepare(s);
  EXPECT_TRUE(p.points.empty());
  EXPECT_EQ(p.NumBeams(), 315u);
}

}  // namespace
}  // namespace manifold::matching
