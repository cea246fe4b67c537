// A thread that watches an abort flag (set by a second SIGINT/SIGTERM, app/mission_cli.h) while
// the mission's own thread may be busy for a long time (draining the SLAM queues, closing loops,
// writing the outputs) and runs an action once when the flag is set: the mission's action seals
// session.log (every whole record flushed to disk) and hands over to the caller's exit (issue 13:
// a second Ctrl-C forces a fast exit that still leaves session.log consistent).
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace manifold::station {

class AbortWatch {
 public:
  // Polls *flag every poll_period_s (wall) until destroyed; calls action (once) when it is true.
  AbortWatch(const std::atomic<bool>* flag, std::function<void()> action,
             double poll_period_s = 0.01);
  ~AbortWatch();  // stops watching; waits for an action that has begun
  AbortWatch(const AbortWatch&) = delete;
  AbortWatch& operator=(const AbortWatch&) = delete;

  bool fired() const { return fired_.load(); }

 private:
  void Watch(const std::atomic<bool>* flag, double poll_period_s);

  std::function<void()> action_;
  std::atomic<bool> done_{false};
  std::atomic<bool> fired_{false};
  std::thread thread_;
};

}  // namespace manifold::station
