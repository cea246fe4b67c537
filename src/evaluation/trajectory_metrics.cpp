#include "evaluation/trajectory_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace manifold::evaluation {

namespace {

using geometry::Point2;
using geometry::SE2;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct ErrorSamples {
  std::vector<double> trans, trans_sq, rot, rot_sq;
  void Add(const SE2& e) {
    const double t = e.translation().Norm();
    const double r = std::abs(e.theta()) * kRadToDeg;
    trans.push_back(t);
    trans_sq.push_back(t * t);
    rot.push_back(r);
    rot_sq.push_back(r * r);
  }
  RelationErrorStats Stats() const {
    return {ComputeMeanStd(trans), ComputeMeanStd(trans_sq), ComputeMeanStd(rot),
            ComputeMeanStd(rot_sq)};
  }
};

void SortByTime(std::vector<TimedPose>& poses) {
  std::stable_sort(poses.begin(), poses.end(), [](const TimedPose& a, const TimedPose& b) {
    return a.timestamp_s < b.timestamp_s;
  });
}

}  // namespace

MeanStd ComputeMeanStd(const std::vector<double>& values) {
  MeanStd out;
  if (values.empty()) return out;
  double sum = 0.0;
  for (const double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  if (values.size() < 2) return out;
  double ss = 0.0;
  for (const double v : values) ss += (v - out.mean) * (v - out.mean);
  out.std = std::sqrt(ss / static_cast<double>(values.size() - 1));
  return out;
}

SE2 KummerleError(const SE2& estimated, const SE2& reference) {
  return reference.Inverse() * estimated;
}

SE2 CartographerError(const SE2& estimated, const SE2& reference) {
  return estimated * reference.Inverse();
}

const TimedPose* FindNearest(const std::vector<TimedPose>& sorted, double t, double max_dt_s) {
  auto it = std::lower_bound(sorted.begin(), sorted.end(), t,
                             [](const TimedPose& p, double v) { return p.timestamp_s < v; });
  const TimedPose* best = nullptr;
  double best_dt = max_dt_s;
  if (it != sorted.end() && std::abs(it->timestamp_s - t) <= best_dt) {
    best = &*it;
    best_dt = std::abs(it->timestamp_s - t);
  }
  if (it != sorted.begin() && std::abs(std::prev(it)->timestamp_s - t) <= best_dt) {
    best = &*std::prev(it);
  }
  return best;
}

RelationsResult EvaluateRelations(std::vector<TimedPose> trajectory,
                                  const std::vector<PoseRelation>& relations,
                                  const RelationsOptions& options) {
  SortByTime(trajectory);
  RelationsResult result;
  ErrorSamples kummerle, cartographer;
  for (const auto& rel : relations) {
    const TimedPose* p1 = FindNearest(trajectory, rel.t1_s, options.max_time_diff_s);
    const TimedPose* p2 = FindNearest(trajectory, rel.t2_s, options.max_time_diff_s);
    if (p1 == nullptr || p2 == nullptr) {
      ++result.skipped;
      continue;
    }
    const SE2 estimated = geometry::Between(p1->pose, p2->pose);
    kummerle.Add(KummerleError(estimated, rel.t1_T_t2));
    cartographer.Add(CartographerError(estimated, rel.t1_T_t2));
    ++result.used;
  }
  result.kummerle = kummerle.Stats();
  result.cartographer = cartographer.Stats();
  return result;
}

SE2 AlignPoints(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  if (a.empty() || a.size() != b.size()) return SE2::Identity();
  Point2 ca, cb;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ca = ca + a[i];
    cb = cb + b[i];
  }
  const double inv_n = 1.0 / static_cast<double>(a.size());
  ca = ca * inv_n;
  cb = cb * inv_n;
  // The rotation maximising Σ (b_i − cb)·R(a_i − ca): θ = atan2(Σ cross, Σ dot).
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Point2 da = a[i] - ca, db = b[i] - cb;
    dot += da.Dot(db);
    cross += da.Cross(db);
  }
  const double theta = std::atan2(cross, dot);
  const SE2 rotation(0.0, 0.0, theta);
  const Point2 t = cb - rotation * ca;
  return SE2(t.x, t.y, theta);
}

PoseAgreement ComparePoses(std::vector<TimedPose> estimate, const std::vector<TimedPose>& reference,
                           const PoseAgreementOptions& options) {
  SortByTime(estimate);
  PoseAgreement out;
  std::vector<SE2> est, ref;
  for (const auto& r : reference) {
    const TimedPose* e = FindNearest(estimate, r.timestamp_s, options.max_time_diff_s);
    if (e == nullptr) {
      ++out.unmatched;
      continue;
    }
    est.push_back(e->pose);
    ref.push_back(r.pose);
  }
  out.matched = est.size();
  if (est.empty()) return out;
  if (options.align) {
    std::vector<Point2> a, b;
    for (std::size_t i = 0; i < est.size(); ++i) {
      a.push_back(est[i].translation());
      b.push_back(ref[i].translation());
    }
    out.reference_T_estimate = AlignPoints(a, b);
  }
  double sum_sq = 0.0, sum = 0.0, rot_sq = 0.0;
  for (std::size_t i = 0; i < est.size(); ++i) {
    const SE2 aligned = out.reference_T_estimate * est[i];
    const double d = (aligned.translation() - ref[i].translation()).Norm();
    const double dr = geometry::AngleDiff(aligned.theta(), ref[i].theta()) * kRadToDeg;
    sum_sq += d * d;
    sum += d;
    rot_sq += dr * dr;
    out.ate_max_m = std::max(out.ate_max_m, d);
  }
  const double n = static_cast<double>(est.size());
  out.ate_rmse_m = std::sqrt(sum_sq / n);
  out.ate_mean_m = sum / n;
  out.rot_rmse_deg = std::sqrt(rot_sq / n);
  return out;
}

}  // namespace manifold::evaluation
