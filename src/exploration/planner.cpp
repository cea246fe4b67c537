#include "exploration/planner.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace manifold::exploration {
namespace {

using grid::CellIndex;
constexpr float kInf = std::numeric_limits<float>::infinity();

constexpr float kDiag = 1.41421356f;

// Radix heap (Ahuja, Mehlhorn, Orlin, Tarjan, "Faster Algorithms for the Shortest Path
// Problem", J. ACM 37(2), 1990) over the bit patterns of non-negative floats, which sort like
// the floats. Dijkstra's keys never fall below the last one popped (A*'s neither, with a
// consistent heuristic; rounding is absorbed by clamping), which is all a radix heap needs.
class RadixHeap {
 public:
  void Push(float key, int cell) {
    const std::uint32_t k = std::max(std::bit_cast<std::uint32_t>(key), last_);
    buckets_[Bucket(k)].push_back({k, cell});
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  // The entry with the least key: (key, cell).
  std::pair<float, int> Pop() {
    if (buckets_[0].empty()) {
      std::size_t i = 1;
      while (buckets_[i].empty()) ++i;
      std::uint32_t least = buckets_[i][0].key;
      for (const Item& e : buckets_[i]) least = std::min(least, e.key);
      last_ = least;
      for (const Item& e : buckets_[i]) buckets_[Bucket(e.key)].push_back(e);
      buckets_[i].clear();
    }
    const Item e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<float>(e.key), e.cell};
  }

 private:
  struct Item {
    std::uint32_t key;
    int cell;
  };
  std::size_t Bucket(std::uint32_t k) const {
    return k == last_ ? 0 : static_cast<std::size_t>(32 - std::countl_zero(k ^ last_));
  }
  std::array<std::vector<Item>, 33> buckets_;
  std::uint32_t last_ = 0;
  std::size_t size_ = 0;
};

// Snaps a world point to a traversable cell, or an Error naming `what`.
Result<CellIndex> Snap(const CostGrid& grid, geometry::Point2 p, double radius_m,
                       const char* what) {
  const auto c = grid.NearestTraversable(grid.WorldToCell(p), radius_m);
  if (!c) return Error{std::string(what) + " is blocked (no traversable cell nearby)", "planner"};
  return *c;
}

// Relaxes the 8 neighbours of `cell`; calls push(neighbour, new_cost) for each improvement.
// Diagonal steps need both orthogonal neighbours passable (no corner cutting).
template <typename Push>
void Expand(const CostGrid& grid, int cell, std::vector<float>& cost, std::vector<int>& parent,
            Push&& push) {
  // Border cells are never traversable (CostGrid::Build), so a traversable cell's neighbours
  // all exist.
  const int w = grid.width();
  const auto open = [&](int q) { return grid.StepFactor(static_cast<std::size_t>(q)) > 0.0f; };
  const float step = static_cast<float>(grid.resolution_m());
  const auto relax = [&](bool passable, int q, float length) {
    if (!passable) return;
    const float nc = cost[cell] + length * step * grid.StepFactor(static_cast<std::size_t>(q));
    if (nc < cost[q]) {
      cost[q] = nc;
      parent[q] = cell;
      push(q, nc);
    }
  };
  const bool east = open(cell + 1), west = open(cell - 1), north = open(cell + w),
             south = open(cell - w);
  relax(east, cell + 1, 1.0f);
  relax(west, cell - 1, 1.0f);
  relax(north, cell + w, 1.0f);
  relax(south, cell - w, 1.0f);
  relax(east && north && open(cell + w + 1), cell + w + 1, kDiag);
  relax(west && north && open(cell + w - 1), cell + w - 1, kDiag);
  relax(east && south && open(cell - w + 1), cell - w + 1, kDiag);
  relax(west && south && open(cell - w - 1), cell - w - 1, kDiag);
}

// The path to `goal` along parent links, in a raster of the given width, origin and resolution.
Path Backtrack(int width, geometry::Point2 origin, double resolution_m,
               const std::vector<float>& cost, const std::vector<int>& parent, int goal) {
  Path path;
  for (int i = goal; i >= 0; i = parent[i]) {
    path.points.push_back(
        {origin.x + (i % width + 0.5) * resolution_m, origin.y + (i / width + 0.5) * resolution_m});
  }
  std::reverse(path.points.begin(), path.points.end());
  path.length_m = PolylineLength(path.points);
  path.cost = cost[goal];
  return path;
}

// Whether the segment a-b crosses only traversable cells with clearance >= min_clearance_m.
bool LineClear(const CostGrid& grid, geometry::Point2 a, geometry::Point2 b,
               double min_clearance_m) {
  const double len = (b - a).Norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * grid.resolution_m()))));
  for (int i = 0; i <= n; ++i) {
    const CellIndex c = grid.WorldToCell(a + (b - a) * (static_cast<double>(i) / n));
    if (!grid.Traversable(c) || grid.ClearanceM(c) < min_clearance_m - 1e-6) return false;
  }
  return true;
}

}  // namespace

