// Internal to usarsim/client: the Asio side of Connection (connection.h), one io_context on
// one thread. Threading: the members under "connection thread only" are touched by handlers
// only; Send()/Stop()/counters() from other threads meet them through mutex_ and atomics.
#pragma once

#include <array>
#include <atomic>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "usarsim/client/asio.h"
#include "usarsim/client/connection.h"

namespace manifold::usarsim::client {

double SteadySeconds();

class Connection::Impl {
 public:
  Impl(ConnectionOptions options, ConnectionCallbacks callbacks)
      : options_(std::move(options)),
        callbacks_(std::move(callbacks)),
        where_("usarsim client " + Endpoint(options_)),
        framer_(options_.max_line_bytes == 0 ? kMaxLineBytes : options_.max_line_bytes) {
    if (!options_.clock) options_.clock = SteadySeconds;
  }
  ~Impl();

  Status Start();
  Status Send(std::string_view line);
  void Stop();

  ConnectionState state() const {
    std::lock_guard lock(mutex_);
    return state_;
  }
  ConnectionCounters counters() const;
  Error last_error() const {
    std::lock_guard lock(mutex_);
    return last_error_;
  }
  const ConnectionOptions& options() const { return options_; }

 private:
  // All of these run on the connection's thread.
  void BeginConnecting();
  void StartAttempt();
  void OnConnected(const ErrorCode& ec, int attempt);
  void AttemptFailed(const std::string& reason);
  void DoRead();
  void OnRead(const ErrorCode& ec, std::size_t n);
  void StartWrite();
  void OnWrite(const ErrorCode& ec, std::size_t n);
  void EndSession(ConnectionState state, const std::string& what);  // the one fail funnel
  void DoStop();
  void CloseAll();
  bool Quiet() const { return ended_ || stop_requested_.load(); }  // no more callbacks / work

  ConnectionOptions options_;
  const ConnectionCallbacks callbacks_;
  const std::string where_;

  asio::io_context io_;  // first member after options: destroyed after the I/O objects
  tcp::resolver resolver_{io_};
  tcp::socket socket_{io_};
  asio::steady_timer deadline_{io_};  // connect timeout of the current attempt
  asio::steady_timer retry_{io_};     // backoff wait between attempts
  LineFramer framer_;
  std::array<char, 16 * 1024> read_buffer_{};
  std::string in_flight_;  // bytes being written

  // Connection thread only.
  int attempt_ = 0;
  bool attempt_open_ = false;  // resolve or connect of attempt_ in progress
  bool timed_out_ = false;
  bool ended_ = false;

  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> connect_attempts_{0}, lines_received_{0}, bytes_received_{0},
      lines_too_long_{0}, lines_sent_{0}, bytes_sent_{0};

  mutable std::mutex mutex_;
  ConnectionState state_ = ConnectionState::kIdle;  // guarded by mutex_
  std::deque<std::string> queue_;                   // guarded by mutex_: lines not yet written
  std::size_t queue_bytes_ = 0;                     // guarded by mutex_
  std::size_t in_flight_lines_ = 0;                 // guarded by mutex_
  std::size_t in_flight_bytes_ = 0;                 // guarded by mutex_
  bool writing_ = false;             // guarded by mutex_: a StartWrite is posted or a write is on
  std::uint64_t lines_dropped_ = 0;  // guarded by mutex_
  Error last_error_;                 // guarded by mutex_

  std::mutex join_mutex_;  // serialises joins of thread_
  std::thread thread_;
};

}  // namespace manifold::usarsim::client
