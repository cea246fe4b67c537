// Offline replay (ARCHITECTURE.md, "Data flow"): feeds the per-robot SLAM pipeline from a
// CARMEN log or a session log, in recorded order, as fast as the CPU allows (or paced at a
// speed, for the operator's page: replay_view.h), and writes the output folder. Deterministic:
// the same input and config give bit-identical outputs, paced or not.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/result.h"
#include "config/slam_config.h"
#include "graph/graph_data.h"
#include "slam/robot_slam.h"
#include "station/health.h"
#include "station/operator_view.h"
#include "station/outputs.h"
#include "station/report_export.h"

namespace manifold::station {

struct ReplayOptions {
  config::SlamConfig config = config::DefaultSlamConfig();
  // Called now and then with the fraction of the input done (0..1); may be empty.
  std::function<void(double fraction)> progress;
  // Data seconds (the scans' stamps) per wall second; 0 = as fast as possible.
  double speed = 0.0;
  // The operator's page (operator_view.h, started by the caller): a view of the replay every
  // view period, the last one when the outputs are written. Null: none.
  OperatorView* web = nullptr;
  // Also the judges' report in out_dir/report/ (report_export.h), with these options.
  bool write_report = false;
  BundleOptions report;
};

struct ReplaySummary {
  std::size_t scans = 0, nodes = 0, links = 0, components = 0, robots = 0;
  slam::SlamStats slam;  // summed over the robots (their scans, nodes and links are above)
  std::size_t lines_skipped = 0;
  std::size_t landmarks = 0, landmark_sightings = 0, loop_links = 0;
  std::size_t loop_candidates = 0, loop_landmarks = 0;
  std::size_t proximity_candidates = 0, proximity_links = 0;  // loop closing without landmarks
  // Proximity matches refused by the sanity test against the drift, far ones that their
  // neighbours contradicted, closures the audit after the refit dropped, and the sequential
  // links a refit stretched (the closures near them were dropped).
  std::size_t proximity_refused = 0, proximity_unconfirmed = 0, closures_dropped = 0;
  std::size_t sequential_stretched = 0;
  std::size_t proximity_ambiguous = 0;
  // Online loop closing (config::SlamConfig::online_every_nodes): passes run and the links
  // they added (the counts above are those of the last closing, before the outputs).
  std::size_t online_closings = 0, online_closure_links = 0;
  std::string input;         // what was measured of the input (ScanSource::Facts), may be empty
  std::string motion_prior;  // the prior used, "(measured)" when chosen from the input
  bool times_usable = true;  // else no duration and no real-time factor
  double data_duration_s = 0.0;  // last scan time - first scan time (0 when times unusable)
  double slam_time_s = 0.0;      // wall time of the SLAM alone
  double wall_time_s = 0.0;      // wall time including reading and writing the outputs
  double real_time_factor = 0.0;  // data_duration_s / wall_time_s
  std::vector<std::string> warnings;
  std::vector<std::string> report_notes;  // what the report had to assume (graph_report.h)
  // Files of a previous run in the output folder removed before writing (previous_outputs.h).
  std::size_t previous_outputs_removed = 0;
  Health health;  // what the result's own figures say of it (health.h)
  // Set when the map was too large for map.max_megapixels at its resolution: the coarser
  // resolution it was written at.
  std::optional<double> map_coarsened_to_m;
  // The graph the outputs were written from (after loop closing), for benchmarks that score it.
  std::shared_ptr<const graph::GraphData> graph;
};

// The replay up to its output graph, nothing written: what `manifold export` needs of a log.
struct ReplayedGraph {
  OutputGraph output;
  std::vector<AnchoredTrajectory> tracks;  // with their report poses
  ReplaySummary summary;                   // wall_time_s: up to the output graph
  bool single_file = false;                // a CARMEN log's one robot (trajectory.tum)
  mapping::MissionInfo info;               // the log's name, now, its duration
};
Result<ReplayedGraph> ReplayToGraph(const std::string& log_path, const ReplayOptions& options);
// The replay's outputs of `replayed` (as Replay writes them) into out_dir.
Result<ReplaySummary> WriteReplayOutputs(const std::string& log_path, const std::string& out_dir,
                                         const ReplayedGraph& replayed,
                                         const ReplayOptions& options);

// Runs the SLAM on `log_path` and writes out_dir/{trajectory.tum (a CARMEN log) |
// trajectories/<robot>.tum (a session log), graph.g2o, map.pgm, map.yaml, map.png,
// landmarks.csv, summary.yaml}, and out_dir/report/ when asked. An unreadable input is an error
// before anything is written.
Result<ReplaySummary> Replay(const std::string& log_path, const std::string& out_dir,
                             const ReplayOptions& options);

}  // namespace manifold::station
