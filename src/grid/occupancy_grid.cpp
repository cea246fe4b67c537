#include "grid/occupancy_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace manifold::grid {

float ProbabilityToLogOdds(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

double LogOddsToProbability(float l) {
  return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(l)));
}

OccupancyGrid::OccupancyGrid(const GridOptions& options)
    : options_(options),
      occupied_log_odds_(ProbabilityToLogOdds(options.occupied_probability)),
      free_log_odds_(ProbabilityToLogOdds(options.free_probability)) {
  assert(options.resolution_m > 0.0);
}

OccupancyGrid::OccupancyGrid(const GridOptions& options, geometry::Point2 origin_world, int width,
                             int height)
    : OccupancyGrid(options) {
  assert(width >= 0 && height >= 0);
  growable_ = false;
  Resize(origin_world, width, height);
}

namespace {

bool FiniteBounds(const Bounds& b) { return std::isfinite(b.min.x + b.min.y + b.max.x + b.max.y); }

// Cells along one axis from `from` (on the lattice) to `to`, as a double (no overflow).
double Cells(double from, double to, double res) {
  return std::max(1.0, std::ceil((to - from) / res - 1e-9));
}

std::string CellsText(double w, double h) {
  return std::to_string(static_cast<long long>(std::min(w, 1e15))) + " x " +
         std::to_string(static_cast<long long>(std::min(h, 1e15)));
}

}  // namespace

Status OccupancyGrid::CheckSize(const Bounds& b, const GridOptions& options) {
  if (!FiniteBounds(b)) return Error{"the bounds are not finite", "grid"};
  const double res = options.resolution_m;
  const double w = Cells(std::floor(b.min.x / res) * res, b.max.x, res);
  const double h = Cells(std::floor(b.min.y / res) * res, b.max.y, res);
  if (w * h > static_cast<double>(options.max_cells)) {
    return Error{"a grid of " + CellsText(w, h) + " cells (" +
                     std::to_string(static_cast<long long>(std::min(b.max.x - b.min.x, 1e15))) +
                     " x " +
                     std::to_string(static_cast<long long>(std::min(b.max.y - b.min.y, 1e15))) +
                     " m) is more than max_cells " + std::to_string(options.max_cells),
                 "grid"};
  }
  return OkStatus();
}

OccupancyGrid OccupancyGrid::FromBounds(const Bounds& bounds, const GridOptions& options) {
  const double res = options.resolution_m;
  if (!FiniteBounds(bounds)) return OccupancyGrid(options, {0.0, 0.0}, 1, 1);
  const double x0 = std::floor(bounds.min.x / res) * res;
  const double y0 = std::floor(bounds.min.y / res) * res;
  const double cap = static_cast<double>(std::max<std::size_t>(options.max_cells, 1));
  double w = Cells(x0, bounds.max.x, res), h = Cells(y0, bounds.max.y, res);
  if (w * h > cap) {  // cut: keep the aspect where possible
    const double side = std::floor(std::sqrt(cap));
    w = std::min(w, std::max(side, std::floor(cap / std::min(h, side))));
    h = std::min(h, std::floor(cap / w));
  }
  return OccupancyGrid(options, {x0, y0}, static_cast<int>(w), static_cast<int>(h));
}

Bounds OccupancyGrid::WorldBounds() const {
  const double res = options_.resolution_m;
  return {origin_, {origin_.x + width_ * res, origin_.y + height_ * res}};
}

geometry::Point2 OccupancyGrid::WorldToGrid(geometry::Point2 p) const {
  return {(p.x - origin_.x) / options_.resolution_m, (p.y - origin_.y) / options_.resolution_m};
}

CellIndex OccupancyGrid::WorldToCell(geometry::Point2 p) const {
  const geometry::Point2 g = WorldToGrid(p);
  return {static_cast<int>(std::floor(g.x)), static_cast<int>(std::floor(g.y))};
}

geometry::Point2 OccupancyGrid::CellCenter(CellIndex c) const {
  const double res = options_.resolution_m;
  return {origin_.x + (c.x + 0.5) * res, origin_.y + (c.y + 0.5) * res};
}

