// A local map for scan matching: the prepared points (with their fitted normals and the
// Weighted Scan Matcher's per-point covariances, prepared_scan.h) of several scans, each placed
// at its pose in one frame (the current node's), thinned to one point per voxel and indexed by
// a grid of cells for nearest-neighbour search. Matching a scan against the last few nodes
// instead of one node's scan gives the matcher more surface at long range and around corners,
// where one sparse (1 degree) scan leaves gaps; this is Karto's "running scans" and KISS-ICP's
// local voxel map, kept as points so that WSM's model applies unchanged.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "geometry/se2.h"
#include "matching/prepared_scan.h"

namespace manifold::matching {

struct LocalMapOptions {
  double voxel_m = 0.05;  // one point per voxel (the first added; one with a normal beats one without)
  double cell_m = 0.3;    // search grid cell
};

class LocalMap {
 public:
  explicit LocalMap(const LocalMapOptions& options = {});

  // Adds the points of `scan` (robot frame) placed at map_T_robot. Scans added first win their
  // voxels: add the most trusted (the current node's) first. Call Build() before searching.
  void Add(const PreparedScan& scan, const geometry::SE2& map_T_robot);
  void Build();

  // Index in points() of the point nearest to q (map frame) within gate_m, or -1.
  int FindNearest(const geometry::Point2& q, double gate_m) const;

  const std::vector<PreparedPoint>& points() const { return points_; }
  std::size_t scans() const { return scans_; }

 private:
  LocalMapOptions options_;
  std::vector<PreparedPoint> points_;
  // Voxel key -> index in points_, while adding: an open-addressing table (linear probing,
  // kEmptyKey marks a free slot, at most half full), cleared by Build().
  std::vector<std::pair<std::int64_t, std::uint32_t>> voxel_point_;
  std::size_t voxels_ = 0;
  std::size_t scans_ = 0;
  // Search grid: points sorted by cell, cell_start_[c] .. cell_start_[c + 1] in order_.
  double min_x_ = 0.0, min_y_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> order_;
};

}  // namespace manifold::matching
