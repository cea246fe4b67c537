// What a live mission says about itself: the status lines printed while it runs (one for the
// mission, one per robot: connection, state, nodes, distance, queue, SLAM lag, last scan age),
// the summary.yaml written with every set of outputs, and the summary returned at the end.
// Pure formatting of values the control loop gathered.
#pragma once

#include <string>
#include <vector>

#include "graph/graph_data.h"
#include "slam/loop_closure.h"
#include "station/live_robot.h"
#include "station/mission.h"

namespace manifold::station {

struct RobotReport {
  std::string name;
  std::string state;  // the planner's state, "stalled" or "lost"
  LiveRobotStatus status;
  std::size_t stalls = 0;  // times the watchdog stopped it
};

struct MissionProgress {
  std::string server;           // "host:port"
  double sim_elapsed_s = 0.0;   // since the first sensor reading
  double wall_elapsed_s = 0.0;
  double session_clock_s = 0.0;  // the recorder's clock now (scan ages are on it)
  std::size_t frontiers = 0;
  double free_area_m2 = 0.0;    // of the exploration's map
  double max_lag_s = 0.0;
  std::size_t session_records = 0;
  // Where the control thread's time went (wall seconds), and the SLAM threads' in total.
  double slam_threads_s = 0.0, live_map_s = 0.0, planner_s = 0.0, autosaves_s = 0.0;
  // Online loop closing (online_closer.h): passes applied, the closures they added, the wall
  // time of their searches (off the SLAM threads) and the longest the SLAM threads were parked.
  std::size_t online_closings = 0, online_closure_links = 0;
  double online_closing_s = 0.0, max_slam_parked_s = 0.0;
};

// The mission's line, then one per robot.
std::vector<std::string> StatusLines(const MissionProgress& progress, std::size_t nodes,
                                     const std::vector<RobotReport>& robots);

// summary.yaml without the loop-closing figures (the outputs add those).
std::string SummaryYaml(const std::string& stop_reason, const MissionProgress& progress,
                        const graph::GraphData& data, const std::vector<RobotReport>& robots);

// The loop-closing lines of summary.yaml.
std::string LoopClosureYaml(const slam::LoopClosureReport& loops, std::size_t components_after);

// The summary RunMission returns.
MissionSummary MakeMissionSummary(const std::string& stop_reason, const MissionProgress& progress,
                                  const graph::GraphData& data,
                                  const slam::LoopClosureReport& loops, std::size_t autosaves,
                                  const std::vector<RobotReport>& robots);

}  // namespace manifold::station
