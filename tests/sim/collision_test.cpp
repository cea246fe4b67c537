// Robots stop at contact with walls and with each other, at any speed and step size.
#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::SE2;

TEST(CollisionTest, StopsAtTheWallWithALargeStep) {
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(5, 4, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 100, 100, true).ok());
  sim.Step(20.0, nullptr);  // 14 m of travel requested, the wall face is 4.85 m away
  const double front = sim.truth(*h)->x() + 0.3;
  EXPECT_LE(front, 9.85);
  EXPECT_GT(front, 9.85 - 0.001);
  EXPECT_NEAR(sim.truth(*h)->y(), 4.0, 1e-9);
}

TEST(CollisionTest, NoTunnellingThroughAThinWallAtAbsurdSpeed) {
  World w = testing::MakeRoom(10, 8);
  testing::AddBox(w, 6.0, 0.0, 6.05, 8.0);  // one cell thick
  SimOptions o = testing::NoiseFree();
  o.robot.max_wheel_spin_rad_s = 500.0;  // 65 m/s
  o.physics_step_s = 0.1;
  Simulation sim(std::move(w), o, 1);
  auto h = sim.Spawn("r", SE2(3, 4, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 100, 100, true).ok());
  sim.Step(1.0, nullptr);
  EXPECT_LE(sim.truth(*h)->x() + 0.3, 6.0);
  EXPECT_GT(sim.truth(*h)->x() + 0.3, 6.0 - 0.005);
}

TEST(CollisionTest, TurnsInPlaceAtContact) {
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(9.0, 4, 0.0));
  ASSERT_TRUE(h.ok());
  ASSERT_TRUE(sim.Drive(*h, 100, 100, true).ok());
  sim.Step(2.0, nullptr);
  const double x = sim.truth(*h)->x();
  ASSERT_TRUE(sim.Drive(*h, -2.0, 2.0, false).ok());
  sim.Step(1.0, nullptr);
  EXPECT_NEAR(sim.truth(*h)->theta(), 0.13 * 4.0 / 0.4712, 1e-9);
  EXPECT_NEAR(sim.truth(*h)->x(), x, 0.01);
  // Now heading away at an angle it can leave the wall again.
  ASSERT_TRUE(sim.Drive(*h, -3.0, -3.0, false).ok());
  sim.Step(2.0, nullptr);
  EXPECT_LT(sim.truth(*h)->x(), x - 0.2);
}

TEST(CollisionTest, RobotsStopAtEachOther) {
  Simulation sim(testing::MakeRoom(10, 8), testing::NoiseFree(), 1);
  auto a = sim.Spawn("a", SE2(2, 4, 0.0));
  auto b = sim.Spawn("b", SE2(8, 4, 3.14159265358979));
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(sim.Drive(*a, 100, 100, true).ok());
  ASSERT_TRUE(sim.Drive(*b, 100, 100, true).ok());
  sim.Step(10.0, nullptr);
  const double gap = sim.truth(*b)->x() - sim.truth(*a)->x();
  EXPECT_GE(gap, 0.6 - 1e-9);
  EXPECT_LT(gap, 0.6 + 0.002);
  EXPECT_GT(sim.truth(*a)->x(), 4.0);  // both moved before meeting
  EXPECT_LT(sim.truth(*b)->x(), 6.0);
}

TEST(CollisionTest, SpawnRejectsWallsOtherRobotsOutsideAndDuplicates) {
  World w = testing::MakeRoom(10, 8);
  testing::AddBox(w, 4.0, 4.0, 5.0, 5.0);
  w.start_poses.push_back({"Start1", SE2(2, 2, 0)});
  Simulation sim(std::move(w), testing::NoiseFree(), 1);
  EXPECT_FALSE(sim.Spawn("a", SE2(4.5, 4.5, 0)).ok());  // inside a box
  EXPECT_FALSE(sim.Spawn("a", SE2(3.8, 4.5, 0)).ok());  // overlapping the box
  EXPECT_FALSE(sim.Spawn("a", SE2(0.3, 4.0, 0)).ok());  // overlapping the outer wall
  EXPECT_FALSE(sim.Spawn("a", SE2(-5, 4.0, 0)).ok());   // outside
  EXPECT_FALSE(sim.Spawn("", SE2(2, 6, 0)).ok());       // no name
  ASSERT_TRUE(sim.SpawnAtStart("a", "start1").ok());
  EXPECT_NEAR(sim.truth(*sim.Find("a"))->x(), 2.0, 1e-12);
  EXPECT_FALSE(sim.Spawn("b", SE2(2.5, 2.0, 0)).ok());  // overlapping robot a
  EXPECT_FALSE(sim.Spawn("a", SE2(7, 6, 0)).ok());      // name taken
  EXPECT_FALSE(sim.SpawnAtStart("c", "Start9").ok());
  auto b = sim.Spawn("b", SE2(2.61, 2.0, 0));
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(sim.robot_count(), 2u);
  sim.Remove(*b);
  EXPECT_EQ(sim.robot_count(), 1u);
  EXPECT_FALSE(sim.truth(*b).has_value());
  EXPECT_FALSE(sim.Drive(*b, 1, 1, false).ok());
  auto c = sim.Spawn("b", SE2(2.61, 2.0, 0));  // the place and the name are free again
  ASSERT_TRUE(c.ok());
  EXPECT_NE(c->value, b->value);  // handles are not reused
}

}  // namespace
}  // namespace manifold::sim
