// Trajectory accuracy metrics. Pure functions of timestamped poses; no files.
//
// Relations metric (Kümmerle, Steder, Dornhege, Ruhnke, Grisetti, Stachniss, Kleiner, "On
// measuring the accuracy of SLAM algorithms", Autonomous Robots 27(4), 2009): each relation
// (t1, t2, δ_ref) gives the reference pose at t2 in the frame of the pose at t1. With the
// estimated poses P1 = T(t1), P2 = T(t2) (nearest trajectory pose within max_time_diff_s of each
// stamp, as Freiburg's metricEvaluator matches; relations without both are skipped), the
// estimated relation is δ_est = P1⁻¹·P2 and two error transforms are reported:
//
//   kummerle:     E = δ_ref⁻¹ · δ_est   = δ_est ⊖ δ_ref, the paper's ε(δ) = δ ⊖ δ*, with ⊖ the
//                 inverse of motion composition (a ⊖ b = b⁻¹·a). In 2D |trans(E)| equals
//                 |t_est − t_ref|, the plain difference of the two relative translations.
//   cartographer: E = δ_est · δ_ref⁻¹, as cartographer/ground_truth/compute_relations_metrics
//                 (ComputeError: (pose1⁻¹·pose2)·expected⁻¹); |trans(E)| = |t_est − R(Δθ)·t_ref|.
//
// Both take rot(E) = |Δθ| = |normalize(θ_est − θ_ref)| (identical in 2D). For every used
// relation: trans = |trans(E)| (m), trans² (m²), rot in degrees and rot² (deg²); each reported
// as mean ± sample standard deviation (divisor n − 1, as Cartographer; 0 when n < 2).
// Differences from the originals: Cartographer interpolates poses (and clamps outside the
// trajectory) where this matches the nearest pose; trajectories here are one pose per scan at
// the scan's own stamp, which is what relation stamps refer to.
//
// Pose agreement: absolute trajectory error (Sturm et al., IROS 2012) of an estimate against
// reference poses at matching stamps, optionally after the least-squares rigid SE(2) alignment
// of the estimate onto the reference (2D Umeyama without scale).
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/se2.h"

namespace manifold::evaluation {

struct TimedPose {
  double timestamp_s = 0.0;
  geometry::SE2 pose;
};

struct PoseRelation {
  double t1_s = 0.0;
  double t2_s = 0.0;
  geometry::SE2 t1_T_t2;
};

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n − 1)
};

MeanStd ComputeMeanStd(const std::vector<double>& values);

struct RelationErrorStats {
  MeanStd trans_m, trans_sq_m2, rot_deg, rot_sq_deg2;
};

struct RelationsOptions {
  double max_time_diff_s = 0.1;
};

struct RelationsResult {
  std::size_t used = 0;
  std::size_t skipped = 0;  // no trajectory pose within max_time_diff_s of t1 or t2
  RelationErrorStats kummerle;
  RelationErrorStats cartographer;
};

// Error transforms of one relation (see the top of this file).
geometry::SE2 KummerleError(const geometry::SE2& estimated, const geometry::SE2& reference);
geometry::SE2 CartographerError(const geometry::SE2& estimated, const geometry::SE2& reference);

// `trajectory` in any order (sorted inside).
RelationsResult EvaluateRelations(std::vector<TimedPose> trajectory,
                                  const std::vector<PoseRelation>& relations,
                                  const RelationsOptions& options = {});

// The pose of `sorted` nearest in time to t, if one lies within max_dt_s; nullptr otherwise.
const TimedPose* FindNearest(const std::vector<TimedPose>& sorted, double t, double max_dt_s);

struct PoseAgreementOptions {
  double max_time_diff_s = 0.1;
  bool align = false;  // first align the estimate rigidly onto the reference (SE(2))
};

struct PoseAgreement {
  std::size_t matched = 0;
  std::size_t unmatched = 0;  // reference poses with no estimate within max_time_diff_s
  double ate_rmse_m = 0.0;
  double ate_mean_m = 0.0;
  double ate_max_m = 0.0;
  double rot_rmse_deg = 0.0;
  geometry::SE2 reference_T_estimate;  // the alignment used (identity without align)
};

PoseAgreement ComparePoses(std::vector<TimedPose> estimate, const std::vector<TimedPose>& reference,
                           const PoseAgreementOptions& options = {});

// Least-squares rigid motion T minimising Σ|b_i − T·a_i|² (2D Umeyama / Kabsch, no scale).
geometry::SE2 AlignPoints(const std::vector<geometry::Point2>& a,
                          const std::vector<geometry::Point2>& b);

}  // namespace manifold::evaluation
