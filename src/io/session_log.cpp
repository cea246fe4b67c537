#include "io/session_log.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace manifold::io {

namespace {

constexpr std::string_view kMagic = "# manifold-session ";

Error ErrnoError(const std::string& what, const std::string& path) {
  return Error{what + ": " + std::strerror(errno), path};
}

bool IsNameChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u > 0x20 && u != 0x7f;
}

Status ValidateMetadata(const SessionMetadata& metadata) {
  for (const auto& [key, value] : metadata) {
    if (key.empty()) return Error{"empty metadata key", ""};
    for (const char c : key) {
      if (!IsNameChar(c)) return Error{"metadata key '" + key + "' holds a space or control", ""};
    }
    if (value.find_first_of("\r\n") != std::string::npos) {
      return Error{"metadata value of '" + key + "' holds a line break", ""};
    }
  }
  return OkStatus();
}

// "# key value" → (key, value); value is the rest of the line after one space.
std::pair<std::string, std::string> ParseMetadataLine(std::string_view line) {
  line.remove_prefix(1);
  while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
  const auto space = line.find(' ');
  if (space == std::string_view::npos) return {std::string(line), ""};
  return {std::string(line.substr(0, space)), std::string(line.substr(space + 1))};
}

}  // namespace

Status ValidateRobotName(std::string_view name) {
  if (name.empty()) return Error{"empty robot name", ""};
  if (name.size() > kMaxRobotNameBytes) {
    return Error{"robot name '" + std::string(name.substr(0, 16)) + "...' is " +
                     std::to_string(name.size()) + " bytes long, more than " +
                     std::to_string(kMaxRobotNameBytes),
                 ""};
  }
  for (const char c : name) {
    if (!IsNameChar(c)) {
      return Error{"robot name '" + std::string(name) + "' holds a space or control character", ""};
    }
  }
  return OkStatus();
}

Result<std::string> FormatSessionRecord(double time_s, std::string_view robot, Direction direction,
                                        std::string_view raw_line) {
  if (!std::isfinite(time_s)) return Error{"time is not finite", ""};
  if (std::abs(time_s) > kMaxSessionTimeS) return Error{"time is out of range", ""};
  if (auto ok = ValidateRobotName(robot); !ok.ok()) return ok.error();
  if (!raw_line.empty() && raw_line.back() == '\n') raw_line.remove_suffix(1);
  if (!raw_line.empty() && raw_line.back() == '\r') raw_line.remove_suffix(1);
  if (raw_line.find_first_of("\r\n") != std::string_view::npos) {
    return Error{"protocol line holds a CR or LF inside", ""};
  }
  char head[64];
  std::snprintf(head, sizeof head, "%.6f", time_s);
  std::string out = head;
  out.reserve(out.size() + robot.size() + raw_line.size() + 4);
  out += ' ';
  out += robot;
  out += direction == Direction::kReceived ? " < " : " > ";
  out += raw_line;
  return out;
}

Result<SessionRecord> ParseSessionRecord(std::string_view line) {
  const auto s1 = line.find(' ');
  const auto s2 = s1 == std::string_view::npos ? s1 : line.find(' ', s1 + 1);
  if (s2 == std::string_view::npos) return Error{"expected 'time robot direction line'", ""};
  const auto time = ParseDouble(line.substr(0, s1));
  if (!time)
    return Error{
        "time '" + std::string(line.substr(0, std::min<std::size_t>(s1, 32))) + "' is not a number",
        ""};
  if (std::abs(*time) > kMaxSessionTimeS) return Error{"time is out of range", ""};
  SessionRecord rec;
  rec.time_s = *time;
  rec.robot = std::string(line.substr(s1 + 1, s2 - s1 - 1));
  if (auto ok = ValidateRobotName(rec.robot); !ok.ok()) return ok.error();
  const std::string_view rest = line.substr(s2 + 1);
  if (rest.empty() || (rest[0] != '<' && rest[0] != '>') || (rest.size() > 1 && rest[1] != ' ')) {
    return Error{"direction must be '<' or '>'", ""};
  }
  rec.direction = rest[0] == '<' ? Direction::kReceived : Direction::kSent;
  if (rest.size() > 2) rec.line = std::string(rest.substr(2));
  // The line reader split at LF and dropped one CR before it; any CR left is corruption.
  if (rec.line.find('\r') != std::string::npos) return Error{"protocol line holds a CR", ""};
  return rec;
}

SessionLogWriter::SessionLogWriter(std::string path, std::FILE* file)
    : path_(std::move(path)), file_(file) {}

SessionLogWriter::SessionLogWriter(SessionLogWriter&& o) noexcept
    : path_(std::move(o.path_)), file_(std::exchange(o.file_, nullptr)) {}

SessionLogWriter::~SessionLogWriter() {
  if (file_ != nullptr) (void)Close();
}

