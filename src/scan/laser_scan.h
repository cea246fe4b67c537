// The laser scan value type: ranges as measured, with the fan geometry and the sensor's mount
// on the robot. Beam i points at angle_min_rad + i * angle_increment_rad in the laser frame
// (REP-103: x forward, y left, counter-clockwise positive), so beam 0 is the rightmost one
// for the usual -90..+90 degree fan (CARMEN FLASER, USARSim RangeScanner).
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/se2.h"

namespace manifold::scan {

struct LaserScan {
  double timestamp_s = 0.0;
  std::vector<float> ranges_m;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  geometry::SE2 robot_T_laser;  // mount of the laser on the robot

  double BeamAngle(std::size_t i) const { return angle_min_rad + static_cast<double>(i) * angle_increment_rad; }
  // True when beam i holds a usable echo: finite, inside (range_min, range_max).
  bool Valid(std::size_t i) const;
};

// A scan point with the index of the beam it came from.
struct ScanPoint {
  geometry::Point2 p;
  std::uint32_t beam = 0;
};

struct PointFilterOptions {
  // Beams at or beyond this fraction of range_max count as "no echo" (some lasers report
  // max range, some 0 or a sentinel like 81.91 m for no return).
  double max_range_fraction = 0.999;
  // Beams shorter than this are dropped (robot's own body, dust).
  double min_range_m = 0.0;
  // Hard cap on the range used, in metres; 0 = no cap.
  double max_usable_range_m = 0.0;
};

// The unit vectors {cos, sin} of the scan's beams in the laser frame. Kept per thread for the
// last scan geometry (first angle, step, beam count) asked for: a log's or a robot's scans all
// share one, so the trigonometry is done once instead of per beam of every scan. Valid until
// the same thread asks for another geometry.
const std::vector<geometry::Point2>& BeamDirections(const LaserScan& scan);

// Valid beams as points in the frame chosen: the laser frame, or the robot frame when
// `in_robot_frame` is true (applies robot_T_laser).
std::vector<ScanPoint> ToPoints(const LaserScan& scan, const PointFilterOptions& options = {},
                                bool in_robot_frame = true);

// Number of valid beams under the options.
std::size_t CountValid(const LaserScan& scan, const PointFilterOptions& options = {});

// True when beam i passes the options' filters.
bool Usable(const LaserScan& scan, std::size_t i, const PointFilterOptions& options);

}  // namespace manifold::scan
