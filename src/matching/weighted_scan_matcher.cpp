// Weighted Scan Matcher (Pfister et al., ICRA 2002). Each step names the part of the paper it
// implements: the per-point uncertainty model (range noise + incidence-dependent
// correspondence error) is in prepared_scan.cpp; here are the weighted correspondence error,
// the weighted least-squares displacement, its covariance and the iteration.
#include "matching/weighted_scan_matcher.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "matching/local_map.h"

namespace manifold::matching {
namespace {

using geometry::Point2;
using geometry::SE2;

constexpr double kSqrt12 = 3.4641016151377544;

// Inline rigid transform of a point (hot loop; SE2::operator* is out of line).
inline Point2 Transform(const SE2& t, const Point2& p) {
  return {t.cos() * p.x - t.sin() * p.y + t.x(), t.sin() * p.x + t.cos() * p.y + t.y()};
}

struct Accumulator {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();  // information, sum w J J^T
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // sum w J r
  double chi2 = 0.0;
  double sum_r2 = 0.0;
  int n = 0;     // pairs
  int rows = 0;  // residual rows: 1 per point-to-line pair, 2 per point-to-point pair
};

// The reference of a match: one prepared scan (searched in its beam order) or a local map.
inline int Nearest(const PreparedScan& ref, const Point2& q, double gate,
                   const WeightedScanMatcherOptions& o) {
  return FindNearest(ref, q, gate, o.max_window_beams);  // prepared_scan.h
}
inline int Nearest(const LocalMap& ref, const Point2& q, double gate,
                   const WeightedScanMatcherOptions&) {
  return ref.FindNearest(q, gate);
}
inline const std::vector<PreparedPoint>& Points(const PreparedScan& ref) { return ref.points; }
inline const std::vector<PreparedPoint>& Points(const LocalMap& ref) { return ref.points(); }

// A pair whose reference point has no fitted normal (sparse beams at long range, clutter):
// the paper's own point-to-point form, e = u_ref - (R u_cur + p) with the full pair covariance
// P = C_ref + R C_cur R^T and weight P^-1, J = [I | perp(lever)].
void AddPointToPoint(const PreparedPoint& rp, const PreparedPoint& c, const Point2& q,
                     const SE2& pose, Accumulator& acc) {
  const double cs = pose.cos(), sn = pose.sin();
  const double a = cs * c.cov_xx - sn * c.cov_xy, b = cs * c.cov_xy - sn * c.cov_yy;
  const double d = sn * c.cov_xx + cs * c.cov_xy, e = sn * c.cov_xy + cs * c.cov_yy;
  // A rough surface (clutter, a corner) is uncertain by its scatter in every direction.
  const double rough = rp.roughness_m * rp.roughness_m + c.roughness_m * c.roughness_m;
  Eigen::Matrix2d p;
  p << rp.cov_xx + a * cs - b * sn + rough, rp.cov_xy + a * sn + b * cs,
      rp.cov_xy + a * sn + b * cs, rp.cov_yy + d * sn + e * cs + rough;
  const double det = p(0, 0) * p(1, 1) - p(0, 1) * p(1, 0);
  if (!(det > 1e-18)) return;
  Eigen::Matrix2d w;
  w << p(1, 1) / det, -p(0, 1) / det, -p(1, 0) / det, p(0, 0) / det;
  const Point2 lever = q - pose.translation();
  Eigen::Matrix<double, 2, 3> j;
  j << 1.0, 0.0, -lever.y, 0.0, 1.0, lever.x;
  const Eigen::Vector2d r(q.x - rp.p.x, q.y - rp.p.y);
  const Eigen::Matrix<double, 3, 2> jtw = j.transpose() * w;
  acc.h += jtw * j;
  acc.g += jtw * r;
  acc.chi2 += r.dot(w * r);
  acc.sum_r2 += r.squaredNorm();
  ++acc.n;
  acc.rows += 2;
}

// Optional along-direction extent of the matched points (for the sliding range).
struct Extent {
  Point2 dir;
  double lo = std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::lowest();
};

// One pass of correspondences at `pose` (reference_T_current). For pair i the error is the
// point-to-line form of the paper's correspondence error e_i = u_ref - (R u_cur + p), projected
// on the reference normal n: r_i = n^T (R u_cur + p - u_ref). Its variance is the projection of
// the paper's pair covariance, n^T (C_ref + R C_cur R^T) n, plus the fitted normal's
// uncertainty times the along-line offset; w_i = 1 / variance is the paper's weighting.
template <typename Ref>
Accumulator Pass(const Ref& ref, const PreparedScan& cur, const SE2& pose, double gate,
                 const WeightedScanMatcherOptions& o, Extent* extent) {
  Accumulator acc;
  const double min_normal_dot = std::cos(o.max_normal_angle_rad);
  const Point2 t = pose.translation();
  const std::vector<PreparedPoint>& ref_points = Points(ref);
  for (const PreparedPoint& c : cur.points) {
    const Point2 q = Transform(pose, c.p);
    const int k = Nearest(ref, q, gate, o);
    if (k < 0) continue;
    const PreparedPoint& rp = ref_points[k];
    if (!rp.has_normal) {
      if (!o.point_to_point_without_normal) continue;
      AddPointToPoint(rp, c, q, pose, acc);
    } else {
      const Point2& n = rp.normal;
      if (c.has_normal && pose.Rotate(c.normal).Dot(n) < min_normal_dot) continue;
      const Point2 d = q - rp.p;
      const double r = n.Dot(d);
      const double along = rp.tangent.Dot(d);
      const Point2 m{pose.cos() * n.x + pose.sin() * n.y, -pose.sin() * n.x + pose.cos() * n.y};
      const double var = n.x * n.x * rp.cov_xx + 2.0 * n.x * n.y * rp.cov_xy +
                         n.y * n.y * rp.cov_yy + m.x * m.x * c.cov_xx +
                         2.0 * m.x * m.y * c.cov_xy + m.y * m.y * c.cov_yy +
                         along * along * rp.normal_var_rad2;
      const double w = 1.0 / std::max(var, 1e-12);
      const Point2 lever = q - t;
      const double jt = n.x * -lever.y + n.y * lever.x;  // J = dr/d(x, y, theta) = (n, jt)
      const double wx = w * n.x, wy = w * n.y, wt = w * jt;
      acc.h(0, 0) += wx * n.x, acc.h(0, 1) += wx * n.y, acc.h(0, 2) += wx * jt;
      acc.h(1, 1) += wy * n.y, acc.h(1, 2) += wy * jt, acc.h(2, 2) += wt * jt;
      acc.g(0) += wx * r, acc.g(1) += wy * r, acc.g(2) += wt * r;
      acc.chi2 += w * r * r;
      acc.sum_r2 += r * r;
      ++acc.n;
      ++acc.rows;
    }
    if (extent != nullptr) {
      const double s = extent->dir.Dot(q);
      extent->lo = std::min(extent->lo, s);
      extent->hi = std::max(extent->hi, s);
    }
  }
  acc.h(1, 0) = acc.h(0, 1), acc.h(2, 0) = acc.h(0, 2), acc.h(2, 1) = acc.h(1, 2);
  return acc;
}

// Information in the scaled parameters (x, y, L*theta), ascending eigen-decomposition.
Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ScaledEigen(const Eigen::Matrix3d& h, double l) {
  const Eigen::Vector3d d(1.0, 1.0, 1.0 / l);
  const Eigen::Matrix3d hs = d.asDiagonal() * h * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(hs);
  return eig;
}

bool IsWeak(const Eigen::Vector3d& eigenvalues, int i, double ratio) {
  return eigenvalues(i) <= ratio * eigenvalues(2) || eigenvalues(i) <= 0.0;
}

// Gauss-Newton step of the weighted least-squares displacement (the paper's ML estimate,
// delta = -(sum w J^T J)^-1 sum w J^T r), restricted to the well-observed subspace so a
// corridor's free direction keeps the initial guess instead of drifting on noise.
Eigen::Vector3d SolveStep(const Accumulator& acc, const WeightedScanMatcherOptions& o) {
  const auto eig = ScaledEigen(acc.h, o.rotation_scale_m);
  const Eigen::Vector3d gs(acc.g(0), acc.g(1), acc.g(2) / o.rotation_scale_m);
  Eigen::Vector3d step_s = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (IsWeak(eig.eigenvalues(), i, o.degenerate_eigen_ratio)) continue;
    const Eigen::Vector3d v = eig.eigenvectors().col(i);
    step_s -= v * (v.dot(gs) / eig.eigenvalues()(i));
  }
  return {step_s(0), step_s(1), step_s(2) / o.rotation_scale_m};
}

SE2 Add(const SE2& pose, const Eigen::Vector3d& step) {
  return {pose.x() + step(0), pose.y() + step(1), pose.theta() + step(2)};
}

bool BeyondBounds(const SE2& pose, const SE2& guess, const WeightedScanMatcherOptions& o) {
  return (pose.translation() - guess.translation()).Norm() > o.max_correction_m ||
         std::abs(geometry::AngleDiff(pose.theta(), guess.theta())) > o.max_correction_rad;
}

}  // namespace

