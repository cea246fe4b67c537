// Branch-and-bound correlative scan matching, after the idea of Cartographer's
// FastCorrelativeScanMatcher2D (Hess, Kohler, Rapp, Andor, "Real-Time Loop Closure in 2D LIDAR
// SLAM", ICRA 2016, Algorithms 2 and 3): the reference points are rasterised into a blurred
// likelihood grid (cell value exp(-d^2 / 2 sigma^2) of the distance to the nearest reference
// point), and a stack of coarser grids is precomputed whose cell at level h holds the maximum of
// the 2^h x 2^h finest cells starting there. A pose's score is the mean likelihood at the
// current points; a coarse grid's score bounds the score of every pose its cell covers, so a
// depth-first search over translations (every rotation of the window is scored at the finest
// angular step) finds the best pose of the discretised window exactly while scoring few poses.
// Global within its window: it does not need the guess to be in a matcher's basin, which is what
// large steps (keyframe logs) and loop closures after real drift need. The result is meant to
// seed the Weighted Scan Matcher, which refines it and gives the covariance.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "geometry/se2.h"

namespace manifold::matching {

struct BranchBoundOptions {
  double resolution_m = 0.05;  // finest cell and translation step
  double blur_sigma_m = 0.05;  // likelihood spread around each reference point
  int levels = 7;              // grids 2^0 .. 2^(levels-1) cells wide
  std::size_t max_points = 250;  // current points scored (thinned evenly)
  // The angular step keeps the farthest scored point within about one cell (Cartographer's
  // rule), computed from this quantile of the points' ranges; clamped to the bounds below.
  double range_quantile = 0.9;
  double min_angular_step_rad = 0.0017;
  double max_angular_step_rad = 0.02;
};

struct SearchWindow {
  double linear_m = 0.5;    // +- this in x and in y around the guess
  double angular_rad = 0.3;  // +- this in theta
};

struct BranchBoundResult {
  bool found = false;  // a pose scored above min_score
  geometry::SE2 pose;  // reference_T_current
  double score = 0.0;  // mean likelihood of the current points at pose, 0..1
  std::size_t scored = 0;  // poses scored (all levels)
};

class BranchBoundMatcher {
 public:
  // Precomputes the grids of `reference` (points in the reference frame), over the region the
  // search may reach: `region_min` .. `region_max` (reference frame; the caller bounds it to
  // where the current points can land, so far-away reference points cost nothing).
  // Only the grids a window of +- max_linear_m needs are built (a small window, few levels).
  BranchBoundMatcher(const std::vector<geometry::Point2>& reference, geometry::Point2 region_min,
                     geometry::Point2 region_max, const BranchBoundOptions& options = {},
                     double max_linear_m = 1e9);

  // The best reference_T_current within `window` around `guess` for `current` (points in the
  // current robot frame) scoring above min_score.
  // With `exclude`, poses whose translation lies within exclude_radius_m of it are passed over:
  // the best pose elsewhere in the window (the runner-up to a peak found before).
  BranchBoundResult Match(const std::vector<geometry::Point2>& current, const geometry::SE2& guess,
                          const SearchWindow& window, double min_score,
                          const geometry::Point2* exclude = nullptr,
                          double exclude_radius_m = 0.0) const;

  // Mean likelihood of `current` placed at reference_T_current (finest grid).
  double Score(const std::vector<geometry::Point2>& current,
               const geometry::SE2& reference_T_current) const;

 private:
  struct Candidate;
  double ScoreCells(const std::vector<int>& cells_x, const std::vector<int>& cells_y, int ox,
                    int oy, int level) const;
  float At(int level, int x, int y) const;

  BranchBoundOptions options_;
  geometry::Point2 origin_;  // centre of finest cell (0, 0)
  int width_ = 0, height_ = 0;
  int pad_ = 0;  // cells of padding on the low sides, so a coarse cell may start before the grid
  std::vector<std::unique_ptr<float[]>> levels_;  // (width_ + pad_) x (height_ + pad_) each
};

// Region the current points can reach from `guess` within `window` (their bounding box at the
// guess, grown by the window's reach), to size a BranchBoundMatcher.
void SearchRegion(const std::vector<geometry::Point2>& current, const geometry::SE2& guess,
                  const SearchWindow& window, geometry::Point2* region_min,
                  geometry::Point2* region_max);

}  // namespace manifold::matching
