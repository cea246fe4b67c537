#include "usarsim/framer.h"

#include <algorithm>

namespace manifold::usarsim {

LineFramer::LineFramer(std::size_t max_line_bytes)
    : max_(max_line_bytes == 0 ? 1 : max_line_bytes) {}

void LineFramer::Reset() {
  partial_.clear();
  discarding_ = false;
  discarded_ = 0;
}

std::size_t LineFramer::EndLine(const Sink& sink) {
  if (discarding_) {
    FramedLine line{std::string_view(), true, discarded_};
    discarding_ = false;
    discarded_ = 0;
    ++too_long_lines_;
    sink(line);
    return 1;
  }
  if (partial_.empty()) return 0;  // blank line, or the second byte of CR LF / LF CR
  ++lines_;
  sink(FramedLine{std::string_view(partial_.data(), partial_.size()), false, partial_.size()});
  partial_.clear();
  return 1;
}

std::size_t LineFramer::Feed(std::string_view bytes, const Sink& sink) {
  std::size_t delivered = 0;
  while (!bytes.empty()) {
    std::size_t end = 0;
    while (end < bytes.size() && bytes[end] != '\r' && bytes[end] != '\n') ++end;
    const std::string_view chunk = bytes.substr(0, end);
    if (discarding_) {
      discarded_ += chunk.size();
    } else if (partial_.size() + chunk.size() > max_) {
      // Too long: drop what is held and everything up to the next line end.
      discarding_ = true;
      discarded_ = partial_.size() + chunk.size();
      partial_.clear();
      partial_.shrink_to_fit();
    } else {
      const std::size_t need = partial_.size() + chunk.size();
      if (need > partial_.capacity()) {  // grow geometrically, but never past the bound
        partial_.reserve(std::min(max_, std::max(need, 2 * partial_.capacity())));
      }
      partial_.insert(partial_.end(), chunk.begin(), chunk.end());
    }
    if (end == bytes.size()) break;
    delivered += EndLine(sink);
    bytes.remove_prefix(end + 1);
  }
  return delivered;
}

std::size_t LineFramer::Finish(const Sink& sink) { return EndLine(sink); }

}  // namespace manifold::usarsim
