// A mission's outputs (outputs.h) and the judges' report in DIR/report/ (graph_report.h,
// report_export.h), written from a snapshot: at the end, and every autosave period while it
// runs, on a thread of their own so that neither the control loop nor a SLAM thread waits for
// loop closing and file writing; every file atomically, so a crash or a late operator still
// leaves a complete report. An autosave that finds the last one still writing is skipped.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/result.h"
#include "config/slam_config.h"
#include "graph/graph_data.h"
#include "slam/loop_closure.h"
#include "station/health.h"
#include "station/outputs.h"
#include "station/report_export.h"

namespace manifold::station {

// Everything a set of outputs needs, captured on the control thread.
struct OutputJob {
  std::shared_ptr<const graph::GraphData> graph;
  std::vector<AnchoredTrajectory> tracks;
  std::string summary;        // summary.yaml without the loop-closing lines
  HealthInputs health;        // the robots' figures; the components and closures come later
  mapping::MissionInfo info;  // the report's title: mission, time of the job, sim time covered
};

// Loop closing on a copy of the snapshot (slam/loop_closure.h), then every output file in dir
// and the report in dir/report. `notes` (may be null) gets what the report had to assume.
struct WrittenOutputs {
  slam::LoopClosureReport loops;
  Health health;
  std::vector<graph::Link> closures;  // the links loop closing added
};
Result<WrittenOutputs> WriteMissionOutputs(const std::string& dir, const OutputJob& job,
                                           const config::SlamConfig& slam,
                                           const BundleOptions& report = {},
                                           std::vector<std::string>* notes = nullptr);

class Autosaver {
 public:
  Autosaver(std::string dir, config::SlamConfig slam, BundleOptions report = {});
  ~Autosaver();  // Join()
  Autosaver(const Autosaver&) = delete;
  Autosaver& operator=(const Autosaver&) = delete;

  // Starts writing `job` in the background; false (and nothing started) while the last one
  // still writes. A job without nodes writes nothing. Errors are logged.
  bool Start(OutputJob job);
  // Waits for the one being written, if any.
  void Join();
  // Writes `job` now on the calling thread (the mission's last outputs), never while a Start()ed
  // one still writes (Join first). Logs the report's notes it has not logged before.
  Result<WrittenOutputs> Write(const OutputJob& job);
  bool busy() const { return busy_.load(); }
  std::size_t started() const { return started_; }
  double time_s() const { return time_s_.load(); }  // wall time spent writing, in total
  // The loop closures of the last outputs written (for the operator's view), a copy.
  std::vector<graph::Link> closures() const;

 private:
  std::string dir_;
  config::SlamConfig slam_;
  BundleOptions report_;
  std::set<std::string> logged_notes_;  // by Write, which never runs twice at once
  std::thread thread_;
  std::atomic<bool> busy_{false};
  std::atomic<double> time_s_{0.0};
  std::size_t started_ = 0;
  mutable std::mutex closures_mu_;
  std::vector<graph::Link> closures_;  // guarded by closures_mu_
};

}  // namespace manifold::station
