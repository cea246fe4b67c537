#include "web/map_image.h"

#include <algorithm>
#include <cassert>

namespace manifold::web {

MapImage MapImageFromGrid(const grid::OccupancyGrid& grid, std::uint64_t revision) {
  MapImage image;
  image.revision = revision;
  image.resolution_m = grid.resolution_m();
  image.origin_world = grid.origin();
  image.width = grid.width();
  image.height = grid.height();
  // One linear pass over the log-odds with grid::OccupancyGrid::State()'s own thresholds
  // (the test holds the two equal), twice as fast as asking State() cell by cell.
  const float occupied = grid::ProbabilityToLogOdds(grid.options().occupied_probability);
  const float free = grid::ProbabilityToLogOdds(grid.options().free_probability);
  const std::vector<float>& cells = grid.cells();
  image.cells.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const float l = cells[i];
    image.cells[i] = l >= occupied ? kMapOccupied : l <= free ? kMapFree : kMapUnknown;
  }
  return image;
}

int DownscaleFactor(const MapImage& image, int max_side_px) {
  if (max_side_px <= 0) return 1;
  const int side = std::max(image.width, image.height);
  return std::max(1, (side + max_side_px - 1) / max_side_px);
}

MapImage Downscale(const MapImage& image, int factor) {
  if (factor <= 1 || image.empty()) return image;
  MapImage out;
  out.revision = image.revision;
  out.resolution_m = image.resolution_m * factor;
  out.origin_world = image.origin_world;
  out.width = (image.width + factor - 1) / factor;
  out.height = (image.height + factor - 1) / factor;
  out.cells.assign(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height),
                   kMapUnknown);
  // MapCell values are ordered unknown < free < occupied, so the block's maximum is the rule.
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = &image.cells[static_cast<std::size_t>(y) * image.width];
    std::uint8_t* out_row = &out.cells[static_cast<std::size_t>(y / factor) * out.width];
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t& cell = out_row[x / factor];
      cell = std::max(cell, row[x]);
    }
  }
  assert(out.cells.size() == static_cast<std::size_t>(out.width) * out.height);
  return out;
}

}  // namespace manifold::web
