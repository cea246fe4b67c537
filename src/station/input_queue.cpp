#include "station/input_queue.h"

#include <algorithm>
#include <cassert>
#include <string>
#include <variant>

namespace manifold::station {
namespace {

std::size_t StringBytes(const std::string& s) {
  // A short string lives inside the object (SSO); a longer one owns its capacity.
  return s.capacity() > 15 ? s.capacity() + 1 : 0;
}

struct Bytes {
  std::size_t operator()(const ScanInput& s) const {
    std::size_t n = StringBytes(s.robot);
    if (s.scan) n += sizeof(scan::LaserScan) + s.scan->ranges_m.capacity() * sizeof(float);
    return n;
  }
  std::size_t operator()(const SightingInput& s) const {
    return StringBytes(s.robot) + StringBytes(s.info);
  }
  std::size_t operator()(const VictimSensorInput& v) const { return StringBytes(v.robot); }
  std::size_t operator()(const TagReleaseInput& t) const { return StringBytes(t.robot); }
};

}  // namespace

std::size_t InputBytes(const StreamInput& input) {
  return sizeof(QueuedInput) + std::visit(Bytes{}, input);
}

void InputQueue::DropOne(bool for_bytes) {
  assert(!queue_.empty());
  auto it = std::find_if(queue_.begin(), queue_.end(), [](const Entry& e) {
    return std::holds_alternative<ScanInput>(e.input.event);
  });
  if (it == queue_.end()) {
    it = queue_.begin();
    ++stats_.others_dropped;
  } else {
    ++stats_.scans_dropped;
    if (for_bytes) ++stats_.scans_dropped_for_bytes;
  }
  stats_.bytes -= it->bytes;
  queue_.erase(it);
}

void InputQueue::Push(QueuedInput input) {
  const std::size_t bytes = InputBytes(input.event);
  while (!queue_.empty() && queue_.size() + 1 > options_.max_events) DropOne(false);
  while (!queue_.empty() && stats_.bytes + bytes > options_.max_bytes) DropOne(true);
  queue_.push_back(Entry{std::move(input), bytes});
  stats_.bytes += bytes;
  stats_.depth = queue_.size();
  stats_.max_depth = std::max(stats_.max_depth, stats_.depth);
  stats_.max_bytes = std::max(stats_.max_bytes, stats_.bytes);
}

std::optional<QueuedInput> InputQueue::Pop() {
  if (queue_.empty()) return std::nullopt;
  Entry e = std::move(queue_.front());
  queue_.pop_front();
  stats_.bytes -= e.bytes;
  stats_.depth = queue_.size();
  return std::move(e.input);
}

}  // namespace manifold::station
