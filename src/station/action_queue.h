// The operator's actions on their way from the web server's I/O thread to the mission's control
// loop (issue 16): a bounded queue behind a rate limit (a token bucket), so that an operator
// token holder cannot flood the station. Push() takes a short lock and never waits for the
// control loop; Drain() hands the control loop everything queued, oldest first.
#pragma once

#include <cstddef>
#include <deque>
#include <mutex>
#include <vector>

#include "common/result.h"
#include "web/action.h"

namespace manifold::station {

struct ActionQueueOptions {
  std::size_t capacity = 32;  // actions waiting at once; more are refused
  double max_per_s = 5.0;     // sustained rate
  double burst = 10.0;        // actions accepted at once after a quiet spell
};

class ActionQueue {
 public:
  explicit ActionQueue(ActionQueueOptions options = {});

  // Queues `action` at now_s (any monotonic clock, the same at every call). Errors, shown to the
  // operator: over the rate ("too many actions"), or the queue full ("the station is busy").
  Status Push(web::Action action, double now_s);
  // Everything queued, oldest first; the queue is empty afterwards.
  std::vector<web::Action> Drain();

  std::size_t accepted() const;
  std::size_t refused() const;

 private:
  const ActionQueueOptions options_;
  mutable std::mutex mu_;
  std::deque<web::Action> queue_;  // guarded by mu_, as are the fields below
  double tokens_ = 0.0;
  double last_s_ = 0.0;
  bool started_ = false;
  std::size_t accepted_ = 0, refused_ = 0;
};

}  // namespace manifold::station
