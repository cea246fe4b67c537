// P2AT skid-steer kinematics: v = r (wr + wl) / 2, w = r (wr - wl) / b, r = 0.13, b = 0.4712.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/simulation.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::SE2;

constexpr double kR = 0.13, kB = 0.4712, kMax = 5.385;

Simulation Open(double width = 40, double height = 40) {
  return Simulation(testing::MakeRoom(width, height), testing::NoiseFree(), 1);
}

TEST(KinematicsTest, StraightLineAtTopSpeed) {
  Simulation sim = Open();
  auto h = sim.Spawn("r", SE2(10, 10, 0.5));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, kMax, kMax, false).ok());
  sim.Step(2.0, nullptr);
  const SE2 p = *sim.truth(*h);
  const double d = 2.0 * kR * kMax;  // 1.4001 m
  EXPECT_NEAR(p.x(), 10 + d * std::cos(0.5), 1e-9);
  EXPECT_NEAR(p.y(), 10 + d * std::sin(0.5), 1e-9);
  EXPECT_NEAR(p.theta(), 0.5, 1e-12);
  EXPECT_NEAR(kR * kMax, 0.7, 0.001);
}

TEST(KinematicsTest, LeftSlowerThanRightTurnsLeft) {
  Simulation sim = Open();
  auto h = sim.Spawn("r", SE2(20, 20, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 1.0, 3.0, false).ok());
  sim.Step(0.5, nullptr);
  const SE2 p = *sim.truth(*h);
  EXPECT_GT(p.theta(), 0.0);  // yaw grows: counter-clockwise
  EXPECT_NEAR(p.theta(), 0.5 * kR * 2.0 / kB, 1e-9);
  EXPECT_GT(p.y(), 20.0);  // heading +x, it drifts towards +y: left
}

TEST(KinematicsTest, ArcHasTheRadiusOfTheWheelSpeeds) {
  Simulation sim = Open();
  auto h = sim.Spawn("r", SE2(20, 15, 0.0));
  ASSERT_TRUE(h.ok());
  const double wl = 2.0, wr = 4.0;
  const double radius = (kB / 2.0) * (wr + wl) / (wr - wl);  // 0.7068 m
  ASSERT_TRUE(sim.Drive(*h, wl, wr, false).ok());
  for (int i = 0; i < 50; ++i) {
    sim.Step(0.1, nullptr);
    const SE2 p = *sim.truth(*h);
    ASSERT_NEAR(std::hypot(p.x() - 20.0, p.y() - (15.0 + radius)), radius, 1e-9);
  }
}

TEST(KinematicsTest, OppositeWheelsSpinInPlace) {
  Simulation sim = Open();
  auto h = sim.Spawn("r", SE2(20, 20, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 2.0, -2.0, false).ok());  // right backwards: clockwise
  sim.Step(1.0, nullptr);
  const SE2 p = *sim.truth(*h);
  EXPECT_NEAR(p.x(), 20.0, 1e-12);
  EXPECT_NEAR(p.y(), 20.0, 1e-12);
  EXPECT_NEAR(p.theta(), -kR * 4.0 / kB, 1e-9);
}

TEST(KinematicsTest, NormalizedPercentAndClamping) {
  Simulation sim = Open();
  auto h = sim.Spawn("r", SE2(20, 20, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 50, 100, true).ok());
  EXPECT_NEAR(sim.info(*h)->left_rad_s, kMax / 2, 1e-12);
  EXPECT_NEAR(sim.info(*h)->right_rad_s, kMax, 1e-12);
  ASSERT_TRUE(sim.Drive(*h, -150, 1000, true).ok());
  EXPECT_NEAR(sim.info(*h)->left_rad_s, -kMax, 1e-12);
  EXPECT_NEAR(sim.info(*h)->right_rad_s, kMax, 1e-12);
  ASSERT_TRUE(sim.Drive(*h, 99.0, -7.0, false).ok());
  EXPECT_NEAR(sim.info(*h)->left_rad_s, kMax, 1e-12);
  EXPECT_NEAR(sim.info(*h)->right_rad_s, -kMax, 1e-12);
}

TEST(KinematicsTest, NonFiniteDriveIsAnErrorAndKeepsTheCommand) {
  Simulation sim = Open();
  auto h = sim.Spawn("r", SE2(20, 20, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 1.0, 2.0, false).ok());
  EXPECT_FALSE(sim.Drive(*h, std::nan(""), 1.0, false).ok());
  EXPECT_FALSE(sim.Drive(*h, 1.0, std::numeric_limits<double>::infinity(), true).ok());
  EXPECT_NEAR(sim.info(*h)->left_rad_s, 1.0, 1e-12);
  EXPECT_NEAR(sim.info(*h)->right_rad_s, 2.0, 1e-12);
  EXPECT_FALSE(sim.Drive(RobotHandle{999}, 1.0, 1.0, false).ok());
}

TEST(KinematicsTest, ResultDoesNotDependOnStepSize) {
  Simulation a = Open(), b = Open();
  auto ha = a.Spawn("r", SE2(20, 20, 0.3));
  auto hb = b.Spawn("r", SE2(20, 20, 0.3));
  ASSERT_TRUE(ha.ok() && hb.ok());
  ASSERT_TRUE(a.Drive(*ha, 3.0, 5.0, false).ok());
  ASSERT_TRUE(b.Drive(*hb, 3.0, 5.0, false).ok());
  a.Step(3.0, nullptr);
  for (int i = 0; i < 300; ++i) b.Step(0.01, nullptr);
  EXPECT_NEAR(a.truth(*ha)->x(), b.truth(*hb)->x(), 1e-9);
  EXPECT_NEAR(a.truth(*ha)->y(), b.truth(*hb)->y(), 1e-9);
  EXPECT_NEAR(a.time_s(), 3.0, 1e-12);
  EXPECT_NEAR(b.time_s(), 3.0, 1e-9);
}

}  // namespace
}  // namespace manifold::sim
