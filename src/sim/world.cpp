#include "sim/world.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace manifold::sim {

using geometry::Point2;

OccupancyMap::OccupancyMap(int width, int height, double resolution_m, Point2 origin)
    : width_(std::max(0, width)),
      height_(std::max(0, height)),
      resolution_m_(resolution_m),
      origin_(origin),
      cells_(static_cast<std::size_t>(width_) * height_, 0) {}

void OccupancyMap::SetBlocked(int col, int row, bool blocked) {
  if (col < 0 || row < 0 || col >= width_ || row >= height_) return;
  cells_[static_cast<std::size_t>(row) * width_ + col] = blocked ? 1 : 0;
}

bool OccupancyMap::Inside(double x, double y) const {
  return x >= origin_.x && y >= origin_.y && x < origin_.x + width_m() &&
         y < origin_.y + height_m();
}

int OccupancyMap::Col(double x) const {
  const double c = std::floor((x - origin_.x) / resolution_m_);
  return static_cast<int>(std::clamp(c, -1.0, static_cast<double>(width_)));
}

int OccupancyMap::Row(double y) const {
  const double r = std::floor((y - origin_.y) / resolution_m_);
  return static_cast<int>(std::clamp(r, -1.0, static_cast<double>(height_)));
}

std::size_t OccupancyMap::CountBlocked() const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), 1));
}

namespace {

// State of an Amanatides-Woo traversal in cell units: t is the ray parameter (cells travelled).
struct Traversal {
  int col, row, step_col, step_row;
  double t_max_x, t_max_y, t_delta_x, t_delta_y;
};

Traversal StartTraversal(double gx, double gy, double dx, double dy) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Traversal tr;
  tr.col = static_cast<int>(std::floor(gx));
  tr.row = static_cast<int>(std::floor(gy));
  tr.step_col = dx > 0 ? 1 : -1;
  tr.step_row = dy > 0 ? 1 : -1;
  tr.t_delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
  tr.t_delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
  tr.t_max_x = dx > 0 ? (tr.col + 1 - gx) / dx : (dx < 0 ? (tr.col - gx) / dx : kInf);
  tr.t_max_y = dy > 0 ? (tr.row + 1 - gy) / dy : (dy < 0 ? (tr.row - gy) / dy : kInf);
  return tr;
}

// Steps the traversal into the next cell, again and again, calling step(col, row, t) with the
// ray parameter t at which the ray enters that cell, while step returns true.
template <typename Step>
void Walk(Traversal tr, Step&& step) {
  while (true) {
    double t;
    if (tr.t_max_x < tr.t_max_y) {
      t = tr.t_max_x;
      tr.t_max_x += tr.t_delta_x;
      tr.col += tr.step_col;
    } else {
      t = tr.t_max_y;
      tr.t_max_y += tr.t_delta_y;
      tr.row += tr.step_row;
    }
    if (!step(tr.col, tr.row, t)) return;
  }
}

}  // namespace

double OccupancyMap::CastRay(Point2 from, double angle_rad, double max_range_m) const {
  const double gx = (from.x - origin_.x) / resolution_m_;
  const double gy = (from.y - origin_.y) / resolution_m_;
  if (!(gx >= 0 && gy >= 0 && gx < width_ && gy < height_)) return max_range_m;
  const Traversal tr = StartTraversal(gx, gy, std::cos(angle_rad), std::sin(angle_rad));
  const std::uint8_t* cells = cells_.data();
  if (cells[static_cast<std::ptrdiff_t>(tr.row) * width_ + tr.col]) return 0.0;
  const double max_t = max_range_m / resolution_m_;
  double range = max_range_m;
  Walk(tr, [&](int col, int row, double t) {
    if (col < 0 || col >= width_ || row < 0 || row >= height_ || t > max_t) return false;
    if (!cells[static_cast<std::ptrdiff_t>(row) * width_ + col]) return true;
    range = t * resolution_m_;
    return false;
  });
  return range;
}

bool OccupancyMap::LineOfSight(Point2 a, Point2 b) const {
  if (Occupied(a.x, a.y) || Occupied(b.x, b.y)) return false;
  const Point2 d = b - a;
  const double length = d.Norm();
  if (length <= 0.0) return true;
  const double gx = (a.x - origin_.x) / resolution_m_;
  const double gy = (a.y - origin_.y) / resolution_m_;
  const double max_t = length / resolution_m_;
  bool clear = true;
  Walk(StartTraversal(gx, gy, d.x / length, d.y / length), [&](int col, int row, double t) {
    if (t >= max_t) return false;
    clear = !Blocked(col, row);
    return clear;
  });
  return clear;
}

bool OccupancyMap::DiscCollides(Point2 centre, double radius_m) const {
  const double r2 = radius_m * radius_m;
  const int c0 = Col(centre.x - radius_m), c1 = Col(centre.x + radius_m);
  const int r0 = Row(centre.y - radius_m), r1 = Row(centre.y + radius_m);
  for (int row = r0; row <= r1; ++row) {
    const double y0 = origin_.y + row * resolution_m_;
    const double ny = std::clamp(centre.y, y0, y0 + resolution_m_) - centre.y;
    if (ny * ny >= r2) continue;
    for (int col = c0; col <= c1; ++col) {
      if (!Blocked(col, row)) continue;
      const double x0 = origin_.x + col * resolution_m_;
      const double nx = std::clamp(centre.x, x0, x0 + resolution_m_) - centre.x;
      if (nx * nx + ny * ny < r2) return true;
    }
  }
  return false;
}

const StartPose* World::FindStart(const std::string& tag) const {
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string wanted = lower(tag);
  for (const StartPose& s : start_poses) {
    if (lower(s.tag) == wanted) return &s;
  }
  return nullptr;
}

}  // namespace manifold::sim
