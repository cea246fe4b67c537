#include "station/exploration_control.h"

#include <chrono>

namespace manifold::station {

namespace {

double SecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

ExplorationControl::ExplorationControl(std::size_t robots,
                                       const exploration::ExplorerOptions& options,
                                       const grid::GridOptions& live_map)
    : live_map_(live_map), planner_(robots, options) {}

std::vector<DriveCommand> ExplorationControl::Step(const graph::GraphData& snapshot,
                                                   const std::vector<ExploringRobot>& robots,
                                                   double sim_t_s) {
  std::vector<std::pair<RobotId, geometry::Point2>> robots_now;
  for (const ExploringRobot& r : robots) {
    if (r.world_T_robot) robots_now.push_back({r.id, r.world_T_robot->translation()});
  }
  const auto t_map = std::chrono::steady_clock::now();
  live_map_.Update(snapshot, robots_now);
  live_map_s_ += SecondsSince(t_map);
  std::vector<geometry::SE2> poses;
  std::vector<const scan::LaserScan*> scans;
  for (const ExploringRobot& r : robots) {
    poses.push_back(r.world_T_robot.value_or(r.world_T_spawn));
    scans.push_back(r.live_scan);
  }
  const auto t_plan = std::chrono::steady_clock::now();
  const auto commands = planner_.Update(live_map_.grid(), poses, scans, sim_t_s);
  planner_s_ += SecondsSince(t_plan);
  std::vector<DriveCommand> out;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (scans[i] != nullptr) out.push_back({i, commands[i]});  // no scan yet: no command
  }
  return out;
}

double FreeAreaM2(const grid::OccupancyGrid& grid) {
  std::size_t free = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.State({x, y}) == grid::CellState::kFree) ++free;
    }
  }
  return static_cast<double>(free) * grid.resolution_m() * grid.resolution_m();
}

}  // namespace manifold::station
