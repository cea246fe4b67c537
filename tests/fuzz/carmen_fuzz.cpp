// libFuzzer target for the CARMEN reader (io/carmen_log.h) and what replay measures of a log
// (io/carmen_profile.h): the input is written to a scratch file (plain, or gzip when it starts
// with the gzip magic: the LineReader inflates it) and read whole with ReadCarmenLog, as
// `manifold replay` does, then measured, its odometry chained and described; each line is also
// parsed on its own with ParseFlaser / ParseRobotLaser1 / ParseOdom. A small byte bound and a
// small beam bound run alongside the defaults so that the too-large paths are reached by small
// inputs. Sanitizers catch memory and UB errors; the properties below abort on logic errors:
//   - the counts agree with the records (FLASER + ROBOTLASER1 + ODOM), line numbers increase,
//     at most kMaxLogWarnings warnings are kept (and the read error), each with a line and a
//     reason;
//   - no scan has more beams than max_beams, and every record's numbers are finite;
//   - ScanOdometry gives one entry per scan, or none.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_checks.h"
#include "fuzz_files.h"
#include "io/carmen_log.h"
#include "io/carmen_profile.h"

namespace {

using namespace manifold;

using fuzz::Check;
using fuzz::Finite;

void CheckLaser(const io::LaserRecord& r, const io::CarmenOptions& options) {
  Check(static_cast<long long>(r.scan.ranges_m.size()) <= options.max_beams);
  Check(std::isfinite(r.scan.timestamp_s) && std::isfinite(r.scan.angle_min_rad) &&
        std::isfinite(r.scan.angle_increment_rad));
  Check(Finite(r.laser_pose) && Finite(r.odom_pose) && Finite(r.scan.robot_T_laser));
}

void CheckLog(const io::CarmenLog& log, const io::CarmenOptions& options) {
  std::size_t lasers = 0, odoms = 0, last_line = 0;
  for (const auto& record : log.records) {
    const std::size_t line_no = std::visit([](const auto& r) { return r.line_no; }, record);
    Check(line_no > last_line);
    last_line = line_no;
    if (const auto* laser = std::get_if<io::LaserRecord>(&record)) {
      CheckLaser(*laser, options);
      ++lasers;
    } else {
      Check(Finite(std::get<io::OdomRecord>(record).pose));
      ++odoms;
    }
  }
  Check(lasers == log.counts.flaser + log.counts.robotlaser && odoms == log.counts.odom);
  // The first kMaxLogWarnings corrupt lines, and a read error after them (carmen_log.h).
  Check(log.warnings.size() <= io::kMaxLogWarnings + 1);
  for (const auto& w : log.warnings) Check(w.line_no > 0 && !w.what.empty());
  const auto odometry = io::ScanOdometry(log);
  Check(odometry.empty() || odometry.size() == lasers);
  const io::CarmenProfile profile = io::MeasureCarmenLog(log);
  Check(profile.scans == lasers);
  Check(!io::Describe(profile).empty());
}

void ParseEachLine(std::string_view bytes, const io::CarmenOptions& options) {
  while (!bytes.empty()) {
    const std::size_t end = std::min(bytes.find('\n'), bytes.size());
    const std::string_view line = bytes.substr(0, end);
    bytes.remove_prefix(std::min(end + 1, bytes.size()));
    if (auto r = io::ParseFlaser(line, options)) CheckLaser(*r, options);
    if (auto r = io::ParseRobotLaser1(line, options)) CheckLaser(*r, options);
    if (auto r = io::ParseOdom(line)) Check(Finite(r->pose));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string path = fuzz::WriteScratch("log.clf", bytes);
  io::CarmenOptions small;
  small.max_beams = 16;
  small.max_bytes = 256;
  for (const io::CarmenOptions& options : {io::CarmenOptions{}, small}) {
    auto log = io::ReadCarmenLog(path, options);
    Check(log.ok());  // the scratch file exists: whatever it holds is warnings, not an Error
    CheckLog(*log, options);
  }
  ParseEachLine(bytes, io::CarmenOptions{});
  ParseEachLine(bytes, small);
  return 0;
}
