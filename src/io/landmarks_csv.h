// landmarks.csv (ARCHITECTURE.md, Files): header `type,id,x,y`, one landmark per line (type
// rfid | victim, metres, world frame), for a station's estimates and a simulator's truth alike.
// The reader ignores extra columns after y.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"

namespace manifold::io {

struct LandmarkRow {
  std::string type;  // "rfid" or "victim"
  std::int64_t id = 0;
  geometry::Point2 world_p;
  // An estimate's support (written when with_sightings): how many sightings it comes from and
  // their RMS distance from it.
  std::size_t sightings = 0;
  double spread_m = 0.0;
};

// The file's text, rows in the given order, coordinates with `decimals` decimals; with
// with_sightings, two more columns: `sightings,spread_m`.
std::string FormatLandmarksCsv(const std::vector<LandmarkRow>& rows, int decimals,
                               bool with_sightings = false);

// The rows of a landmarks.csv text; `where` names the source in errors ("path:line"). A type
// other than rfid or victim, a malformed number or a missing header is an error.
Result<std::vector<LandmarkRow>> ParseLandmarksCsv(const std::string& text,
                                                   const std::string& where);
Result<std::vector<LandmarkRow>> ReadLandmarksCsv(const std::string& path);

}  // namespace manifold::io
