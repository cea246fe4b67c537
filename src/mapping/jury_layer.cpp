#include "mapping/jury_layer.h"

#include <opencv2/core.hpp>
#include <vector>

#include "mapping/map_image.h"

namespace manifold::mapping {
namespace {

// The grid cell under each pixel centre, for one row and one column of the frame (the frame is
// axis-aligned, so a pixel's cell is (column's x, row's y)); -1 outside the grid.
struct Lookup {
  std::vector<int> cell_x;  // per column
  std::vector<int> cell_y;  // per row
};

Lookup MakeLookup(const grid::OccupancyGrid& grid, const RasterFrame& frame) {
  Lookup l;
  l.cell_x.resize(frame.width_px);
  l.cell_y.resize(frame.height_px);
  for (int c = 0; c < frame.width_px; ++c) {
    const int x = grid.WorldToCell(frame.PixelCentre(c, 0)).x;
    l.cell_x[c] = x >= 0 && x < grid.width() ? x : -1;
  }
  for (int r = 0; r < frame.height_px; ++r) {
    const int y = grid.WorldToCell(frame.PixelCentre(0, r)).y;
    l.cell_y[r] = y >= 0 && y < grid.height() ? y : -1;
  }
  return l;
}

// Calls fn(row pointer index, column, cell state, linear cell index or -1) for every pixel.
template <typename Fn>
void ForEachPixel(const grid::OccupancyGrid& grid, const RasterFrame& frame, Fn&& fn) {
  const Lookup l = MakeLookup(grid, frame);
  for (int r = 0; r < frame.height_px; ++r) {
    for (int c = 0; c < frame.width_px; ++c) {
      if (l.cell_x[c] < 0 || l.cell_y[r] < 0) {
        fn(r, c, grid::CellState::kUnknown, -1L);
        continue;
      }
      const grid::CellIndex cell{l.cell_x[c], l.cell_y[r]};
      fn(r, c, grid.State(cell), static_cast<long>(grid.Linear(cell)));
    }
  }
}

cv::Vec3b Bgr(Rgb c) { return {c.b, c.g, c.r}; }

}  // namespace

cv::Mat RenderJuryLayer(const grid::OccupancyGrid& grid, std::span<const std::uint8_t> cleared,
                        const RasterFrame& frame) {
  cv::Mat img(frame.height_px, frame.width_px, CV_8UC3);
  const bool use_cleared = cleared.size() == grid.cells().size();
  ForEachPixel(grid, frame, [&](int r, int c, grid::CellState s, long cell) {
    cv::Vec3b& px = img.at<cv::Vec3b>(r, c);
    switch (s) {
      case grid::CellState::kOccupied:
        px = Bgr(kJuryOccupied);
        break;
      case grid::CellState::kFree:
        px = use_cleared && cleared[cell] != 0 ? Bgr(kJuryCleared) : Bgr(kJuryFree);
        break;
      case grid::CellState::kUnknown:
        px = Bgr(kJuryUnknown);
        break;
    }
  });
  return img;
}

cv::Mat RenderTrinaryMap(const grid::OccupancyGrid& grid, const RasterFrame& frame) {
  cv::Mat img(frame.height_px, frame.width_px, CV_8UC1);
  ForEachPixel(grid, frame, [&](int r, int c, grid::CellState s, long) {
    img.at<std::uint8_t>(r, c) = s == grid::CellState::kOccupied ? kTrinaryOccupied
                                 : s == grid::CellState::kFree   ? kTrinaryFree
                                                                 : kTrinaryUnknown;
  });
  return img;
}

}  // namespace manifold::mapping
