#include "matching/correlative_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace manifold::matching {
namespace {

using geometry::Point2;
using geometry::SE2;

// Smoothed occupancy lookup of the reference points: cell value exp(-d^2 / 2 sigma^2) of the
// distance to the nearest point within a few cells.
class LookupTable {
 public:
  LookupTable(const PreparedScan& ref, double resolution_m, double sigma_m, double margin_m)
      : res_(resolution_m) {
    double min_x = std::numeric_limits<double>::max(), min_y = min_x;
    double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
    for (const PreparedPoint& p : ref.points) {
      min_x = std::min(min_x, p.p.x), max_x = std::max(max_x, p.p.x);
      min_y = std::min(min_y, p.p.y), max_y = std::max(max_y, p.p.y);
    }
    origin_ = {min_x - margin_m, min_y - margin_m};
    width_ = static_cast<int>((max_x - min_x + 2 * margin_m) / res_) + 1;
    height_ = static_cast<int>((max_y - min_y + 2 * margin_m) / res_) + 1;
    cells_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
    const int reach = static_cast<int>(std::ceil(3.0 * sigma_m / res_));
    for (const PreparedPoint& p : ref.points) Stamp(p.p, reach, sigma_m);
  }

  // The cell of q: x = (q.x - origin) / resolution rounded (and y); it may lie off the table.
  int CellX(double qx) const { return static_cast<int>(std::floor((qx - origin_.x) / res_ + 0.5)); }
  int CellY(double qy) const { return static_cast<int>(std::floor((qy - origin_.y) / res_ + 0.5)); }
  int width() const { return width_; }
  int height() const { return height_; }
  const float* Row(int y) const { return cells_.data() + static_cast<std::size_t>(y) * width_; }

 private:
  void Stamp(const Point2& p, int reach, double sigma_m) {
    const int cx = static_cast<int>((p.x - origin_.x) / res_ + 0.5);
    const int cy = static_cast<int>((p.y - origin_.y) / res_ + 0.5);
    for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
      for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
        const Point2 c{origin_.x + x * res_, origin_.y + y * res_};
        const float v =
            static_cast<float>(std::exp(-(c - p).SquaredNorm() / (2.0 * sigma_m * sigma_m)));
        float& cell = cells_[static_cast<std::size_t>(y) * width_ + x];
        cell = std::max(cell, v);
      }
    }
  }

  double res_;
  Point2 origin_;
  int width_ = 0, height_ = 0;
  std::vector<float> cells_;
};

}  // namespace

CorrelativeMatcher::CorrelativeMatcher(const CorrelativeMatcherOptions& options)
    : options_(options), refiner_(options.refine) {}

SE2 CorrelativeMatcher::Search(const PreparedScan& reference, const PreparedScan& current,
                               const SE2& initial_guess) const {
  const CorrelativeMatcherOptions& o = options_;
  if (reference.points.empty() || current.points.empty()) return initial_guess;
  const LookupTable table(reference, o.resolution_m, o.smoothing_sigma_m, o.linear_window_m);
  const int nt = static_cast<int>(o.angular_window_rad / o.angular_step_rad);
  const int nl = static_cast<int>(o.linear_window_m / o.resolution_m);
  const int side = 2 * nl + 1;
  // Per rotation, every translation's score at once: each current point adds the table's row
  // segment under it (translations step by one cell) to the scores, points in scan order, so
  // that every pose sums the same values in the same order as scoring it alone would.
  std::vector<double> scores(static_cast<std::size_t>(side) * side);
  double best_score = -1.0;
  SE2 best = initial_guess;
  for (int it = -nt; it <= nt; ++it) {
    const SE2 rot(0.0, 0.0, initial_guess.theta() + it * o.angular_step_rad);
    std::fill(scores.begin(), scores.end(), 0.0);
    for (std::size_t k = 0; k < current.points.size(); k += std::max(1, o.point_stride)) {
      const Point2 q = rot.Rotate(current.points[k].p) + initial_guess.translation();
      // Translation (ix, iy) puts the point in cell (cx + ix, cy + iy); off the table it adds
      // nothing.
      const int cx = table.CellX(q.x), cy = table.CellY(q.y);
      const int ix0 = std::max(-nl, -cx), ix1 = std::min(nl, table.width() - 1 - cx);
      for (int iy = std::max(-nl, -cy); iy <= std::min(nl, table.height() - 1 - cy); ++iy) {
        const float* row = table.Row(cy + iy) + cx;
        double* out = scores.data() + static_cast<std::size_t>(iy + nl) * side + nl;
        for (int ix = ix0; ix <= ix1; ++ix) out[ix] += row[ix];
      }
    }
    for (int iy = -nl; iy <= nl; ++iy) {
      for (int ix = -nl; ix <= nl; ++ix) {
        const double score = scores[static_cast<std::size_t>(iy + nl) * side + ix + nl];
        if (score > best_score) {
          best_score = score;
          best = SE2(initial_guess.x() + ix * o.resolution_m,
                     initial_guess.y() + iy * o.resolution_m, rot.theta());
        }
      }
    }
  }
  return best;
}

MatchResult CorrelativeMatcher::Match(const PreparedScan& reference, const PreparedScan& current,
                                      const SE2& initial_guess) const {
  MatchResult r = refiner_.Match(reference, current, Search(reference, current, initial_guess));
  return r;
}

}  // namespace manifold::matching
