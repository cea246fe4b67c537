// A robot's tracks place each reading at the pose of its own time (issue 14: a victim seen
// between two scans was put at the last scan's pose, 0.66 m off while the robot turned), keep
// the victim-sensor and tag-release poses for the report, and drop what has no scan near it.
#include "station/robot_tracks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "station/outputs.h"
#include "support/synthetic_world.h"
#include "teammate_scene.h"

namespace manifold::station {
namespace {

using geometry::Point2;
using geometry::SE2;
namespace synth = manifold::testing;

// Turning on the spot at 0.6 rad/s in the room with boxes, a scan every 0.2 s.
SE2 TruePose(double t) { return SE2(0.5, 0.2, 0.6 * t); }

ScanInput ScanAt(double t) {
  synth::LaserSpec spec;
  spec.range_sigma_m = 0.0;
  auto scan =
      std::make_shared<scan::LaserScan>(synth::Cast(synth::RoomWithBoxes(), TruePose(t), spec, 3));
  scan->timestamp_s = t;
  return ScanInput{"R", scan, TruePose(t), TruePose(0.0), false};
}

slam::SlamOptions Options() {
  slam::SlamOptions o;
  o.motion_prior = slam::MotionPrior::kOdometry;
  return o;
}

// The victim at `world_p`, as a robot at its true pose at t sees it.
SightingInput Sighting(double t, Point2 world_p) {
  return {"R", LandmarkId{LandmarkType::kVictim, 1}, TruePose(t).Inverse() * world_p, t,
          "Victim1 alive"};
}

TEST(RobotTracks, ASightingBetweenScansIsPlacedAtThePoseOfItsTime) {
  graph::Graph graph;
  RobotTracks tracks(RobotId{0}, "R", &graph, Options());
  const Point2 victim{3.2, 1.9};  // about 3 m away
  for (int i = 0; i < 20; ++i) {
    const double t = 0.2 * i;
    tracks.OnInput(ScanAt(t));
    // Seen 0.1 s after this scan, and decoded before the next scan (as the decoder releases a
    // scan only with its odometry): the robot has turned 0.06 rad since the last scan.
    if (i >= 2 && i < 18) tracks.OnInput(Sighting(t + 0.1, victim));
  }
  tracks.FinishTrack();
  const auto landmarks = EstimateLandmarks(*graph.Snapshot());
  ASSERT_EQ(landmarks.size(), 1u);
  EXPECT_EQ(landmarks[0].observations, 16u);
  // At the last scan's pose each sighting would be 3 m * 0.06 rad = 0.18 m off, all to one side.
  EXPECT_LT((landmarks[0].world_p - victim).Norm(), 0.03);
  for (const auto* o : graph.Snapshot()->ObservationsOf(landmarks[0].id)) {
    const Point2 p = graph.Snapshot()->FindNode(o->node)->world_T_node * o->node_p_landmark;
    EXPECT_LT((p - victim).Norm(), 0.05) << o->timestamp_s;
  }
  EXPECT_EQ(tracks.stats().sightings, 16u);
  EXPECT_EQ(tracks.stats().sightings_dropped, 0u);
}

TEST(RobotTracks, VictimSensorReportsAndTagReleasesKeepTheirPosesAndTheSensorsView) {
  graph::Graph graph;
  RobotTracks tracks(RobotId{0}, "R", &graph, Options());
  VictimSensorSettings view;
  view.range_m = 5.0;
  tracks.OnInput(VictimSensorInput{"R", 0.0, view, {}});  // before any scan: nowhere to put it
  tracks.OnInput(ScanAt(0.0));
  tracks.OnInput(ScanAt(0.2));
  tracks.OnInput(VictimSensorInput{"R", 0.3, {}, {}});  // waits for the scan of 0.4
  view.fov_rad = 0.5;
  tracks.OnInput(TagReleaseInput{"R", 0.1});  // between the two scans: placed now
  tracks.OnInput(VictimSensorInput{"R", 0.5, view, {}});
  EXPECT_EQ(tracks.report_poses().victim_sensor.size(), 0u);
  EXPECT_EQ(tracks.report_poses().tag_releases.size(), 0u);  // behind the waiting report
  tracks.OnInput(ScanAt(0.4));
  ASSERT_EQ(tracks.report_poses().victim_sensor.size(), 1u);
  ASSERT_EQ(tracks.report_poses().tag_releases.size(), 1u);
  tracks.FinishTrack();  // 0.5 is within kMaxWaitS of the last scan
  const ReportPoses& r = tracks.report_poses();
  ASSERT_EQ(r.victim_sensor.size(), 2u);
  EXPECT_NEAR(r.victim_sensor[0].timestamp_s, 0.3, 1e-12);
  EXPECT_NEAR(r.tag_releases[0].timestamp_s, 0.1, 1e-12);
  const auto data = graph.Snapshot();
  const SE2 at =
      data->FindNode(r.victim_sensor[0].node)->world_T_node * r.victim_sensor[0].node_T_robot;
  EXPECT_NEAR(at.theta(), TruePose(0.3).theta(), 0.01);
  // The view: each field as last reported.
  ASSERT_TRUE(r.victim_sensor_settings.range_m && r.victim_sensor_settings.fov_rad);
  EXPECT_NEAR(*r.victim_sensor_settings.range_m, 5.0, 1e-12);
  EXPECT_NEAR(*r.victim_sensor_settings.fov_rad, 0.5, 1e-12);
}

TEST(RobotTracks, AReadingLongAfterTheTracksLastScanIsDropped) {
  graph::Graph graph;
  RobotTracks tracks(RobotId{0}, "R", &graph, Options());
  tracks.OnInput(Sighting(0.0, {1.0, 1.0}));  // no scan yet
  tracks.OnInput(ScanAt(0.0));
  tracks.OnInput(Sighting(0.0 + RobotTracks::kMaxWaitS + 0.5, {1.0, 1.0}));
  tracks.FinishTrack();
  EXPECT_EQ(tracks.stats().sightings, 2u);
  EXPECT_EQ(tracks.stats().sightings_dropped, 2u);
  EXPECT_EQ(graph.Snapshot()->observations().size(), 0u);
}

// Issue 13: a restarted server reuses RFID IDs (ours counted dropped tags from 10000 in every
// run). One track of 20 scans, stamped from t0 (the server's clock), seeing `tags` (ID, world
// position) after each scan; a new track when `new_track`.
void TrackSeeing(RobotTracks& tracks, double t0, bool new_track,
                 const std::vector<std::pair<std::int64_t, Point2>>& tags) {
  for (int i = 0; i < 20; ++i) {
    const double t = 0.2 * i;
    ScanInput scan = ScanAt(t);
    std::const_pointer_cast<scan::LaserScan>(scan.scan)->timestamp_s = t0 + t;
    scan.new_track = new_track && i == 0;
    tracks.OnInput(scan);
    for (const auto& [id, world_p] : tags) {
      tracks.OnInput(SightingInput{"R", LandmarkId{LandmarkType::kRfid, id},
                                   TruePose(t).Inverse() * world_p, t0 + t, ""});
    }
  }
}

std::vector<LandmarkEstimate> TagsWithId(const std::vector<LandmarkEstimate>& all,
                                         std::int64_t id) {
  std::vector<LandmarkEstimate> out;
  for (const auto& l : all) {
    if (l.id == LandmarkId{LandmarkType::kRfid, id}) out.push_back(l);
  }
  return out;
}

TEST(RobotTracks, ATagIdSeenAgainAfterAServerRestartElsewhereIsAnotherTag) {
  graph::Graph graph;
  RobotTracks tracks(RobotId{0}, "R", &graph, Options());
  const Point2 dropped_before{3.2, 1.9}, dropped_after{0.5, -1.0};  // 3.9 m apart
  const Point2 world_tag{2.0, -1.5};  // the world's own tag 4, in both runs
  TrackSeeing(tracks, 300.0, false, {{10000, dropped_before}, {4, world_tag}});
  // The restarted server: a new session, its clock from 5 s, its first dropped tag 10000 again.
  TrackSeeing(tracks, 5.0, true, {{10000, dropped_after}, {4, world_tag}});
  tracks.FinishTrack();
  EXPECT_EQ(tracks.run(), 1);
  const auto data = graph.Snapshot();
  // No vertex of the graph ties the two runs through tag 10000.
  EXPECT_EQ(data->ObservationsOf({LandmarkType::kRfid, 10000}).size(), 20u);
  const auto landmarks = EstimateLandmarks(*data);
  const auto tag = TagsWithId(landmarks, 10000);
  ASSERT_EQ(tag.size(), 2u);
  EXPECT_EQ(tag[0].run, 0);
  EXPECT_EQ(tag[1].run, 1);
  EXPECT_LT((tag[0].world_p - dropped_before).Norm(), 0.05);
  EXPECT_LT((tag[1].world_p - dropped_after).Norm(), 0.05);
  EXPECT_EQ(tag[0].observations, 20u);
  // The world's tag, where both runs saw it, is one landmark of both runs' sightings.
  const auto world = TagsWithId(landmarks, 4);
  ASSERT_EQ(world.size(), 1u);
  EXPECT_EQ(world[0].observations, 40u);
  EXPECT_LT((world[0].world_p - world_tag).Norm(), 0.05);
  // landmarks.csv lists tag 10000 twice, with the server's ID.
  const std::string csv = LandmarksCsv(landmarks);
  const auto first = csv.find("rfid,10000,");
  ASSERT_NE(first, std::string::npos) << csv;
  EXPECT_NE(csv.find("rfid,10000,", first + 1), std::string::npos) << csv;
}

TEST(RobotTracks, ARespawnOnTheSameServerClockKeepsOneTagPerId) {
  // The clock goes on (a respawn, or a reconnection to the same server): one run, one tag per ID
  // wherever it was seen, as before issue 13.
  graph::Graph graph;
  RobotTracks tracks(RobotId{0}, "R", &graph, Options());
  TrackSeeing(tracks, 300.0, false, {{10000, {3.2, 1.9}}});
  TrackSeeing(tracks, 305.0, true, {{10000, {0.5, -1.0}}});
  tracks.FinishTrack();
  EXPECT_EQ(tracks.run(), 0);
  const auto tag = TagsWithId(EstimateLandmarks(*graph.Snapshot()), 10000);
  ASSERT_EQ(tag.size(), 1u);
  EXPECT_EQ(tag[0].observations, 40u);
}

// Teammates are the only things that move in a scan. At a crowded start a still robot saw the
// robots in front of it drive off along a corridor, and its match went with them (a live
// maps/large run had Robot3 0.87 m off within 5 s). Here robot A stands still in a 3 m wide
// corridor, facing along it, with robot B (a 0.5 m box) 1 m ahead; B drives off at 0.5 m/s.
// B is all that A sees along the corridor. With a team board each track takes the other robot
// out of its scans; without one A is dragged. (The live settings' filter of narrow blobs is
// off here: the mask alone keeps A still.)
TEST(RobotTracks, ATeammateDrivingOffDoesNotDragAStillRobotWithATeamBoard) {
  const SE2 a_pose(0.0, -0.5, 0.0);
  auto b_pose = [](double t) { return SE2(1.0 + 0.5 * t, -0.5, 0.0); };
  auto scan_of = [&](const std::string& robot, const SE2& pose, const SE2& other, double t,
                     std::uint64_t seed) {
    const SE2 start = robot == "A" ? a_pose : b_pose(0.0);
    return ScanInput{robot, synth::ScanBesideTeammate(pose, other, t, seed), pose, start, false};
  };
  auto run = [&](TeamBoard* team) {
    graph::Graph graph;
    slam::SlamOptions o = Options();
    o.degenerate_keeps_prediction = true;  // as live: along the empty corridor, the odometry
    RobotTracks a(RobotId{0}, "A", &graph, o, team);
    RobotTracks b(RobotId{1}, "B", &graph, o, team);
    double worst = 0.0;
    for (int i = 0; i <= 40; ++i) {  // 8 s: B ends 5 m ahead
      const double t = 0.2 * i;
      b.OnInput(scan_of("B", b_pose(t), a_pose, t, 2 * i));
      a.OnInput(scan_of("A", a_pose, b_pose(t), t, 2 * i + 1));  // exact odometry: still
      worst = std::max(worst, (a.world_T_robot().translation() - a_pose.translation()).Norm());
    }
    return worst;
  };
  TeamBoard team;
  const double with_board = run(&team);
  const double without = run(nullptr);
  std::printf("still robot's worst error: %.3f m with the team board, %.3f m without\n", with_board,
              without);
  EXPECT_LT(with_board, 0.02);
  EXPECT_GT(without, 0.1);  // the failure the board fixes, shown on the same input
}

}  // namespace
}  // namespace manifold::station