std::string_view ToString(MatchStatus status) {
  switch (status) {
    case MatchStatus::kOk:
      return "ok";
    case MatchStatus::kTooFewPoints:
      return "too few points";
    case MatchStatus::kTooFewCorrespondences:
      return "too few correspondences";
    case MatchStatus::kLowOverlap:
      return "low overlap";
    case MatchStatus::kNotConstrained:
      return "not constrained";
    case MatchStatus::kDiverged:
      return "diverged";
  }
  return "unknown";
}

WeightedScanMatcher::WeightedScanMatcher(const WeightedScanMatcherOptions& options)
    : options_(options) {}

PreparedScan WeightedScanMatcher::Prepare(const scan::LaserScan& scan) const {
  return matching::Prepare(scan, options_.model);
}

MatchResult WeightedScanMatcher::Match(const PreparedScan& reference,
                                       const scan::LaserScan& current,
                                       const SE2& initial_guess) const {
  return Match(reference, Prepare(current), initial_guess);
}

MatchResult WeightedScanMatcher::Match(const scan::LaserScan& reference,
                                       const scan::LaserScan& current,
                                       const SE2& initial_guess) const {
  return Match(Prepare(reference), Prepare(current), initial_guess);
}

namespace {

// Covariance of the displacement, the paper's (sum w J^T J)^-1 (times the chi^2/dof factor),
// from the scaled eigen-decomposition. Weak directions are left out of the inverse, and the
// sliding-range variance is put on the weak axis instead: a pure translation along the
// corridor (or a pure rotation), so that the widening does not leak into the other axes.
void FillCovariance(const Accumulator& acc, const Eigen::Vector3d& weak_axis, double weak_sigma,
                    int weak_count, const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& eig,
                    const WeightedScanMatcherOptions& o, MatchResult& out) {
  const int dof = std::max(1, acc.rows - 3);
  const double scale = o.scale_covariance_by_residual ? std::max(1.0, acc.chi2 / dof) : 1.0;
  Eigen::Matrix3d cov_s = Eigen::Matrix3d::Zero();
  for (int i = weak_count; i < 3; ++i) {
    const Eigen::Vector3d v = eig.eigenvectors().col(i);
    cov_s += (scale / eig.eigenvalues()(i)) * v * v.transpose();
  }
  const Eigen::Vector3d d(1.0, 1.0, 1.0 / o.rotation_scale_m);
  out.covariance = d.asDiagonal() * cov_s * d.asDiagonal();
  if (weak_count > 0) out.covariance += weak_sigma * weak_sigma * weak_axis * weak_axis.transpose();
  for (int i = 1; i < weak_count; ++i)
    out.covariance += Eigen::Matrix3d::Identity();  // unconstrained
  out.quality.covariance_scale = scale;
}

}  // namespace

