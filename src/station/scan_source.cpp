#include "station/scan_source.h"

#include <deque>
#include <filesystem>
#include <map>

#include "io/carmen_log.h"
#include "io/carmen_profile.h"
#include "io/line_reader.h"
#include "io/session_log.h"
#include "station/reading_validator.h"
#include "usarsim/messages.h"

namespace manifold::station {

namespace {

constexpr std::size_t kMaxWarnings = 200;

void Warn(SourceStats& stats, std::size_t line_no, const std::string& what) {
  ++stats.lines_skipped;
  if (stats.warnings.size() < kMaxWarnings) {
    stats.warnings.push_back("line " + std::to_string(line_no) + ": " + what);
  }
}

void CountScan(SourceStats& stats, double t) {
  if (stats.scans == 0) stats.first_scan_time_s = t;
  stats.last_scan_time_s = t;
  ++stats.scans;
}

// A CARMEN log, read whole (the public logs are a few MB): one robot, laser records with the
// odometry at each (io/carmen_profile.h: ODOM records chained past GMapping's resets, else the
// FLASER odom fields; none when it is not real odometry). Measured first: no-echo placeholders
// become no echo, and unusable time stamps are replaced by the scan order.
class CarmenSource final : public ScanSource {
 public:
  explicit CarmenSource(io::CarmenLog log) : log_(std::move(log)) {
    for (const auto& w : log_.warnings) Warn(stats_, w.line_no, w.what);
    profile_ = io::MeasureCarmenLog(log_);
    if (profile_.real_odometry) odometry_ = io::ScanOdometry(log_);
    std::size_t index = 0;
    for (auto& record : log_.records) {
      auto* laser = std::get_if<io::LaserRecord>(&record);
      if (laser == nullptr) continue;
      if (profile_.no_echo.threshold_m) scan::MarkNoEcho(laser->scan, *profile_.no_echo.threshold_m);
      if (profile_.times != io::TimeQuality::kUsable) laser->scan.timestamp_s = index;
      ++index;
    }
  }
  // The odometry of a scan (io::ScanOdometry, measured in the constructor): the ODOM records'
  // increments chained past GMapping's resets when the log has them, else FLASER's own odom
  // fields; none for a scan no ODOM record preceded since the last scan.
  std::optional<StreamInput> Next() override {
    while (next_ < log_.records.size()) {
      auto* laser = std::get_if<io::LaserRecord>(&log_.records[next_++]);
      if (laser == nullptr) continue;
      CountScan(stats_, laser->scan.timestamp_s);
      const std::optional<geometry::SE2> odom =
          scan_ < odometry_.size() ? odometry_[scan_] : std::nullopt;
      ++scan_;
      // The map is built in the log's frame: the robot starts at the first scan's pose.
      if (!start_) start_ = laser->laser_pose * laser->scan.robot_T_laser.Inverse();
      return ScanInput{"robot", std::make_shared<const scan::LaserScan>(std::move(laser->scan)),
                         odom, start_, false};
    }
    return std::nullopt;
  }
  double Progress() const override {
    return log_.records.empty() ? 1.0 : static_cast<double>(next_) / log_.records.size();
  }
  std::optional<Error> ReadError() const override { return log_.read_error; }
  const SourceStats& stats() const override { return stats_; }
  InputFacts Facts() const override {
    return {true, profile_.real_odometry, profile_.times == io::TimeQuality::kUsable,
            io::Describe(profile_)};
  }

 private:
  io::CarmenLog log_;
  io::CarmenProfile profile_;
  std::vector<std::optional<geometry::SE2>> odometry_;  // per scan, empty without odometry
  std::size_t next_ = 0, scan_ = 0;
  std::optional<geometry::SE2> start_;
  SourceStats stats_;
};

// A session log: the protocol lines of every robot, decoded as the live station does.
class SessionSource final : public ScanSource {
 public:
  // Progress is the share of the file's bytes consumed (records are counted by their text), so
  // the log is read once.
  SessionSource(io::SessionLogReader reader, std::uintmax_t file_bytes)
      : reader_(std::move(reader)), total_(file_bytes) {}

