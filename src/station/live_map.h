// The map the exploration plans on during a mission: an occupancy grid kept up to date from
// graph snapshots by inserting only the nodes not inserted yet (the paper: "only new nodes and
// links need sharing"); when a node it holds has moved (an optimisation refit) it renders again
// from scratch. Coarser than the exported map (default 0.1 m), growable up to its max_cells (a
// node beyond is left out and counted). Pure, single-threaded.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"
#include "graph/graph_data.h"
#include "grid/occupancy_grid.h"
#include "scan/laser_scan.h"

namespace manifold::station {

class LiveMap {
 public:
  explicit LiveMap(const grid::GridOptions& options);

  // Brings the grid up to date with `data`; returns true when anything changed. A new node's
  // scan is inserted with the teammates at `robots_now` (their latest estimates, taken as
  // where they were when the node was made) masked out (team_mask.h).
  bool Update(const graph::GraphData& data,
              const std::vector<std::pair<RobotId, geometry::Point2>>& robots_now = {});

  const grid::OccupancyGrid& grid() const { return grid_; }
  std::size_t nodes_inserted() const { return inserted_.size(); }
  std::size_t full_renders() const { return full_renders_; }
  // Scans the grid refused (it would have grown beyond options.max_cells), and why.
  std::size_t scans_refused() const { return scans_refused_; }
  const std::string& last_error() const { return last_error_; }

 private:
  void Insert(const scan::LaserScan& scan, const geometry::SE2& world_T_robot);
  grid::GridOptions options_;
  grid::OccupancyGrid grid_;
  struct Inserted {
    geometry::SE2 pose;                          // the pose it was inserted at
    std::shared_ptr<const scan::LaserScan> scan;  // as inserted (teammates masked)
  };
  std::unordered_map<NodeId, Inserted> inserted_;
  std::uint64_t version_ = 0;
  bool any_ = false;
  std::size_t full_renders_ = 0;
  std::size_t scans_refused_ = 0;
  std::string last_error_;
};

}  // namespace manifold::station