double OccupancyGrid::Probability(CellIndex c) const { return LogOddsToProbability(LogOdds(c)); }

CellState OccupancyGrid::State(CellIndex c) const {
  const float l = LogOdds(c);
  if (l >= occupied_log_odds_) return CellState::kOccupied;
  if (l <= free_log_odds_) return CellState::kFree;
  return CellState::kUnknown;
}

void OccupancyGrid::SetLogOdds(CellIndex c, float log_odds) {
  if (!Contains(c)) return;
  cells_[Linear(c)] = std::clamp(log_odds, options_.clamp_min, options_.clamp_max);
}

void OccupancyGrid::Update(CellIndex c, float delta) {
  if (!Contains(c)) return;
  float& l = cells_[Linear(c)];
  l = std::clamp(l + delta, options_.clamp_min, options_.clamp_max);
}

void OccupancyGrid::BeginBatch() {
  if (++batch_ == 0) {  // wrapped: forget all stamps
    std::fill(stamps_.begin(), stamps_.end(), 0u);
    batch_ = 1;
  }
}

Status OccupancyGrid::EnsureContains(const Bounds& b) {
  if (!growable_) return OkStatus();
  if (!FiniteBounds(b)) return Error{"the bounds are not finite", "grid"};
  const Bounds have = WorldBounds();
  if (!empty() && b.min.x >= have.min.x && b.min.y >= have.min.y && b.max.x < have.max.x &&
      b.max.y < have.max.y) {
    return OkStatus();
  }
  const double m = options_.growth_margin_m;
  Bounds want{{b.min.x - m, b.min.y - m}, {b.max.x + m, b.max.y + m}};
  if (!empty()) {
    want.min = {std::min(want.min.x, have.min.x), std::min(want.min.y, have.min.y)};
    want.max = {std::max(want.max.x, have.max.x), std::max(want.max.y, have.max.y)};
  }
  const double res = options_.resolution_m;
  // Keep the existing cell lattice: shift the origin by whole cells.
  const geometry::Point2 anchor = empty() ? geometry::Point2{0.0, 0.0} : origin_;
  const double x0 = anchor.x + std::floor((want.min.x - anchor.x) / res) * res;
  const double y0 = anchor.y + std::floor((want.min.y - anchor.y) / res) * res;
  const double w = std::ceil((want.max.x - x0) / res);
  const double h = std::ceil((want.max.y - y0) / res);
  if (w * h > static_cast<double>(options_.max_cells)) {
    return Error{"growing to " + CellsText(w, h) + " cells is more than max_cells " +
                     std::to_string(options_.max_cells),
                 "grid"};
  }
  Resize({x0, y0}, static_cast<int>(w), static_cast<int>(h));
  return OkStatus();
}

void OccupancyGrid::Resize(geometry::Point2 new_origin, int new_width, int new_height) {
  const double res = options_.resolution_m;
  const int dx = static_cast<int>(std::lround((origin_.x - new_origin.x) / res));
  const int dy = static_cast<int>(std::lround((origin_.y - new_origin.y) / res));
  std::vector<float> cells(static_cast<std::size_t>(new_width) * new_height, 0.0f);
  std::vector<std::uint32_t> stamps(cells.size(), 0u);
  for (int y = 0; y < height_; ++y) {
    const int ny = y + dy;
    if (ny < 0 || ny >= new_height) continue;
    for (int x = 0; x < width_; ++x) {
      const int nx = x + dx;
      if (nx < 0 || nx >= new_width) continue;
      const std::size_t to = static_cast<std::size_t>(ny) * new_width + nx;
      cells[to] = cells_[Linear({x, y})];
      stamps[to] = stamps_[Linear({x, y})];
    }
  }
  cells_ = std::move(cells);
  stamps_ = std::move(stamps);
  origin_ = new_origin;
  width_ = new_width;
  height_ = new_height;
}

}  // namespace manifold::grid
