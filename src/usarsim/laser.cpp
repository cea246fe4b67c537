#include "usarsim/laser.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "usarsim/frames.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim {

geometry::SE2 MountFromGeo(const GeoItem& geo) { return WireToWorldSE2(geo.pose); }

int BeamCount(double fov_rad, double resolution_rad) {
  if (!(fov_rad > 0.0) || !(resolution_rad > 0.0)) return 0;
  const double n = std::floor(fov_rad / resolution_rad + 1e-6) + 1.0;
  return n < 1e9 ? static_cast<int>(n) : 1000000000;
}

int AngleDecimals(double fov_rad, double resolution_rad, int beams, int min_decimals) {
  const int first = std::clamp(min_decimals, 0, 9);
  auto count_at = [&](int d) {
    auto read_back = [d](double v) {
      auto r = ParseReal(FormatRealTruncated(v, d));
      return r ? *r : 0.0;
    };
    return BeamCount(read_back(fov_rad), read_back(resolution_rad));
  };
  // The reading's own count first; a reading whose count disagrees with its angles anyway
  // keeps the count of its angles.
  for (int wanted : {beams, BeamCount(fov_rad, resolution_rad)}) {
    for (int d = first; d <= 9; ++d) {
      if (count_at(d) == wanted) return d;
    }
  }
  return first;
}

LaserScanOptions LaserOptionsFrom(const RangeScannerConfItem& conf, const GeoItem* geo) {
  LaserScanOptions o;
  o.range_min_m = conf.min_range_m;
  o.range_max_m = conf.max_range_m;
  if (geo != nullptr) o.robot_T_laser = MountFromGeo(*geo);
  return o;
}

Result<scan::LaserScan> ToLaserScan(const RangeScannerReading& r, const LaserScanOptions& o) {
  const char* where = "SEN RangeScanner";
  const std::size_t n = r.ranges_m.size();
  if (n < 2) return Error{"fewer than 2 ranges", where};
  if (!(r.fov_rad > 0.0) || r.fov_rad > 2.0 * std::numbers::pi + 1e-3) {
    return Error{"FOV " + FormatReal(r.fov_rad) + " is not in (0, 2 pi]", where};
  }
  if (!(r.resolution_rad > 0.0)) return Error{"Resolution is not positive", where};
  const double expected = BeamCount(r.fov_rad, r.resolution_rad);
  if (std::fabs(expected - static_cast<double>(n)) > o.max_count_mismatch) {
    return Error{std::to_string(n) + " ranges but FOV/Resolution gives " +
                     std::to_string(static_cast<long long>(expected)),
                 where};
  }
  scan::LaserScan s;
  s.timestamp_s = r.time_s.value_or(0.0);
  s.angle_min_rad = -r.fov_rad / 2.0;
  s.angle_increment_rad = r.fov_rad / static_cast<double>(n - 1);
  s.range_min_m = o.range_min_m;
  s.range_max_m = o.range_max_m;
  s.robot_T_laser = o.robot_T_laser;
  s.ranges_m.reserve(n);
  for (double v : r.ranges_m) s.ranges_m.push_back(static_cast<float>(v));
  return s;
}

RangeScannerReading FromLaserScan(const scan::LaserScan& scan, const std::string& name) {
  RangeScannerReading r;
  r.time_s = scan.timestamp_s;
  r.name = name;
  r.resolution_rad = scan.angle_increment_rad;
  const std::size_t n = scan.ranges_m.size();
  r.fov_rad = n > 1 ? scan.angle_increment_rad * static_cast<double>(n - 1) : 0.0;
  r.ranges_m.reserve(n);
  for (float v : scan.ranges_m) {
    const double d = static_cast<double>(v);
    r.ranges_m.push_back(std::isfinite(d) && d < scan.range_max_m ? d : scan.range_max_m);
  }
  return r;
}

}  // namespace manifold::usarsim
