// CARMEN log reader (Montemerlo, Roy, Thrun, "Perspectives on standardization in mobile robot
// programming: the Carnegie Mellon Navigation (CARMEN) toolkit", IROS 2003), for the Radish /
// Freiburg slam-evaluation logs (Kümmerle et al. 2009) and GMapping's corrected .gfs logs.
// See /work/shared/datasets/README.md §4 for the message layouts:
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp host logger_timestamp
//   ODOM x y theta tv rv accel ipc_timestamp host logger_timestamp
//   ROBOTLASER1 type start fov res max_range accuracy rem_mode n r.. n_rem rem.. laser_x laser_y
//               laser_theta robot_x robot_y robot_theta tv rv fwd side turn ipc host logger
// PARAM, NEFF, SYNC, comments and unknown messages are counted and skipped. A corrupt line is
// recorded as a warning with its line number and skipped; reading goes on. Plain or .gz files.
//
// FLASER fan: FLASER stores no angles. The fan is 180° starting at -90° (beam 0 on the right).
// For an odd n (181, 361) the step is 180°/(n-1), so the fan ends exactly at +90°. For an even n
// (180, 360) the step is 180°/n (kHalfOpen: the last beam is at +89° / +89.5°). Evidence: each
// scan of intel- and aces-corrected.log.gz (n = 180) placed at its GMapping-corrected pose and
// compared with the previous scan (mean point-to-segment distance of inliers < 0.2 m, ranges
// < 20 m, all scans): intel 0.02429 m half-open vs 0.02496 m stretched (180°/179°) and 0.02480 m
// centred (-89.5..+89.5); aces 0.03013 / 0.03101 / 0.03064 m. Over step scales 0.994..1.011 and
// start offsets -0.5..+0.5°, 1° from -90° fits best in both logs. carmen_log_test.cpp,
// FanConventionFitsCorrectedPoses, re-measures it on 200 intel scans and asserts the order.
// robot_T_laser of FLASER scans is the identity (the logs' laser offset PARAMs are 0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "io/line_reader.h"
#include "scan/laser_scan.h"

namespace manifold::io {

enum class FanConvention {
  kHalfOpen,   // even n: step = fov / n, last beam at +fov/2 - step (default, see above)
  kStretched,  // even n: step = fov / (n - 1), last beam at +fov/2
};

struct CarmenOptions {
  // FLASER stores no maximum range: range_max_m of its scans.
  double flaser_range_max_m = 80.0;
  // Readings at or above this are "no return" (81.91 in SICK logs); they are stored as
  // range_max_m, which LaserScan::Valid() and scan::Usable() treat as no echo.
  double no_return_m = 81.9;
  double flaser_fov_deg = 180.0;
  FanConvention fan = FanConvention::kHalfOpen;
  // A beam count above this is treated as corruption.
  long long max_beams = 8192;
  // ReadCarmenLog holds the whole log: reading stops with an error after this many bytes of
  // text (decompressed). The public logs are a few MB.
  std::uint64_t max_bytes = std::uint64_t{512} << 20;
};

// Warnings kept per reader; further corrupt lines are only counted (CarmenCounts::corrupt).
inline constexpr std::size_t kMaxLogWarnings = 1000;

// A laser scan. scan.timestamp_s is the ipc_timestamp, as printed (gfs logs: %g, relative).
struct LaserRecord {
  scan::LaserScan scan;
  geometry::SE2 laser_pose;  // FLASER x y theta / ROBOTLASER1 laser_x laser_y laser_theta
  geometry::SE2 odom_pose;   // FLASER odom_x odom_y odom_theta / ROBOTLASER1 robot_x ...
  bool robot_laser = false;  // from ROBOTLASER1 (then scan.robot_T_laser = odom⁻¹·laser)
  double logger_timestamp_s = 0.0;
  std::size_t line_no = 0;
};

struct OdomRecord {
  geometry::SE2 pose;
  double tv_mps = 0.0;
  double rv_radps = 0.0;
  double accel_mps2 = 0.0;
  double timestamp_s = 0.0;  // ipc_timestamp
  double logger_timestamp_s = 0.0;
  std::size_t line_no = 0;
};

using CarmenRecord = std::variant<LaserRecord, OdomRecord>;

struct LogWarning {
  std::size_t line_no = 0;
  std::string what;
};

struct CarmenCounts {
  std::size_t flaser = 0, robotlaser = 0, odom = 0;  // records produced
  std::size_t param = 0, neff = 0, sync = 0, comment = 0, empty = 0, unknown = 0;  // skipped
  std::size_t corrupt = 0;  // lines reported as warnings
};

// Streaming reader: records in file order.
class CarmenReader {
 public:
  static Result<CarmenReader> Open(const std::string& path, const CarmenOptions& options = {});

  // The next FLASER / ROBOTLASER1 / ODOM record; nullopt at the end (or after a read error,
  // which is then the last warning).
  std::optional<CarmenRecord> Next();

  // The first kMaxLogWarnings warnings.
  const std::vector<LogWarning>& warnings() const { return warnings_; }
  const CarmenCounts& counts() const { return counts_; }
  // Why reading stopped early (unreadable, a line too long, too large), when it did.
  const std::optional<Error>& read_error() const { return lines_.error(); }
  // PARAM name → value (last one wins).
  const std::map<std::string, std::string>& params() const { return params_; }
  const std::string& path() const { return lines_.path(); }

 private:
  CarmenReader(LineReader lines, const CarmenOptions& options);
  // A record, nothing (skipped line), or a warning.
  std::optional<CarmenRecord> ParseLine(std::string_view line, std::size_t line_no);

  LineReader lines_;
  CarmenOptions options_;
  std::vector<LogWarning> warnings_;
  CarmenCounts counts_;
  std::map<std::string, std::string> params_;
  bool read_error_reported_ = false;
};

struct CarmenLog {
  std::vector<CarmenRecord> records;
  std::vector<LogWarning> warnings;
  std::optional<Error> read_error;  // reading stopped early (also the last warning)
  CarmenCounts counts;
  std::map<std::string, std::string> params;
};

// Reads a whole log. An unreadable file is an Error naming the path; corrupt lines are warnings.
Result<CarmenLog> ReadCarmenLog(const std::string& path, const CarmenOptions& options = {});

// Parses one FLASER / ROBOTLASER1 / ODOM line; an Error (what, no where) if it is corrupt.
Result<LaserRecord> ParseFlaser(std::string_view line, const CarmenOptions& options = {});
Result<LaserRecord> ParseRobotLaser1(std::string_view line, const CarmenOptions& options = {});
Result<OdomRecord> ParseOdom(std::string_view line);

// The fan of an n-beam FLASER under the options: angle_min_rad and angle_increment_rad.
void SetFlaserFan(std::size_t n, const CarmenOptions& options, scan::LaserScan& scan);

}  // namespace manifold::io
