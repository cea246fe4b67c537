#include "station/session_recorder.h"

#include <spdlog/spdlog.h>

namespace manifold::station {

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::Create(
    const std::string& path, const io::SessionMetadata& metadata, bool overwrite) {
  auto writer = io::SessionLogWriter::Create(path, metadata, overwrite);
  if (!writer) return writer.error();
  return std::unique_ptr<SessionRecorder>(new SessionRecorder(std::move(*writer), path));
}

SessionRecorder::SessionRecorder(io::SessionLogWriter writer, std::string path)
    : writer_(std::move(writer)), path_(std::move(path)), start_(std::chrono::steady_clock::now()) {}

double SessionRecorder::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void SessionRecorder::Record(std::string_view robot, io::Direction direction,
                             std::string_view line) {
  std::lock_guard lock(mu_);
  if (closed_) return;
  Status st = writer_.Append(Now(), robot, direction, line);
  if (st) {
    ++records_;
  } else if (errors_++ == 0) {
    spdlog::error("session log: {}", st.error().Message());
  }
}

void SessionRecorder::RecordComment(std::string_view text) {
  std::lock_guard lock(mu_);
  if (closed_) return;
  if (Status st = writer_.AppendComment(text); !st && errors_++ == 0) {
    spdlog::error("session log: {}", st.error().Message());
  }
}

Status SessionRecorder::Flush() {
  std::lock_guard lock(mu_);
  if (closed_) return OkStatus();
  return writer_.Flush();
}

Status SessionRecorder::Close() {
  std::lock_guard lock(mu_);
  if (closed_) return OkStatus();
  closed_ = true;
  return writer_.Close();
}

std::size_t SessionRecorder::records() const {
  std::lock_guard lock(mu_);
  return records_;
}

std::size_t SessionRecorder::errors() const {
  std::lock_guard lock(mu_);
  return errors_;
}

}  // namespace manifold::station
