// Loop closing and map merging through unique landmarks (Pfingsthorn, Slamet, Visser 2007: "RFID
// tags and victims reveal overlaps, where scan matching adds the link that closes a loop or
// merges two robots' maps, and an optimisation refits the graph"). For every landmark seen from
// two nodes that are not neighbours on a track (two robots, or one robot far apart in time),
// the landmark says how far the second node drifted from the first; from that guess a
// correlative search refined by WSM matches the two nodes' raw scans, and a match that holds
// becomes a kLoopClosure link. Without a landmark, nodes that lie close together (another
// robot's, or the same robot's much earlier) are matched from their current estimates, in a
// window that holds the uncertainty of their relative pose (slam/closure_search.h). Each
// component is then refitted by pose-graph optimisation (every robot's known first node held
// fixed, a robust loss on the closures); closures that disagree with the rest are dropped and
// the refit is done again.
//
// Pure and deterministic: works on a copy of a snapshot and returns the refitted copy, so the
// live graph and its SLAM threads are never touched and a replay refits exactly alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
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
  // Proximity closures (no landmark, slam/closure_search.h): every proximity_stride-th node b
  // of each track is matched with the nearest node a of each other robot (and of its own,
  // proximity_min_node_gap back) that the uncertainty of their relative pose brings within
  // proximity_radius_m and proximity_max_heading_rad, not already linked to it; the search window
  // holds proximity_drift_sigmas of that uncertainty (no less than proximity_window_*, no more
  // than proximity_max_window_*), and the match must pass the sanity test against it (gate_chi2).
  bool proximity = true;
  int proximity_stride = 1;
  int proximity_min_node_gap = 30;  // own track: nodes at least this far apart in index
  double proximity_radius_m = 2.0;
  // ...or this many median ranges of b's scan, when farther (ClosureSearchOptions); 0 = off.
  // In a hall a pass metres beside an earlier one sees the same walls: acapulco's aligned ATE
  // 0.337 -> 0.185 m at 1.0 (its map's cells hit / the reference's 1.26 -> 1.10: fewer doubled
  // walls), the other logs within 0.002 m. A trial on older code admitted a closure 1.15 m
  // false from 6 m away on a replayed maps/large session; on the code of 293af40, 46 replayed
  // live sessions (maps/large and office) hold: mean worst robot RMSE 0.0431 -> 0.0418 m, the
  // worst 0.082 -> 0.088 m (issue 12's closing note has the table).
  double proximity_radius_per_median_range = 1.0;
  double proximity_max_heading_rad = 0.8;
  double proximity_window_m = 0.3;
  double proximity_window_rad = 0.08;
  double proximity_max_window_m = 3.0;
  double proximity_max_window_rad = 0.5;
  double proximity_drift_sigmas = 3.0;
  double proximity_min_score = 0.45;  // the search's mean likelihood of b's points
  // Refused as ambiguous: a pose over proximity_ambiguity_radius_m from the found one scores at
  // least this share of its score (0 = no such test; slam/scan_to_map.h). A corridor or a row
  // of doors fits a step along as well: such a closure slid 0.56 m in maps/large.
  double proximity_ambiguity_ratio = 0.9;
  double proximity_ambiguity_radius_m = 0.3;
  double gate_chi2 = 16.3;
  // Consistency: a proximity closure that moves its node beyond proximity_window_* is refused
  // when more closures from nodes within proximity_consensus_nodes of it disagree with its
  // correction than agree (slam/closure_search.h).
  bool proximity_consensus = true;
  int proximity_consensus_nodes = 10;
  double proximity_consensus_m = 0.2;
  double proximity_consensus_rad = 0.05;
  // Rounds of proximity matching and refit; each later round starts from the refitted poses.
  int proximity_passes = 1;
  // Nodes of different components share one frame (a mission: every track starts at a known
  // world pose), so a proximity match may merge them. False for logs whose lost tracks restart
  // in a frame of their own.
  bool shares_world_frame = true;
  matching::WeightedScanMatcherOptions matcher;
  // Cauchy loss on the proximity closures and the graph's relocalisation / merge links (not on
  // the sequential links, nor on closures through a unique landmark), scale in whitened
  // residual units; 0 = no robust loss. Applied in a second solve that starts from the least-
  // squares one: from the drifted estimate a true closure is many sigmas of its own tight
  // covariance away, and the loss would ignore it.
  double loss_scale = 3.0;
  // After the refit, a closure whose whitened residual exceeds this disagrees with the others
  // and the tracks: it is dropped and the refit done again without it (0 = keep all). A
  // sequential link, or a run of up to proximity_consensus_nodes of them, stretched beyond it
  // drops the closures near it on its track (those within proximity_consensus_nodes):
  // closures that outvoted the track's own steps.
  double audit_max_sigma = 5.0;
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
  std::size_t proximity_refused = 0;  // matches that failed the sanity test against the drift
  std::size_t proximity_ambiguous = 0;  // searches refused as ambiguous (proximity_ambiguity_ratio)
  std::size_t proximity_unconfirmed = 0;  // far matches that no neighbouring closure confirmed
  std::size_t closures_dropped = 0;   // closures the audit after the refit dropped
  std::size_t sequential_stretched = 0;  // sequential links a refit stretched (audit_max_sigma)
  std::size_t components_before = 0, components_after = 0;
  double chi2_before = 0.0, chi2_after = 0.0;  // summed over the refitted components
  double time_s = 0.0;
};

struct LoopClosureResult {
  std::shared_ptr<const graph::GraphData> graph;  // the refitted copy
  std::vector<graph::Link> added_links;           // the closures it holds beyond `data`'s
  LoopClosureReport report;
};

// A stretch of one robot's track, by node index (both ends included).
struct TrackSegment {
  RobotId robot;
  std::uint32_t first = 0, last = 0;
  bool Holds(const NodeId& n) const {
    return n.robot == robot && n.index >= first && n.index <= last;
  }
};

// The tracks around every sequential (odometry) link that the poses of `refitted` stretch
// beyond options.audit_max_sigma (whitened, its covariance floored as in the refit): from
// proximity_consensus_nodes before the link to as many after it. Also around every run of up
// to proximity_consensus_nodes consecutive links, none stretched alone, whose composed step
// (and composed covariance) is: closures that squeeze a track a little at each of several
// links (overlapping runs give one segment). A refit stretches a track's own measured steps
// that far only when closures outvote them; CloseLoops drops the closures with an end in such
// a segment and refits again. Links from a robot's first node (held at its known start) are
// left out. Empty when audit_max_sigma is 0.
std::vector<TrackSegment> StretchedSegments(const graph::GraphData& refitted,
                                            const LoopClosureOptions& options);

// Closes loops on `data`. Proximity closures are looked for from the nodes b of each robot whose
// index is at least first_b[robot] (all for robots not named: an online closing passes the
// first index it has not looked from yet).
Result<LoopClosureResult> CloseLoops(const graph::GraphData& data,
                                     const LoopClosureOptions& options = {},
                                     const std::map<RobotId, std::uint32_t>& first_b = {});

}  // namespace manifold::slam
