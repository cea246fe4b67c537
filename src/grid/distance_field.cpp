#include "grid/distance_field.h"

#include <algorithm>
#include <cmath>

namespace manifold::grid {
namespace {

constexpr double kInfinity = 1e20;

// 1-D squared distance transform of f (Felzenszwalb & Huttenlocher, Algorithm 1): the lower
// envelope of the parabolas (q - p)^2 + f(p). f is read and written through `at`.
template <typename At>
void Transform1D(int n, At&& at, std::vector<double>& f, std::vector<double>& z,
                 std::vector<int>& v) {
  for (int q = 0; q < n; ++q) f[q] = at(q);
  int k = 0;
  v[0] = 0;
  z[0] = -kInfinity;
  z[1] = kInfinity;
  for (int q = 1; q < n; ++q) {
    double s = 0.0;
    while (true) {
      const int p = v[k];
      s = ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * (q - p));
      if (s > z[k]) break;  // z[0] = -infinity ends the loop
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfinity;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double d = q - v[k];
    at(q) = d * d + f[v[k]];
  }
}

}  // namespace

DistanceField DistanceField::FromRaster(const std::vector<bool>& occupied, int width, int height,
                                        geometry::Point2 origin_world, double resolution_m,
                                        double max_distance_m) {
  DistanceField field;
  field.width_ = width;
  field.height_ = height;
  field.origin_ = origin_world;
  field.resolution_m_ = resolution_m;
  field.max_distance_m_ = max_distance_m;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  std::vector<double> sq(n);
  for (std::size_t i = 0; i < n; ++i) sq[i] = occupied[i] ? 0.0 : kInfinity;
  const int longest = std::max(width, height);
  std::vector<double> f(longest), z(longest + 1);
  std::vector<int> v(longest);
  for (int x = 0; x < width; ++x) {
    Transform1D(
        height, [&](int y) -> double& { return sq[static_cast<std::size_t>(y) * width + x]; }, f, z,
        v);
  }
  for (int y = 0; y < height; ++y) {
    Transform1D(
        width, [&](int x) -> double& { return sq[static_cast<std::size_t>(y) * width + x]; }, f, z,
        v);
  }
  field.distance_m_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    field.distance_m_[i] =
        static_cast<float>(std::min(max_distance_m, std::sqrt(sq[i]) * resolution_m));
  }
  return field;
}

DistanceField DistanceField::FromOccupied(const OccupancyGrid& grid, double max_distance_m) {
  std::vector<bool> occupied(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      occupied[grid.Linear({x, y})] = grid.State({x, y}) == CellState::kOccupied;
    }
  }
  return FromRaster(occupied, grid.width(), grid.height(), grid.origin(), grid.resolution_m(),
                    max_distance_m);
}

double DistanceField::Distance(CellIndex c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return max_distance_m_;
  return distance_m_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

double DistanceField::DistanceAt(geometry::Point2 p) const {
  return Distance({static_cast<int>(std::floor((p.x - origin_.x) / resolution_m_)),
                   static_cast<int>(std::floor((p.y - origin_.y) / resolution_m_))});
}

}  // namespace manifold::grid
