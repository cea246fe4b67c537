// Loop closing and map merging through unique landmarks (Pfingsthorn, Slamet, Visser 2007: "RFID
// tags and victims reveal overlaps, where scan matching adds the link that closes a loop or
// merges two robots' maps, and an optimisation refits the graph"). For every landmark seen from
// two nodes that are not neighbours on a track (two robots, or one robot far apart in time),
// the landmark says how far the second node drifted from the first; from that guess a
// correlative search refined by WSM matches the two nodes' raw scans, and a match that holds
// becomes a kLoopClosure link. Each component is then refitted by pose-graph optimisation
// (every robot's known first node held fixed).
//
// Pure and deterministic: works on a copy of a snapshot and returns the refitted copy, so the
// live graph and its SLAM threads are never touched and a replay refits exactly alike.
#pragma once

#include <cstddef>
#include <memory>

#include "common/result.h"
#include "graph/graph_data.h"
#include "matching/weighted_scan_matcher.h"

namespace manifold::slam {

struct LoopClosureOptions {
  int min_node_gap = 30;            // same robot: only nodes at least this far apart in index
  double max_node_distance_m = 4.0;  // the two nodes, after the landmark's correction
  double max_correction_m = 1.5;    // landmark-implied drift beyond this is not believed
  double search_window_m = 0.6;     // correlative search around the landmark's guess
  double search_window_rad = 0.12;
  double min_overlap_ratio = 0.55;
  // The match must land this close to the landmark's guess: a correlative search near the edge
  // of its window is more likely an alias (a parallel wall, the next doorway) than the truth.
  double max_match_from_guess_m = 0.35;
  int max_pairs_per_landmark = 6;
  matching::WeightedScanMatcherOptions matcher;
  // Cauchy loss scale in whitened residual units; 0 = no robust loss. Off by default: WSM's
  // link covariances are tight, so a true closure after drift looks like a many-sigma outlier
  // and a robust loss would ignore exactly the links that matter; closures are verified by
  // scan matching instead.
  double loss_scale = 0.0;
};

struct LoopClosureReport {
  std::size_t landmarks = 0;      // seen from two eligible nodes
  std::size_t candidates = 0;     // node pairs matched
  std::size_t links = 0;          // loop-closure links added
  std::size_t components_before = 0, components_after = 0;
  double chi2_before = 0.0, chi2_after = 0.0;  // summed over the refitted components
  double time_s = 0.0;
};

struct LoopClosureResult {
  std::shared_ptr<const graph::GraphData> graph;  // the refitted copy
  LoopClosureReport report;
};

Result<LoopClosureResult> CloseLoops(const graph::GraphData& data,
                                     const LoopClosureOptions& options = {});

}  // namespace manifold::slam
