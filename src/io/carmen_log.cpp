#include "io/carmen_log.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace manifold::io {

namespace {

using Fields = std::vector<std::string_view>;

Error Corrupt(std::string what) { return Error{std::move(what), ""}; }

// Parses fields[first, first + count) as doubles into out; false on the first bad one.
bool ParseRun(const Fields& f, std::size_t first, std::size_t count, std::vector<double>& out,
              std::string& bad) {
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto v = ParseDouble(f[first + i]);
    if (!v) {
      bad = "field " + std::to_string(first + i + 1) + " '" +
            std::string(f[first + i].substr(0, 32)) + "' is not a number";
      return false;
    }
    out[i] = *v;
  }
  return true;
}

// The beam count at fields[index], checked against the limit.
Result<std::size_t> BeamCount(const Fields& f, std::size_t index, long long max_beams) {
  if (f.size() <= index) return Corrupt("truncated before the beam count");
  const auto n = ParseCount(f[index]);
  if (!n) return Corrupt("beam count '" + std::string(f[index].substr(0, 32)) + "' is not a count");
  if (*n > max_beams) return Corrupt("beam count " + std::to_string(*n) + " exceeds the limit");
  return static_cast<std::size_t>(*n);
}

Error FieldCount(const char* type, std::size_t expected, std::size_t found) {
  return Corrupt(std::string(type) + " expects " + std::to_string(expected) + " fields, found " +
                 std::to_string(found));
}

float NoReturnAware(double r, double no_return_m, double range_max_m) {
  return static_cast<float>(r >= no_return_m ? range_max_m : r);
}

// CARMEN message names are upper-case words (FLASER, ROBOTLASER1, TRUEPOS...); anything else
// at the start of a line (binary garbage, a stray number) is corruption, not a new message.
bool LooksLikeMessageType(std::string_view type) {
  if (type.empty() || type.size() > 64 || !(type[0] >= 'A' && type[0] <= 'Z')) return false;
  for (const char c : type) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

}  // namespace

void SetFlaserFan(std::size_t n, const CarmenOptions& options, scan::LaserScan& scan) {
  const double fov = options.flaser_fov_deg * std::numbers::pi / 180.0;
  scan.angle_min_rad = -0.5 * fov;
  if (n < 2) {
    scan.angle_increment_rad = 0.0;
    return;
  }
  const bool half_open = (n % 2 == 0) && options.fan == FanConvention::kHalfOpen;
  scan.angle_increment_rad = fov / static_cast<double>(half_open ? n : n - 1);
}

Result<LaserRecord> ParseFlaser(std::string_view line, const CarmenOptions& options) {
  const Fields f = SplitFields(line);
  const auto n = BeamCount(f, 1, options.max_beams);
  if (!n.ok()) return n.error();
  const std::size_t expected = *n + 11;  // type n r.. x y theta ox oy otheta ipc host logger
  if (f.size() != expected) return FieldCount("FLASER", expected, f.size());
  std::vector<double> v;
  std::string bad;
  if (!ParseRun(f, 2, *n + 7, v, bad)) return Corrupt(bad);
  const auto logger = ParseDouble(f[*n + 10]);
  if (!logger) return Corrupt("logger timestamp is not a number");
  LaserRecord rec;
  scan::LaserScan& s = rec.scan;
  s.range_min_m = 0.0;
  s.range_max_m = options.flaser_range_max_m;
  SetFlaserFan(*n, options, s);
  s.ranges_m.resize(*n);
  for (std::size_t i = 0; i < *n; ++i) {
    if (v[i] < 0.0) return Corrupt("negative range at beam " + std::to_string(i));
    s.ranges_m[i] = NoReturnAware(v[i], options.no_return_m, s.range_max_m);
  }
  const double* p = v.data() + *n;
  rec.laser_pose = geometry::SE2(p[0], p[1], p[2]);
  rec.odom_pose = geometry::SE2(p[3], p[4], p[5]);
  s.timestamp_s = p[6];
  rec.logger_timestamp_s = *logger;
  return rec;
}

Result<LaserRecord> ParseRobotLaser1(std::string_view line, const CarmenOptions& options) {
  const Fields f = SplitFields(line);
  const auto n = BeamCount(f, 8, options.max_beams);
  if (!n.ok()) return n.error();
  const auto n_rem = BeamCount(f, 9 + *n, options.max_beams);
  if (!n_rem.ok()) return Error{"remission count: " + n_rem.error().what, ""};
  const std::size_t expected = *n + *n_rem + 24;
  if (f.size() != expected) return FieldCount("ROBOTLASER1", expected, f.size());
  std::vector<double> head, ranges, tail;
  std::string bad;
  if (!ParseRun(f, 1, 7, head, bad) || !ParseRun(f, 9, *n, ranges, bad) ||
      !ParseRun(f, 10 + *n + *n_rem, 12, tail, bad)) {
    return Corrupt(bad);
  }
  const auto ipc = ParseDouble(f[expected - 3]);
  const auto logger = ParseDouble(f[expected - 1]);
  if (!ipc || !logger) return Corrupt("timestamp is not a number");
  LaserRecord rec;
  rec.robot_laser = true;
  scan::LaserScan& s = rec.scan;
  s.angle_min_rad = head[1];
  s.angle_increment_rad = head[3];
  s.range_max_m = head[4];
  s.ranges_m.resize(*n);
  for (std::size_t i = 0; i < *n; ++i) {
    if (ranges[i] < 0.0) return Corrupt("negative range at beam " + std::to_string(i));
    s.ranges_m[i] = NoReturnAware(ranges[i], options.no_return_m, s.range_max_m);
  }
  rec.laser_pose = geometry::SE2(tail[0], tail[1], tail[2]);
  rec.odom_pose = geometry::SE2(tail[3], tail[4], tail[5]);
  s.robot_T_laser = geometry::Between(rec.odom_pose, rec.laser_pose);
  s.timestamp_s = *ipc;
  rec.logger_timestamp_s = *logger;
  return rec;
}