namespace {

struct IterationState {
  SE2 pose;
  Eigen::Vector3d last_step = Eigen::Vector3d::Zero();
  Accumulator last;  // the last iteration's pairs (at the pose before the last step)
  bool last_at_final_gate = false;
  int iterations = 0;
  int correspondences = 0;
  bool converged = false;
  MatchStatus failure = MatchStatus::kOk;  // kOk while no failure
};

// The paper's iteration: re-pair and re-solve until the displacement settles; the gate shrinks
// from initial_gate_m to final_gate_m, rejecting outliers ever more strictly.
template <typename Ref>
IterationState Iterate(const Ref& ref, const PreparedScan& cur, const SE2& guess,
                       const WeightedScanMatcherOptions& o) {
  IterationState s;
  s.pose = guess;
  double gate = o.initial_gate_m;
  int at_final_gate = 0;
  for (int it = 1; it <= o.max_iterations; ++it) {
    s.iterations = it;
    const Accumulator acc = Pass(ref, cur, s.pose, gate, o, nullptr);
    s.correspondences = acc.n;
    if (acc.n < o.min_correspondences) {
      s.failure = MatchStatus::kTooFewCorrespondences;
      return s;
    }
    s.last = acc;
    s.last_at_final_gate = gate <= o.final_gate_m;
    const Eigen::Vector3d previous = s.last_step;
    Eigen::Vector3d step = SolveStep(acc, o);
    // A pair flipping between two neighbours makes a 2-cycle: settle half-way and stop.
    const bool cycle = gate <= o.final_gate_m && (step + previous).norm() < 1e-3 * step.norm() &&
                       std::hypot(step(0), step(1)) < 10.0 * o.converged_step_m;
    if (cycle) step *= 0.5;
    s.pose = Add(s.pose, step);
    s.last_step = step;
    if (BeyondBounds(s.pose, guess, o)) {
      s.failure = MatchStatus::kDiverged;
      return s;
    }
    // Settled: below the tolerances, or (a longer limit cycle among flipping pairs) below ten
    // times them after five iterations at the final gate.
    const double tol = at_final_gate >= 5 ? 10.0 : 1.0;
    const bool small = std::hypot(step(0), step(1)) < tol * o.converged_step_m &&
                       std::abs(step(2)) < tol * o.converged_step_rad;
    if ((small && gate <= o.final_gate_m) || cycle) {
      s.converged = true;
      return s;
    }
    at_final_gate += gate <= o.final_gate_m;
    // Shrink the gate, faster when the step shows the pose is already close.
    const double motion_m = std::hypot(step(0), step(1)) + o.rotation_scale_m * std::abs(step(2));
    gate = std::max(o.final_gate_m,
                    std::min(gate * o.gate_shrink, o.final_gate_m + o.gate_step_factor * motion_m));
  }
  return s;
}

// The weak axis: a pure translation along the weak eigenvector's translational part, with the
// sliding range (uniform over the matched extent, clamped) as sigma; when the weak direction
// is mostly rotational (a round room), a pure rotation with max_degenerate_sigma_rad.
struct WeakAxis {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double sigma = 0.0;
};

WeakAxis MakeWeakAxis(const Extent& extent, int n, double trans_norm,
                      const WeightedScanMatcherOptions& o) {
  WeakAxis w;
  if (trans_norm < 0.5) {
    w.axis = Eigen::Vector3d::UnitZ();
    w.sigma = o.max_degenerate_sigma_rad;
    return w;
  }
  w.axis = Eigen::Vector3d(extent.dir.x, extent.dir.y, 0.0);
  const double span = n > 0 ? extent.hi - extent.lo : 0.0;
  w.sigma = std::clamp(span / kSqrt12, o.min_degenerate_sigma_m, o.max_degenerate_sigma_m);
  return w;
}

MatchStatus Classify(const MatchQuality& q, const IterationState& s,
                     const WeightedScanMatcherOptions& o) {
  if (q.correspondences < o.min_correspondences) return MatchStatus::kTooFewCorrespondences;
  if (q.overlap_ratio < o.min_overlap_ratio) return MatchStatus::kLowOverlap;
  if (q.degenerate_directions > 1) return MatchStatus::kNotConstrained;
  const bool still_moving = std::hypot(s.last_step(0), s.last_step(1)) > 100.0 * o.converged_step_m;
  if (!s.converged && still_moving) return MatchStatus::kDiverged;
  return MatchStatus::kOk;
}

template <typename Ref>
MatchResult MatchImpl(const Ref& reference, const PreparedScan& current, const SE2& initial_guess,
                      const WeightedScanMatcherOptions& o) {
  MatchResult out;
  out.reference_T_current = initial_guess;
  if (static_cast<int>(Points(reference).size()) < o.min_points ||
      static_cast<int>(current.points.size()) < o.min_points) {
    out.status = MatchStatus::kTooFewPoints;
    return out;
  }
  const IterationState s = Iterate(reference, current, initial_guess, o);
  MatchQuality& q = out.quality;
  out.reference_T_current = s.pose;
  q.iterations = s.iterations;
  q.converged = s.converged;
  q.correspondences = s.correspondences;
  if (s.failure != MatchStatus::kOk) {
    out.status = s.failure;
    return out;
  }
  // The last iteration's pairs describe the result when it converged at the final gate (the
  // pose has moved by less than the tolerance since) and nothing is weak; otherwise one more
  // pass at the estimate, which also measures the extent along the weak direction.
  const auto last = ScaledEigen(s.last.h, o.rotation_scale_m);
  const Eigen::Vector3d v0 = last.eigenvectors().col(0);
  const double trans_norm = std::hypot(v0(0), v0(1));
  Extent extent;
  extent.dir = trans_norm > 1e-9 ? Point2{v0(0) / trans_norm, v0(1) / trans_norm} : Point2{1, 0};
  const bool reuse = s.converged && s.last_at_final_gate &&
                     !IsWeak(last.eigenvalues(), 0, o.degenerate_eigen_ratio);
  const Accumulator fin =
      reuse ? s.last : Pass(reference, current, s.pose, o.final_gate_m, o, &extent);
  const auto eig = ScaledEigen(fin.h, o.rotation_scale_m);
  q.correspondences = fin.n;
  q.overlap_ratio = static_cast<double>(fin.n) / static_cast<double>(current.points.size());
  q.residual_rms_m = fin.n > 0 ? std::sqrt(fin.sum_r2 / fin.n) : 0.0;
  q.information_eigenvalues = eig.eigenvalues();
  q.information_eigenvectors = eig.eigenvectors();
  for (int i = 0; i < 3; ++i)
    q.degenerate_directions += IsWeak(eig.eigenvalues(), i, o.degenerate_eigen_ratio);
  const Eigen::Vector3d w0 = eig.eigenvectors().col(0);
  if (q.degenerate_directions > 0) q.degenerate_direction = w0.x() < 0.0 ? -w0 : w0;
  const WeakAxis weak = MakeWeakAxis(extent, fin.n, trans_norm, o);
  FillCovariance(fin, weak.axis, weak.sigma, q.degenerate_directions, eig, o, out);
  out.status = Classify(q, s, o);
  return out;
}

}  // namespace

MatchResult WeightedScanMatcher::Match(const PreparedScan& reference, const PreparedScan& current,
                                       const SE2& initial_guess) const {
  return MatchImpl(reference, current, initial_guess, options_);
}

MatchResult WeightedScanMatcher::Match(const LocalMap& reference, const PreparedScan& current,
                                       const SE2& initial_guess) const {
  return MatchImpl(reference, current, initial_guess, options_);
}

}  // namespace manifold::matching