Result<SessionLogWriter> SessionLogWriter::Create(const std::string& path,
                                                  const SessionMetadata& metadata, bool overwrite) {
  if (auto ok = ValidateMetadata(metadata); !ok.ok()) return ok.error().In(path);
  std::error_code ec;
  const std::filesystem::path target(path);
  if (target.has_parent_path()) {
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) return Error{"cannot create directory: " + ec.message(), target.parent_path().string()};
  }
  // "x": fail if the file exists (C11 / glibc), so a recording is not overwritten.
  std::FILE* f = std::fopen(path.c_str(), overwrite ? "wb" : "wbx");
  if (f == nullptr) return ErrnoError("cannot create session log", path);
  SessionLogWriter writer(path, f);
  std::string header = std::string(kMagic) + std::to_string(kSessionLogVersion) + "\n";
  for (const auto& [key, value] : metadata) header += "# " + key + " " + value + "\n";
  if (std::fwrite(header.data(), 1, header.size(), f) != header.size()) {
    return ErrnoError("write failed", path);
  }
  if (auto ok = writer.Flush(); !ok.ok()) return ok.error();
  return writer;
}

Status SessionLogWriter::Append(double time_s, std::string_view robot, Direction direction,
                                std::string_view raw_line) {
  if (file_ == nullptr) return Error{"append after close", path_};
  auto text = FormatSessionRecord(time_s, robot, direction, raw_line);
  if (!text.ok()) return text.error().In(path_);
  text->push_back('\n');
  if (std::fwrite(text->data(), 1, text->size(), file_) != text->size()) {
    return ErrnoError("write failed", path_);
  }
  return OkStatus();
}

Status SessionLogWriter::AppendComment(std::string_view text) {
  if (file_ == nullptr) return Error{"append after close", path_};
  if (text.find_first_of("\r\n") != std::string_view::npos) {
    return Error{"a comment holds a line break", path_};
  }
  const std::string line = "# " + std::string(text) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
    return ErrnoError("write failed", path_);
  }
  return OkStatus();
}

Status SessionLogWriter::Flush() {
  if (file_ == nullptr) return Error{"flush after close", path_};
  if (std::fflush(file_) != 0) return ErrnoError("flush failed", path_);
  if (::fsync(::fileno(file_)) != 0) return ErrnoError("fsync failed", path_);
  return OkStatus();
}

Status SessionLogWriter::Close() {
  if (file_ == nullptr) return Error{"close twice", path_};
  Status flushed = Flush();
  const int rc = std::fclose(std::exchange(file_, nullptr));
  if (!flushed.ok()) return flushed;
  if (rc != 0) return ErrnoError("close failed", path_);
  return OkStatus();
}

Result<SessionLogReader> SessionLogReader::Open(const std::string& path) {
  auto lines = LineReader::Open(path, kMaxRecordBytes);
  if (!lines.ok()) return lines.error();
  SessionLogReader reader(std::move(lines).value());
  const auto first = reader.lines_.Next();
  const auto where = path + ":1";
  if (!first || first->substr(0, kMagic.size()) != kMagic) {
    if (reader.lines_.error()) return reader.lines_.error().value();
    return Error{"not a manifold session log (expected '# manifold-session <version>')", where};
  }
  const auto version = ParseCount(first->substr(kMagic.size()));
  if (!version || *version < 1) return Error{"bad session log version", where};
  if (*version > kSessionLogVersion) {
    return Error{"session log version " + std::to_string(*version) +
                     " is newer than this build reads (" + std::to_string(kSessionLogVersion) +
                     "); update manifold",
                 where};
  }
  reader.version_ = static_cast<int>(*version);
  while (const auto line = reader.lines_.Next()) {
    if (line->empty()) continue;
    if (line->front() != '#') {
      reader.pending_ = std::string(*line);
      reader.pending_line_no_ = reader.lines_.line_no();
      break;
    }
    reader.metadata_.push_back(ParseMetadataLine(*line));
  }
  return reader;
}

void SessionLogReader::ForEachComment(const std::function<void(std::string_view)>& comment) {
  pending_.reset();  // a record
  while (const auto line = lines_.Next()) {
    if (line->size() >= 2 && line->substr(0, 2) == "# ") comment(line->substr(2));
  }
}

std::optional<SessionRecord> SessionLogReader::Next() {
  while (true) {
    std::string_view line;
    std::size_t line_no = 0;
    std::string held;
    if (pending_) {
      held = std::move(*pending_);
      pending_.reset();
      line = held;
      line_no = pending_line_no_;
    } else if (const auto next = lines_.Next()) {
      line = *next;
      line_no = lines_.line_no();
    } else {
      break;
    }
    if (line.empty() || line.front() == '#') continue;
    auto rec = ParseSessionRecord(line);
    if (rec.ok()) {
      line_no_ = line_no;
      return std::move(rec).value();
    }
    if (warnings_.size() < kMaxLogWarnings) {
      warnings_.push_back({line_no, rec.error().what});
    } else {
      ++warnings_dropped_;
    }
  }
  if (lines_.error() && !read_error_reported_) {
    read_error_reported_ = true;
    warnings_.push_back({lines_.line_no() + 1, lines_.error()->what});
  }
  return std::nullopt;
}

}  // namespace manifold::io
