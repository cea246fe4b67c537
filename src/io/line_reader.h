// Line-by-line reading of text files, plain or gzip-compressed, streaming. zlib's gzread reads
// both (a file without the gzip magic is passed through unchanged), so callers never care
// which they got. Lines are split on '\n' here (not with gzgets), so embedded NUL bytes and
// very long lines are handled; a trailing '\r' is dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"

namespace manifold::io {

class LineReader {
 public:
  // Lines longer than this stop the reader with an error, "line N too long" (binary garbage
  // without newlines, /dev/zero); a reader may ask for less (a session log's records).
  static constexpr std::size_t kMaxLineBytes = 1u << 20;

  // An error naming the path when the file cannot be opened or is a directory. Reading stops
  // with an error at a line longer than max_line_bytes and after max_total_bytes (decompressed).
  static Result<LineReader> Open(const std::string& path,
                                 std::size_t max_line_bytes = kMaxLineBytes,
                                 std::uint64_t max_total_bytes = UINT64_MAX);
  LineReader(LineReader&& other) noexcept;
  LineReader& operator=(LineReader&& other) noexcept;
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  ~LineReader();

  // The next line without its line terminator, valid until the next call; nullopt at the
  // end of the file or when reading failed (then error() says why).
  std::optional<std::string_view> Next();
  // 1-based number of the line last returned by Next() (0 before the first).
  std::size_t line_no() const { return line_no_; }
  // Set when reading stopped early: corrupt or truncated gzip data, an over-long line.
  const std::optional<Error>& error() const { return error_; }
  const std::string& path() const { return path_; }

 private:
  LineReader(std::string path, void* file, std::size_t max_line_bytes,
             std::uint64_t max_total_bytes);
  bool Fill();  // reads more bytes into buffer_; false at EOF or on error

  std::string path_;
  void* file_ = nullptr;   // gzFile, kept opaque so zlib.h stays out of this header
  std::string buffer_;     // bytes read but not yet returned
  std::size_t begin_ = 0;  // start of the unreturned part of buffer_
  std::string line_;
  std::size_t line_no_ = 0;
  std::size_t max_line_bytes_ = kMaxLineBytes;
  std::uint64_t max_total_bytes_ = UINT64_MAX;
  std::uint64_t total_bytes_ = 0;
  bool eof_ = false;
  std::optional<Error> error_;
};

// Small helpers for the whitespace-separated text formats read in io/.
// Splits on spaces and tabs; no empty tokens.
std::vector<std::string_view> SplitFields(std::string_view line);
// The whole token as a finite double (std::from_chars; a leading '+' is accepted, "nan",
// "inf" and trailing garbage are not).
std::optional<double> ParseDouble(std::string_view token);
// Reads a whitespace-separated table of `columns` finite numbers per line; blank lines and lines
// starting with '#' are skipped. `row` receives each row's numbers and "path:line", and may
// refuse it with an Error. The first bad line ends the reading with an error naming path:line
// ("expected 8 fields '<layout>', found 7", "field 3 is not a number").
Status ReadNumberRows(
    const std::string& path, std::size_t columns, const std::string& layout,
    const std::function<Status(std::span<const double> values, const std::string& where)>& row);

// The whole token as a non-negative integer.
std::optional<long long> ParseCount(std::string_view token);

}  // namespace manifold::io
