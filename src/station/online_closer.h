// Online loop closing during a live mission (issue 12: "close loops online during live missions
// ... so the robots' own estimates and the exploration map benefit"). Every `period` new nodes
// of the whole graph (config::OnlinePeriodNodes, the replay's period too) the control thread
// starts a pass on a thread of its own: it snapshots the graph and runs slam::CloseLoops on the
// snapshot while the SLAM threads go on; then it parks every robot's SLAM thread between two
// inputs (LiveRobot::ParkSlam, locked in robot-id order), adds the closures and writes the
// refitted poses (slam/online_refit.h: nodes added meanwhile move with their robot's
// correction), lets every SLAM go on from its node's new pose (LiveRobot::ResyncSlam), and
// unparks them. The SLAM threads wait only for the apply (links and poses), never for the search.
// Threads: MaybeStart, Join and stats from the control thread; the pass on its own.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "common/ids.h"
#include "config/slam_config.h"
#include "graph/graph.h"
#include "station/live_robot.h"

namespace manifold::station {

struct OnlineClosingStats {
  std::size_t passes = 0;  // applied
  std::size_t links = 0;   // closures added by them
  std::size_t failed = 0;  // passes that returned an error (logged)
  double search_s = 0.0;   // wall time of the searches and refits (off the SLAM threads)
  double parked_s = 0.0, max_parked_s = 0.0;  // wall time the SLAM threads were parked
};

class OnlineCloser {
 public:
  // `robots` is the mission's list, fixed while passes may run.
  OnlineCloser(graph::Graph* graph, const std::vector<std::unique_ptr<LiveRobot>>* robots,
               const config::SlamConfig& config);
  ~OnlineCloser();  // Join()
  OnlineCloser(const OnlineCloser&) = delete;
  OnlineCloser& operator=(const OnlineCloser&) = delete;

  // Starts a pass when the graph holds `period` nodes more than when the last one started and
  // none runs; true when one started. Never with a period of 0.
  bool MaybeStart();
  // Waits for the pass running, if any.
  void Join();
  OnlineClosingStats stats() const;
  int period() const { return period_; }

 private:
  void Pass(std::shared_ptr<const graph::GraphData> before);
  // Parks every SLAM, applies the pass, resyncs every SLAM; the parked wall time.
  Result<std::size_t> Apply(const graph::GraphData& before, const slam::LoopClosureResult& closed);

  graph::Graph* graph_;
  const std::vector<std::unique_ptr<LiveRobot>>* robots_;
  config::SlamConfig config_;
  int period_;
  std::size_t nodes_at_last_start_ = 0;
  std::map<RobotId, std::uint32_t> first_b_;  // the pass thread's (one at a time)
  std::thread thread_;
  std::atomic<bool> busy_{false};
  mutable std::mutex stats_mu_;
  OnlineClosingStats stats_;  // guarded by stats_mu_
};

}  // namespace manifold::station
