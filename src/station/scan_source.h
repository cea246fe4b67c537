// Where replayed scans come from: a CARMEN log (one robot, FLASER / ROBOTLASER1 with their
// odometry) or a manifold session log (every robot of a mission, decoded from the recorded
// protocol lines exactly as the live station decodes them). Both yield the same events in
// recorded order, so the SLAM sees one kind of input.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::station {

struct ScanEventIn {
  std::string robot;                        // robot name ("robot" for a CARMEN log)
  std::shared_ptr<const scan::LaserScan> scan;
  std::optional<geometry::SE2> odom_T_robot;  // odometry pose at the scan, when known
  std::optional<geometry::SE2> world_T_start;  // where the robot started, when known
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
  // The next scan, or nullopt at the end of the input.
  virtual std::optional<ScanEventIn> Next() = 0;
  // Progress through the input, 0..1.
  virtual double Progress() const = 0;
  virtual const SourceStats& stats() const = 0;
};

// Opens a CARMEN log (plain or .gz) or a session log, told apart by the session log's header.
// An unreadable or unrecognised file is an Error naming the path.
Result<std::unique_ptr<ScanSource>> OpenScanSource(const std::string& path);

}  // namespace manifold::station
