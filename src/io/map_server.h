// ROS map_server map files (http://wiki.ros.org/map_server, "Map format"): an image plus a
// YAML file with image, resolution, origin [x, y, yaw], negate, occupied_thresh, free_thresh.
// The writer produces exactly what map_saver writes for a trinary map: a P5 PGM with 0 for
// occupied, 254 for free and 205 for unknown, row 0 = top (highest y), and the YAML with the
// fixed thresholds 0.65 / 0.196. The reader accepts any map_server YAML in trinary mode (and
// ignores extra keys, so a manifold world.yaml reads as well). Files are written atomically.
#pragma once

#include <string>

#include "common/result.h"
#include "geometry/se2.h"
#include "grid/occupancy_grid.h"

namespace manifold::io {

struct MapServerMetadata {
  std::string image;  // as written in the YAML (relative to the YAML's folder unless absolute)
  double resolution_m = 0.05;
  geometry::Point2 origin_world;  // lower-left corner of the lower-left pixel
  double origin_yaw_rad = 0.0;    // kept, but not applied (map_server ignores it too)
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

struct MapServerMap {
  MapServerMetadata metadata;
  // Occupied cells hold clamp_max, free cells clamp_min, unknown cells 0.
  grid::OccupancyGrid grid;
};

// map_saver's YAML text for `image_name` (e.g. "map.pgm").
std::string FormatMapServerYaml(const std::string& image_name, const grid::OccupancyGrid& grid);

// map_saver's P5 PGM bytes for the grid's trinary classification.
std::string EncodeTrinaryPgm(const grid::OccupancyGrid& grid);

// Writes basename.pgm and basename.yaml (whose image key is the PGM's file name).
Status WriteMapServer(const grid::OccupancyGrid& grid, const std::string& basename);

// Reads a map_server YAML and its image (PGM or PNG), classified as map_server's trinary mode
// does: p = (255 - v) / 255 (or v / 255 when negate); occupied when p > occupied_thresh, free
// when p < free_thresh, unknown otherwise. `options` sets the grid's log-odds and thresholds;
// its resolution_m is replaced by the file's.
Result<MapServerMap> ReadMapServer(const std::string& yaml_path,
                                   const grid::GridOptions& options = {});

}  // namespace manifold::io
