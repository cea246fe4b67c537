// The range scanner: 181 beams, range[0] the rightmost, walls and other robots, noise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/simulation.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::SE2;

// One scan of robot `name` (spawned at `pose`) after a tiny step.
scan::LaserScan ScanAt(Simulation& sim, RobotHandle h) {
  std::vector<SensorEvent> events;
  sim.Step(0.001, &events);
  auto scans = testing::EventsOf<LaserReading>(events, h);
  EXPECT_EQ(scans.size(), 1u);
  return scans.empty() ? scan::LaserScan{} : scans.front().scan;
}

TEST(LaserTest, FanGeometryFollowsTheProtocol) {
  Simulation sim(testing::MakeRoom(), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(5, 3, 0));
  ASSERT_TRUE(h.ok());
  const scan::LaserScan s = ScanAt(sim, *h);
  ASSERT_EQ(s.ranges_m.size(), 181u);  // floor(3.1415 / 0.0174) + 1
  EXPECT_NEAR(s.angle_min_rad, -3.1415 / 2, 1e-12);
  EXPECT_NEAR(s.angle_increment_rad, 3.1415 / 180.0, 1e-12);  // FOV / (N - 1)
  EXPECT_NEAR(s.range_min_m, 0.1, 1e-12);
  EXPECT_NEAR(s.range_max_m, 20.0, 1e-12);
  EXPECT_NEAR(s.robot_T_laser.x(), 0.144, 1e-12);
  EXPECT_NEAR(s.timestamp_s, sim.time_s(), 1e-12);
}

TEST(LaserTest, RangesToKnownWallsAndBeamZeroIsTheRightmost) {
  // Room walls at x = 0.15, 9.85 and y = 0.15, 7.85. The robot faces +x at (5, 3): its right
  // (beam 0) looks at the wall 2.85 m away, its left (beam 180) at the one 4.85 m away.
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(5, 3, 0));
  ASSERT_TRUE(h.ok());
  const scan::LaserScan s = ScanAt(sim, *h);
  const double laser_x = 5.144;
  EXPECT_NEAR(s.ranges_m[90], 9.85 - laser_x, 1e-4);
  for (std::size_t i : {0u, 10u, 45u, 135u, 170u, 180u}) {
    const double a = s.BeamAngle(i);
    // Distance to the wall the beam meets, from the laser at (5.144, 3).
    const double to_y_wall = a < 0 ? (3.0 - 0.15) / -std::sin(a) : (7.85 - 3.0) / std::sin(a);
    const double to_x_wall = a < std::numbers::pi / 2 ? (9.85 - laser_x) / std::cos(a) : 1e9;
    EXPECT_NEAR(s.ranges_m[i], std::min(to_y_wall, to_x_wall), 1e-4) << "beam " << i;
  }
  EXPECT_NEAR(s.ranges_m[0], 2.85, 1e-3);
  EXPECT_NEAR(s.ranges_m[180], 4.85, 1e-3);
}

TEST(LaserTest, TurnedRobotSeesTheRoomRotated) {
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(5, 3, std::numbers::pi / 2));  // facing +y: right is +x
  ASSERT_TRUE(h.ok());
  const scan::LaserScan s = ScanAt(sim, *h);
  EXPECT_NEAR(s.ranges_m[90], 7.85 - 3.144, 1e-4);
  EXPECT_NEAR(s.ranges_m[0], 4.85, 1e-3);
  EXPECT_NEAR(s.ranges_m[180], 4.85, 1e-3);
}

TEST(LaserTest, OtherRobotsAreSeenAsDiscs) {
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 1);
  auto a = sim.Spawn("a", SE2(3, 4, 0));
  auto b = sim.Spawn("b", SE2(5, 4, 1.0));
  ASSERT_TRUE(a.ok() && b.ok());
  std::vector<SensorEvent> events;
  sim.Step(0.001, &events);
  const auto sa = testing::EventsOf<LaserReading>(events, *a).at(0).scan;
  const auto sb = testing::EventsOf<LaserReading>(events, *b).at(0).scan;
  EXPECT_NEAR(sa.ranges_m[90], 2.0 - 0.144 - 0.3, 1e-3);  // beam 90 is 0.27 deg off axis
  // b's own disc is not in its scan: its beams reach the walls.
  for (float r : sb.ranges_m) EXPECT_GT(r, 0.5);
}

TEST(LaserTest, NoEchoReadsMaxRange) {
  SimOptions o = testing::NoiseFree();
  o.laser.max_range_m = 3.0;
  o.laser.noise_sigma_m = 0.05;  // no noise on a missing echo
  Simulation sim(testing::MakeRoom(20, 20), o, 1);
  auto h = sim.Spawn("r", SE2(10, 10, 0));
  ASSERT_TRUE(h.ok());
  for (float r : ScanAt(sim, *h).ranges_m) EXPECT_FLOAT_EQ(r, 3.0f);
}

TEST(LaserTest, GaussianNoiseHasTheConfiguredSigma) {
  SimOptions o = testing::NoiseFree();
  o.laser.noise_sigma_m = 0.01;
  o.laser.rate_hz = 100.0;
  Simulation noisy(testing::MakeRoom(10, 8), o, 7);
  Simulation exact(testing::MakeRoom(10, 8), testing::NoiseFree(), 7);
  auto hn = noisy.Spawn("r", SE2(5, 3, 0.2));
  auto he = exact.Spawn("r", SE2(5, 3, 0.2));
  ASSERT_TRUE(hn.ok() && he.ok());
  const auto truth = ScanAt(exact, *he).ranges_m;
  std::vector<SensorEvent> events;
  noisy.Step(1.0, &events);  // 100 scans
  double sum = 0, sum2 = 0;
  int n = 0;
  for (const auto& reading : testing::EventsOf<LaserReading>(events, *hn)) {
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const double e = reading.scan.ranges_m[i] - truth[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  ASSERT_GT(n, 15000);
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0005);  // 4 standard errors of the mean
  EXPECT_NEAR(sigma, 0.01, 0.0005);
}

}  // namespace
}  // namespace manifold::sim
