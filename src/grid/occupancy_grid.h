// Occupancy grid in log-odds (Moravec & Elfes, "High resolution maps from wide angle sonar",
// ICRA 1985; Thrun, Burgard, Fox, "Probabilistic Robotics", 2005, ch. 9): each cell holds
// l = log(p / (1 - p)) as a float, 0 meaning "unknown" (p = 0.5). Updates add log_odds_hit or
// log_odds_miss and clamp to [clamp_min, clamp_max] so a cell can change its mind.
//
// Geometry: cell (x, y) covers [origin.x + x * res, origin.x + (x + 1) * res) and likewise in y,
// so origin is the world position of the lower-left corner of cell (0, 0), as in a ROS
// map_server yaml. Cells are stored row-major, row 0 = lowest y. A default-constructed grid is
// empty and grows when scans are inserted; FromBounds() makes a fixed-size grid instead.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"

namespace manifold::grid {

struct GridOptions {
  double resolution_m = 0.05;
  float log_odds_hit = 0.9f;    // p = 0.71 for a single hit
  float log_odds_miss = -0.7f;  // p = 0.33 for a single miss
  float clamp_min = -2.0f;      // p = 0.12
  float clamp_max = 3.5f;       // p = 0.97
  // Beams are used up to this range: a longer echo, or a no-echo beam, clears free space up to
  // max_range_m and marks no hit.
  double max_range_m = 20.0;
  bool clear_no_echo_beams = true;
  // Trinary classification: occupied when p >= occupied_probability, free when
  // p <= free_probability, unknown otherwise.
  double occupied_probability = 0.65;
  double free_probability = 0.35;
  // A growable grid pads each growth by this much so that growth is rare.
  double growth_margin_m = 5.0;
  // A grid never holds more cells than this (8 bytes each: 268 MB; 290 m square at 5 cm): a
  // growth beyond is refused (an Error) and FromBounds is cut to it, so that no input can make
  // a grid exhaust memory.
  std::size_t max_cells = std::size_t{1} << 25;
};

struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex&) const = default;
};

enum class CellState : std::uint8_t { kUnknown, kFree, kOccupied };

// Axis-aligned world rectangle.
struct Bounds {
  geometry::Point2 min;
  geometry::Point2 max;
};

class OccupancyGrid {
 public:
  // An empty grid that grows to hold whatever is inserted.
  explicit OccupancyGrid(const GridOptions& options = {});
  // A fixed grid of width x height cells with its lower-left corner at origin_world.
  OccupancyGrid(const GridOptions& options, geometry::Point2 origin_world, int width, int height);
  // A fixed grid covering `bounds` (snapped outward to whole cells). Bounds that need more than
  // max_cells (see CheckSize) or are not finite give a grid cut to max_cells from bounds.min (or
  // one cell at the origin): callers that may see such bounds check first.
  static OccupancyGrid FromBounds(const Bounds& bounds, const GridOptions& options = {});
  // OK when a grid covering `bounds` fits options.max_cells; else an Error naming its size.
  static Status CheckSize(const Bounds& bounds, const GridOptions& options);

  const GridOptions& options() const { return options_; }
  double resolution_m() const { return options_.resolution_m; }
  geometry::Point2 origin() const { return origin_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool growable() const { return growable_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  // World rectangle covered by the cells.
  Bounds WorldBounds() const;

  bool Contains(CellIndex c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  // The cell holding p (floor), which may lie outside the grid.
  CellIndex WorldToCell(geometry::Point2 p) const;
  // Centre of the cell in world coordinates.
  geometry::Point2 CellCenter(CellIndex c) const;
  // Continuous cell coordinates: (p - origin) / resolution.
  geometry::Point2 WorldToGrid(geometry::Point2 p) const;

  // Log-odds of the cell; 0 (unknown) outside the grid.
  float LogOdds(CellIndex c) const { return Contains(c) ? cells_[Linear(c)] : 0.0f; }
  double Probability(CellIndex c) const;
  CellState State(CellIndex c) const;
  CellState StateAt(geometry::Point2 p) const { return State(WorldToCell(p)); }
  // Sets the log-odds (clamped); ignored outside the grid.
  void SetLogOdds(CellIndex c, float log_odds);
  // Adds delta (clamped); ignored outside the grid.
  void Update(CellIndex c, float delta);

  // Starts a batch (one scan): in a batch UpdateOnce() changes each cell at most once, so a
  // cell hit by one beam is not erased by the neighbouring beams that graze it.
  void BeginBatch();
  // Update() unless the cell was already updated in this batch; true when applied. Inline:
  // it is the inner loop of ray insertion.
  bool UpdateOnce(CellIndex c, float delta) {
    if (!Contains(c)) return false;
    const std::size_t i = Linear(c);
    if (batch_ != 0) {
      if (stamps_[i] == batch_) return false;
      stamps_[i] = batch_;
    }
    cells_[i] = std::clamp(cells_[i] + delta, options_.clamp_min, options_.clamp_max);
    return true;
  }

  // Grows a growable grid (with margin) so it contains `bounds`; no-op for a fixed grid. An
  // Error, the grid unchanged, for non-finite bounds or a growth beyond max_cells.
  Status EnsureContains(const Bounds& bounds);

  // Row-major log-odds, row 0 = lowest y.
  const std::vector<float>& cells() const { return cells_; }
  std::size_t Linear(CellIndex c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }

 private:
  void Resize(geometry::Point2 new_origin, int new_width, int new_height);

  GridOptions options_;
  geometry::Point2 origin_;
  int width_ = 0;
  int height_ = 0;
  bool growable_ = true;
  float occupied_log_odds_ = 0.0f;
  float free_log_odds_ = 0.0f;
  std::vector<float> cells_;
  std::vector<std::uint32_t> stamps_;  // batch in which each cell was last updated
  std::uint32_t batch_ = 0;
};

// log(p / (1 - p)) and its inverse.
float ProbabilityToLogOdds(double p);
double LogOddsToProbability(float l);

}  // namespace manifold::grid
