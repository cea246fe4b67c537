// What a CARMEN log holds, measured before it is replayed, so that one default configuration
// serves raw dense logs (MIT CSAIL), GMapping's corrected keyframe logs (intel, aces, ...) and
// whatever else comes in:
//  - the odometry at each scan: the ODOM records chained (a GMapping-corrected log writes, after
//    every scan, an ODOM record repeating the scan's corrected pose: a jump of the odometry frame,
//    not motion, recognised by that repeated pose rather than by its time stamp, which is 0 in
//    most such records but not in all); else the FLASER odom fields. Whether it is real: it
//    moves (a log whose odometry never changes has none);
//  - the fan (beams, angular step), the spacing between scans (median step and turn);
//  - whether the time stamps can be used (not all 0, not constant, not wrapped, increasing);
//  - the no-echo placeholders (scan/no_echo.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/se2.h"
#include "io/carmen_log.h"
#include "scan/no_echo.h"

namespace manifold::io {

enum class OdometrySource { kNone, kOdomRecords, kLaserFields };
enum class TimeQuality { kUsable, kZero, kConstant, kNotIncreasing, kWrapped };
const char* ToString(TimeQuality quality);

struct CarmenProfile {
  std::size_t scans = 0;
  std::size_t beams = 0;                 // of the first scan
  double angle_increment_rad = 0.0;
  OdometrySource odometry = OdometrySource::kNone;
  bool real_odometry = false;            // present, and it moves
  bool gmapping_resets = false;          // ODOM records repeating each scan's pose were skipped
  double median_step_m = 0.0;            // between consecutive scans, by the odometry
  double median_turn_rad = 0.0;
  TimeQuality times = TimeQuality::kUsable;
  double duration_s = 0.0;               // last - first scan stamp (0 when unusable)
  scan::NoEchoPlaceholders no_echo;
};

// The odometry pose at each laser record of `log` (records order), per the rules above; all
// nullopt without odometry, and nullopt for a scan that no raw ODOM record preceded since the
// last scan (the odometry did not see that step). *resets (optional) tells whether GMapping resets were found.
std::vector<std::optional<geometry::SE2>> ScanOdometry(const CarmenLog& log,
                                                       bool* resets = nullptr);

// Classifies the scan stamps (in record order).
TimeQuality ClassifyTimes(const std::vector<double>& stamps);

CarmenProfile MeasureCarmenLog(const CarmenLog& log);

// One line: "910 scans, 180 beams at 1.00 deg, step 0.67 m / 21.8 deg, odometry: ODOM records
// (GMapping resets skipped), times usable (2651 s), no echo >= 81.83 m (4172 readings)".
std::string Describe(const CarmenProfile& profile);

}  // namespace manifold::io
