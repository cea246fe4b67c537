// The Weighted Scan Matcher of Pfister, Kriechbaum, Roumeliotis and Burdick, "Weighted Range
// Sensor Matching Algorithms for Mobile Robot Displacement Estimation", ICRA 2002.
//
// Where each step of the paper is (its symbols; the full text was not at hand, so steps are
// named by what they compute, not by equation number):
//  - per-point uncertainty: measurement noise Q_i (range noise along the beam, grown by the
//    footprint at incidence alpha) plus correspondence error C_i (along the surface, one beam
//    spacing rho*dtheta/cos(alpha) wide): prepared_scan.cpp, SetPointCovariance;
//  - pair error e_i = u_ref - (R u_cur + p) with covariance P_i = C_i + Q_ref + R Q_cur R^T and
//    weight P_i^-1: weighted_scan_matcher.cpp, Pass (projected on the reference normal);
//  - the weighted least-squares / ML displacement, argmin sum e_i^T P_i^-1 e_i, linearised in
//    the rotation and iterated: SolveStep and Iterate;
//  - its covariance, the inverse of sum J_i^T P_i^-1 J_i (the paper's P_pp for translation,
//    here joint over x, y, theta): FillCovariance.
//
// Deviations, on purpose: pairs are point-to-line (the residual is projected on the
// reference's fitted normal, so the paper's along-surface correspondence term drops out except
// where the two surfaces disagree) and solved jointly in (x, y, theta) instead of rotation then
// translation. The paper's correspondence term assumes pairs are off by at most a beam spacing,
// which makes its covariance over-confident where scans can slide (a featureless corridor):
// such a weak direction, found from the eigenvalues of the information, is not updated (the
// guess is kept), its variance is widened to the sliding range, and it is flagged in the result.
// Outliers: a distance gate that shrinks over the iterations, plus a normal-agreement test.
#pragma once

#include "geometry/se2.h"
#include "matching/local_map.h"
#include "matching/match_result.h"
#include "matching/prepared_scan.h"
#include "scan/laser_scan.h"

namespace manifold::matching {

struct WeightedScanMatcherOptions {
  ScanModelOptions model;
  int max_iterations = 30;
  double initial_gate_m = 0.6;  // pairs farther apart than the gate are outliers...
  double final_gate_m = 0.12;   // ...and the gate shrinks geometrically to this
  double gate_shrink = 0.5;
  double gate_step_factor = 4.0;      // ...or to final + factor * last step's motion, if smaller
  int max_window_beams = 24;          // half-width cap of the search in reference beam order
  double max_normal_angle_rad = 0.8;  // pairs whose normals disagree more are rejected
  double converged_step_m = 2e-4;
  double converged_step_rad = 5e-5;
  int min_points = 20;
  int min_correspondences = 20;
  double min_overlap_ratio = 0.25;
  double max_correction_m = 1.5;  // beyond this from the initial guess: diverged
  double max_correction_rad = 0.7;
  double rotation_scale_m = 1.0;  // L: makes theta commensurate with metres for eigen-analysis
  // Weak when eigenvalue < ratio * largest. A featureless simulated corridor gives ~1e-5, one
  // with a single door recess ~5e-5; consecutive MIT CSAIL scans mostly 1e-1..3e-3, and there
  // re-matching from +-0.15 m along the weakest direction lands on the same pose.
  double degenerate_eigen_ratio = 1e-3;
  double min_degenerate_sigma_m = 0.1;    // widened sigma along a weak direction: the sliding
  double max_degenerate_sigma_m = 1.0;    // range (extent / sqrt(12)) clamped to these bounds
  double max_degenerate_sigma_rad = 0.5;  // widened sigma when the weak direction is rotation
  bool scale_covariance_by_residual = true;
  // Reference points without a fitted normal (sparse beams at long range, where neighbours are
  // too far apart for a line; clutter) pair point-to-point with the full pair covariance (the
  // paper's own form) instead of being left out.
  bool point_to_point_without_normal = false;
};

class WeightedScanMatcher {
 public:
  explicit WeightedScanMatcher(const WeightedScanMatcherOptions& options = {});

  // Builds the reusable per-scan model (normals, covariances, beam table).
  PreparedScan Prepare(const scan::LaserScan& scan) const;

  // Estimates reference_T_current (robot frames) from initial_guess.
  MatchResult Match(const PreparedScan& reference, const PreparedScan& current,
                    const geometry::SE2& initial_guess) const;
  MatchResult Match(const PreparedScan& reference, const scan::LaserScan& current,
                    const geometry::SE2& initial_guess) const;
  // Against a local map (local_map.h): reference_T_current is then map_T_current.
  MatchResult Match(const LocalMap& reference, const PreparedScan& current,
                    const geometry::SE2& initial_guess) const;
  MatchResult Match(const scan::LaserScan& reference, const scan::LaserScan& current,
                    const geometry::SE2& initial_guess) const;

  const WeightedScanMatcherOptions& options() const { return options_; }

 private:
  WeightedScanMatcherOptions options_;
};

}  // namespace manifold::matching
