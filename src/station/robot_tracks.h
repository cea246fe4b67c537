// One robot's tracks on the shared graph: a track is the robot from one spawn to the next, and
// its SLAM pipeline (slam::RobotSlam) is fed with the decoded stream (stream_decoder.h); the
// robot's landmark sightings are stored on the node it is at (ARCHITECTURE.md: "tags/victims ->
// landmark observations"). A robot spawned again starts a new track in a new component. Used the
// same way by the live station (one per SLAM thread) and by the replay, so both build the same
// graph from the same lines. Single-threaded; the Graph is shared and thread-safe.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "graph/graph.h"
#include "slam/robot_slam.h"
#include "station/stream_decoder.h"

namespace manifold::station {

struct MappingStats {
  slam::SlamStats slam;     // summed over the robot's tracks
  std::size_t tracks = 0;   // respawns + 1 once scanning
  std::size_t sightings = 0, sightings_dropped = 0;  // dropped: no node yet
  double distance_m = 0.0;  // travelled, from consecutive estimates
};

class RobotTracks {
 public:
  RobotTracks(RobotId robot, std::string name, graph::Graph* graph,
              const slam::SlamOptions& options);

  slam::ScanEvent OnScan(const ScanInput& scan);
  void OnSighting(const SightingInput& sighting);

  RobotId robot() const { return robot_; }
  const std::string& name() const { return name_; }
  bool started() const { return slam_ != nullptr; }
  // The graph's poses were refitted: the SLAM continues from its node's new pose.
  void Resync(const graph::GraphData& refitted) {
    if (slam_) slam_->Resync(refitted);
  }
  // The current estimate (world frame); identity before the first scan.
  geometry::SE2 world_T_robot() const;
  const std::shared_ptr<const scan::LaserScan>& last_scan() const { return last_scan_; }
  MappingStats stats() const;
  // The pose entry of the last scan (nullptr before the first).
  const slam::TrajectoryEntry* last_entry() const;
  // Every scan's pose relative to its node (all tracks, in order).
  std::vector<slam::TrajectoryEntry> TrajectoryEntries() const;

 private:
  RobotId robot_;
  std::string name_;
  graph::Graph* graph_;
  slam::SlamOptions options_;
  std::unique_ptr<slam::RobotSlam> slam_;
  std::vector<std::unique_ptr<slam::RobotSlam>> finished_;  // earlier tracks
  std::shared_ptr<const scan::LaserScan> last_scan_;
  std::optional<geometry::SE2> last_pose_;
  MappingStats stats_;
};

}  // namespace manifold::station
