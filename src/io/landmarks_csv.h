// landmarks.csv (ARCHITECTURE.md, Files): header `type,id,x,y`, one landmark per line (type
// rfid | victim, metres, world frame), for a station's estimates and a simulator's truth alike.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/se2.h"

namespace manifold::io {

struct LandmarkRow {
  std::string type;  // "rfid" or "victim"
  std::int64_t id = 0;
  geometry::Point2 world_p;
};

// The file's text, rows in the given order, coordinates with `decimals` decimals.
std::string FormatLandmarksCsv(const std::vector<LandmarkRow>& rows, int decimals);

}  // namespace manifold::io
