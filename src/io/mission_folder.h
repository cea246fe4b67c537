// The report input of a finished mission or replay, read back from its output folder
// (ARCHITECTURE.md, "Files"): map.yaml + map.pgm (the map), trajectories/<robot>.tum or
// trajectory.tum (the paths) and landmarks.csv (victims and tags). The folder keeps less than
// the graph did: victims have no sightings, status or first-seen time, tags no sightings and no
// dropper, and the victim sensor's poses are taken to be every trajectory pose (the sensor ran
// at every scan). A station with its graph at hand fills mapping::ReportInput itself.
#pragma once

#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "grid/occupancy_grid.h"
#include "mapping/report_input.h"

namespace manifold::io {

struct MissionFolder {
  grid::OccupancyGrid grid;
  mapping::ReportInput report;
  std::vector<geometry::SE2> victim_sensor_poses;
};

// victim_method: the method written for the folder's victims (landmarks.csv does not say).
Result<MissionFolder> ReadMissionFolder(const std::string& dir,
                                        const std::string& victim_method = "VictRFID");

}  // namespace manifold::io
