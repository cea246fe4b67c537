// Loop closing and map merging through unique landmarks (Pfingsthorn, Slamet, Visser 2007: "RFID
// tags and victims reveal overlaps, where scan matching adds the link that closes a loop or
// merges two robots' maps, and an optimisation refits the graph"). For every landmark seen from
// two nodes that are not neighbours on a track (two robots, or one robot far apart in time),
// the landmark says how far the second node drifted from the first; from that guess a
// correlative search refined by WSM matches the two nodes' raw scans, and a match that holds
// becomes a kLoopClosure link. Without a landmark, nodes that lie close together (another
// robot's, or the same robot's much earlier) are matched the same way from their current
// estimates, in a narrower window: the robots map in the world frame from their known starts,
// so drift is small and the estimates are the guess. Each component is then refitted by
// pose-graph optimisation (every robot's known first node held fixed).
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
  // Proximity closures (no landmark): every proximity_stride-th node of each track is matched
  // with the nearest node of each other robot (and its own, min_node_gap away) lying within
  // proximity_radius_m and proximity_max_heading_rad, not already linked to it.
  bool proximity = true;
  int proximity_stride = 3;
  int proximity_min_node_gap = 30;  // own track: nodes at least this far apart in index
  double proximity_radius_m = 1.0;
  double proximity_max_heading_rad = 0.8;
  double proximity_window_m = 0.3;
  double proximity_window_rad = 0.08;
  double proximity_max_match_from_guess_m = 0.25;
  // Own-track pairs fewer than min_node_gap nodes apart (a proximity_min_node_gap below it links
  // a node to the ones a few metres back, tying the chain across more than one link): their
  // relative estimate rests on a handful of links and is good to a few centimetres, so a match
  // must land this close to it.
  double proximity_recent_max_match_from_guess_m = 0.1;
  // Rounds of proximity matching and refit; each later round starts from the refitted poses.
  int proximity_passes = 1;
  // Nodes of different components share one frame (a mission: every track starts at a known
  // world pose), so a proximity match may merge them. False for logs whose lost tracks restart
  // in a frame of their own.
  bool shares_world_frame = true;
  matching::WeightedScanMatcherOptions matcher;
  // Cauchy loss scale in whitened residual units; 0 = no robust loss. Off by default: WSM's
  // link covariances are tight, so a true closure after drift looks like a many-sigma outlier
  // and a robust loss would ignore exactly the links that matter; closures are verified by
  // scan matching instead.
  double loss_scale = 0.0;
  // Added to every link's covariance before the refit (standard deviations). WSM's own
  // covariance says a link is good to a millimetre along its strong directions while its real
  // error is several; without a floor the refit trusts those directions absolutely and pushes
  // all of a closure's correction into the weak ones.
  double covariance_floor_m = 0.01;
  double covariance_floor_rad = 0.003;
};

struct LoopClosureReport {
  std::size_t landmarks = 0;      // seen from two eligible nodes
  std::size_t candidates = 0;     // node pairs matched (landmark-paired)
  std::size_t links = 0;          // loop-closure links added (landmark-paired)
  std::size_t proximity_candidates = 0;  // node pairs matched (nearby, no landmark)
  std::size_t proximity_links = 0;
  std::size_t components_before = 0, components_after = 0;
  double chi2_before = 0.0, chi2_after = 0.0;  // summed over the refitted components
  double time_s = 0.0;
};

struct LoopClosureResult {
  std::shared_ptr<const graph::GraphData> graph;  // the refitted copy
  std::vector<graph::Link> added_links;           // the closures it holds beyond `data`'s
  LoopClosureReport report;
};

Result<LoopClosureResult> CloseLoops(const graph::GraphData& data,
                                     const LoopClosureOptions& options = {});

}  // namespace manifold::slam
