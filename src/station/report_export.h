// The bundle a mission hands the judges (issue 14), written into one folder by the station
// (at every autosave and at the end of a mission, by a replay, by `manifold export`), every file
// atomically (a judge never gets half a file):
//   map.tif + map.tfw            the map, map_saver's trinary greys, GeoTIFF at pixels_per_m
//   jury.tif + jury.tfw          the jury layer: unknown blue, free white, obstacles black,
//                                cleared green, nothing else (mapping/jury_layer.h)
//   annotated.png, annotated.tif + annotated.tfw   the annotated map (mapping/annotated_map.h)
//   victims.txt, victims.csv, tags.csv, report.yaml (io/mission_report.h)
//   paths.geojson, victims.geojson, tags.geojson   (io/geojson.h)
// Victims within victim_merge_radius_m are merged first, so every file shows the same list.
// The cleared area is computed from each victim sensor's view and the poses at which it ran.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "common/result.h"
#include "grid/occupancy_grid.h"
#include "io/mission_report.h"
#include "mapping/cleared_area.h"
#include "mapping/report_input.h"
#include "slam/victim_parts.h"

namespace manifold::station {

struct BundleOptions {
  double pixels_per_m = 30.0;
  double victim_merge_radius_m = 2.0;
  double grid_spacing_m = 1.0;
  mapping::ClearedOptions cleared;
  int projected_epsg = 0;  // 0: the local engineering frame (io/geotiff.h)
  // The view of a victim sensor whose server did not describe it (no CONF / GEO reply): the
  // documented defaults of the simulator's VictRFID (config/sim.yaml, sim.victim: 6 m, 40°,
  // at the robot's centre), which are also USARSim's VictSensor's MOAST CONF.
  mapping::VictimSensorView default_victim_sensor;
  // How VictSensor parts are clustered into victims (graph_report.h).
  slam::VictimPartsOptions victim_parts;
};

// One victim sensor's view and every pose of its robot (world_T_robot) at which it reported.
struct VictimSensorSweep {
  mapping::VictimSensorView view;
  std::vector<geometry::SE2> world_T_robot;
};

// The union of the sweeps' cleared areas over `grid`.
mapping::ClearedArea ClearedAreaOf(const grid::OccupancyGrid& grid,
                                   std::span<const VictimSensorSweep> sweeps,
                                   const mapping::ClearedOptions& options = {});

// The names of the bundle's files, as WriteReportBundle writes them (for clearing a previous one).
std::vector<std::string> ReportBundleFiles();

// Writes the bundle into dir (created when missing) and returns what report.yaml says.
Result<io::ReportSummary> WriteReportBundle(const std::string& dir, const grid::OccupancyGrid& grid,
                                            const mapping::ReportInput& input,
                                            std::span<const VictimSensorSweep> sweeps,
                                            const BundleOptions& options = {});

}  // namespace manifold::station
