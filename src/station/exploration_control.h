// The control step of a live mission: the exploration's map is brought up to date from a graph
// snapshot (live_map.h), the team's frontier exploration planned on it (exploration/explorer.h),
// and one wheel command given to every robot that is connected and scanning. Pure apart from
// timing its own work; the mission sends the commands.
#pragma once

#include <optional>
#include <vector>

#include "common/ids.h"
#include "exploration/explorer.h"
#include "geometry/se2.h"
#include "graph/graph_data.h"
#include "grid/occupancy_grid.h"
#include "scan/laser_scan.h"
#include "station/live_map.h"

namespace manifold::station {

// One robot as the planner sees it now.
struct ExploringRobot {
  RobotId id;
  // The SLAM's estimate; before the first one, where the robot was spawned.
  std::optional<geometry::SE2> world_T_robot;
  geometry::SE2 world_T_spawn;
  // Its latest scan when it is connected and live; null gets no command.
  const scan::LaserScan* live_scan = nullptr;
};

struct DriveCommand {
  std::size_t robot = 0;  // index into the robots of Step()
  exploration::RobotCommand command;
};

class ExplorationControl {
 public:
  ExplorationControl(std::size_t robots, const exploration::ExplorerOptions& options,
                     const grid::GridOptions& live_map);

  // One step at sim time sim_t_s: map update (teammates at their estimates masked out of new
  // nodes' scans), planning, and a command for each robot with a live scan.
  std::vector<DriveCommand> Step(const graph::GraphData& snapshot,
                                 const std::vector<ExploringRobot>& robots, double sim_t_s);
  // Brings the map up to date without planning (before the final outputs).
  void UpdateMap(const graph::GraphData& snapshot) { live_map_.Update(snapshot, {}); }

  const LiveMap& live_map() const { return live_map_; }
  const exploration::ExplorationPlanner& planner() const { return planner_; }
  double live_map_time_s() const { return live_map_s_; }  // wall time spent, in total
  double planner_time_s() const { return planner_s_; }

 private:
  LiveMap live_map_;
  exploration::ExplorationPlanner planner_;
  double live_map_s_ = 0.0, planner_s_ = 0.0;
};

// Free area of a grid, m².
double FreeAreaM2(const grid::OccupancyGrid& grid);

}  // namespace manifold::station
