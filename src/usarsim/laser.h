// Decoded USARSim RangeScanner readings -> scan::LaserScan, the value the station maps with.
// The wire sends ranges "from right to left" (UDK RangeScanner.GetData): range[0] is the
// RIGHTMOST beam. In the REP-103 laser frame (x forward, y left, ccw positive) that is
// angle_min = -FOV/2 increasing counter-clockwise, so the ranges are kept in wire order.
// Choice: the N beams cover the FOV symmetrically, angle_min = -FOV/2 and
// increment = FOV/(N-1); it equals Resolution when FOV is a multiple of it (N =
// floor(FOV/Res)+1) and it undoes the 4-decimal truncation on the wire (0.0174, 3.1414 ->
// 0.017452 = 1 degree for 181 beams). Assumes an upright mount (GEO roll ~ 0).
#pragma once

#include "common/result.h"
#include "geometry/se2.h"
#include "scan/laser_scan.h"
#include "usarsim/messages.h"

namespace manifold::usarsim {

struct LaserScanOptions {
  double range_min_m = 0.1;     // CONF MinRange (P2AT default 0.1)
  double range_max_m = 20.0;    // CONF MaxRange; no echo is reported as this value
  geometry::SE2 robot_T_laser;  // world-frame mount (use MountFromGeo)
  // Accept a beam count off floor(FOV/Res)+1 by at most this many beams.
  int max_count_mismatch = 2;
};

// The beam count a receiver derives from a reading's FOV and Resolution, UDK's rule
// N = floor(FOV / Resolution) + 1 (a 1e-6 slack keeps 3.1415 / 0.0174533 from flooring low);
// 0 when either is not positive.
int BeamCount(double fov_rad, double resolution_rad);
// The fewest decimals d >= min_decimals (at most 9) such that FOV and Resolution truncated to
// d digits give `beams` back through BeamCount: 4 for the usual 1 and 0.5 degree lasers
// ("0.0174", "3.1415"), 5 for 0.25 degrees over pi (0.0043 would give 731 beams for 721).
// When no d gives `beams` (a reading whose count disagrees with its angles), the fewest that
// give BeamCount(fov, resolution) back; min_decimals when none does.
int AngleDecimals(double fov_rad, double resolution_rad, int beams, int min_decimals = 4);

// Options from the scanner's CONF item (ranges) and GEO item (mount).
LaserScanOptions LaserOptionsFrom(const RangeScannerConfItem& conf, const GeoItem* geo = nullptr);
// The mount of a GEO item as an SE2 in the REP-103 robot frame (x, -y, -yaw).
geometry::SE2 MountFromGeo(const GeoItem& geo);

// Errors: fewer than 2 ranges, FOV or Resolution not positive, FOV > 2 pi, or a beam count
// inconsistent with FOV/Resolution. timestamp_s = time_s or 0.
Result<scan::LaserScan> ToLaserScan(const RangeScannerReading& reading,
                                    const LaserScanOptions& options = {});

// The inverse, for the server: a RangeScannerReading from a REP-103 scan (right-to-left order,
// fov = (N-1) * increment, resolution = increment). Ranges beyond range_max become range_max.
RangeScannerReading FromLaserScan(const scan::LaserScan& scan, const std::string& name);

}  // namespace manifold::usarsim