  std::optional<StreamInput> Next() override {
    while (pending_.empty()) {
      auto rec = reader_.Next();
      if (!rec) {
        if (flushed_) break;
        flushed_ = true;  // the end: what the decoder still holds (stream_decoder.h)
        decoder_.Flush(&decoded_);
        TakeDecoded();
        continue;
      }
      done_ += rec->robot.size() + rec->line.size() + kRecordOverheadBytes;
      auto message = usarsim::Decode(rec->line);
      // What only a client sends is not decoded when the server sent it (reading_validator.h).
      if (message && rec->direction == io::Direction::kReceived && IsClientCommand(*message)) {
        continue;
      }
      if (Status st =
              message ? decoder_.Feed(rec->robot, *message, &decoded_) : Status(message.error());
          !st) {
        Warn(stats_, reader_.line_no(), rec->robot + ": " + st.error().Message());
        continue;
      }
      TakeDecoded();
    }
    if (!pending_.empty()) {
      StreamInput e = std::move(pending_.front());
      pending_.pop_front();
      return e;
    }
    for (std::size_t i = reported_warnings_; i < reader_.warnings().size(); ++i) {
      Warn(stats_, reader_.warnings()[i].line_no, reader_.warnings()[i].what);
    }
    stats_.lines_skipped += reader_.warnings_dropped() - dropped_counted_;
    dropped_counted_ = reader_.warnings_dropped();
    reported_warnings_ = reader_.warnings().size();
    return std::nullopt;
  }
  double Progress() const override {
    return total_ == 0 ? 1.0 : std::min(1.0, static_cast<double>(done_) / total_);
  }
  const SourceStats& stats() const override { return stats_; }
  bool SharesWorldFrame() const override { return true; }
  std::optional<Error> ReadError() const override { return reader_.read_error(); }
  std::vector<std::string> RobotOrder() const override {
    std::vector<std::string> out;
    for (const auto& [key, value] : reader_.metadata()) {
      if (key != "robots") continue;
      std::size_t begin = 0;
      while (begin <= value.size()) {
        const std::size_t end = std::min(value.find(',', begin), value.size());
        if (end > begin) out.push_back(value.substr(begin, end - begin));
        begin = end + 1;
      }
    }
    return out;
  }

 private:
  static constexpr std::size_t kRecordOverheadBytes = 13;  // "%.6f", direction, spaces, '\n'
  io::SessionLogReader reader_;
  std::uintmax_t total_ = 0;
  std::uintmax_t done_ = 0;
  std::size_t reported_warnings_ = 0;
  std::size_t dropped_counted_ = 0;
  // Moves what the decoder yielded into pending_, counting the scans.
  void TakeDecoded() {
    for (auto& e : decoded_) {
      if (const auto* scan = std::get_if<ScanInput>(&e)) CountScan(stats_, scan->scan->timestamp_s);
      pending_.push_back(std::move(e));
    }
    decoded_.clear();
  }

  StreamDecoder decoder_;
  bool flushed_ = false;
  std::vector<StreamInput> decoded_;
  std::deque<StreamInput> pending_;
  SourceStats stats_;
};

std::uintmax_t FileBytes(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t n = std::filesystem::file_size(path, ec);
  return ec ? 0 : n;
}

}  // namespace

bool IsSessionLog(const std::string& path) {
  auto lines = io::LineReader::Open(path);
  if (!lines) return false;
  auto first = lines->Next();
  return first && first->rfind("# manifold-session", 0) == 0;
}

Result<std::unique_ptr<ScanSource>> OpenScanSource(const std::string& path) {
  if (IsSessionLog(path)) {
    auto reader = io::SessionLogReader::Open(path);
    if (!reader) return reader.error();
    return std::unique_ptr<ScanSource>(
        std::make_unique<SessionSource>(std::move(*reader), FileBytes(path)));
  }
  auto log = io::ReadCarmenLog(path);
  if (!log) return log.error();
  if (log->counts.flaser + log->counts.robotlaser == 0) {
    if (log->read_error) return *log->read_error;  // "line 1 too long", "is a directory"
    return Error{"no laser scans found: neither a CARMEN log with FLASER/ROBOTLASER1 lines nor "
                 "a manifold session log",
                 path};
  }
  return std::unique_ptr<ScanSource>(std::make_unique<CarmenSource>(std::move(*log)));
}

}  // namespace manifold::station
