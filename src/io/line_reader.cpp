#include "io/line_reader.h"

#include <zlib.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

namespace manifold::io {

namespace {

constexpr unsigned kChunkBytes = 64u << 10;

}  // namespace

LineReader::LineReader(std::string path, void* file, std::size_t max_line_bytes,
                       std::uint64_t max_total_bytes)
    : path_(std::move(path)),
      file_(file),
      max_line_bytes_(max_line_bytes),
      max_total_bytes_(max_total_bytes) {}

LineReader::LineReader(LineReader&& o) noexcept { *this = std::move(o); }

LineReader& LineReader::operator=(LineReader&& o) noexcept {
  if (this == &o) return *this;
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
  path_ = std::move(o.path_);
  file_ = std::exchange(o.file_, nullptr);
  buffer_ = std::move(o.buffer_);
  begin_ = o.begin_;
  line_ = std::move(o.line_);
  line_no_ = o.line_no_;
  max_line_bytes_ = o.max_line_bytes_;
  max_total_bytes_ = o.max_total_bytes_;
  total_bytes_ = o.total_bytes_;
  eof_ = o.eof_;
  error_ = std::move(o.error_);
  return *this;
}

LineReader::~LineReader() {
  if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

Result<LineReader> LineReader::Open(const std::string& path, std::size_t max_line_bytes,
                                    std::uint64_t max_total_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Error{"is a directory, not a log file", path};
  }
  errno = 0;
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) {
    const std::string why = errno != 0 ? std::strerror(errno) : "out of memory";
    return Error{"cannot open for reading: " + why, path};
  }
  gzbuffer(f, kChunkBytes);
  return LineReader(path, f, max_line_bytes, max_total_bytes);
}

bool LineReader::Fill() {
  if (eof_ || error_) return false;
  buffer_.erase(0, begin_);
  begin_ = 0;
  const std::size_t old = buffer_.size();
  buffer_.resize(old + kChunkBytes);
  const int n = gzread(static_cast<gzFile>(file_), buffer_.data() + old, kChunkBytes);
  if (n < 0) {
    int code = 0;
    const char* msg = gzerror(static_cast<gzFile>(file_), &code);
    buffer_.resize(old);
    std::string what = code == Z_ERRNO ? std::strerror(errno) : (msg ? msg : "read error");
    error_ = Error{"read failed after line " + std::to_string(line_no_) + ": " + what, path_};
    return false;
  }
  buffer_.resize(old + static_cast<std::size_t>(n));
  total_bytes_ += static_cast<std::uint64_t>(n);
  if (total_bytes_ > max_total_bytes_) {
    error_ = Error{"larger than " + std::to_string(max_total_bytes_) + " bytes (after line " +
                       std::to_string(line_no_) + "); not read further",
                   path_};
    return false;
  }
  if (n == 0) {
    // gzread returns 0 both at a clean end and at a truncated gzip stream; tell them apart.
    int code = 0;
    const char* msg = gzerror(static_cast<gzFile>(file_), &code);
    if (code != Z_OK) {
      error_ = Error{
          "read failed after line " + std::to_string(line_no_) + ": " + (msg ? msg : "read error"),
          path_};
      return false;
    }
    eof_ = true;
    return false;
  }
  return true;
}

std::optional<std::string_view> LineReader::Next() {
  if (file_ == nullptr) return std::nullopt;
  std::size_t scan_from = begin_;
  const auto too_long = [this] {
    error_ = Error{"line " + std::to_string(line_no_ + 1) + " too long: more than " +
                       std::to_string(max_line_bytes_) + " bytes without a line break",
                   path_};
    return std::nullopt;
  };
  while (true) {
    const std::size_t nl = buffer_.find('\n', scan_from);
    if (nl != std::string::npos) {
      if (nl - begin_ > max_line_bytes_ + 1) return too_long();  // (+1: a CR before the LF)
      line_.assign(buffer_, begin_, nl - begin_);
      begin_ = nl + 1;
      break;
    }
    if (buffer_.size() - begin_ > max_line_bytes_ + 1) return too_long();
    const std::size_t pending = buffer_.size() - begin_;
    if (!Fill()) {
      if (error_ || pending == 0) return std::nullopt;
      line_.assign(buffer_, begin_, pending);  // last line without a newline
      begin_ = buffer_.size();
      break;
    }
    scan_from = begin_ + pending;
  }
  if (!line_.empty() && line_.back() == '\r') line_.pop_back();
  ++line_no_;
  return std::string_view(line_);
}

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::optional<double> ParseDouble(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<long long> ParseCount(std::string_view token) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (token.empty() || ec != std::errc() || end != token.data() + token.size() || v < 0) {
    return std::nullopt;
  }
  return v;
}

Status ReadNumberRows(
    const std::string& path, std::size_t columns, const std::string& layout,
    const std::function<Status(std::span<const double> values, const std::string& where)>& row) {
  auto lines = LineReader::Open(path);
  if (!lines.ok()) return lines.error();
  std::vector<double> values(columns);
  while (const auto line = lines->Next()) {
    const auto f = SplitFields(*line);
    if (f.empty() || f[0].front() == '#') continue;
    const std::string where = path + ":" + std::to_string(lines->line_no());
    if (f.size() != columns) {
      return Error{"expected " + std::to_string(columns) + " fields '" + layout + "', found " +
                       std::to_string(f.size()),
                   where};
    }
    for (std::size_t i = 0; i < columns; ++i) {
      const auto d = ParseDouble(f[i]);
      if (!d) return Error{"field " + std::to_string(i + 1) + " is not a number", where};
      values[i] = *d;
    }
    if (Status s = row(values, where); !s) return s;
  }
  if (lines->error()) return lines->error().value();
  return OkStatus();
}

}  // namespace manifold::io
