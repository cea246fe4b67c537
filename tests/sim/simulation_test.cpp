// Sensor scheduling in simulation time, battery, reproducibility with a seed.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/rng.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::SE2;

template <typename T>
int Count(const std::vector<SensorEvent>& events, RobotHandle h) {
  return static_cast<int>(testing::EventsOf<T>(events, h).size());
}

TEST(SimulationTest, EachSensorReportsAtItsDefaultRate) {
  Simulation sim(testing::MakeRoom(), SimOptions{}, 1);
  auto h = sim.Spawn("r", SE2(5, 4, 0));
  ASSERT_TRUE(h.ok());
  std::vector<SensorEvent> events;
  for (int i = 0; i < 40; ++i) sim.Step(0.25, &events);  // 10 s
  EXPECT_NEAR(Count<StatusReading>(events, *h), 100, 1);
  EXPECT_NEAR(Count<LaserReading>(events, *h), 50, 1);
  EXPECT_NEAR(Count<OdometryReading>(events, *h), 100, 1);
  EXPECT_NEAR(Count<InsReading>(events, *h), 100, 1);
  EXPECT_NEAR(Count<GroundTruthReading>(events, *h), 100, 1);
  EXPECT_NEAR(Count<RfidReading>(events, *h), 20, 1);
  EXPECT_NEAR(Count<VictimReading>(events, *h), 20, 1);
  EXPECT_EQ(Count<VictimPartsReading>(events, *h), 0);
  double last = 0.0;
  for (const SensorEvent& e : events) {
    EXPECT_GE(TimeOf(e), last);
    last = TimeOf(e);
  }
  EXPECT_NEAR(last, 10.0, 1e-9);
  const auto sta = testing::EventsOf<StatusReading>(events, *h);
  EXPECT_NEAR(sta.back().battery_s, 1200.0 - 10.0, 1e-6);
}

TEST(SimulationTest, ABadStepDoesNothing) {
  Simulation sim(testing::MakeRoom(), SimOptions{}, 1);
  std::vector<SensorEvent> events;
  sim.Step(0.0, &events);
  sim.Step(-1.0, &events);
  sim.Step(std::numeric_limits<double>::quiet_NaN(), &events);
  EXPECT_NEAR(sim.time_s(), 0.0, 1e-15);
  EXPECT_TRUE(events.empty());
}

TEST(SimulationTest, AFlatBatteryStopsTheRobotAndItsSensors) {
  SimOptions o;
  o.robot.battery_life_s = 1.0;
  Simulation sim(testing::MakeRoom(), o, 1);
  auto h = sim.Spawn("r", SE2(3, 4, 0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 100, 100, true).ok());
  sim.Step(1.0, nullptr);
  const double x = sim.truth(*h)->x();
  EXPECT_NEAR(x, 3.0 + 0.13 * 5.385, 0.01);
  std::vector<SensorEvent> events;
  sim.Step(1.0, &events);
  EXPECT_NEAR(sim.truth(*h)->x(), x, 1e-12);
  EXPECT_EQ(Count<LaserReading>(events, *h), 0);
  const auto sta = testing::EventsOf<StatusReading>(events, *h);
  ASSERT_FALSE(sta.empty());
  EXPECT_NEAR(sta.back().battery_s, 0.0, 1e-12);
}

// Everything one robot observes, flattened, for exact comparison.
std::vector<double> Trace(std::uint64_t seed, bool with_other_robot) {
  Simulation sim(testing::MakeRoom(30, 10), SimOptions{}, seed);
  auto h = sim.Spawn("alpha", SE2(3, 5, 0));
  if (with_other_robot) {
    auto other = sim.Spawn("beta", SE2(27, 5, 0));  // far behind alpha's back
    EXPECT_TRUE(other.ok());
    EXPECT_TRUE(sim.Drive(*other, 2, 3, false).ok());
  }
  EXPECT_TRUE(sim.Drive(*h, 4.0, 3.0, false).ok());
  std::vector<SensorEvent> events;
  for (int i = 0; i < 30; ++i) sim.Step(0.1, &events);
  std::vector<double> out;
  for (const auto& s : testing::EventsOf<LaserReading>(events, *h)) {
    out.insert(out.end(), s.scan.ranges_m.begin(), s.scan.ranges_m.end());
  }
  for (const auto& o : testing::EventsOf<OdometryReading>(events, *h)) {
    out.insert(out.end(), {o.odom_T_robot.x(), o.odom_T_robot.y(), o.odom_T_robot.theta()});
  }
  for (const auto& o : testing::EventsOf<InsReading>(events, *h)) {
    out.insert(out.end(), {o.world_T_robot.x(), o.world_T_robot.y(), o.world_T_robot.theta()});
  }
  return out;
}

TEST(SimulationTest, SameSeedSameReadingsOtherSeedOtherReadings) {
  const auto a = Trace(11, false), b = Trace(11, false), c = Trace(12, false);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  std::size_t same_ab = 0, same_ac = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same_ab += a[i] == b[i];
    same_ac += a[i] == c[i];
  }
  EXPECT_EQ(same_ab, a.size());
  EXPECT_LT(same_ac, a.size() / 2);
}

TEST(SimulationTest, AnotherRobotDoesNotChangeARobotsNoise) {
  const auto alone = Trace(11, false), together = Trace(11, true);
  ASSERT_EQ(alone.size(), together.size());
  for (std::size_t i = 0; i < alone.size(); ++i) ASSERT_EQ(alone[i], together[i]) << i;
}

TEST(RngTest, RobotSeedsDifferByNameAndSeed) {
  EXPECT_NE(RobotSeed(1, "a"), RobotSeed(1, "b"));
  EXPECT_NE(RobotSeed(1, "a"), RobotSeed(2, "a"));
  EXPECT_EQ(RobotSeed(1, "a"), RobotSeed(1, "a"));
  Rng rng(3);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < 20000; ++i) {
    const double g = rng.Gaussian();
    sum += g;
    sum2 += g * g;
  }
  EXPECT_NEAR(sum / 20000, 0.0, 0.03);
  EXPECT_NEAR(sum2 / 20000, 1.0, 0.04);
}

}  // namespace
}  // namespace manifold::sim
