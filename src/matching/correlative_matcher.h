// A coarse correlative search to seed the Weighted Scan Matcher after a large jump, in the
// spirit of Olson, "Real-Time Correlative Scan Matching" (ICRA 2009): the reference points are
// rasterised into a smoothed lookup table, every pose on a grid of (x, y, theta) around the
// guess is scored by summing the table at the transformed current points, and the best pose is
// refined by WeightedScanMatcher, whose result (covariance, quality) is returned. Slower than
// WSM alone (milliseconds), so meant as a fallback when WSM fails or the guess is poor.
#pragma once

#include "geometry/se2.h"
#include "matching/match_result.h"
#include "matching/prepared_scan.h"
#include "matching/weighted_scan_matcher.h"

namespace manifold::matching {

struct CorrelativeMatcherOptions {
  WeightedScanMatcherOptions refine;
  double linear_window_m = 0.8;     // search +- this in x and y around the guess
  double angular_window_rad = 0.7;  // and +- this in theta
  double resolution_m = 0.1;        // lookup-table cell and translation step
  double angular_step_rad = 0.035;  // rotation step (2 degrees)
  double smoothing_sigma_m = 0.1;   // Gaussian blur of the table
  int point_stride = 3;             // score every n-th current point
};

class CorrelativeMatcher {
 public:
  explicit CorrelativeMatcher(const CorrelativeMatcherOptions& options = {});

  // Coarse search around initial_guess, then WSM refinement from the best pose.
  MatchResult Match(const PreparedScan& reference, const PreparedScan& current,
                    const geometry::SE2& initial_guess) const;

  // Only the coarse search: the best grid pose (no refinement).
  geometry::SE2 Search(const PreparedScan& reference, const PreparedScan& current,
                       const geometry::SE2& initial_guess) const;

 private:
  CorrelativeMatcherOptions options_;
  WeightedScanMatcher refiner_;
};

}  // namespace manifold::matching
