// One client connection of the simulator server: it only moves bytes (STYLE.md practice 8).
// Reads are split into lines by the codec's framer and handed to `on_line`; writes go through
// a bounded queue. Everything runs on the connection's own strand (the socket's executor), so
// a slow client never blocks another. A client that stops reading is cut off once its queue
// holds more than `max_queued_bytes` (cf. the write queue of Boost.Beast's chat-multi example).
// Internal to sim/server: includes Asio.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "sim/server/asio.h"
#include "sim/server/rate_limited_log.h"
#include "usarsim/framer.h"

namespace manifold::sim::server {

using ClientId = std::uint64_t;

struct ConnectionHooks {
  // A complete line arrived (terminator stripped). Called on the connection's strand.
  std::function<void(ClientId, std::string line)> on_line;
  // The connection is gone (peer closed, error, cut off or Close()). Called once.
  std::function<void(ClientId)> on_closed;
};

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, ClientId id, std::size_t max_queued_bytes, ConnectionHooks hooks);

  // Sends `greeting` and starts reading. Call once, after construction into a shared_ptr.
  void Start(std::string greeting);
  // Queues bytes for sending; thread-safe (posts to the strand).
  void Send(std::string data);
  // Closes the socket; thread-safe. on_closed follows.
  void Close();

  ClientId id() const { return id_; }
  const std::string& peer() const { return peer_; }

 private:
  void DoRead();
  void OnRead(const ErrorCode& ec, std::size_t n);
  void Enqueue(std::string data);
  void DoWrite();
  void OnWrite(const ErrorCode& ec, std::size_t n);
  void Fail(const ErrorCode& ec, const char* what);
  void Shutdown();

  tcp::socket socket_;
  ClientId id_;
  std::string peer_;
  std::size_t max_queued_bytes_;
  ConnectionHooks hooks_;
  usarsim::LineFramer framer_;
  RateLimitedLog log_;
  std::array<char, 8192> read_buffer_{};
  std::deque<std::string> queue_;  // front() is being written while writing_
  std::size_t queued_bytes_ = 0;
  bool writing_ = false;
  bool closed_ = false;
};

}  // namespace manifold::sim::server
