// RFID reader, VictRFID, VictSensor parts and the RFIDReleaser.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "sim/simulation.h"
#include "test_world.h"

namespace manifold::sim {
namespace {

using geometry::SE2;

// One step's readings of type T for robot h.
template <typename T>
T ReadOnce(Simulation& sim, RobotHandle h) {
  std::vector<SensorEvent> events;
  sim.Step(0.001, &events);
  auto r = testing::EventsOf<T>(events, h);
  EXPECT_EQ(r.size(), 1u);
  return r.empty() ? T{} : r.front();
}

World RoomWithWall() {
  World w = testing::MakeRoom(20, 10);
  testing::AddBox(w, 12.0, 0.0, 12.2, 10.0);  // a wall across the room at x = 12
  return w;
}

TEST(RfidTest, TagsWithinThreeMetresInLineOfSightRelativeToTheRobot) {
  World w = RoomWithWall();
  w.rfid_tags = {{1, {10.0, 7.5}},  // 2.5 m away
                 {2, {10.0, 1.4}},  // 3.6 m away: out of range
                 {3, {13.0, 5.0}},  // 2.0 m away behind the wall
                 {4, {8.0, 5.0}}};  // 2.0 m away
  Simulation sim(std::move(w), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(10, 5, -std::numbers::pi / 2));  // facing -y: left is +x
  ASSERT_TRUE(h.ok());
  const auto reading = ReadOnce<RfidReading>(sim, *h);
  std::set<std::int64_t> ids;
  for (const auto& t : reading.tags) ids.insert(t.id);
  EXPECT_EQ(ids, (std::set<std::int64_t>{1, 4}));
  for (const auto& t : reading.tags) {
    if (t.id == 1) {  // +y in the world is behind a robot facing -y
      EXPECT_NEAR(t.robot_p_tag.x, -2.5, 1e-9);
      EXPECT_NEAR(t.robot_p_tag.y, 0.0, 1e-9);
    }
    if (t.id == 4) {  // -x in the world is to the right of a robot facing -y
      EXPECT_NEAR(t.robot_p_tag.x, 0.0, 1e-9);
      EXPECT_NEAR(t.robot_p_tag.y, -2.0, 1e-9);
    }
  }
}

TEST(VictimTest, VictimsWithinSixMetresInTheFortyDegreeConeInLineOfSight) {
  World w = RoomWithWall();
  const double deg = std::numbers::pi / 180.0;
  auto at = [](double d, double a) {
    return geometry::Point2{2 + d * std::cos(a), 5 + d * std::sin(a)};
  };
  w.victims = {{1, "Victim1", at(5.0, 0.0), "alive"},        // ahead
               {2, "Victim2", at(5.0, 15 * deg), "dead"},    // inside the cone
               {3, "Victim3", at(5.0, -25 * deg), "alive"},  // outside the cone
               {4, "Victim4", at(7.0, 0.0), "alive"},        // too far
               {5, "Victim5", {14.0, 5.0}, "alive"}};
  w.victims.push_back({6, "Victim6", at(3.0, -18 * deg), "alive"});
  Simulation sim(std::move(w), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(2, 5, 0));
  ASSERT_TRUE(h.ok());
  const auto reading = ReadOnce<VictimReading>(sim, *h);
  std::set<std::int64_t> ids;
  for (const auto& v : reading.victims) ids.insert(v.id);
  EXPECT_EQ(ids, (std::set<std::int64_t>{1, 2, 6}));
  for (const auto& v : reading.victims) {
    if (v.id != 2) continue;
    EXPECT_EQ(v.name, "Victim2");
    EXPECT_EQ(v.status, "dead");
    EXPECT_NEAR(v.robot_p_victim.x, 5.0 * std::cos(15 * deg), 1e-9);
    EXPECT_NEAR(v.robot_p_victim.y, 5.0 * std::sin(15 * deg), 1e-9);
  }
}

TEST(VictimTest, VictimBehindAWallIsNotSeen) {
  World w = RoomWithWall();
  w.victims = {{1, "Victim1", {14.0, 5.0}, "alive"}};
  Simulation sim(std::move(w), testing::NoiseFree(), 1);
  auto h = sim.Spawn("r", SE2(10, 5, 0));
  ASSERT_TRUE(h.ok());
  EXPECT_TRUE(ReadOnce<VictimReading>(sim, *h).victims.empty());
}

TEST(VictimPartsTest, OnlyWhenEnabledAndEmptyWithoutVictims) {
  World w = RoomWithWall();
  w.victims = {{1, "Victim1", {6.0, 5.0}, "alive"}};
  {
    Simulation sim(w, testing::NoiseFree(), 1);
    auto h = sim.Spawn("r", SE2(2, 5, 0));
    std::vector<SensorEvent> events;
    sim.Step(2.0, &events);
    EXPECT_TRUE(testing::EventsOf<VictimPartsReading>(events, *h).empty());
  }
  SimOptions o = testing::NoiseFree();
  o.victim_parts.enabled = true;
  o.victim_parts.noise_sigma_per_m = 0.0;
  Simulation sim(w, o, 1);
  auto ahead = sim.Spawn("ahead", SE2(2, 5, 0));
  auto away = sim.Spawn("away", SE2(2, 8, std::numbers::pi));
  ASSERT_TRUE(ahead.ok() && away.ok());
  const auto parts = ReadOnce<VictimPartsReading>(sim, *ahead).parts;
  ASSERT_GE(parts.size(), 5u);
  std::set<std::string> names;
  for (const auto& p : parts) {
    names.insert(p.part_name);
    EXPECT_NEAR(p.robot_p_part.x, 4.0, 0.81);  // parts lie within a body length of the victim
  }
  EXPECT_TRUE(names.count("Head") || names.count("Pelvis"));
  const auto none = testing::EventsOf<VictimPartsReading>(
      [&] {
        std::vector<SensorEvent> e;
        sim.Step(0.5, &e);
        return e;
      }(),
      *away);
  ASSERT_FALSE(none.empty());
  EXPECT_TRUE(none.front().parts.empty());  // {Status NoVictims}
}

TEST(ReleaserTest, TwentyUniqueTagsThenFailsAndTheReaderSeesThem) {
  World w = testing::MakeRoom();
  w.rfid_tags = {{10000, {1.0, 1.0}}, {5, {2.0, 2.0}}};
  Simulation sim(std::move(w), testing::NoiseFree(), 1);
  auto a = sim.Spawn("a", SE2(5, 4, 0));
  auto b = sim.Spawn("b", SE2(7, 4, 0));
  ASSERT_TRUE(a.ok() && b.ok());
  std::set<std::int64_t> ids = {10000, 5};
  for (int i = 0; i < 20; ++i) {
    auto ta = sim.ReleaseTag(*a);
    auto tb = sim.ReleaseTag(*b);
    ASSERT_TRUE(ta.ok() && tb.ok());
    EXPECT_TRUE(ids.insert(ta->id).second);
    EXPECT_TRUE(ids.insert(tb->id).second);
    EXPECT_EQ(ta->remaining, 19 - i);
    EXPECT_NEAR(ta->position.x, 5.0, 1e-12);
  }
  EXPECT_FALSE(sim.ReleaseTag(*a).ok());
  EXPECT_FALSE(sim.ReleaseTag(RobotHandle{99}).ok());
  const auto tags = sim.tags();
  ASSERT_EQ(tags.size(), 42u);
  EXPECT_FALSE(tags[0].released);
  EXPECT_TRUE(tags[2].released);
  EXPECT_EQ(tags[2].released_by, "a");
  const auto reading = ReadOnce<RfidReading>(sim, *a);
  EXPECT_EQ(reading.tags.size(), 40u);  // its own 20 under it, b's 20 at 2 m
}

}  // namespace
}  // namespace manifold::sim
