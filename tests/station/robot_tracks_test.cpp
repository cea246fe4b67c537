// A robot's tracks place each reading at the pose of its own time (issue 14: a victim seen
// between two scans was put at the last scan's pose, 0.66 m off while the robot turned), keep
// the victim-sensor and tag-release poses for the report, and drop what has no scan near it.
#include "station/robot_tracks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "station/outputs.h"
#include "support/synthetic_world.h"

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

}  // namespace
}  // namespace manifold::station
