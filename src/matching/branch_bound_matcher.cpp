#include "matching/branch_bound_matcher.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace manifold::matching {

using geometry::Point2;
using geometry::SE2;

struct BranchBoundMatcher::Candidate {
  int angle = 0;  // index into the rotations
  int ox = 0, oy = 0;  // translation offset in cells
  double score = 0.0;
};

namespace {

// Rounds to the nearest integer without a libm call (values are far above -1e6).
inline int Round(double v) { return static_cast<int>(v + 1e6 + 0.5) - 1000000; }

}  // namespace

BranchBoundMatcher::BranchBoundMatcher(const std::vector<Point2>& reference, Point2 region_min,
                                       Point2 region_max, const BranchBoundOptions& options,
                                       double max_linear_m)
    : options_(options) {
  const double res = options_.resolution_m;
  // Levels beyond the one whose cell spans the whole window are never used.
  const double cells = 2.0 * std::ceil(std::min(max_linear_m, 1e6) / res) + 1.0;
  options_.levels = std::clamp(static_cast<int>(std::ceil(std::log2(cells))) + 1, 1,
                               std::max(1, options_.levels));
  const double reach_m = 3.0 * options_.blur_sigma_m;
  origin_ = region_min;
  width_ = std::max(1, static_cast<int>(std::ceil((region_max.x - region_min.x) / res)) + 1);
  height_ = std::max(1, static_cast<int>(std::ceil((region_max.y - region_min.y) / res)) + 1);
  pad_ = 1 << (std::max(1, options_.levels) - 1);
  const int stride = width_ + pad_;
  const int rows = height_ + pad_;
  const std::size_t size = static_cast<std::size_t>(stride) * rows;
  auto fine = std::make_unique<float[]>(size);
  const int reach = static_cast<int>(std::ceil(reach_m / res));
  const double inv_two_var = 1.0 / (2.0 * options_.blur_sigma_m * options_.blur_sigma_m);
  // exp(-d^2 / 2 sigma^2) tabulated over d^2 up to the reach (the stamping's hot loop).
  constexpr int kTable = 1024;
  const double max_d2 = 2.0 * (reach + 1) * (reach + 1) * res * res;
  std::vector<float> table(kTable + 1);
  for (int k = 0; k <= kTable; ++k) {
    table[k] = static_cast<float>(std::exp(-(max_d2 * k / kTable) * inv_two_var));
  }
  const double to_index = kTable / max_d2;
  std::vector<double> dx2(static_cast<std::size_t>(2 * reach + 1));  // per point: (x - p.x)^2
  for (const Point2& p : reference) {
    if (p.x < region_min.x - reach_m || p.y < region_min.y - reach_m ||
        p.x > region_max.x + reach_m || p.y > region_max.y + reach_m) {
      continue;
    }
    const int cx = Round((p.x - origin_.x) / res), cy = Round((p.y - origin_.y) / res);
    const int x0 = std::max(0, cx - reach), x1 = std::min(width_ - 1, cx + reach);
    for (int x = x0; x <= x1; ++x) {
      const double dx = origin_.x + x * res - p.x;
      dx2[x - x0] = dx * dx;
    }
    for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y) {
      const double dy = origin_.y + y * res - p.y;
      const double dy2 = dy * dy;
      float* row = fine.get() + static_cast<std::size_t>(y + pad_) * stride + pad_;
      for (int x = x0; x <= x1; ++x) {
        const int k = std::min(kTable, static_cast<int>((dx2[x - x0] + dy2) * to_index));
        row[x] = std::max(row[x], table[k]);
      }
    }
  }
  levels_.push_back(std::move(fine));
  // Level h: the maximum over the 2^h x 2^h finest cells from (x, y), from level h - 1's four
  // cells (x, y), (x + s, y), (x, y + s), (x + s, y + s), s = 2^(h-1), those of them inside the
  // grid. Row by row, without a branch per cell; every cell is written (no zeroing first).
  for (int h = 1; h < options_.levels; ++h) {
    const int s = 1 << (h - 1);
    const float* prev = levels_.back().get();
    auto next = std::make_unique_for_overwrite<float[]>(size);
    const int with_right = std::max(0, stride - s);  // columns whose x + s is inside the grid
    for (int yy = 0; yy < rows; ++yy) {
      const float* row = prev + static_cast<std::size_t>(yy) * stride;
      float* out = next.get() + static_cast<std::size_t>(yy) * stride;
      if (yy + s < rows) {
        const float* up = row + static_cast<std::size_t>(s) * stride;
        for (int x = 0; x < with_right; ++x) {
          out[x] = std::max(std::max(row[x], row[x + s]), std::max(up[x], up[x + s]));
        }
        for (int x = with_right; x < stride; ++x) out[x] = std::max(row[x], up[x]);
      } else {
        for (int x = 0; x < with_right; ++x) out[x] = std::max(row[x], row[x + s]);
        for (int x = with_right; x < stride; ++x) out[x] = row[x];
      }
    }
    levels_.push_back(std::move(next));
  }
}

float BranchBoundMatcher::At(int level, int x, int y) const {
  if (x < -pad_ || y < -pad_ || x >= width_ || y >= height_) return 0.0f;
  return levels_[level][static_cast<std::size_t>(y + pad_) * (width_ + pad_) + x + pad_];
}

double BranchBoundMatcher::ScoreCells(const std::vector<int>& cx, const std::vector<int>& cy,
                                      int ox, int oy, int level) const {
  double sum = 0.0;
  for (std::size_t i = 0; i < cx.size(); ++i) sum += At(level, cx[i] + ox, cy[i] + oy);
  return cx.empty() ? 0.0 : sum / static_cast<double>(cx.size());
}

