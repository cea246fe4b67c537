// Loop-closure candidates without landmarks, sized by the drift: for a node b, the nodes a it may
// overlap are those whose estimated distance, less three sigmas of the uncertainty of their
// relative pose (slam/path_uncertainty.h: composed along the least uncertain path of links
// between them), is within reach; b is then matched against the local map of a's track around
// a by a branch-and-bound search over a window that holds that uncertainty (a few decimetres
// for nodes a few links apart, metres round a long loop), refined by the Weighted Scan Matcher
// (slam/scan_to_map.h), and the match must pass the same sanity test as every other: it lands
// within the uncertainty of the prediction (ROBUST-SLAM.md, section 3; Cartographer's
// constraint builder searches a fixed +-7 m instead). Two identical rooms farther apart than
// the drift allows are never searched, so never merged.
#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "graph/graph_data.h"
#include "matching/prepared_scan.h"
#include "matching/weighted_scan_matcher.h"
#include "slam/path_uncertainty.h"
#include "slam/scan_to_map.h"

namespace manifold::slam {

struct ClosureSearchOptions {
  int stride = 3;             // every stride-th node of a track is a b
  int min_node_gap = 30;      // own track: a at least this many nodes before b
  double radius_m = 1.0;      // a within this of b (after three sigmas of drift)...
  // ...or within this many of the median range of b's scan, when farther: a revisit within what
  // the scan typically sees can overlap it (metres apart in a hall, only close by in a room).
  double radius_per_median_range = 0.0;
  double max_heading_rad = 0.8;  // ...and facing within this (after three sigmas)
  int candidates_per_robot = 1;  // the nearest a of each robot (by estimate)
  bool shares_world_frame = true;
  // The window: sigmas * sigma of the relative pose plus the margins, clamped.
  double sigmas = 3.0;
  double margin_m = 0.15, margin_rad = 0.03;
  double min_window_m = 0.3, max_window_m = 3.0;
  double min_window_rad = 0.08, max_window_rad = 0.5;
  // a's local map: nodes of a's track within map_nodes / 2 of it in index and map_radius_m.
  int map_nodes = 6;
  double map_radius_m = 5.0;
  ScanToMapOptions match{.search = {.resolution_m = 0.1, .blur_sigma_m = 0.1, .levels = 6},
                         .window = {},
                         .min_score = 0.45};
  double min_overlap_ratio = 0.55;
  double gate_chi2 = 16.3;  // the sanity test against the prediction (0 = none)
  // A closure moving b beyond min_window_* from its estimate is refused when more of the
  // closures between the same robots from b's within consensus_nodes of it on its track
  // disagree with its correction of b (beyond consensus_m / consensus_rad) than agree.
  bool consensus = true;
  int consensus_nodes = 10;
  double consensus_m = 0.2, consensus_rad = 0.05;
  PathUncertaintyOptions drift;
};

// A pair of nodes in a canonical order (first < second): a link or closure either way round.
using NodePair = std::pair<NodeId, NodeId>;
inline NodePair Ordered(NodeId a, NodeId b) { return a < b ? NodePair{a, b} : NodePair{b, a}; }

struct ClosureCandidateStats {
  std::size_t pairs = 0, searched = 0, found = 0, refused_by_gate = 0, accepted = 0;
  std::size_t refused_without_consensus = 0;
  std::size_t refused_ambiguous = 0;  // a runner-up scored nearly as well (ScanToMapOptions)
};

// A closure link a -> b (from_T_to = a_T_b) with the matcher's covariance.
struct FoundClosure {
  NodeId a, b;
  geometry::SE2 a_T_b;
  Eigen::Matrix3d covariance;
  // The search window it was found in (half-widths about b's estimate); unbounded when unknown.
  double window_m = std::numeric_limits<double>::infinity();
  double window_rad = std::numeric_limits<double>::infinity();
};

// Consistency with the other closures (ROBUST-SLAM.md, section 4, episode consensus): a closure
// of `found` that moves b beyond the narrow window (min_window_*) from its estimate in `data` is
// weighed against the closures between the same two robots from b's within consensus_nodes of
// it on b's track, to a's within consensus_nodes of its a on a's track (the same revisit). Those
// whose correction of b agrees with it (consensus_m / consensus_rad) support it, the others
// contradict it; it is refused (counted in stats->refused_without_consensus) when more
// contradict than support. Only a closure whose search window held that correction can
// contradict it: one searched more narrowly could not have found it, so its finding the track
// where it was is no evidence against it (else a run of tight near closures outvotes the true
// one a revisit after drift gives). A revisit after real drift gives a run of closures that all move the
// track alike; an alias (the next office, a parallel wall) is a lone jump among neighbours that
// found the track where it was. A far closure without neighbours (a sparse revisit) stands on
// its own checks. Sets stats->accepted to what is kept.
std::vector<FoundClosure> ConsistentClosures(const graph::GraphData& data,
                                             std::vector<FoundClosure> found,
                                             const ClosureSearchOptions& options,
                                             ClosureCandidateStats* stats);

// Looks for closures of every b of `data` (per the stride) whose index is at least
// first_b[robot] (0 for robots not named), skipping pairs in `linked`. `prepared` caches the
// nodes' prepared scans (model of `matcher`).
std::vector<FoundClosure> SearchClosures(
    const graph::GraphData& data, const ClosureSearchOptions& options,
    const matching::WeightedScanMatcher& matcher,
    const std::map<RobotId, std::uint32_t>& first_b,
    const std::vector<std::pair<NodeId, NodeId>>& linked,
    std::unordered_map<NodeId, matching::PreparedScan>* prepared, ClosureCandidateStats* stats);

}  // namespace manifold::slam
