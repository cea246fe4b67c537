// The client side of one USARSim session (PROTOCOL.md Part 1): a TCP connection to the server
// for one robot, kept apart from the pure codec (ARCHITECTURE.md: Asio in usarsim/client only).
// It only moves bytes (STYLE.md practice 8): received bytes are cut into lines by the codec's
// LineFramer and handed to `on_line` undecoded; Send() queues whole lines. Structure after
// Boost.Asio's cpp11/timeouts example (deadline per connect, one fail funnel) and Boost.Beast's
// chat-multi (bounded write queue). Each Connection runs one io_context on its own thread.
//
// Life cycle: kIdle -> Start() -> kConnecting (attempts with exponential backoff, each with a
// timeout) -> kConnected -> kDisconnected (server closed, I/O error, send overflow) | kFailed
// (max_attempts used up) | kStopped (Stop()). A session that ended stays ended: to reconnect,
// the caller destroys this Connection and makes a new one (the caller decides when; the new
// one starts with a fresh backoff).
//
// This header is Asio-free (pimpl).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "common/result.h"
#include "usarsim/client/connection_options.h"

namespace manifold::usarsim::client {

enum class ConnectionState { kIdle, kConnecting, kConnected, kDisconnected, kFailed, kStopped };

const char* ToString(ConnectionState state);

// Every callback runs on the connection's thread, one at a time, never after Stop() returned.
// A callback may call Send() and Stop(), but must not destroy the Connection.
struct ConnectionCallbacks {
  // One complete received line without its line end; `line` is valid during the call only.
  // receive_time_s is options.clock() when the bytes that completed it were read.
  std::function<void(std::string_view line, double receive_time_s)> on_line;
  // Every state change after Start() except kStopped: kConnecting, kConnected, then one of
  // kDisconnected or kFailed (the last callback; on_error has told the reason just before).
  std::function<void(ConnectionState state)> on_state;
  // An environment error that ended the session or the attempts: what + where (Endpoint()).
  std::function<void(const Error& error)> on_error;
};

struct ConnectionCounters {
  std::uint64_t connect_attempts = 0;
  std::uint64_t lines_received = 0;  // delivered to on_line
  std::uint64_t bytes_received = 0;  // raw bytes read from the socket
  std::uint64_t lines_too_long = 0;  // discarded by the framer (> max_line_bytes)
  std::uint64_t lines_sent = 0;      // handed to the socket and written
  std::uint64_t bytes_sent = 0;
  std::uint64_t lines_dropped = 0;   // refused by Send() because the queue was full
  std::size_t send_queue_depth = 0;  // lines queued, including the ones being written
  std::size_t send_queue_bytes = 0;
};

class Connection {
 public:
  Connection(ConnectionOptions options, ConnectionCallbacks callbacks);
  // Stops and joins (see Stop()). Must not run on the connection's thread.
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Validates the options and starts the thread, which connects. Once only; an error when the
  // options are bad or it was started before.
  Status Start();

  // Queues one line, thread-safe. A missing line end is added (trailing CR/LF become "\r\n");
  // a CR or LF inside the line is refused. Lines sent before the connection is up wait in the
  // queue. Errors: the line is bad, the queue is full (line dropped; with close_on_overflow
  // the session also ends), or the session has ended.
  Status Send(std::string_view line);

  // Ends the session: closes the socket, cancels retries, joins the thread. Thread-safe,
  // idempotent, prompt (no wait for timeouts). Called from a callback it only requests the
  // stop: no further callback runs and the join happens in a later Stop() or the destructor.
  void Stop();

  ConnectionState state() const;
  ConnectionCounters counters() const;
  // The error that ended the session (empty what while none).
  Error last_error() const;
  const ConnectionOptions& options() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manifold::usarsim::client
