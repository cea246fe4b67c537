// Where replayed scans come from: a CARMEN log (one robot, FLASER / ROBOTLASER1 with their
// odometry) or a manifold session log (every robot of a mission, decoded from the recorded
// protocol lines by the live station's own StreamDecoder). Both yield the same events in
// recorded order, so the SLAM sees one kind of input.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "scan/laser_scan.h"
#include "station/stream_decoder.h"

namespace manifold::station {


// What the source measured of its input before replaying it (a CARMEN log: io/carmen_profile.h).
struct InputFacts {
  bool measured = false;
  bool real_odometry = false;  // the scans carry odometry that moves and is not a reference
  bool times_usable = true;    // else the scans are stamped with their order (0, 1, 2, ...)
  std::string description;     // one line: what was found
};

struct SourceStats {
  std::size_t lines_skipped = 0;  // corrupt lines and undecodable protocol lines
  std::vector<std::string> warnings;  // "line N: what", the first few hundred
  double first_scan_time_s = 0.0;
  double last_scan_time_s = 0.0;
  std::size_t scans = 0;
};

class ScanSource {
 public:
  virtual ~ScanSource() = default;
  // The next scan or landmark sighting, or nullopt at the end of the input.
  virtual std::optional<StreamInput> Next() = 0;
  // Progress through the input, 0..1.
  virtual double Progress() const = 0;
  virtual const SourceStats& stats() const = 0;
  // The robots in the order the recording numbered them (a session log's "# robots a,b,..."
  // header), so a replay gives every robot the RobotId it had live; empty when unknown.
  virtual std::vector<std::string> RobotOrder() const { return {}; }
  // Why reading the input stopped early (a line too long, a read error), when it did.
  virtual std::optional<Error> ReadError() const { return std::nullopt; }
  // Whether every track starts at a known world pose (a session log: the server's start poses),
  // so all components share one frame and nearby nodes may be matched across them.
  virtual bool SharesWorldFrame() const { return false; }
  // What was measured of the input (nothing for a session log: its stream is decoded live).
  virtual InputFacts Facts() const { return {}; }
};

// Whether the file starts with the session log's header ("# manifold-session").
bool IsSessionLog(const std::string& path);

// Opens a CARMEN log (plain or .gz) or a session log, told apart by the session log's header.
// An unreadable or unrecognised file is an Error naming the path.
Result<std::unique_ptr<ScanSource>> OpenScanSource(const std::string& path);

}  // namespace manifold::station
