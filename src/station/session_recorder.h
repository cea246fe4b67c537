// The mission's recording (io/session_log.h): every protocol line received and sent, per robot,
// appended to DIR/session.log in the format the replay reads. Thread-safe: the robots'
// connection threads and the control thread append; Flush() (the control loop calls it at
// least every second) pushes it to disk, so a crash loses at most a second.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include "common/result.h"
#include "io/session_log.h"

namespace manifold::station {

class SessionRecorder {
 public:
  static Result<std::unique_ptr<SessionRecorder>> Create(const std::string& path,
                                                         const io::SessionMetadata& metadata,
                                                         bool overwrite);

  // Seconds on the mission clock (steady, since Create()).
  double Now() const;
  // Appends one line stamped with Now(). A write error is counted, logged once, and does not
  // stop the mission.
  void Record(std::string_view robot, io::Direction direction, std::string_view line);
  // Appends a comment line "# text" (the replay skips it); errors as for Record.
  void RecordComment(std::string_view text);
  Status Flush();
  Status Close();
  std::size_t records() const;
  std::size_t errors() const;
  const std::string& path() const { return path_; }

 private:
  SessionRecorder(io::SessionLogWriter writer, std::string path);
  mutable std::mutex mu_;
  io::SessionLogWriter writer_;
  std::string path_;
  std::chrono::steady_clock::time_point start_;
  std::size_t records_ = 0;
  std::size_t errors_ = 0;
  bool closed_ = false;
};

}  // namespace manifold::station
