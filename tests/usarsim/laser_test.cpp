#include "usarsim/laser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "usarsim/messages.h"

namespace manifold::usarsim {
namespace {

constexpr double kPi = std::numbers::pi;

RangeScannerReading Reading(std::size_t n, double fov, double res) {
  RangeScannerReading r;
  r.time_s = 12.5;
  r.name = "Scanner1";
  r.fov_rad = fov;
  r.resolution_rad = res;
  for (std::size_t i = 0; i < n; ++i) r.ranges_m.push_back(1.0 + 0.01 * static_cast<double>(i));
  return r;
}

TEST(ToLaserScan, SymmetricFanRightmostFirst) {
  // The wire's truncated header for a 181-beam 180 degree scanner (UDK trace).
  auto s = ToLaserScan(Reading(181, 3.1414, 0.0174));
  ASSERT_TRUE(s.ok()) << s.error().Message();
  EXPECT_NEAR(s->angle_min_rad, -3.1414 / 2, 1e-12);
  EXPECT_NEAR(s->BeamAngle(180), 3.1414 / 2, 1e-9);
  EXPECT_NEAR(s->angle_increment_rad, kPi / 180, 2e-5);  // 1 degree, not 0.0174
  EXPECT_NEAR(s->BeamAngle(90), 0.0, 1e-12);
  EXPECT_NEAR(s->ranges_m[0], 1.0f, 1e-6);  // range[0] stays first: rightmost = angle_min
  EXPECT_NEAR(s->timestamp_s, 12.5, 1e-12);
  EXPECT_NEAR(s->range_max_m, 20.0, 1e-12);
}

TEST(ToLaserScan, RightmostBeamPointsToRobotRight) {
  // A wall 1 m to the robot's right: the first beam sees it; in REP-103 that is y = -1.
  RangeScannerReading r = Reading(181, kPi, kPi / 180);
  r.ranges_m.assign(181, 20.0);
  r.ranges_m[0] = 1.0;
  auto s = ToLaserScan(r);
  ASSERT_TRUE(s.ok());
  const auto pts = scan::ToPoints(*s, {}, false);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_NEAR(pts[0].p.x, 0.0, 1e-6);
  EXPECT_NEAR(pts[0].p.y, -1.0, 1e-6);
}

TEST(ToLaserScan, MountFromGeoAndConf) {
  GeoItem geo{"lms200", Pose3{{0.21, 0.05, -0.20}, {0, 0, 0.1}}, "P3AT", std::nullopt};
  RangeScannerConfItem conf{"lms200", 20.0, 0.1, 0.0174, 3.1414, true, false};
  const LaserScanOptions o = LaserOptionsFrom(conf, &geo);
  EXPECT_NEAR(o.robot_T_laser.x(), 0.21, 1e-12);
  EXPECT_NEAR(o.robot_T_laser.y(), -0.05, 1e-12);
  EXPECT_NEAR(o.robot_T_laser.theta(), -0.1, 1e-12);
  EXPECT_NEAR(o.range_min_m, 0.1, 1e-12);
}

TEST(ToLaserScan, RejectsInconsistentReadings) {
  EXPECT_FALSE(ToLaserScan(Reading(1, kPi, kPi / 180)).ok());
  EXPECT_FALSE(ToLaserScan(Reading(181, 0.0, kPi / 180)).ok());
  EXPECT_FALSE(ToLaserScan(Reading(181, kPi, 0.0)).ok());
  EXPECT_FALSE(ToLaserScan(Reading(181, 7.0, kPi / 180)).ok());
  EXPECT_FALSE(ToLaserScan(Reading(90, kPi, kPi / 180)).ok());
  EXPECT_TRUE(ToLaserScan(Reading(180, kPi, kPi / 180)).ok());  // off by one is tolerated
}

TEST(FromLaserScan, InverseThroughTheWire) {
  scan::LaserScan s;
  s.timestamp_s = 3.25;
  s.angle_min_rad = -kPi / 2;
  s.angle_increment_rad = kPi / 180;
  s.range_max_m = 20.0;
  for (int i = 0; i < 181; ++i) s.ranges_m.push_back(i == 5 ? INFINITY : 2.0f + 0.001f * i);
  const RangeScannerReading r = FromLaserScan(s, "Scanner1");
  EXPECT_NEAR(r.ranges_m[5], 20.0, 1e-12);  // no echo = MaxRange
  auto decoded = Decode(Encode(r));
  ASSERT_TRUE(decoded.ok()) << decoded.error().Message();
  auto back = ToLaserScan(std::get<RangeScannerReading>(*decoded));
  ASSERT_TRUE(back.ok()) << back.error().Message();
  ASSERT_EQ(back->ranges_m.size(), 181u);
  EXPECT_NEAR(back->angle_increment_rad, s.angle_increment_rad, 1e-4);
  EXPECT_NEAR(back->angle_min_rad, s.angle_min_rad, 1e-4);
  EXPECT_NEAR(back->ranges_m[100], s.ranges_m[100], 1e-4);
}

}  // namespace
}  // namespace manifold::usarsim
