// Options of the USARSim client connection (usarsim/client/connection.h) and the pure parts
// of its policy: validation and the exponential retry backoff. No sockets here.
// Protocol: /work/shared/usarsim/PROTOCOL.md Part 1, "Transport" (TCP, CR LF lines).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "common/result.h"
#include "usarsim/framer.h"

namespace manifold::usarsim::client {

struct ConnectionOptions {
  std::string host = "127.0.0.1";  // name or address; resolved at every attempt
  std::uint16_t port = 3000;
  std::string label;  // for logs and Error::where, e.g. the robot name; may be empty

  double connect_timeout_s = 2.0;  // per attempt (resolve + connect)
  double initial_backoff_s = 0.2;  // wait after the first failed attempt
  double max_backoff_s = 5.0;      // the wait doubles (backoff_factor) up to this
  double backoff_factor = 2.0;
  int max_attempts = 0;  // connect attempts before kFailed; 0 = until Stop()

  // Send queue bound (lines waiting, not yet handed to the socket). Beyond it Send() drops the
  // line and returns an error, or, with close_on_overflow, the session ends (kDisconnected).
  std::size_t max_queued_lines = 1024;
  std::size_t max_queued_bytes = 1 << 20;
  bool close_on_overflow = false;

  std::size_t max_line_bytes = kMaxLineBytes;  // longer received lines are discarded, counted
  bool tcp_no_delay = true;                    // DRIVE commands should not wait for Nagle

  // Receive timestamps (seconds); default: std::chrono::steady_clock since its epoch.
  // Called on the connection's thread.
  std::function<double()> clock;
};

// An error naming the first bad field ("connect_timeout_s must be > 0"), or ok.
Status ValidateOptions(const ConnectionOptions& options);

// The wait after `failed_attempts` (>= 1) failed attempts:
// min(initial_backoff_s * backoff_factor^(failed_attempts - 1), max_backoff_s).
double RetryDelayS(const ConnectionOptions& options, int failed_attempts);

// "label host:port" or "host:port": the `where` of every error of the connection.
std::string Endpoint(const ConnectionOptions& options);

}  // namespace manifold::usarsim::client
