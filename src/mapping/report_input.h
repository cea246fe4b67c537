// What a mission hands the judges, as plain values the station fills from its graph (and the
// export of an output folder from its files): the robots' paths, the victims with their
// sightings, the RFID tags, and the mission's name and times. The exported pictures
// (annotated_map.h) and reports (io/mission_report.h) read only these.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/se2.h"

namespace manifold::mapping {

struct PathPose {
  double time_s = 0.0;  // simulation time
  geometry::SE2 world_T_robot;
};

// One robot's path in time order: its start is the first pose, its end the last.
struct RobotPath {
  std::string name;
  std::vector<PathPose> poses;
};

struct VictimSighting {
  double time_s = 0.0;
  std::string robot;
  geometry::Point2 world_p;
};

struct VictimEstimate {
  std::int64_t id = 0;                    // the report's number (the sensor's id for VictRFID)
  std::string name;                       // "Victim3", or empty
  std::string status;                     // "alive", "dead", or empty when the sensor does not say
  std::string method;                     // how it was found, e.g. "VictRFID", "VictSensor"
  geometry::Point2 world_p;               // the estimate
  std::vector<VictimSighting> sightings;  // may be empty
};

struct TagEstimate {
  std::int64_t id = 0;
  geometry::Point2 world_p;
  std::size_t sightings = 0;
  // Set when a robot of the team dropped the tag; empty for a tag found in the world.
  std::string dropped_by;
  std::optional<geometry::Point2> dropped_at_world;
  std::optional<double> dropped_time_s;
};

struct MissionInfo {
  std::string team = "manifold";
  std::string mission;          // e.g. the world's name
  std::string date_time;        // wall-clock time of the export, as the caller formats it
  double mission_time_s = 0.0;  // simulation time covered
};

struct ReportInput {
  MissionInfo info;
  std::vector<RobotPath> paths;
  std::vector<VictimEstimate> victims;
  std::vector<TagEstimate> tags;
};

// Length of the path's polyline, metres.
double PathLength(const RobotPath& path);

}  // namespace manifold::mapping
