#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/rng.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::Point2;
using testing::AddBox;
using testing::MakeRoom;

TEST(OccupancyMapTest, RowZeroIsTheBottomAndOutsideIsBlocked) {
  OccupancyMap m(4, 3, 0.5, {-1.0, 2.0});
  m.SetBlocked(0, 0, true);
  EXPECT_TRUE(m.Occupied(-0.9, 2.1));   // lower-left cell
  EXPECT_FALSE(m.Occupied(-0.9, 3.4));  // upper-left cell
  EXPECT_TRUE(m.Occupied(-1.1, 2.5));   // left of the map
  EXPECT_TRUE(m.Occupied(0.0, 3.6));    // above the map
  EXPECT_EQ(m.CountBlocked(), 1u);
}

TEST(OccupancyMapTest, CastRayHitsWallFacesExactly) {
  const World w = MakeRoom(10, 8);
  EXPECT_NEAR(w.CastRay({5.0, 4.0}, 0.0, 20.0), 4.85, 1e-9);
  EXPECT_NEAR(w.CastRay({5.0, 4.0}, std::numbers::pi, 20.0), 4.85, 1e-9);
  EXPECT_NEAR(w.CastRay({5.0, 3.0}, std::numbers::pi / 2, 20.0), 4.85, 1e-9);
  EXPECT_NEAR(w.CastRay({5.0, 3.0}, -std::numbers::pi / 2, 20.0), 2.85, 1e-9);
  // 45 degrees from (1, 1) meets the top wall (y = 7.85) before the right one (x = 9.85).
  EXPECT_NEAR(w.CastRay({1.0, 1.0}, std::numbers::pi / 4, 20.0), 6.85 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(w.CastRay({5.0, 4.0}, 0.0, 3.0), 3.0, 1e-12);    // beyond max range: no echo
  EXPECT_NEAR(w.CastRay({0.05, 4.0}, 0.0, 20.0), 0.0, 1e-12);  // starts inside a wall
}

TEST(OccupancyMapTest, RayLeavingTheMapHasNoEcho) {
  World w;
  w.map = OccupancyMap(100, 100, 0.05, {0.0, 0.0});
  EXPECT_NEAR(w.CastRay({2.5, 2.5}, 0.3, 20.0), 20.0, 1e-12);
}

// The DDA result agrees with fine sampling along the ray on random rays in a cluttered map.
TEST(OccupancyMapTest, CastRayMatchesDenseSampling) {
  World w = MakeRoom(10, 8);
  AddBox(w, 3.0, 2.0, 3.6, 5.0);
  AddBox(w, 6.1, 5.2, 7.3, 5.5);
  AddBox(w, 7.0, 1.0, 7.2, 3.7);
  Rng rng(42);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Point2 o{0.3 + 9.4 * rng.Uniform(), 0.3 + 7.4 * rng.Uniform()};
    if (w.Occupied(o.x, o.y)) continue;
    const double a = 2 * std::numbers::pi * rng.Uniform();
    const double r = w.CastRay(o, a, 20.0);
    double sampled = 20.0;
    for (double t = 0.0; t < 20.0; t += 1e-4) {
      if (w.Occupied(o.x + t * std::cos(a), o.y + t * std::sin(a))) {
        sampled = t;
        break;
      }
    }
    ASSERT_NEAR(r, sampled, 2e-4) << "ray " << i;
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(OccupancyMapTest, LineOfSightStopsAtWalls) {
  World w = MakeRoom(10, 8);
  AddBox(w, 4.9, 0.0, 5.1, 6.0);  // a wall from the floor up to y = 6
  EXPECT_FALSE(w.LineOfSight({2.0, 3.0}, {8.0, 3.0}));
  EXPECT_TRUE(w.LineOfSight({2.0, 7.0}, {8.0, 7.0}));
  EXPECT_TRUE(w.LineOfSight({2.0, 3.0}, {2.0, 5.0}));
  EXPECT_TRUE(w.LineOfSight({2.0, 3.0}, {2.0, 3.0}));
  EXPECT_FALSE(w.LineOfSight({2.0, 3.0}, {5.0, 3.0}));  // the end lies in the wall
}

TEST(OccupancyMapTest, DiscCollidesWithNearbyCellsOnly) {
  const World w = MakeRoom(10, 8);
  EXPECT_FALSE(w.map.DiscCollides({5.0, 4.0}, 0.3));
  EXPECT_FALSE(w.map.DiscCollides({0.46, 4.0}, 0.3));  // 1 cm from the wall face at 0.15
  EXPECT_TRUE(w.map.DiscCollides({0.44, 4.0}, 0.3));
  EXPECT_TRUE(w.map.DiscCollides({0.4, 0.4}, 0.3));  // corner
}

TEST(WorldTest, FindStartIgnoresCase) {
  World w = MakeRoom();
  w.start_poses.push_back({"Start1", geometry::SE2(1, 1, 0)});
  ASSERT_NE(w.FindStart("start1"), nullptr);
  EXPECT_EQ(w.FindStart("START1")->tag, "Start1");
  EXPECT_EQ(w.FindStart("Start2"), nullptr);
}

}  // namespace
}  // namespace manifold::sim
