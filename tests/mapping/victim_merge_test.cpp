#include "mapping/victim_merge.h"

#include <gtest/gtest.h>

namespace manifold::mapping {
namespace {

VictimEstimate Victim(std::int64_t id, geometry::Point2 p, int sightings, double t0 = 10.0) {
  VictimEstimate v{id, "Victim" + std::to_string(id), "alive", "VictRFID", p, {}};
  for (int i = 0; i < sightings; ++i) {
    v.sightings.push_back(
        {t0 + i, "Robot" + std::to_string(id), p + geometry::Point2{0.1 * (i % 2 ? 1 : -1), 0.0}});
  }
  return v;
}

TEST(MergeNearbyVictims, VictimsWithinTwoMetresAreOne) {
  const auto out = MergeNearbyVictims({Victim(5, {0.0, 0.0}, 3), Victim(2, {1.5, 0.0}, 1)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].id, 2);
  EXPECT_EQ(out[0].name, "Victim5");  // the most-sighted member's
  EXPECT_EQ(out[0].sightings.size(), 4u);
  EXPECT_NEAR(out[0].world_p.x, 1.5 / 4.0, 1e-12);  // weighted 3 : 1
  EXPECT_NEAR(out[0].world_p.y, 0.0, 1e-12);
}

TEST(MergeNearbyVictims, VictimsFartherApartStayAndChainsJoin) {
  const auto apart = MergeNearbyVictims({Victim(1, {0.0, 0.0}, 1), Victim(2, {0.0, 2.5}, 1)});
  EXPECT_EQ(apart.size(), 2u);
  const auto chain = MergeNearbyVictims({Victim(1, {0.0, 0.0}, 1), Victim(2, {1.8, 0.0}, 1),
                                         Victim(3, {3.6, 0.0}, 1), Victim(4, {10.0, 0.0}, 1)});
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[0].id, 1);
  EXPECT_NEAR(chain[0].world_p.x, 1.8, 1e-12);
  EXPECT_EQ(chain[1].id, 4);
}

TEST(MergeNearbyVictims, SightingsAreInTimeOrder) {
  const auto out =
      MergeNearbyVictims({Victim(1, {0.0, 0.0}, 2, 50.0), Victim(2, {0.5, 0.0}, 2, 5.0)});
  ASSERT_EQ(out.size(), 1u);
  for (std::size_t i = 1; i < out[0].sightings.size(); ++i) {
    EXPECT_LE(out[0].sightings[i - 1].time_s, out[0].sightings[i].time_s);
  }
  const auto first = FirstSighting(out[0]);
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(first->time_s, 5.0, 1e-12);
  EXPECT_EQ(first->robot, "Robot2");
}

TEST(SightingSpread, IsTheRmsDistanceFromTheEstimate) {
  VictimEstimate v = Victim(1, {2.0, 3.0}, 4);  // sightings 0.1 m either side
  EXPECT_NEAR(SightingSpread(v), 0.1, 1e-12);
  v.sightings.clear();
  EXPECT_NEAR(SightingSpread(v), 0.0, 1e-12);
  EXPECT_FALSE(FirstSighting(v).has_value());
}

}  // namespace
}  // namespace manifold::mapping
