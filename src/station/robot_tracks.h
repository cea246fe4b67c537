// One robot's tracks on the shared graph: a track is the robot from one spawn to the next, and
// its SLAM pipeline (slam::RobotSlam) is fed with the decoded stream (stream_decoder.h); the
// robot's landmark sightings are stored relative to a node at the robot's pose at the sighting's
// own time (ARCHITECTURE.md: "tags/victims -> landmark observations"; recent_poses.h), and so
// are the poses at which its victim sensor reported and at which it released tags, for the
// judges' report. A reading later than the last processed scan waits for the next scan (or
// for the track's end). A robot spawned again starts a new track in a new component. Used the
// same way by the live station (one per SLAM thread) and by the replay, so both build the same
// graph from the same lines. A track on a clock that went back (a restarted server) begins a new
// server run, and the run's RFID tags are landmarks of their own (landmark_runs.h).
// Single-threaded; the Graph is shared and thread-safe.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "common/ids.h"
#include "graph/graph.h"
#include "slam/robot_slam.h"
#include "station/recent_poses.h"
#include "station/stream_decoder.h"
#include "station/team_board.h"
#include "station/team_mask_log.h"

namespace manifold::station {

// A VictSensor part (stream_decoder.h) at the robot's pose of its report, relative to a node.
struct VictimPartEntry {
  slam::TrajectoryEntry at;  // stamped with the report's time
  std::string part_name;
  geometry::Point2 robot_p_part;
};

// What the judges' report needs of a robot besides its trajectory: the poses at which its
// victim sensor reported (with victims or without: the cleared area), the VictSensor parts it
// saw, and the poses at which it released a tag, relative to nodes like its trajectory, and its
// victim sensor's view as the server gave it (each field as last answered).
struct ReportPoses {
  std::vector<slam::TrajectoryEntry> victim_sensor;
  std::vector<VictimPartEntry> victim_parts;
  std::vector<slam::TrajectoryEntry> tag_releases;
  VictimSensorSettings victim_sensor_settings;
};

struct MappingStats {
  slam::SlamStats slam;                              // summed over the robot's tracks
  std::size_t tracks = 0;                            // respawns + 1 once scanning
  std::size_t sightings = 0, sightings_dropped = 0;  // dropped: no scan of the track near
  double distance_m = 0.0;                           // travelled, from consecutive estimates
};

class RobotTracks {
 public:
  // With a team board (team_board.h), each scan is matched with the beams on the other robots'
  // latest positions taken out (team_mask.h), and the robot's own position is published there.
  RobotTracks(RobotId robot, std::string name, graph::Graph* graph,
              const slam::SlamOptions& options, TeamBoard* team = nullptr);

  // Live: `recorded` gets the teammate positions each scan is masked with (when there are
  // any), for the session log (team_mask_log.h).
  void RecordMasksWith(
      std::function<void(double time_s, const std::vector<geometry::Point2>&)> recorded) {
    mask_sink_ = std::move(recorded);
  }
  // Replay: mask each scan with the positions the live mission recorded for it, not with the
  // team board's (which the log's order fills differently from the live threads).
  void UseRecordedMasks(RecordedTeamMasks* masks) { recorded_masks_ = masks; }

  slam::ScanEvent OnScan(const ScanInput& scan);
  void OnSighting(const SightingInput& sighting);
  void OnVictimSensor(const VictimSensorInput& report);
  void OnTagRelease(const TagReleaseInput& release);
  // Any decoded input; the scan's event for a scan.
  std::optional<slam::ScanEvent> OnInput(const StreamInput& input);
  // No more scans of this track: the readings still waiting for one take the last scan's pose
  // when they are within kMaxWaitS of it, and are dropped otherwise.
  void FinishTrack();
  static constexpr double kMaxWaitS = 1.0;
  // A new track whose first scan is this much earlier than the last scan of the one before
  // starts a new server run: its RFID tags are other landmarks (landmark_runs.h).
  static constexpr double kRunClockBackS = 1.0;
  // A teammate's position older (or newer) than this, from the scan's time, is not masked: at
  // 1 m/s it may have moved more than the mask's margin around the robot (team_mask.h).
  static constexpr double kTeamMaxDtS = 0.25;
  int run() const { return run_; }  // server runs seen before the current one

  RobotId robot() const { return robot_; }
  const std::string& name() const { return name_; }
  bool started() const { return slam_ != nullptr; }
  // The graph's poses were refitted: the SLAM continues from its node's new pose.
  void Resync(const graph::GraphData& refitted) {
    if (slam_) slam_->Resync(refitted);
    recent_.Resync(refitted);
  }
  // The current estimate (world frame); identity before the first scan.
  geometry::SE2 world_T_robot() const;
  const std::shared_ptr<const scan::LaserScan>& last_scan() const { return last_scan_; }
  MappingStats stats() const;
  // The pose entry of the last scan (nullptr before the first).
  const slam::TrajectoryEntry* last_entry() const;
  // Every scan's pose relative to its node (all tracks, in order).
  std::vector<slam::TrajectoryEntry> TrajectoryEntries() const;
  const ReportPoses& report_poses() const { return report_; }

 private:
  using Reading = std::variant<SightingInput, VictimSensorInput, TagReleaseInput>;
  static double TimeOf(const Reading& r);
  // Places the reading at the pose of its time, or keeps it for the next scan.
  void Place(const Reading& reading);
  void Anchor(const Reading& reading, const slam::TrajectoryEntry& at);
  void Drop(const Reading& reading);

  RobotId robot_;
  std::string name_;
  graph::Graph* graph_;
  slam::SlamOptions options_;
  TeamBoard* team_;
  std::function<void(double, const std::vector<geometry::Point2>&)> mask_sink_;
  RecordedTeamMasks* recorded_masks_ = nullptr;
  std::unique_ptr<slam::RobotSlam> slam_;
  std::vector<std::unique_ptr<slam::RobotSlam>> finished_;  // earlier tracks
  std::shared_ptr<const scan::LaserScan> last_scan_;
  std::optional<geometry::SE2> last_odom_;  // odometry at last_scan_, when it had one
  std::optional<geometry::SE2> last_pose_;
  RecentPoses recent_;            // of the current track
  std::vector<Reading> waiting_;  // later than the last scan, in arrival order
  ReportPoses report_;
  MappingStats stats_;
  int run_ = 0;
};

}  // namespace manifold::station