Result<OdomRecord> ParseOdom(std::string_view line) {
  const Fields f = SplitFields(line);
  if (f.size() != 10) return FieldCount("ODOM", 10, f.size());
  std::vector<double> v;
  std::string bad;
  if (!ParseRun(f, 1, 7, v, bad)) return Corrupt(bad);
  const auto logger = ParseDouble(f[9]);
  if (!logger) return Corrupt("logger timestamp is not a number");
  OdomRecord rec;
  rec.pose = geometry::SE2(v[0], v[1], v[2]);
  rec.tv_mps = v[3];
  rec.rv_radps = v[4];
  rec.accel_mps2 = v[5];
  rec.timestamp_s = v[6];
  rec.logger_timestamp_s = *logger;
  return rec;
}

CarmenReader::CarmenReader(LineReader lines, const CarmenOptions& options)
    : lines_(std::move(lines)), options_(options) {}

Result<CarmenReader> CarmenReader::Open(const std::string& path, const CarmenOptions& options) {
  auto lines = LineReader::Open(path, LineReader::kMaxLineBytes, options.max_bytes);
  if (!lines.ok()) return lines.error();
  return CarmenReader(std::move(lines).value(), options);
}

std::optional<CarmenRecord> CarmenReader::ParseLine(std::string_view line, std::size_t line_no) {
  const auto type_end = line.find_first_of(" \t");
  const std::string_view type = line.substr(0, type_end);
  auto warn = [&](const Error& e) {
    ++counts_.corrupt;
    if (warnings_.size() < kMaxLogWarnings) {
      warnings_.push_back({line_no, std::string(type.substr(0, 32)) + ": " + e.what});
    }
    return std::nullopt;
  };
  if (type == "FLASER") {
    auto r = ParseFlaser(line, options_);
    if (!r.ok()) return warn(r.error());
    ++counts_.flaser;
    r->line_no = line_no;
    return std::move(r).value();
  }
  if (type == "ODOM") {
    auto r = ParseOdom(line);
    if (!r.ok()) return warn(r.error());
    ++counts_.odom;
    r->line_no = line_no;
    return std::move(r).value();
  }
  if (type == "ROBOTLASER1") {
    auto r = ParseRobotLaser1(line, options_);
    if (!r.ok()) return warn(r.error());
    ++counts_.robotlaser;
    r->line_no = line_no;
    return std::move(r).value();
  }
  if (type == "PARAM") {
    const Fields f = SplitFields(line);
    if (f.size() >= 3) params_[std::string(f[1])] = std::string(f[2]);
    ++counts_.param;
  } else if (type == "NEFF") {
    ++counts_.neff;
  } else if (type == "SYNC") {
    ++counts_.sync;
  } else if (LooksLikeMessageType(type)) {
    ++counts_.unknown;
  } else {
    return warn(Corrupt("not a CARMEN message type"));
  }
  return std::nullopt;
}

std::optional<CarmenRecord> CarmenReader::Next() {
  while (const auto line = lines_.Next()) {
    const std::string_view l = *line;
    const auto first = l.find_first_not_of(" \t");
    if (first == std::string_view::npos) {
      ++counts_.empty;
      continue;
    }
    if (l[first] == '#') {
      ++counts_.comment;
      continue;
    }
    if (auto rec = ParseLine(l.substr(first), lines_.line_no())) return rec;
  }
  if (lines_.error() && !read_error_reported_) {
    read_error_reported_ = true;
    warnings_.push_back({lines_.line_no() + 1, lines_.error()->what});
  }
  return std::nullopt;
}

Result<CarmenLog> ReadCarmenLog(const std::string& path, const CarmenOptions& options) {
  auto reader = CarmenReader::Open(path, options);
  if (!reader.ok()) return reader.error();
  CarmenLog log;
  while (auto rec = reader->Next()) log.records.push_back(std::move(*rec));
  log.warnings = reader->warnings();
  log.read_error = reader->read_error();
  log.counts = reader->counts();
  log.params = reader->params();
  return log;
}

}  // namespace manifold::io
