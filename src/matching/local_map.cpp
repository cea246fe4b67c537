#include "matching/local_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace manifold::matching {

namespace {

using geometry::Point2;

std::int64_t VoxelKey(const Point2& p, double voxel_m) {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x / voxel_m));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y / voxel_m));
  return (ix << 32) ^ (iy & 0xffffffff);
}

// No voxel has this key: floor(x / voxel) would have to be -2^31 with iy's bits all clear.
constexpr std::int64_t kEmptyKey = std::numeric_limits<std::int64_t>::min();

std::size_t Slot(std::int64_t key, std::size_t mask) {
  // A 64-bit mix (the finaliser of MurmurHash3) so that neighbouring voxels spread.
  auto h = static_cast<std::uint64_t>(key);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return static_cast<std::size_t>(h) & mask;
}

// The point in the map frame: position, normal and tangent rotated, covariance R C R^T.
PreparedPoint Placed(const PreparedPoint& in, const geometry::SE2& t) {
  PreparedPoint out = in;
  out.p = t * in.p;
  out.normal = t.Rotate(in.normal);
  out.tangent = t.Rotate(in.tangent);
  const double c = t.cos(), s = t.sin();
  // R C R^T for C = [[xx, xy], [xy, yy]].
  const double a = c * in.cov_xx - s * in.cov_xy, b = c * in.cov_xy - s * in.cov_yy;
  const double d = s * in.cov_xx + c * in.cov_xy, e = s * in.cov_xy + c * in.cov_yy;
  out.cov_xx = a * c - b * s;
  out.cov_xy = a * s + b * c;
  out.cov_yy = d * s + e * c;
  return out;
}

}  // namespace

LocalMap::LocalMap(const LocalMapOptions& options) : options_(options) {}

void LocalMap::Add(const PreparedScan& scan, const geometry::SE2& map_T_robot) {
  ++scans_;
  // Keep the table at most half full for every point this scan may add.
  if (2 * (voxels_ + scan.points.size()) > voxel_point_.size()) {
    std::size_t size = 64;
    while (size < 2 * (voxels_ + scan.points.size())) size *= 2;
    std::vector<std::pair<std::int64_t, std::uint32_t>> table(size, {kEmptyKey, 0});
    for (const auto& entry : voxel_point_) {
      if (entry.first == kEmptyKey) continue;
      std::size_t i = Slot(entry.first, size - 1);
      while (table[i].first != kEmptyKey) i = (i + 1) & (size - 1);
      table[i] = entry;
    }
    voxel_point_ = std::move(table);
  }
  const std::size_t mask = voxel_point_.size() - 1;
  for (const PreparedPoint& in : scan.points) {
    PreparedPoint pt = Placed(in, map_T_robot);
    const std::int64_t key = VoxelKey(pt.p, options_.voxel_m);
    std::size_t i = Slot(key, mask);
    while (voxel_point_[i].first != kEmptyKey && voxel_point_[i].first != key) i = (i + 1) & mask;
    if (voxel_point_[i].first == kEmptyKey) {  // a fresh voxel: the first point wins it...
      voxel_point_[i] = {key, static_cast<std::uint32_t>(points_.size())};
      ++voxels_;
      points_.push_back(pt);
    } else if (pt.has_normal && !points_[voxel_point_[i].second].has_normal) {
      points_[voxel_point_[i].second] = pt;  // ...unless it had no normal and this one has
    }
  }
}

void LocalMap::Build() {
  voxel_point_.clear();
  voxels_ = 0;
  cell_start_.clear();
  order_.clear();
  width_ = height_ = 0;
  if (points_.empty()) return;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  min_x_ = min_y_ = std::numeric_limits<double>::max();
  for (const PreparedPoint& p : points_) {
    min_x_ = std::min(min_x_, p.p.x), max_x = std::max(max_x, p.p.x);
    min_y_ = std::min(min_y_, p.p.y), max_y = std::max(max_y, p.p.y);
  }
  const double c = options_.cell_m;
  width_ = static_cast<int>((max_x - min_x_) / c) + 1;
  height_ = static_cast<int>((max_y - min_y_) / c) + 1;
  std::vector<std::uint32_t> cell_of(points_.size());
  cell_start_.assign(static_cast<std::size_t>(width_) * height_ + 1, 0);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int cx = static_cast<int>((points_[i].p.x - min_x_) / c);
    const int cy = static_cast<int>((points_[i].p.y - min_y_) / c);
    cell_of[i] = static_cast<std::uint32_t>(cy * width_ + cx);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t k = 1; k < cell_start_.size(); ++k) cell_start_[k] += cell_start_[k - 1];
  order_.resize(points_.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    order_[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
}

int LocalMap::FindNearest(const Point2& q, double gate_m) const {
  if (width_ == 0) return -1;
  const double c = options_.cell_m;
  const int x0 = std::max(0, static_cast<int>(std::floor((q.x - gate_m - min_x_) / c)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::floor((q.x + gate_m - min_x_) / c)));
  const int y0 = std::max(0, static_cast<int>(std::floor((q.y - gate_m - min_y_) / c)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor((q.y + gate_m - min_y_) / c)));
  int best = -1;
  double best_d2 = gate_m * gate_m;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t cell = static_cast<std::size_t>(y) * width_ + x;
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const Point2& p = points_[order_[k]].p;
        const double dx = p.x - q.x, dy = p.y - q.y;
        const double d2 = dx * dx + dy * dy;
        if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(order_[k]);
      }
    }
  }
  return best;
}

}  // namespace manifold::matching
