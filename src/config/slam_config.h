// Loads the SLAM configuration (config/slam.yaml) in one validating layer: the per-robot
// pipeline (slam::SlamOptions, with the Weighted Scan Matcher's options) and the map
// renderer's grid options. Unknown keys, wrong types and out-of-range values are errors that
// name the file and the key ("config/slam.yaml: slam.matcher.max_iterations").
//
//   slam:
//     motion_prior: auto | none | constant_velocity | odometry
//     new_node: {distance_m, rotation_rad, max_sigma_m, max_sigma_rad, min_overlap_ratio}
//     relocalization: {enabled, radius_m, max_candidates, min_overlap_ratio, old_node_gap,
//                      old_radius_m, old_window_m, old_window_rad, retry_after_nodes}
//     correlative_fallback: {enabled, window_m, window_rad}
//     lost_after_failures: 8
//     matcher: {max_iterations, initial_gate_m, final_gate_m, gate_shrink, max_window_beams,
//               min_correspondences, min_overlap_ratio, max_correction_m, max_correction_rad,
//               degenerate_eigen_ratio, min_degenerate_sigma_m, max_degenerate_sigma_m,
//               range_sigma_m, max_usable_range_m, min_range_m}
//   map: {resolution_m, max_range_m, margin_m, clear_no_echo_beams, occupied_probability,
//         free_probability}
//   loop_closure: {enabled, min_node_gap, max_node_distance_m, max_correction_m,
//                  search_window_m, search_window_rad, min_overlap_ratio,
//                  max_pairs_per_landmark, loss_scale}
//
// Every key is optional; absent keys keep the defaults of the structs.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "common/result.h"
#include "grid/occupancy_grid.h"
#include "slam/loop_closure.h"
#include "slam/robot_slam.h"
#include "config/yaml_fields.h"

namespace manifold::config {

// The online closing period of a measured log's replay when the config leaves it to the replay.
inline constexpr int kAutoOnlineEveryNodes = 25;

struct SlamConfig {
  slam::SlamOptions slam;
  // slam.motion_prior is chosen from the input (ChooseForInput): odometry when it has real
  // odometry (live robots, session logs, CARMEN logs measured to), else constant_velocity.
  // False once a prior is named.
  bool motion_prior_auto = true;
  grid::GridOptions map;
  double map_margin_m = 1.0;
  // The exported map is rendered coarser (its resolution doubled until it fits) beyond this.
  double map_max_megapixels = 50.0;
  // Before outputs are written, loop closing through landmarks refits a copy of the graph
  // (slam/loop_closure.h); its matcher is slam.matcher.
  bool close_loops = true;
  // Also close loops (and refit the graph the SLAM goes on from) every this many new nodes of
  // the whole graph, while the drift is still small: live missions (on a snapshot, off the SLAM
  // threads, station/online_closer.h) and replays alike; 0 = only before the outputs; -1 (the
  // default) = kAutoOnlineEveryNodes.
  int online_every_nodes = -1;
  // Online passes close proximity loops too (else only through landmarks, and proximity
  // closing waits for the outputs: config/missions/slam-live.yaml says why for live missions).
  bool online_proximity = true;
  slam::LoopClosureOptions loop_closure;
};

// What the SLAM knows of its input before the first scan: a live mission and its session log
// know their robots, which report odometry; a replayed CARMEN log is measured first
// (station/scan_source.h InputFacts), since some carry corrected poses as their "odometry".
struct InputKind {
  bool real_odometry = true;
  std::size_t robots = 1;
};

// `c` with what it leaves to the input chosen: motion_prior auto becomes odometry where the
// input has real odometry (a step without a reading still falls back to constant velocity),
// else constant_velocity; other robots are left out of matching
// (slam.matcher.drop_blobs_narrower_than_m) only where there are other robots.
SlamConfig ChooseForInput(SlamConfig c, const InputKind& input);

// The online closing period in new nodes (online_every_nodes resolved; 0 = none, also when
// close_loops is off).
inline int OnlinePeriodNodes(const SlamConfig& c) {
  if (!c.close_loops) return 0;
  return c.online_every_nodes >= 0 ? c.online_every_nodes : kAutoOnlineEveryNodes;
}

// "none", "constant_velocity" or "odometry"; nullopt for anything else.
std::optional<slam::MotionPrior> ParseMotionPrior(const std::string& name);
// The config's name of `prior` (ParseMotionPrior's inverse).
const char* MotionPriorName(slam::MotionPrior prior);

// The defaults of every struct, unchanged.
SlamConfig DefaultSlamConfig();

// Reads a file with `slam:`, `map:` and/or `loop_closure:` sections over the defaults.
Result<SlamConfig> LoadSlamConfig(const std::string& yaml_path);

// The file's text for `config` (every key of the tables below), which LoadSlamConfig reads back
// to the same values.
std::string WriteSlamConfig(const SlamConfig& config);

// The key table over `c` (its motion prior as the name in `prior`): the one place that knows
// the keys, for loading, writing and tests that visit every field.
Section SlamConfigSection(SlamConfig& c, std::string& prior);

}  // namespace manifold::config
