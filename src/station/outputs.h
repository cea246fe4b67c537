// The output folder of a replay or a mission (ARCHITECTURE.md, "Files"): the map rendered
// from the graph (map_server PGM + YAML, annotated PNG), trajectories (TUM), the graph (g2o)
// and a summary. Every file is written atomically, so a reader never sees half a file.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "common/result.h"
#include "graph/graph_data.h"
#include "grid/occupancy_grid.h"
#include "io/tum.h"

namespace manifold::station {

struct RobotTrack {
  std::string name;
  std::vector<io::StampedPose> poses;  // one per scan, world frame
};

struct MapOptions {
  grid::GridOptions grid;
  double margin_m = 1.0;
  std::string title;  // footer of map.png
};

// Renders every node's raw scan at the node's pose in `data`.
grid::OccupancyGrid RenderMap(const graph::GraphData& data, const MapOptions& options);

// DIR/map.pgm, map.yaml, map.png (with the tracks drawn) and graph.g2o.
Status WriteMapAndGraph(const std::string& dir, const graph::GraphData& data,
                        const std::vector<RobotTrack>& tracks, const MapOptions& options);

// One TUM file per track: DIR/<relative_path> for a single track or
// DIR/trajectories/<name>.tum each.
Status WriteTrajectory(const std::string& path, const RobotTrack& track);

// A flat `key: value` YAML document, keys in the given order.
std::string FormatSummaryYaml(const std::vector<std::pair<std::string, std::string>>& fields);

}  // namespace manifold::station
