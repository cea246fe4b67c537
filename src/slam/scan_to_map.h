// Matching a scan against a local map of recent nodes, seeded by a global search over the
// prior's window: the front end's path for large steps (keyframe logs: a metre and tens of
// degrees between scans, where the Weighted Scan Matcher alone converges wrongly and reports
// success) and for poor matches against the current node (sparse 1-degree scans in large halls,
// where one node's scan gives too few correspondences). The nodes' prepared scans are placed
// at their poses in the first node's frame (matching/local_map.h); a branch-and-bound search
// (matching/branch_bound_matcher.h) over the prior's window finds the best pose, the Weighted
// Scan Matcher refines it against the same map, and the refined pose must stay close to the
// searched one. Where the match is degenerate (a corridor), the prior stands along the weak
// direction: the search's pick there is arbitrary.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "geometry/se2.h"
#include "matching/branch_bound_matcher.h"
#include "matching/match_result.h"
#include "matching/prepared_scan.h"
#include "matching/weighted_scan_matcher.h"
#include "slam/step_prior.h"

namespace manifold::slam {

struct ScanToMapOptions {
  matching::BranchBoundOptions search{.resolution_m = 0.1, .blur_sigma_m = 0.1, .levels = 6};
  WindowLimits window;
  double min_score = 0.2;  // mean likelihood of the scan's points at the searched pose
  // The refined pose must stay this close to the searched one (two cells, a few steps).
  double max_refine_shift_m = 0.25;
  double max_refine_shift_rad = 0.06;
  // Reference points without a normal pair point-to-point here (sparse 1-degree scans in large
  // halls fit a line on under half of their points), whatever the tracking matcher does.
  bool point_to_point = true;
  // A match is refused as ambiguous when a pose farther than ambiguity_radius_m from the
  // searched one scores at least ambiguity_ratio of its score (0 = no such test): a corridor
  // or a row of doors where the scan fits as well a step along (loop closures).
  double ambiguity_ratio = 0.0;
  double ambiguity_radius_m = 0.3;
};

struct ScanToMapStats {
  std::size_t searches = 0, found = 0, refined = 0, ambiguous = 0;
};

// A node of the local map: its prepared scan and its pose in the map frame (the first node's).
using MapNode = std::pair<const matching::PreparedScan*, geometry::SE2>;

// The match of `current` against the map of `nodes` (nodes[0] is the reference frame, so the
// result's reference_T_current is node_T_robot of nodes[0]), from `prior`.
matching::MatchResult MatchToLocalMap(const std::vector<MapNode>& nodes,
                                      const matching::PreparedScan& current,
                                      const StepPrior& prior,
                                      const matching::WeightedScanMatcher& matcher,
                                      const ScanToMapOptions& options, ScanToMapStats* stats);
// The same against the map of the nodes built beforehand (BuildLocalMap), so that the scans
// matched against one set of nodes share one map.
matching::MatchResult MatchToLocalMap(const matching::LocalMap& map,
                                      const matching::PreparedScan& current,
                                      const StepPrior& prior,
                                      const matching::WeightedScanMatcher& matcher,
                                      const ScanToMapOptions& options, ScanToMapStats* stats);

// The local map of `nodes`, each scan at its pose, the first node's winning its voxels.
matching::LocalMap BuildLocalMap(const std::vector<MapNode>& nodes);

// Replaces the component of (estimate - prior) along the match's degenerate direction (over
// x, y, L*theta) by zero: the prior stands where the scans say nothing.
void KeepPriorAlongWeakDirection(matching::MatchResult& match, const geometry::SE2& prior,
                                 double rotation_scale_m);

// The match's covariance with its variance along the degenerate direction (over x, y, L*theta)
// replaced by that of `prior_covariance` there, and no correlation left with that direction:
// where the prior stands (KeepPriorAlongWeakDirection), the link is as sure as the prior, not
// as unsure as the matcher's widened variance says.
void PriorCovarianceAlongWeakDirection(matching::MatchResult& match,
                                       const Eigen::Matrix3d& prior_covariance,
                                       double rotation_scale_m);

// A match that is nearly degenerate: the information's smallest eigenvalue is above
// `threshold` times its largest (the matcher's degenerate_eigen_ratio) by less than `decades`
// decades. Along that weakest direction (over x, y, L*theta) the match moves from `prior` by
// the share log10(ratio / threshold) / decades of what it found: none at the threshold, as for
// a degenerate match (KeepPriorAlongWeakDirection), all of it `decades` above. Without this the
// rule is a knife-edge: at a ratio of 1.25e-3 a live corridor match claimed 0.026 m along the
// corridor, was 0.12 m off, and pulled the robot back scan after scan (where 0.98e-3 had kept
// the odometry). Returns whether the match was moved; the covariance is left as it is.
bool ShrinkTowardsPriorAlongWeakest(matching::MatchResult& match, const geometry::SE2& prior,
                                    double threshold, double decades, double rotation_scale_m);

}  // namespace manifold::slam
