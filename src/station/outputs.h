// The output folder of a replay or a mission (ARCHITECTURE.md, "Files"): the map rendered
// from the graph (map_server PGM + YAML, annotated PNG), trajectories (TUM), the graph (g2o),
// the landmarks (CSV) and a summary. Every file is written atomically, so a reader never sees
// half a file.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/result.h"
#include "graph/graph_data.h"
#include "grid/occupancy_grid.h"
#include "config/slam_config.h"
#include "io/tum.h"
#include "slam/loop_closure.h"
#include "slam/robot_slam.h"
#include "station/robot_tracks.h"

namespace manifold::station {

struct RobotTrajectory {
  std::string name;
  std::vector<io::StampedPose> poses;  // one per scan, world frame
  // The robot's graph id; when set, its body is masked out of its teammates' scans in the map
  // (team_mask.h).
  std::optional<RobotId> robot = std::nullopt;
};

// A landmark's current estimate: the mean of its sightings, each placed at its node's current
// pose. Every refit moves it (the sightings are point constraints of the optimisation, so the
// landmark is a vertex of the graph: optimization/pose_graph_optimizer.h); given the poses, the
// mean is that vertex's optimum.
struct LandmarkEstimate {
  LandmarkId id;
  geometry::Point2 world_p;
  std::size_t observations = 0;
  double spread_m = 0.0;  // RMS distance of the sightings from world_p
  std::string info;       // of the latest observation (victim name and status)
  // The server run it was first seen in (landmark_runs.h): 0 unless the server was restarted.
  // One tag ID may be two landmarks, seen in two runs at different places.
  int run = 0;
};
// Every landmark of `data`, ordered by (type, id, run); the id is the server's.
std::vector<LandmarkEstimate> EstimateLandmarks(const graph::GraphData& data);
// landmarks.csv text: header `type,id,x,y,sightings,spread_m` (type rfid|victim, metres, world
// frame).
std::string LandmarksCsv(const std::vector<LandmarkEstimate>& landmarks);

// One robot's scan poses relative to nodes (slam::RobotSlam's trajectory), so that a refit
// graph moves them, and its victim-sensor and tag-release poses for the judges' report.
struct AnchoredTrajectory {
  std::string name;
  RobotId robot;
  std::vector<slam::TrajectoryEntry> entries;
  ReportPoses report = {};
};

// The loop-closing options of `config` (its loop_closure section with the SLAM's matcher);
// shares_world_frame: every track starts at a known world pose (ScanSource::SharesWorldFrame).
slam::LoopClosureOptions LoopClosureOptionsOf(const config::SlamConfig& config, bool shares_world_frame);
// The options of an online closing pass (online_closer.h, the replay's passes).
slam::LoopClosureOptions OnlineLoopClosureOptionsOf(const config::SlamConfig& config,
                                                    bool shares_world_frame);

// The graph the outputs are written from: the snapshot, refitted by loop closing when the
// config enables it, and every robot's track at its nodes' poses there. With shares_world_frame
// (a mission: every track begins at a server start pose) all components share the world frame
// and nearby nodes of different components may be linked; otherwise (a CARMEN log, whose lost
// tracks restart in frames of their own) proximity closures stay within a component.
struct OutputGraph {
  std::shared_ptr<const graph::GraphData> graph;
  std::vector<RobotTrajectory> tracks;  // robots without a pose are left out
  slam::LoopClosureReport loops;
  std::vector<graph::Link> closures;  // the links loop closing added to the snapshot
};
Result<OutputGraph> MakeOutputGraph(const std::shared_ptr<const graph::GraphData>& snapshot,
                            const std::vector<AnchoredTrajectory>& tracks, const config::SlamConfig& config,
                            bool shares_world_frame);

struct MapOptions {
  grid::GridOptions grid;
  double margin_m = 1.0;
  std::string title;  // footer of map.png
  // A map larger than this is rendered at a coarser resolution (grid.resolution_m doubled until
  // it fits), so a long log's map stays bounded in pixels and memory.
  double max_cells = 50e6;
};

// Renders every node's raw scan at the node's pose in `data`, with the teammates in `tracks`
// (those with a robot id) masked out of each scan.
grid::OccupancyGrid RenderMap(const graph::GraphData& data, const MapOptions& options,
                              const std::vector<RobotTrajectory>& tracks = {});

// DIR/map.pgm, map.yaml, map.png (with the tracks and landmarks drawn), graph.g2o and
// landmarks.csv. Returns the map's resolution (coarser than options.grid's when it had to be).
Result<double> WriteMapAndGraph(const std::string& dir, const graph::GraphData& data,
                        const std::vector<RobotTrajectory>& tracks, const MapOptions& options);
// The same with the map already rendered (RenderMap), e.g. shared with the report; returns
// grid's resolution. `more_landmarks` (the victims of VictSensor parts, which are no graph
// landmarks: graph_report.h) are drawn and listed after the graph's.
Result<double> WriteMapAndGraph(const std::string& dir, const grid::OccupancyGrid& grid,
                                const graph::GraphData& data,
                                const std::vector<RobotTrajectory>& tracks,
                                const std::string& title,
                                const std::vector<LandmarkEstimate>& more_landmarks = {});

// The tracks as DIR/trajectories/<name>.tum, or DIR/trajectory.tum for a single unnamed log.
Status WriteTrajectories(const std::string& dir, const std::vector<RobotTrajectory>& tracks,
                         bool single_file);

// One TUM file.
Status WriteTrajectory(const std::string& path, const RobotTrajectory& track);

}  // namespace manifold::station
