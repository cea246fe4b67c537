// How much of what a robot's server sends the mission records when the station could not use
// it. session.log records every line received so that a replay decodes exactly what the live
// station did; but a line the decoder refused (a reading out of bounds: 31k beams, NaN ranges,
// time going back) or could not parse gives the replay nothing to decode, and a server that
// floods such lines (a 31k-beam laser at 28 MB/s) would grow the log without bound. So of those
// lines, at most `lines` per `window_s` seconds are recorded (the first of each burst: the
// replay sees what the validator saw before it followed a new clock); the rest are counted and
// said in a comment once their window is over. Lines the decoder took are always recorded.
// Pure; the caller holds its own lock.
#pragma once

#include <cstddef>
#include <optional>

namespace manifold::station {

struct RecordBudgetOptions {
  std::size_t lines = 20;  // dropped lines recorded per window (0: none)
  double window_s = 5.0;
};

class RecordBudget {
 public:
  explicit RecordBudget(RecordBudgetOptions options = {}) : options_(options) {}

  // A line the decoder refused or could not parse, `bytes` long, at now_s: true when it is to
  // be recorded.
  bool Allow(double now_s, std::size_t bytes);

  struct Skipped {
    std::size_t lines = 0, bytes = 0;
  };
  // The lines not recorded since the last call, once the window they fell in is over (or at
  // the end: final = true); nullopt when there are none to tell.
  std::optional<Skipped> TakeSkipped(double now_s, bool final = false);

 private:
  RecordBudgetOptions options_;
  double window_start_s_ = -1e300;
  std::size_t in_window_ = 0;
  Skipped skipped_;
};

}  // namespace manifold::station
