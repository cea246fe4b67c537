// Odometry (spawn frame, wheel slip) and INS (world frame, drifting).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulation.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::SE2;

// Drives a square-ish loop for `seconds` and returns (final odometry, true spawn_T_robot).
std::pair<SE2, SE2> Drive(const SimOptions& o, std::uint64_t seed, double seconds) {
  Simulation sim(testing::MakeRoom(40, 40), o, seed);
  const SE2 spawn(20, 20, 0.7);
  auto h = sim.Spawn("r", spawn);
  EXPECT_TRUE(h.ok());
  EXPECT_TRUE(sim.Drive(*h, 4.0, 4.2, false).ok());
  std::vector<SensorEvent> events;
  sim.Step(seconds, &events);
  const auto odo = testing::EventsOf<OdometryReading>(events, *h);
  EXPECT_FALSE(odo.empty());
  return {odo.back().odom_T_robot, geometry::Between(spawn, *sim.truth(*h))};
}

TEST(DeadReckoningTest, NoiseFreeOdometryIsTheMotionSinceSpawn) {
  const auto [odo, truth] = Drive(testing::NoiseFree(), 3, 10.0);
  EXPECT_NEAR(odo.x(), truth.x(), 1e-6);
  EXPECT_NEAR(odo.y(), truth.y(), 1e-6);
  EXPECT_NEAR(odo.theta(), truth.theta(), 1e-6);
  EXPECT_GT(std::hypot(truth.x(), truth.y()), 1.0);  // it did move
}

TEST(DeadReckoningTest, SlipErrorGrowsWithDistanceTravelled) {
  SimOptions o = testing::NoiseFree();
  o.odometry.slip_sigma_sqrt_m = 0.02;
  o.laser.rate_hz = o.rfid.rate_hz = o.victim.rate_hz = 0.0;  // keep it fast
  double short_err2 = 0, long_err2 = 0;
  const int runs = 20;
  for (int seed = 0; seed < runs; ++seed) {
    const auto [a, ta] = Drive(o, seed, 2.0);
    const auto [b, tb] = Drive(o, seed, 16.0);
    short_err2 += std::pow(geometry::AngleDiff(a.theta(), ta.theta()), 2);
    long_err2 += std::pow(geometry::AngleDiff(b.theta(), tb.theta()), 2);
  }
  const double short_rms = std::sqrt(short_err2 / runs), long_rms = std::sqrt(long_err2 / runs);
  // Yaw error variance grows linearly with distance: 2 sigma^2 d / b^2, so sqrt(8) times more
  // after 8 times the distance; the per-run estimates are noisy, hence the loose bounds.
  EXPECT_GT(short_rms, 0.0);
  EXPECT_GT(long_rms, 1.5 * short_rms);
  const double d_long = 16.0 * 0.13 * 4.1;
  const double expected = std::sqrt(2.0 * 0.02 * 0.02 * d_long) / 0.4712;
  EXPECT_NEAR(long_rms, expected, 0.5 * expected);
}

TEST(DeadReckoningTest, ResetRestartsOdometryFromZero) {
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 5);
  auto h = sim.Spawn("r", SE2(3, 4, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 3.0, 3.0, false).ok());
  sim.Step(1.0, nullptr);
  ASSERT_TRUE(sim.ResetOdometry(*h).ok());
  std::vector<SensorEvent> events;
  sim.Step(1.0, &events);
  const auto odo = testing::EventsOf<OdometryReading>(events, *h);
  ASSERT_FALSE(odo.empty());
  EXPECT_NEAR(odo.back().odom_T_robot.x(), 0.39, 1e-6);  // 1 s at 0.39 m/s since the reset
  EXPECT_FALSE(sim.ResetOdometry(RobotHandle{42}).ok());
}

TEST(DeadReckoningTest, OdometryStandsStillWhenTheRobotDoes) {
  SimOptions o;  // default noise
  Simulation sim(testing::MakeRoom(10, 8), o, 5);
  auto h = sim.Spawn("r", SE2(5, 4, 1.0));
  ASSERT_TRUE(h.ok());
  std::vector<SensorEvent> events;
  sim.Step(5.0, &events);
  for (const auto& r : testing::EventsOf<OdometryReading>(events, *h)) {
    EXPECT_NEAR(r.odom_T_robot.x(), 0.0, 1e-12);
    EXPECT_NEAR(r.odom_T_robot.theta(), 0.0, 1e-12);
  }
}

TEST(DeadReckoningTest, InsStartsAtTheTruePoseAndDrifts) {
  SimOptions o = testing::NoiseFree();
  o.ins.yaw_bias_sigma_rad_s = 0.01;
  o.ins.yaw_sigma_sqrt_s = 0.002;
  Simulation sim(testing::MakeRoom(10, 8), o, 5);
  auto h = sim.Spawn("r", SE2(5, 4, 1.0));
  ASSERT_TRUE(h.ok());
  std::vector<SensorEvent> events;
  sim.Step(0.1, &events);
  auto ins = testing::EventsOf<InsReading>(events, *h);
  ASSERT_FALSE(ins.empty());
  EXPECT_NEAR(ins.front().world_T_robot.x(), 5.0, 1e-9);
  EXPECT_NEAR(ins.front().world_T_robot.theta(), 1.0, 0.01);
  events.clear();
  sim.Step(60.0, &events);
  ins = testing::EventsOf<InsReading>(events, *h);
  const double drift = geometry::AngleDiff(ins.back().world_T_robot.theta(), 1.0);
  EXPECT_GT(std::abs(drift), 1e-4);  // a standing robot's INS still drifts
  EXPECT_LT(std::abs(drift), 2.0);
  const auto gt = testing::EventsOf<GroundTruthReading>(events, *h);
  EXPECT_NEAR(gt.back().world_T_robot.theta(), 1.0, 1e-12);
}

}  // namespace
}  // namespace manifold::sim
