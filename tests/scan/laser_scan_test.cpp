#include "scan/laser_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace manifold::scan {
namespace {

LaserScan Fan(std::vector<float> ranges) {
  LaserScan s;
  s.ranges_m = std::move(ranges);
  s.angle_min_rad = -std::numbers::pi / 2;
  s.angle_increment_rad = std::numbers::pi / static_cast<double>(s.ranges_m.size() - 1);
  s.range_min_m = 0.1;
  s.range_max_m = 20.0;
  return s;
}

TEST(LaserScan, BeamZeroIsRightmostAndPointsFollowTheFan) {
  LaserScan s = Fan({2.0f, 3.0f, 4.0f});
  const auto pts = ToPoints(s, {}, false);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_NEAR(pts[0].p.x, 0.0, 1e-9);
  EXPECT_NEAR(pts[0].p.y, -2.0, 1e-9);  // right of the robot: negative y
  EXPECT_NEAR(pts[1].p.x, 3.0, 1e-9);
  EXPECT_NEAR(pts[2].p.y, 4.0, 1e-9);
}

TEST(LaserScan, FiltersNoEchoOutOfRangeAndNonFinite) {
  LaserScan s = Fan({20.0f, 0.05f, std::numeric_limits<float>::quiet_NaN(), 5.0f,
                     std::numeric_limits<float>::infinity(), 19.5f, -1.0f});
  EXPECT_EQ(CountValid(s), 2u);  // 5.0 and 19.5
  PointFilterOptions capped;
  capped.max_usable_range_m = 10.0;
  const auto pts = ToPoints(s, capped);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0].beam, 3u);
}

TEST(LaserScan, MountIsAppliedInRobotFrame) {
  LaserScan s = Fan({1.0f, 1.0f, 1.0f});
  s.robot_T_laser = geometry::SE2(0.2, 0.0, 0.0);
  const auto pts = ToPoints(s);
  EXPECT_NEAR(pts[1].p.x, 1.2, 1e-9);
}

TEST(LaserScan, BeamDirectionsFollowEachScansOwnGeometry) {
  const LaserScan a = Fan({1.0f, 1.0f, 1.0f});  // -90, 0, +90 deg
  ASSERT_EQ(BeamDirections(a).size(), 3u);
  EXPECT_NEAR(BeamDirections(a)[0].y, -1.0, 1e-12);
  EXPECT_NEAR(BeamDirections(a)[1].x, 1.0, 1e-12);
  // Same beam count, another step: the table is not the last scan's.
  LaserScan narrow = a;
  narrow.angle_min_rad = -0.1;
  narrow.angle_increment_rad = 0.1;
  EXPECT_NEAR(BeamDirections(narrow)[2].x, std::cos(0.1), 1e-12);
  EXPECT_NEAR(BeamDirections(narrow)[2].y, std::sin(0.1), 1e-12);
  // Another count, then the first geometry again: each scan's points are its own.
  const LaserScan b = Fan({2.0f, 2.0f, 2.0f, 2.0f, 2.0f});  // 45 deg apart
  EXPECT_NEAR(ToPoints(b, {}, false)[1].p.x, 2.0 * std::cos(std::numbers::pi / 4), 1e-9);
  const auto pts = ToPoints(a, {}, false);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_NEAR(pts[2].p.x, 0.0, 1e-9);
  EXPECT_NEAR(pts[2].p.y, 1.0, 1e-9);
}

}  // namespace
}  // namespace manifold::scan
