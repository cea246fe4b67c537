// Session log: manifold's own recording of a mission, enough to replay it exactly
// (ARCHITECTURE.md, "Session log"). Text, line oriented, append-only, version 1:
//
//   # manifold-session 1                   first line: magic and format version
//   # <key> <value>                        optional metadata, e.g. "# world maps/x/world.yaml",
//   # start_utc 2026-12-13T09:00:00Z       "# start_utc ..." (only before the first record)
//   <time_s> <robot> <dir> <raw line>      one per protocol line received or sent
//
//   time_s  seconds since the session started on the station's mission clock (monotonic, the
//           clock the station schedules by), printed with 6 decimals ("%.6f").
//   robot   the robot's name: non-empty, no spaces, tabs or control characters.
//   dir     '<' received from the server, '>' sent to the server.
//   raw     the protocol line exactly as on the wire, without its CR LF; separated from dir by
//           exactly one space and kept verbatim to the end of the line (braces, spaces, any
//           bytes except CR and LF).
//
// Lines starting with '#' after the first record are comments. A reader rejects a version newer
// than kSessionLogVersion with a clear error. The writer appends to DIR/session.log directly
// (the one file not written through a rename, since it grows during the mission); Flush()
// pushes it to disk (fflush + fsync) and should be called at least once a second. Neither the
// writer nor the reader is thread-safe: one recorder owns the writer.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/result.h"
#include "io/carmen_log.h"  // LogWarning
#include "io/line_reader.h"

namespace manifold::io {

inline constexpr int kSessionLogVersion = 1;

// The longest record a reader takes: a protocol line of the station's client (at most 64 KiB,
// usarsim/framer.h) with its time, robot name (at most 64 bytes, ValidateRobotName) and
// direction. A longer line stops the reader with "line N too long".
inline constexpr std::size_t kMaxRecordBytes = (std::size_t{64} << 10) + 1024;
// Robot names are at most this long (a file name, a protocol segment).
inline constexpr std::size_t kMaxRobotNameBytes = 64;
// Record times are within +-this (about 31 years of mission clock): "%.6f" of a larger one
// would not fit the writer's field, and no mission runs that long.
inline constexpr double kMaxSessionTimeS = 1e9;

enum class Direction { kReceived, kSent };  // '<' from the server, '>' to the server

struct SessionRecord {
  double time_s = 0.0;
  std::string robot;
  Direction direction = Direction::kReceived;
  std::string line;
};

using SessionMetadata = std::vector<std::pair<std::string, std::string>>;

// OK when `name` may be used as a robot name in a session log.
Status ValidateRobotName(std::string_view name);

// One record as a session-log line (without '\n'); an Error for an invalid robot name, a
// raw line holding CR or LF (one trailing CR LF is stripped first) or a time that is not
// finite or beyond kMaxSessionTimeS.
Result<std::string> FormatSessionRecord(double time_s, std::string_view robot, Direction direction,
                                        std::string_view raw_line);
// Parses one record line; an Error (what, no where) when it is corrupt: what the writer
// would refuse (a time beyond kMaxSessionTimeS, a raw line holding a CR) included.
Result<SessionRecord> ParseSessionRecord(std::string_view line);

class SessionLogWriter {
 public:
  // Creates `path` (and missing parent folders) and writes the header. An existing file is
  // an error unless `overwrite`, so that a recording is never clobbered by accident.
  static Result<SessionLogWriter> Create(const std::string& path, const SessionMetadata& metadata,
                                         bool overwrite = false);
  SessionLogWriter(SessionLogWriter&& other) noexcept;
  SessionLogWriter& operator=(SessionLogWriter&&) = delete;
  SessionLogWriter(const SessionLogWriter&) = delete;
  ~SessionLogWriter();  // flushes and closes

  Status Append(double time_s, std::string_view robot, Direction direction,
                std::string_view raw_line);
  // A comment line "# <text>" (after the first record a reader skips it); an Error for text
  // holding CR or LF.
  Status AppendComment(std::string_view text);
  Status Flush();  // fflush + fsync
  Status Close();  // Flush, then close; further calls fail
  const std::string& path() const { return path_; }

 private:
  SessionLogWriter(std::string path, std::FILE* file);
  std::string path_;
  std::FILE* file_ = nullptr;
};

class SessionLogReader {
 public:
  // Opens and reads the header: an Error when the file is unreadable, is not a session log,
  // or has a newer version than this build reads.
  static Result<SessionLogReader> Open(const std::string& path);

  // The next record; corrupt lines are skipped and reported in warnings(). nullopt at the end
  // (a read error is then the last warning).
  std::optional<SessionRecord> Next();

  // The text (after "# ") of every comment line of the rest of the log, in order; records are
  // skipped unparsed. For what the station noted beside the records (station/team_mask_log.h).
  void ForEachComment(const std::function<void(std::string_view)>& comment);

  // 1-based file line of the record last returned by Next().
  std::size_t line_no() const { return line_no_; }
  int version() const { return version_; }
  const SessionMetadata& metadata() const { return metadata_; }
  // The first kMaxLogWarnings warnings, and how many more there were.
  const std::vector<LogWarning>& warnings() const { return warnings_; }
  std::size_t warnings_dropped() const { return warnings_dropped_; }
  // Why reading stopped early (a line too long, a read error), when it did.
  const std::optional<Error>& read_error() const { return lines_.error(); }

 private:
  explicit SessionLogReader(LineReader lines) : lines_(std::move(lines)) {}
  LineReader lines_;
  int version_ = 0;
  SessionMetadata metadata_;
  std::optional<std::string> pending_;  // first record line, read while scanning metadata
  std::size_t pending_line_no_ = 0;
  std::size_t line_no_ = 0;
  std::vector<LogWarning> warnings_;
  std::size_t warnings_dropped_ = 0;
  bool read_error_reported_ = false;
};

}  // namespace manifold::io
