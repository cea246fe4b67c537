#include "usarsim/client/connection_options.h"

#include <algorithm>
#include <cmath>

namespace manifold::usarsim::client {
namespace {

Status Bad(const ConnectionOptions& options, const std::string& what) {
  return Error{what, "usarsim client options " + Endpoint(options)};
}

bool Positive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status ValidateOptions(const ConnectionOptions& options) {
  if (options.host.empty()) return Bad(options, "host must not be empty");
  if (options.port == 0) return Bad(options, "port must be > 0");
  if (!Positive(options.connect_timeout_s)) return Bad(options, "connect_timeout_s must be > 0");
  if (!Positive(options.initial_backoff_s)) return Bad(options, "initial_backoff_s must be > 0");
  if (!Positive(options.max_backoff_s) || options.max_backoff_s < options.initial_backoff_s) {
    return Bad(options, "max_backoff_s must be >= initial_backoff_s");
  }
  if (!std::isfinite(options.backoff_factor) || options.backoff_factor < 1.0) {
    return Bad(options, "backoff_factor must be >= 1");
  }
  if (options.max_attempts < 0) return Bad(options, "max_attempts must be >= 0");
  if (options.max_queued_lines == 0) return Bad(options, "max_queued_lines must be > 0");
  if (options.max_queued_bytes == 0) return Bad(options, "max_queued_bytes must be > 0");
  if (options.max_line_bytes == 0) return Bad(options, "max_line_bytes must be > 0");
  return OkStatus();
}

double RetryDelayS(const ConnectionOptions& options, int failed_attempts) {
  double delay = options.initial_backoff_s;
  for (int i = 1; i < failed_attempts && delay < options.max_backoff_s; ++i) {
    delay *= options.backoff_factor;
  }
  return std::min(delay, options.max_backoff_s);
}

std::string Endpoint(const ConnectionOptions& options) {
  std::string where = options.host + ":" + std::to_string(options.port);
  return options.label.empty() ? where : options.label + " " + where;
}

}  // namespace manifold::usarsim::client
