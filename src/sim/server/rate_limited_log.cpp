#include "sim/server/rate_limited_log.h"

#include <spdlog/spdlog.h>

namespace manifold::sim::server {

void RateLimitedLog::Warn(std::string_view who, std::string_view message) {
  const auto now = std::chrono::steady_clock::now();
  if (now - window_start_ >= period_) {
    if (suppressed_in_window_ > 0) {
      spdlog::warn("{}: {} more messages suppressed", who, suppressed_in_window_);
    }
    window_start_ = now;
    in_window_ = 0;
    suppressed_in_window_ = 0;
  }
  if (in_window_ < burst_) {
    ++in_window_;
    spdlog::warn("{}: {}", who, message);
    return;
  }
  ++suppressed_in_window_;
  ++suppressed_total_;
}

}  // namespace manifold::sim::server
