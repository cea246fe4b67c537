// Incremental line framing for the USARSim byte stream (PROTOCOL.md Part 1, "Transport"):
// bytes arrive in any split; a line ends at CR or LF, so CR LF, LF CR, LF, CR and runs of
// them all work and blank lines are skipped. A line longer than the bound (64 KiB) is
// reported once and discarded up to the next line end; the buffer never grows past the bound.
// Pure: the connection moves bytes, this class only cuts them (STYLE.md practice 8).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace manifold::usarsim {

inline constexpr std::size_t kMaxLineBytes = 64 * 1024;

// What the framer hands out. For a too-long line `text` is empty, too_long is true and
// length is the number of bytes discarded (the whole line).
struct FramedLine {
  std::string_view text;  // valid only during the callback; no CR/LF inside
  bool too_long = false;
  std::size_t length = 0;
};

class LineFramer {
 public:
  using Sink = std::function<void(const FramedLine&)>;

  explicit LineFramer(std::size_t max_line_bytes = kMaxLineBytes);

  // Cuts `bytes` (appended to any partial line kept from before) and calls sink once per
  // complete non-blank line, in order. Returns the number of lines delivered (too-long included).
  std::size_t Feed(std::string_view bytes, const Sink& sink);
  // End of stream: delivers a pending partial line (if any) as if a line end had arrived.
  std::size_t Finish(const Sink& sink);
  // Forgets any partial line and the too-long state.
  void Reset();

  std::size_t pending_bytes() const { return partial_.size(); }
  std::size_t buffer_capacity() const { return partial_.capacity(); }  // <= max_line_bytes
  bool discarding() const { return discarding_; }                      // inside a too-long line
  std::uint64_t lines() const { return lines_; }                       // good lines delivered
  std::uint64_t too_long_lines() const { return too_long_lines_; }     // reported and discarded
  std::size_t max_line_bytes() const { return max_; }

 private:
  std::size_t EndLine(const Sink& sink);

  std::size_t max_;
  std::vector<char> partial_;  // a vector: reserve() allocates exactly what is asked
  bool discarding_ = false;    // inside a too-long line
  std::size_t discarded_ = 0;  // bytes of it so far
  std::uint64_t lines_ = 0;
  std::uint64_t too_long_lines_ = 0;
};

}  // namespace manifold::usarsim