double PolylineLength(const std::vector<geometry::Point2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).Norm();
  return length;
}

Result<Path> PlanPath(const CostGrid& grid, geometry::Point2 start_world,
                      geometry::Point2 goal_world, const PlanOptions& options) {
  const auto start = Snap(grid, start_world, options.snap_radius_m, "start");
  if (!start) return start.error();
  const auto goal = Snap(grid, goal_world, options.snap_radius_m, "goal");
  if (!goal) return goal.error();
  const std::size_t n = static_cast<std::size_t>(grid.width()) * grid.height();
  std::vector<float> cost(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  const int s = static_cast<int>(grid.Linear(*start));
  const int g = static_cast<int>(grid.Linear(*goal));
  const auto heuristic = [&](int i) {
    const CellIndex c = grid.FromLinear(static_cast<std::size_t>(i));
    const float dx = static_cast<float>(std::abs(c.x - goal->x));
    const float dy = static_cast<float>(std::abs(c.y - goal->y));
    // Octile distance; admissible because every step factor is >= 1.
    return static_cast<float>(grid.resolution_m()) *
           (std::max(dx, dy) + (kDiag - 1.0f) * std::min(dx, dy));
  };
  RadixHeap open;
  cost[s] = 0.0f;
  open.Push(heuristic(s), s);
  while (!open.empty()) {
    const int cell = open.Pop().second;
    if (closed[cell]) continue;
    if (cell == g)
      return Backtrack(grid.width(), grid.origin(), grid.resolution_m(), cost, parent, g);
    closed[cell] = 1;
    Expand(grid, cell, cost, parent, [&](int q, float c) { open.Push(c + heuristic(q), q); });
  }
  return Error{"goal is not reachable from start", "planner"};
}

Result<CostMap> CostMap::Compute(const CostGrid& grid, geometry::Point2 start_world,
                                 const PlanOptions& options) {
  CostMap map;
  const Status status = map.Recompute(grid, start_world, options);
  if (!status) return status.error();
  return map;
}

Status CostMap::Recompute(const CostGrid& grid, geometry::Point2 start_world,
                          const PlanOptions& options) {
  width_ = grid.width();
  height_ = grid.height();
  origin_ = grid.origin();
  resolution_m_ = grid.resolution_m();
  const std::size_t n = static_cast<std::size_t>(grid.width()) * grid.height();
  cost_.assign(n, kInf);
  parent_.assign(n, -1);
  const auto start = Snap(grid, start_world, options.snap_radius_m, "start");
  if (!start) return start.error();
  start_ = *start;
  const int s = static_cast<int>(grid.Linear(*start));
  RadixHeap open;
  cost_[s] = 0.0f;
  open.Push(0.0f, s);
  while (!open.empty()) {
    const auto [key, cell] = open.Pop();
    if (key > cost_[cell]) continue;  // stale entry
    Expand(grid, cell, cost_, parent_, [&](int q, float c) { open.Push(c, q); });
  }
  return OkStatus();
}

double CostMap::Cost(CellIndex c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return kInf;
  return cost_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

bool CostMap::Reachable(CellIndex c) const { return std::isfinite(Cost(c)); }

Result<Path> CostMap::PathTo(CellIndex goal) const {
  if (!Reachable(goal)) return Error{"goal is not reachable from start", "planner"};
  return Backtrack(width_, origin_, resolution_m_, cost_, parent_, goal.y * width_ + goal.x);
}

std::vector<geometry::Point2> SimplifyPath(const CostGrid& grid, const Path& path) {
  const auto& p = path.points;
  if (p.size() <= 2) return p;
  std::vector<geometry::Point2> out{p.front()};
  std::size_t i = 0;
  while (i + 1 < p.size()) {
    double min_clearance = std::min(grid.ClearanceM(grid.WorldToCell(p[i])),
                                    grid.ClearanceM(grid.WorldToCell(p[i + 1])));
    std::size_t best = i + 1;
    for (std::size_t k = i + 2; k < p.size(); ++k) {
      min_clearance = std::min(min_clearance, grid.ClearanceM(grid.WorldToCell(p[k])));
      if (!LineClear(grid, p[i], p[k], min_clearance)) break;
      best = k;
    }
    out.push_back(p[best]);
    i = best;
  }
  return out;
}

}  // namespace manifold::exploration
