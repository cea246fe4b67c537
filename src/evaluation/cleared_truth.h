// The truth of a mission's cleared layer and of its victims in view, from the simulator's truth
// files (`--truth-out DIR`: DIR/victim_sensor/<robot>.tum, the true pose at every report of the
// robot's VictRFID or VictSensor) and the world it ran in: the area truly in the victim sensor's
// view is mapping/cleared_area.h's computation on the world's true map from those poses, with
// the sensor's range and field of view of the world's simulator options (sim.victim, or
// sim.victim_parts when only that one is on; config/sim.yaml or the world's own sim: section);
// a victim was in view when some true pose had it within range, inside the cone and in line of
// sight (the simulator's own test). An exported jury layer is read back (io/geo_raster.h) and
// its pure green pixels are what it marks cleared.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/result.h"
#include "evaluation/cleared_score.h"
#include "geometry/se2.h"
#include "grid/occupancy_grid.h"
#include "io/geo_raster.h"

namespace manifold::evaluation {

// A layer of marked cells over a grid's geometry (row 0 = lowest y).
struct MarkedCells {
  grid::OccupancyGrid grid;
  std::vector<std::uint8_t> cells;
};

// The cleared cells of a jury layer: its pixels as cells, marked where pure green (#00FF00).
MarkedCells ClearedOfJury(const io::GeoRaster& jury);

struct ClearedTruth {
  MarkedCells in_view;  // over the world's true map
  std::size_t poses = 0;
  std::vector<std::int64_t> victims_in_view;  // ids, ascending
  double range_m = 0.0, fov_rad = 0.0;        // the sensor's, as simulated
};

// world_yaml: the world (maps/<name>/world.yaml); truth_dir: the simulator's truth folder. An
// error when the truth has no victim-sensor poses.
Result<ClearedTruth> LoadClearedTruth(const std::string& world_yaml, const std::string& truth_dir);

// The jury layer (jury.tif + jury.tfw) against the truth.
Result<ClearedScore> ScoreJuryLayer(const std::string& jury_tif, const ClearedTruth& truth);

}  // namespace manifold::evaluation
