// The report input filled from an output graph: victims with their sightings, name, status and
// first-seen time; tags with who dropped them, where and when; one cleared-area sweep per robot
// with the view its server gave, or the default and a note.
#include "station/graph_report.h"

#include <gtest/gtest.h>

#include "graph/graph.h"
#include "mapping/victim_merge.h"

namespace manifold::station {
namespace {

using geometry::Point2;
using geometry::SE2;

// Two robots: R0 with nodes at x = 0 and x = 2 (t = 10, 20), R1 with one node at (0, 5) turned
// a quarter (t = 12). Observations are relative to the nodes.
struct Fixture {
  graph::Graph graph;
  NodeId a0, a1, b0;
  std::vector<AnchoredTrajectory> tracks;
  Fixture() {
    a0 = *graph.AddNode({RobotId{0}, 10.0, SE2(0, 0, 0), nullptr, std::nullopt});
    a1 = *graph.AddLinkedNode({RobotId{0}, 20.0, SE2(2, 0, 0), nullptr, std::nullopt}, a0,
                              SE2(2, 0, 0), Eigen::Matrix3d::Identity());
    b0 = *graph.AddNode({RobotId{1}, 12.0, SE2(0, 5, M_PI / 2), nullptr, std::nullopt});
    tracks = {{"Alpha", RobotId{0}, {{10.0, a0, SE2()}, {20.0, a1, SE2()}}, {}},
              {"Bravo", RobotId{1}, {{12.0, b0, SE2()}}, {}}};
  }
  void See(LandmarkType type, std::int64_t id, NodeId node, Point2 node_p, double t,
           const std::string& info = "") {
    graph::LandmarkObservation o;
    o.landmark = {type, id};
    o.node = node;
    o.node_p_landmark = node_p;
    o.timestamp_s = t;
    o.info = info;
    ASSERT_TRUE(graph.AddObservation(o));
  }
  GraphReport Report(const mapping::VictimSensorView& default_view = {}) {
    const auto data = graph.Snapshot();
    std::vector<RobotTrajectory> world;
    for (const auto& t : tracks) {
      RobotTrajectory r{t.name, {}, t.robot};
      for (const auto& [time, pose] : slam::WorldTrajectory(t.entries, *data)) {
        r.poses.push_back({time, pose});
      }
      world.push_back(r);
    }
    return MakeGraphReport(*data, world, tracks, {"manifold", "test", "now", 30.0}, default_view);
  }
};

TEST(GraphReport, AVictimHasItsSightingsNameStatusAndFirstSeenRobot) {
  Fixture f;
  // Victim 3 at (3, 1): seen by Alpha from both nodes, then by Bravo (node turned a quarter).
  f.See(LandmarkType::kVictim, 3, f.a1, {1.0, 1.0}, 21.0, "Victim3 alive");
  f.See(LandmarkType::kVictim, 3, f.a0, {3.1, 1.0}, 10.5, "Victim3 alive");
  f.See(LandmarkType::kVictim, 3, f.b0, {-4.0, -3.0}, 12.5, "Victim3 dead");
  const GraphReport r = f.Report();
  ASSERT_EQ(r.input.victims.size(), 1u);
  const mapping::VictimEstimate& v = r.input.victims[0];
  EXPECT_EQ(v.id, 3);
  EXPECT_EQ(v.name, "Victim3");
  EXPECT_EQ(v.status, "dead");  // the last observation's
  EXPECT_EQ(v.method, "VictRFID");
  ASSERT_EQ(v.sightings.size(), 3u);
  EXPECT_NEAR(v.world_p.x, (3.0 + 3.1 + 3.0) / 3.0, 1e-9);
  EXPECT_NEAR(v.world_p.y, 1.0, 1e-9);
  const auto first = mapping::FirstSighting(v);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->robot, "Alpha");
  EXPECT_NEAR(first->time_s, 10.5, 1e-12);
  EXPECT_EQ(v.sightings[2].robot, "Bravo");
  EXPECT_NEAR(v.sightings[2].world_p.x, 3.0, 1e-9);  // (0, 5) + rot90 * (-4, -3)
  EXPECT_NEAR(v.sightings[2].world_p.y, 1.0, 1e-9);
  EXPECT_GT(mapping::SightingSpread(v), 0.0);
  ASSERT_EQ(r.input.paths.size(), 2u);
  EXPECT_EQ(r.input.paths[0].poses.size(), 2u);
  EXPECT_EQ(r.input.info.mission, "test");
}

TEST(GraphReport, ATagJustSeenWhereItsRobotReleasedOneIsDroppedByIt) {
  Fixture f;
  // Alpha released a tag at x = 2 (t = 20); tag 10000 lies there, first seen by Alpha 0.5 s
  // later. Tag 5 was in the world: seen by Alpha long before. Tag 6 is seen just after the
  // release, but 3 m away: not the dropped one.
  f.tracks[0].report.tag_releases = {{20.0, f.a1, SE2()}};
  f.See(LandmarkType::kRfid, 10000, f.a1, {0.1, 0.0}, 20.5);
  f.See(LandmarkType::kRfid, 10000, f.b0, {-5.0, -2.1}, 25.0);  // at (2.1, 0) too
  f.See(LandmarkType::kRfid, 5, f.a0, {2.2, 0.0}, 10.0);
  f.See(LandmarkType::kRfid, 6, f.a1, {0.0, 3.0}, 20.5);
  const GraphReport r = f.Report();
  ASSERT_EQ(r.input.tags.size(), 3u);
  for (const auto& t : r.input.tags) {
    if (t.id == 10000) {
      EXPECT_EQ(t.dropped_by, "Alpha");
      ASSERT_TRUE(t.dropped_at_world && t.dropped_time_s);
      EXPECT_NEAR(t.dropped_at_world->x, 2.0, 1e-9);
      EXPECT_NEAR(*t.dropped_time_s, 20.0, 1e-12);
      EXPECT_EQ(t.sightings, 2u);
    } else {
      EXPECT_TRUE(t.dropped_by.empty()) << t.id;
      EXPECT_FALSE(t.dropped_at_world) << t.id;
    }
  }
}

TEST(GraphReport, EachRobotSweepsWithItsServersViewOrTheDefaultAndANote) {
  Fixture f;
  f.tracks[0].report.victim_sensor = {{10.0, f.a0, SE2()}, {20.0, f.a1, SE2(0, 0, 0.5)}};
  f.tracks[0].report.victim_sensor_settings = {4.0, 0.5, SE2(0.1, 0, 0)};
  f.tracks[1].report.victim_sensor = {{12.0, f.b0, SE2()}};
  f.tracks[1].report.victim_sensor_settings.range_m = 3.0;  // no FOV nor GEO answered
  mapping::VictimSensorView fallback;
  fallback.range_m = 6.0;
  fallback.fov_rad = 0.7;
  const GraphReport r = f.Report(fallback);
  ASSERT_EQ(r.sweeps.size(), 2u);
  EXPECT_NEAR(r.sweeps[0].view.range_m, 4.0, 1e-12);
  EXPECT_NEAR(r.sweeps[0].view.fov_rad, 0.5, 1e-12);
  EXPECT_NEAR(r.sweeps[0].view.robot_T_sensor.x(), 0.1, 1e-12);
  ASSERT_EQ(r.sweeps[0].world_T_robot.size(), 2u);
  EXPECT_NEAR(r.sweeps[0].world_T_robot[1].x(), 2.0, 1e-12);
  EXPECT_NEAR(r.sweeps[0].world_T_robot[1].theta(), 0.5, 1e-12);
  EXPECT_NEAR(r.sweeps[1].view.range_m, 3.0, 1e-12);
  EXPECT_NEAR(r.sweeps[1].view.fov_rad, 0.7, 1e-12);
  ASSERT_EQ(r.notes.size(), 1u);  // only Bravo's view was completed
  EXPECT_NE(r.notes[0].find("Bravo"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[0].find("0.7000 rad"), std::string::npos) << r.notes[0];
}

// VictSensor parts (no victim id): a body at (3, 1) seen by Alpha from both nodes and by Bravo
// (its node turned a quarter) becomes one victim at the parts' part-balanced centroid, numbered
// after the VictRFID victim 3; a lone part elsewhere is none.
TEST(GraphReport, VictSensorPartsOfBothRobotsClusterIntoOneVictimAtTheBodysMiddle) {
  Fixture f;
  f.See(LandmarkType::kVictim, 3, f.a0, {9.0, 9.0}, 10.0, "Victim3 alive");
  // Head at (3.4, 1), Chest at (3.1, 1), Pelvis at (2.7, 1): the centroid of the three names is
  // (3.0667, 1). Alpha's node a1 is at (2, 0), a0 at the origin; Bravo's b0 at (0, 5) facing +y.
  auto& alpha = f.tracks[0].report.victim_parts;
  alpha.push_back({{10.5, f.a0, SE2()}, "Head", {3.4, 1.0}});
  alpha.push_back({{10.5, f.a0, SE2()}, "Chest", {3.1, 1.0}});
  alpha.push_back({{20.5, f.a1, SE2()}, "Pelvis", {0.7, 1.0}});
  alpha.push_back({{20.5, f.a1, SE2()}, "Head", {1.4, 1.0}});
  // Bravo: robot frame x = world y - 5, robot y = -(world x): the Chest (3.1, 1) is (-4, -3.1).
  f.tracks[1].report.victim_parts.push_back({{12.5, f.b0, SE2()}, "Chest", {-4.0, -3.1}});
  f.tracks[1].report.victim_parts.push_back({{13.0, f.b0, SE2()}, "Foot", {5.0, 5.0}});  // alone
  const GraphReport r = f.Report();
  ASSERT_EQ(r.input.victims.size(), 2u);
  const mapping::VictimEstimate& v = r.input.victims[1];
  EXPECT_EQ(r.input.victims[0].method, "VictRFID");
  EXPECT_EQ(v.method, "VictSensor");
  EXPECT_EQ(v.id, 4);
  EXPECT_TRUE(v.name.empty() && v.status.empty());  // the sensor gives neither
  EXPECT_NEAR(v.world_p.x, (3.4 + 3.1 + 2.7) / 3.0, 1e-9);
  EXPECT_NEAR(v.world_p.y, 1.0, 1e-9);
  ASSERT_EQ(v.sightings.size(), 3u);  // one per report: Alpha at 10.5 and 20.5, Bravo at 12.5
  const auto first = mapping::FirstSighting(v);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->robot, "Alpha");
  EXPECT_NEAR(first->time_s, 10.5, 1e-12);
  for (const auto& s : v.sightings) {
    if (s.robot == "Bravo") {
      EXPECT_NEAR(s.world_p.x, 3.1, 1e-9);
      EXPECT_NEAR(s.world_p.y, 1.0, 1e-9);
    }
  }
  // The same victim as a landmark for landmarks.csv and map.png.
  const auto data = f.graph.Snapshot();
  const auto landmarks = PartsVictimLandmarks(*data, f.tracks);
  ASSERT_EQ(landmarks.size(), 1u);
  EXPECT_EQ(landmarks[0].id, (LandmarkId{LandmarkType::kVictim, 4}));
  EXPECT_NEAR(landmarks[0].world_p.x, v.world_p.x, 1e-12);
  EXPECT_EQ(landmarks[0].observations, 3u);
}

TEST(GraphReport, VictimTextSplitsIntoNameAndStatus) {
  EXPECT_EQ(VictimNameAndStatus("Victim3 alive"),
            std::make_pair(std::string("Victim3"), std::string("alive")));
  EXPECT_EQ(VictimNameAndStatus("Victim3"), std::make_pair(std::string("Victim3"), std::string()));
}

}  // namespace
}  // namespace manifold::station
