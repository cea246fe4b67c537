// A log funnel that lets at most `burst` messages per `period` through and then reports how
// many it swallowed, so a client sending only garbage cannot flood the server's log.
#pragma once

#include <chrono>
#include <cstdint>
#include <string_view>

namespace manifold::sim::server {

class RateLimitedLog {
 public:
  RateLimitedLog() : RateLimitedLog(5, std::chrono::seconds(1)) {}
  RateLimitedLog(int burst, std::chrono::steady_clock::duration period)
      : burst_(burst), period_(period) {}

  // Logs `message` at warn level (prefixed by `who`) unless the budget is spent.
  void Warn(std::string_view who, std::string_view message);

  std::uint64_t suppressed_total() const { return suppressed_total_; }

 private:
  int burst_;
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point window_start_{};
  int in_window_ = 0;
  std::uint64_t suppressed_in_window_ = 0;
  std::uint64_t suppressed_total_ = 0;
};

}  // namespace manifold::sim::server
