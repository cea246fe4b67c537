// The queue between a robot's connection thread and its SLAM thread (robot_session.h), bounded
// twice: in events (max_events) and in bytes (max_bytes, what the queued inputs hold: a scan's
// ranges, names and info strings), so that neither a SLAM thread that falls behind nor a laser
// of many beams grows the station's memory without bound (issue 13). Over either bound the
// oldest scan is dropped (sightings, victim reports and tag releases are small and rare: they
// stay unless nothing else is left), and counted. Not thread-safe: the session's lock guards it.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "station/stream_decoder.h"

namespace manifold::station {

struct InputQueueOptions {
  std::size_t max_events = 256;                  // ~50 s of scans at 5 Hz
  std::size_t max_bytes = std::size_t{4} << 20;  // ~5000 scans of 181 beams, ~120 of 8192
};

struct QueuedInput {
  StreamInput event;
  double receive_s = 0.0;  // the session clock when it was received
};

struct InputQueueStats {
  std::size_t depth = 0, max_depth = 0;     // events
  std::size_t bytes = 0, max_bytes = 0;     // InputBytes of the queued events
  std::size_t scans_dropped = 0;            // over either bound
  std::size_t scans_dropped_for_bytes = 0;  // of those, over the byte bound
  std::size_t others_dropped = 0;           // a non-scan input dropped when no scan was left
};

// The memory an input holds, approximately: the object and what it owns on the heap.
std::size_t InputBytes(const StreamInput& input);

class InputQueue {
 public:
  explicit InputQueue(InputQueueOptions options = {}) : options_(options) {}

  // Appends `input`, first dropping the oldest scans while the queue with it would exceed
  // max_events or max_bytes. The newest input is always kept (alone it may exceed max_bytes).
  void Push(QueuedInput input);
  // The oldest input, nothing when empty.
  std::optional<QueuedInput> Pop();
  bool empty() const { return queue_.empty(); }
  const InputQueueStats& stats() const { return stats_; }

 private:
  struct Entry {
    QueuedInput input;
    std::size_t bytes = 0;
  };
  // Drops the oldest scan (else the oldest input); `for_bytes` says which bound asked.
  void DropOne(bool for_bytes);

  InputQueueOptions options_;
  std::deque<Entry> queue_;
  InputQueueStats stats_;
};

}  // namespace manifold::station
