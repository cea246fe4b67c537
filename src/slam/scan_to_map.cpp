#include "slam/scan_to_map.h"

#include <algorithm>
#include <cmath>

#include "matching/local_map.h"

namespace manifold::slam {

using geometry::SE2;

namespace {

// Takes `pulled` (1: all) of the component of (estimate - prior) along u (over x, y, L*theta)
// away: the estimate moves that far back towards the prior along u, and nowhere else.
void PullTowardsPriorAlong(matching::MatchResult& m, const SE2& prior, const Eigen::Vector3d& u,
                           double pulled, double scale_m) {
  const SE2& e = m.reference_T_current;
  Eigen::Vector3d delta(e.x() - prior.x(), e.y() - prior.y(),
                        scale_m * geometry::AngleDiff(e.theta(), prior.theta()));
  delta -= pulled * delta.dot(u) * u;
  m.reference_T_current =
      SE2(prior.x() + delta.x(), prior.y() + delta.y(), prior.theta() + delta.z() / scale_m);
}

}  // namespace

void KeepPriorAlongWeakDirection(matching::MatchResult& m, const SE2& prior, double scale_m) {
  PullTowardsPriorAlong(m, prior, m.quality.degenerate_direction, 1.0, scale_m);
}

void PriorCovarianceAlongWeakDirection(matching::MatchResult& m,
                                       const Eigen::Matrix3d& prior_covariance, double scale_m) {
  const Eigen::Vector3d d = m.quality.degenerate_direction;
  if (d.norm() < 0.5) return;
  const Eigen::DiagonalMatrix<double, 3> s(1.0, 1.0, scale_m);
  const Eigen::DiagonalMatrix<double, 3> s_inv(1.0, 1.0, 1.0 / scale_m);
  const Eigen::Vector3d u = d.normalized();
  const Eigen::Matrix3d off = Eigen::Matrix3d::Identity() - u * u.transpose();
  const Eigen::Matrix3d scaled = s * m.covariance * s;
  const double along = u.dot(s * prior_covariance * s * u);
  const Eigen::Matrix3d result = off * scaled * off + along * u * u.transpose();
  m.covariance = s_inv * result * s_inv;
}

bool ShrinkTowardsPriorAlongWeakest(matching::MatchResult& m, const SE2& prior, double threshold,
                                    double decades, double scale_m) {
  const Eigen::Vector3d& ev = m.quality.information_eigenvalues;
  if (!m.ok() || m.degenerate() || decades <= 0.0 || threshold <= 0.0 || !(ev(2) > 0.0)) {
    return false;
  }
  const double ratio = ev(0) / ev(2);
  const double share = std::log10(std::max(ratio, threshold) / threshold) / decades;
  if (share >= 1.0) return false;
  PullTowardsPriorAlong(m, prior, m.quality.information_eigenvectors.col(0).normalized(),
                        1.0 - share, scale_m);
  return true;
}

matching::LocalMap BuildLocalMap(const std::vector<MapNode>& nodes) {
  matching::LocalMap map;
  for (const auto& [scan, map_T_node] : nodes) map.Add(*scan, map_T_node);
  map.Build();
  return map;
}

matching::MatchResult MatchToLocalMap(const std::vector<MapNode>& nodes,
                                      const matching::PreparedScan& current,
                                      const StepPrior& prior,
                                      const matching::WeightedScanMatcher& matcher,
                                      const ScanToMapOptions& o, ScanToMapStats* stats) {
  return MatchToLocalMap(BuildLocalMap(nodes), current, prior, matcher, o, stats);
}

matching::MatchResult MatchToLocalMap(const matching::LocalMap& map,
                                      const matching::PreparedScan& current,
                                      const StepPrior& prior,
                                      const matching::WeightedScanMatcher& matcher,
                                      const ScanToMapOptions& o, ScanToMapStats* stats) {
  matching::MatchResult failed;
  failed.status = matching::MatchStatus::kTooFewPoints;
  failed.reference_T_current = prior.node_T_robot;
  if (map.scans() == 0 || current.points.empty()) return failed;
  std::vector<geometry::Point2> reference, points;
  reference.reserve(map.points().size());
  for (const auto& p : map.points()) reference.push_back(p.p);
  points.reserve(current.points.size());
  for (const auto& p : current.points) points.push_back(p.p);
  const matching::SearchWindow window = WindowOf(prior.search_covariance, o.window);
  geometry::Point2 lo, hi;
  matching::SearchRegion(points, prior.node_T_robot, window, &lo, &hi);
  const matching::BranchBoundMatcher search(reference, lo, hi, o.search, window.linear_m);
  ++stats->searches;
  const matching::BranchBoundResult found =
      search.Match(points, prior.node_T_robot, window, o.min_score);
  if (!found.found) {
    failed.status = matching::MatchStatus::kLowOverlap;
    return failed;
  }
  ++stats->found;
  if (o.ambiguity_ratio > 0.0) {
    const geometry::Point2 peak = found.pose.translation();
    if (search.Match(points, prior.node_T_robot, window, o.ambiguity_ratio * found.score, &peak,
                     o.ambiguity_radius_m)
            .found) {
      ++stats->ambiguous;
      failed.status = matching::MatchStatus::kLowOverlap;
      return failed;
    }
  }
  matching::MatchResult m = matcher.Match(map, current, found.pose);
  if (!m.ok()) return m;
  if (m.degenerate()) {
    KeepPriorAlongWeakDirection(m, prior.node_T_robot, matcher.options().rotation_scale_m);
  } else {
    const SE2 shift = geometry::Between(found.pose, m.reference_T_current);
    if (shift.translation().Norm() > o.max_refine_shift_m ||
        std::abs(shift.theta()) > o.max_refine_shift_rad) {
      m.status = matching::MatchStatus::kDiverged;  // the refinement slid off the searched pose
      return m;
    }
  }
  ++stats->refined;
  return m;
}

}  // namespace manifold::slam
