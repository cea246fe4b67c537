#include "usarsim/frames.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace manifold::usarsim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

TEST(Frames, WireToWorldNegatesYZPitchYaw) {
  const Pose3 w = WireToWorld(1.0, 2.0, -0.2, 0.1, 0.2, 0.3);
  EXPECT_NEAR(w.location.x, 1.0, kTol);
  EXPECT_NEAR(w.location.y, -2.0, kTol);
  EXPECT_NEAR(w.location.z, 0.2, kTol);
  EXPECT_NEAR(w.orientation.x, 0.1, kTol);
  EXPECT_NEAR(w.orientation.y, -0.2, kTol);
  EXPECT_NEAR(w.orientation.z, -0.3, kTol);
}

TEST(Frames, ClockwiseWireYawIsNegativeWorldYaw) {
  // A robot on the wire turning from +x toward +y (right, clockwise from above) by 90 deg
  // faces world -y: the SE2 maps its forward unit vector to (0, -1).
  const geometry::SE2 world = WireToWorldSE2(0.0, 0.0, kPi / 2);
  const geometry::Point2 fwd = world.Rotate({1.0, 0.0});
  EXPECT_NEAR(fwd.x, 0.0, kTol);
  EXPECT_NEAR(fwd.y, -1.0, kTol);
}

TEST(Frames, AnglesNormalised) {
  // UT2004 prints angles in [0, 2 pi): 6.23 rad pitch is -0.053 rad, then negated.
  const Pose3 w = WireToWorld(0, 0, 0, 6.28, 6.23, 3.5 * kPi);
  EXPECT_NEAR(w.orientation.x, 6.28 - 2 * kPi, 1e-9);
  EXPECT_NEAR(w.orientation.y, -(6.23 - 2 * kPi), 1e-9);
  EXPECT_NEAR(w.orientation.z, kPi / 2, 1e-9);
  for (double a : {w.orientation.x, w.orientation.y, w.orientation.z}) {
    EXPECT_GT(a, -kPi);
    EXPECT_LE(a, kPi);
  }
}

TEST(Frames, RoundTripsRandomPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-50, 50), ang(-kPi + 1e-6, kPi);
  for (int i = 0; i < 100; ++i) {
    const Pose3 p{{pos(rng), pos(rng), pos(rng)}, {ang(rng), ang(rng), ang(rng)}};
    const Pose3 back = WorldToWire(WireToWorld(p));
    EXPECT_NEAR(back.location.x, p.location.x, kTol);
    EXPECT_NEAR(back.location.y, p.location.y, kTol);
    EXPECT_NEAR(back.location.z, p.location.z, kTol);
    EXPECT_NEAR(back.orientation.y, p.orientation.y, 1e-9);
    EXPECT_NEAR(back.orientation.z, p.orientation.z, 1e-9);
    const geometry::SE2 se2 = WireToWorldSE2(p);
    const Pose3 wire = WorldSE2ToWire(se2);
    EXPECT_NEAR(wire.location.x, p.location.x, kTol);
    EXPECT_NEAR(wire.location.y, p.location.y, kTol);
    EXPECT_NEAR(wire.orientation.z, p.orientation.z, 1e-9);
  }
}

TEST(Frames, PointsNegateYZ) {
  const Vec3 w = WireToWorldPoint({0.21, -0.05, -0.20});  // laser 20 cm up, 5 cm left
  EXPECT_NEAR(w.y, 0.05, kTol);
  EXPECT_NEAR(w.z, 0.20, kTol);
  const Vec3 back = WorldToWirePoint(w);
  EXPECT_NEAR(back.y, -0.05, kTol);
}

}  // namespace
}  // namespace manifold::usarsim
