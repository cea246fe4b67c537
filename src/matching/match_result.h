// What a scan matcher returns: reference_T_current with its covariance and quality figures,
// or a failure status saying why the match cannot be trusted.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "geometry/se2.h"

namespace manifold::matching {

enum class MatchStatus {
  kOk,
  kTooFewPoints,           // reference or current has too few usable beams
  kTooFewCorrespondences,  // fewer pairs than min_correspondences at the final pose
  kLowOverlap,             // fraction of current points matched below min_overlap_ratio
  kNotConstrained,         // more than one direction of (x, y, theta) unobservable
  kDiverged,               // the correction ran beyond its bounds or never settled
};

std::string_view ToString(MatchStatus status);

struct MatchQuality {
  int iterations = 0;
  int correspondences = 0;
  double overlap_ratio = 0.0;     // matched current points / usable current points
  double residual_rms_m = 0.0;    // point-to-line residuals at the final pose
  bool converged = false;         // the last step fell below the tolerances
  double covariance_scale = 1.0;  // chi^2 / dof factor applied to the model covariance (>= 1)
  // Eigen-analysis of the information matrix in the scaled parameters (x, y, L*theta), with L
  // = WeightedScanMatcherOptions::rotation_scale_m; ascending eigenvalues, vectors as columns.
  Eigen::Vector3d information_eigenvalues = Eigen::Vector3d::Zero();
  Eigen::Matrix3d information_eigenvectors = Eigen::Matrix3d::Identity();
  // Number of weak directions (eigenvalue below degenerate_eigen_ratio * largest) and the
  // weakest one as a unit vector over (x, y, L*theta), in the reference frame.
  int degenerate_directions = 0;
  Eigen::Vector3d degenerate_direction = Eigen::Vector3d::Zero();
};

struct MatchResult {
  MatchStatus status = MatchStatus::kTooFewPoints;
  geometry::SE2 reference_T_current;
  // Covariance of (x, y, theta) of reference_T_current, in the reference frame; widened along
  // a degenerate direction (see WeightedScanMatcherOptions).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  MatchQuality quality;

  bool ok() const { return status == MatchStatus::kOk; }
  bool degenerate() const { return quality.degenerate_directions > 0; }
};

}  // namespace manifold::matching
