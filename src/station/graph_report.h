// The judges' report of a mission or a replay, filled from its output graph (outputs.h) and its
// robots' report poses (robot_tracks.h), then written as the bundle (report_export.h):
// - paths: every robot's track at the output graph's poses;
// - victims: one per victim id, at the mean of its observations (each at its node's refitted
//   pose); its sightings (time, robot, position), name and status from the sensor's text
//   ("Victim3 alive"), method VictRFID;
// - victims of a VictSensor (UT2004, 2007-2010), whose lines name no victim: every robot's
//   parts, each at its report's refitted pose, clustered (slam/victim_parts.h); each victim is
//   the parts' part-balanced centroid (the sensor reports each part's own centroid, so their
//   mean is the body's middle, not the nearest part, which is the body's edge towards the
//   robot); numbered after the largest VictRFID id, method VictSensor, no name or status (the
//   sensor gives none), one sighting per report that saw it (at that report's parts' mean);
// - RFID tags: one per tag id, at the mean of its observations; a tag the team dropped names
//   the robot, the place (its pose at the release) and the time. The RES of a release names no
//   tag, so a release is paired with the tag its robot saw first within kDropPairWindowS after
//   it and within kDropPairRadiusM of the release pose (the releaser drops the tag under the
//   robot; nearest first seen wins);
// - the cleared area: one sweep per robot, its victim sensor's view from the server's CONF /
//   GEO replies, the options' default where the server did not answer (a note says so).
// Pure: values in, values out.
#pragma once

#include <string>
#include <vector>

#include "common/result.h"
#include "graph/graph_data.h"
#include "io/mission_report.h"
#include "mapping/report_input.h"
#include "slam/victim_parts.h"
#include "station/outputs.h"
#include "station/report_export.h"

namespace manifold::station {

inline constexpr double kDropPairWindowS = 5.0;
inline constexpr double kDropPairRadiusM = 1.0;

struct GraphReport {
  mapping::ReportInput input;
  std::vector<VictimSensorSweep> sweeps;
  // What the report had to assume, for a log line (e.g. a victim sensor's default view).
  std::vector<std::string> notes;
};

// `graph` and `world_tracks`: the output graph (OutputGraph); `tracks`: the robots' anchored
// trajectories with their report poses (the names and ids of the sightings' robots).
GraphReport MakeGraphReport(const graph::GraphData& graph,
                            const std::vector<RobotTrajectory>& world_tracks,
                            const std::vector<AnchoredTrajectory>& tracks,
                            const mapping::MissionInfo& info,
                            const mapping::VictimSensorView& default_view,
                            const slam::VictimPartsOptions& victim_parts = {});

// The victims of every robot's VictSensor parts at the graph's poses (as in the report), and
// the same as landmarks for landmarks.csv and map.png (outputs.h: WriteMapAndGraph), which list
// the graph's landmarks and so no victim of parts otherwise.
std::vector<mapping::VictimEstimate> PartsVictims(const graph::GraphData& graph,
                                                  const std::vector<AnchoredTrajectory>& tracks,
                                                  const slam::VictimPartsOptions& options = {});
std::vector<LandmarkEstimate> PartsVictimLandmarks(const graph::GraphData& graph,
                                                   const std::vector<AnchoredTrajectory>& tracks,
                                                   const slam::VictimPartsOptions& options = {});

// "Victim3 alive" -> {"Victim3", "alive"}; a text without a space is a name without status.
std::pair<std::string, std::string> VictimNameAndStatus(const std::string& info);

// MakeGraphReport over the output graph, then the bundle into dir; `notes` (may be null) gets
// the report's notes.
Result<io::ReportSummary> WriteGraphReport(const std::string& dir, const grid::OccupancyGrid& grid,
                                           const OutputGraph& output,
                                           const std::vector<AnchoredTrajectory>& tracks,
                                           const mapping::MissionInfo& info,
                                           const BundleOptions& options,
                                           std::vector<std::string>* notes = nullptr);

}  // namespace manifold::station
