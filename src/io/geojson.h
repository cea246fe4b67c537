// GeoJSON (RFC 7946) of a mission's results, for GIS users and web maps: the robots' paths as
// LineStrings, the victims and RFID tags as Points, each with its report's fields as properties.
// Coordinates are the mission's world frame in metres (x east, y north), the frame of map.tif;
// RFC 7946 readers that assume longitude/latitude must be told so (QGIS: set the layer's CRS to
// the map's). Numbers with 3 decimals (mm).
#pragma once

#include <string>
#include <vector>

#include "mapping/report_input.h"

namespace manifold::io {

std::string FormatPathsGeoJson(const std::vector<mapping::RobotPath>& paths);
std::string FormatVictimsGeoJson(const std::vector<mapping::VictimEstimate>& victims);
std::string FormatTagsGeoJson(const std::vector<mapping::TagEstimate>& tags);

// A JSON string literal of s (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& s);

}  // namespace manifold::io
