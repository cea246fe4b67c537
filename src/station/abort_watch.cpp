#include "station/abort_watch.h"

#include <cassert>
#include <chrono>

namespace manifold::station {

AbortWatch::AbortWatch(const std::atomic<bool>* flag, std::function<void()> action,
                       double poll_period_s)
    : action_(std::move(action)) {
  assert(flag != nullptr && action_ && poll_period_s > 0.0);
  thread_ = std::thread([this, flag, poll_period_s] { Watch(flag, poll_period_s); });
}

AbortWatch::~AbortWatch() {
  done_.store(true);
  thread_.join();
}

void AbortWatch::Watch(const std::atomic<bool>* flag, double poll_period_s) {
  // Polling, not a condition variable: the flag is set by a signal handler, which may not
  // notify one.
  const auto period = std::chrono::duration<double>(poll_period_s);
  while (!done_.load()) {
    if (flag->load()) {
      fired_.store(true);
      action_();
      return;
    }
    std::this_thread::sleep_for(period);
  }
}

}  // namespace manifold::station
