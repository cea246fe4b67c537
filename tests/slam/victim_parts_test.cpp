#include "slam/victim_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "config/world_config.h"
#include "sim/rng.h"
#include "sim/sensors.h"

namespace manifold::slam {
namespace {

// What the simulator's VictSensor reports (sim/sensors.h: 11 parts per body, 6 m, 40 degrees,
// noise 5% of the distance) from `count` poses around each victim of the office world, at
// 1.5-5 m, facing it within +-10 degrees, from free cells only.
std::vector<VictimPartSighting> OfficeSightings(const sim::World& world, int count,
                                                std::uint64_t seed) {
  sim::VictimPartsOptions options;
  options.enabled = true;
  sim::Rng rng(seed);
  std::vector<VictimPartSighting> out;
  double t = 0.0;
  for (const sim::Victim& v : world.victims) {
    for (int k = 0; k < count; ++k) {
      const double a = 2.0 * std::numbers::pi * rng.Uniform();
      const double d = 1.5 + 3.5 * rng.Uniform();
      const geometry::Point2 p = v.position + geometry::Point2{d * std::cos(a), d * std::sin(a)};
      if (world.Occupied(p.x, p.y)) continue;
      const geometry::SE2 pose(p.x, p.y, a + std::numbers::pi + 0.35 * (rng.Uniform() - 0.5));
      t += 0.5;
      for (const auto& part : sim::SenseVictimParts(world, options, pose, rng)) {
        out.push_back({part.part_name, part.robot_p_part, t, "Robot1", pose});
      }
    }
  }
  return out;
}

TEST(VictimParts, RecoversTheOfficeVictimsFromTheSimulatorsParts) {
  sim::SimOptions sim_options;
  auto world = config::LoadWorld(MANIFOLD_SOURCE_DIR "/maps/office/world.yaml", &sim_options);
  ASSERT_TRUE(world.ok()) << world.error().Message();
  const auto sightings = OfficeSightings(*world, 30, 2007);
  ASSERT_GT(sightings.size(), 500u);
  const auto victims = ClusterVictimParts(sightings);
  // Every true victim is found within 0.3 m, and nothing else. Measured (seed 2007): max
  // 0.229 m, RMS 0.108 m; the estimate sits ~0.09 m towards the head for a full view, as this
  // body has more distinct part names above the pelvis than below it.
  ASSERT_EQ(victims.size(), world->victims.size());
  double sum_sq = 0.0;
  for (const sim::Victim& truth : world->victims) {
    double best = 1e9;
    for (const auto& v : victims) best = std::min(best, (v.world_p - truth.position).Norm());
    EXPECT_LT(best, 0.3) << truth.name;
    sum_sq += best * best;
  }
  EXPECT_LT(std::sqrt(sum_sq / world->victims.size()), 0.15);
  for (const auto& v : victims) {
    double best = 1e9;
    for (const sim::Victim& truth : world->victims) {
      best = std::min(best, (v.world_p - truth.position).Norm());
    }
    EXPECT_LT(best, 0.3) << "victim " << v.number << " is false";
  }
  for (std::size_t i = 0; i < victims.size(); ++i) {
    EXPECT_EQ(victims[i].number, static_cast<int>(i) + 1);
    EXPECT_GE(victims[i].distinct_parts, 5u);
    if (i > 0) {
      EXPECT_LE(victims[i - 1].first_seen_s, victims[i].first_seen_s);
    }
  }
}

VictimPartSighting At(const char* part, double x, double y, double t) {
  return {part, {x, y}, t, "Robot2", geometry::SE2(0.0, 0.0, 0.0)};
}

TEST(VictimParts, AStrayPartOrALoneRepeatedPartIsNoVictim) {
  const std::vector<VictimPartSighting> s = {At("Head", 5.0, 5.0, 1.0),  // alone
                                             At("Hand", 9.0, 1.0, 2.0),  At("Hand", 9.05, 1.0, 3.0),
                                             At("Hand", 9.0, 1.05, 4.0),  // one name
                                             At("Head", 2.0, 0.0, 5.0),  At("Chest", 2.3, 0.0, 6.0),
                                             At("Pelvis", 2.6, 0.0, 7.0)};
  const auto v = ClusterVictimParts(s);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].world_p.x, 2.3, 1e-9);
  EXPECT_EQ(v[0].first_robot, "Robot2");
  EXPECT_NEAR(v[0].first_seen_s, 5.0, 1e-12);
}

TEST(VictimParts, EachPartNameWeighsTheSame) {
  std::vector<VictimPartSighting> s = {At("Pelvis", 0.0, 0.0, 1.0)};
  for (int i = 0; i < 9; ++i) s.push_back(At("Head", 0.4, 0.0, 2.0 + i));  // seen 9 times
  const auto v = ClusterVictimParts(s);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].world_p.x, 0.2, 1e-9);  // not 0.36
  EXPECT_EQ(v[0].sightings.size(), 10u);
}

TEST(VictimParts, TheGateKeepsTwoBodiesApartAndPlacesPartsByThePose) {
  std::vector<VictimPartSighting> s;
  for (int i = 0; i < 4; ++i) {
    // Robot at (10, 0) facing +y: a part 1 m ahead lies at world (10, 1).
    s.push_back({i % 2 ? "Head" : "Chest",
                 {1.0, 0.1 * i},
                 1.0 + i,
                 "Robot1",
                 geometry::SE2(10.0, 0.0, std::numbers::pi / 2.0)});
    s.push_back(At(i % 2 ? "Leg" : "Foot", 10.0 + 0.1 * i, 2.0, 10.0 + i));  // 1 m further
  }
  const auto v = ClusterVictimParts(s);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0].world_p.y, 1.0, 0.2);
  EXPECT_NEAR(v[0].world_p.x, 9.85, 0.1);
  EXPECT_NEAR(v[1].world_p.y, 2.0, 1e-9);
}

}  // namespace
}  // namespace manifold::slam