double BranchBoundMatcher::Score(const std::vector<Point2>& current, const SE2& pose) const {
  if (current.empty()) return 0.0;
  double sum = 0.0;
  for (const Point2& p : current) {
    const Point2 q = pose * p;
    sum += At(0, Round((q.x - origin_.x) / options_.resolution_m),
              Round((q.y - origin_.y) / options_.resolution_m));
  }
  return sum / static_cast<double>(current.size());
}

BranchBoundResult BranchBoundMatcher::Match(const std::vector<Point2>& current_all,
                                            const SE2& guess, const SearchWindow& window,
                                            double min_score, const Point2* exclude,
                                            double exclude_radius_m) const {
  BranchBoundResult result;
  result.pose = guess;
  if (current_all.empty()) return result;
  const BranchBoundOptions& o = options_;
  const std::size_t stride = (current_all.size() + o.max_points - 1) / std::max<std::size_t>(1, o.max_points);
  std::vector<Point2> current;
  for (std::size_t i = 0; i < current_all.size(); i += std::max<std::size_t>(1, stride)) {
    current.push_back(current_all[i]);
  }
  // Angular step: the far points move by about one cell (Cartographer's rule).
  std::vector<double> ranges;
  for (const Point2& p : current) ranges.push_back(p.Norm());
  const std::size_t q = std::min(ranges.size() - 1,
                                 static_cast<std::size_t>(o.range_quantile * ranges.size()));
  std::nth_element(ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(q), ranges.end());
  const double d = std::max(ranges[q], o.resolution_m);
  const double step = std::clamp(std::acos(1.0 - o.resolution_m * o.resolution_m / (2.0 * d * d)),
                                 o.min_angular_step_rad, o.max_angular_step_rad);
  const int n_angles = window.angular_rad > 0.0 ? static_cast<int>(std::ceil(window.angular_rad / step)) : 0;
  const double angle_step = n_angles > 0 ? window.angular_rad / n_angles : 0.0;
  const int n = static_cast<int>(std::ceil(window.linear_m / o.resolution_m));
  std::vector<std::vector<int>> cells_x, cells_y;
  std::vector<double> thetas;
  for (int k = -n_angles; k <= n_angles; ++k) {
    const double theta = guess.theta() + k * angle_step;
    const SE2 pose(guess.x(), guess.y(), theta);
    std::vector<int> xs, ys;
    xs.reserve(current.size()), ys.reserve(current.size());
    for (const Point2& p : current) {
      const Point2 w = pose * p;
      xs.push_back(Round((w.x - origin_.x) / o.resolution_m));
      ys.push_back(Round((w.y - origin_.y) / o.resolution_m));
    }
    cells_x.push_back(std::move(xs));
    cells_y.push_back(std::move(ys));
    thetas.push_back(theta);
  }
  const int top = static_cast<int>(levels_.size()) - 1;
  const int top_step = 1 << top;
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < thetas.size(); ++a) {
    for (int oy = -n; oy <= n; oy += top_step) {
      for (int ox = -n; ox <= n; ox += top_step) {
        candidates.push_back({static_cast<int>(a), ox, oy,
                              ScoreCells(cells_x[a], cells_y[a], ox, oy, top)});
      }
    }
  }
  result.scored = candidates.size();
  double best_score = min_score;
  Candidate best;
  bool found = false;
  // Depth-first, best child first; a candidate whose bound does not beat the best leaf is cut.
  auto search = [&](auto&& self, std::vector<Candidate>& list, int level) -> void {
    std::sort(list.begin(), list.end(),
              [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    for (const Candidate& c : list) {
      if (c.score <= best_score) break;
      if (level == 0) {
        if (exclude != nullptr &&
            std::hypot(guess.x() + c.ox * o.resolution_m - exclude->x,
                       guess.y() + c.oy * o.resolution_m - exclude->y) <= exclude_radius_m) {
          continue;  // the excluded peak
        }
        best_score = c.score, best = c, found = true;
        break;  // sorted: the rest score lower
      }
      const int half = 1 << (level - 1);
      std::vector<Candidate> children;
      for (int dy : {0, half}) {
        for (int dx : {0, half}) {
          const int ox = c.ox + dx, oy = c.oy + dy;
          if (ox > n || oy > n) continue;
          children.push_back({c.angle, ox, oy,
                              ScoreCells(cells_x[c.angle], cells_y[c.angle], ox, oy, level - 1)});
        }
      }
      result.scored += children.size();
      self(self, children, level - 1);
    }
  };
  search(search, candidates, top);
  if (!found) return result;
  result.found = true;
  result.score = best_score;
  result.pose = SE2(guess.x() + best.ox * o.resolution_m, guess.y() + best.oy * o.resolution_m,
                    thetas[best.angle]);
  return result;
}

void SearchRegion(const std::vector<Point2>& current, const SE2& guess, const SearchWindow& window,
                  Point2* region_min, Point2* region_max) {
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  double reach = 0.0;  // farthest point: rotating the window moves it by up to reach * angle
  for (const Point2& p : current) {
    const Point2 w = guess * p;
    min_x = std::min(min_x, w.x), max_x = std::max(max_x, w.x);
    min_y = std::min(min_y, w.y), max_y = std::max(max_y, w.y);
    reach = std::max(reach, p.Norm());
  }
  const double grow = window.linear_m + std::min(reach * window.angular_rad, 2.0 * reach) + 0.2;
  if (current.empty()) min_x = max_x = guess.x(), min_y = max_y = guess.y();
  *region_min = {min_x - grow, min_y - grow};
  *region_max = {max_x + grow, max_y + grow};
}

}  // namespace manifold::matching
