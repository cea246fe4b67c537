// The operator's live web view (issue 16): an HTTP + WebSocket server (Boost.Beast) that serves
// the page embedded in the binary (assets.h) and streams the station's View to every viewer,
// and turns the operator's clicks into Actions for the station.
//
//   station thread  --Publish(View)-->  encoder thread (JSON, PNG)  --frames-->  I/O thread
//                                                                    (HTTP, one WebSocket per
//   station's ActionSink  <--validated Action--  I/O thread  <--JSON--  viewer, bounded queues)
//
// Publish() only moves the View into a slot and wakes the encoder: it never waits for encoding
// or for a socket, so no SLAM or control thread is slowed by a viewer. A view not yet encoded is
// replaced by a newer one; a viewer that has not taken the previous view gets only the newest
// (views are snapshots); a viewer whose write has not completed within write_stall_timeout_s is
// dropped. Security and limits: auth.h and ServerOptions. Structure after Boost.Beast's
// websocket chat-multi example; Asio stays in this module's sources (pimpl).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "web/action.h"
#include "web/view.h"
#include "web/view_json.h"

namespace manifold::web {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 8080;  // 0 = any free port
  // When `port` is taken: try the next 9 ports, then any free one (the URL tells which).
  bool port_fallback = true;
  std::string token;                 // the operator's token; empty = generate one at Start()
  std::size_t max_viewers = 8;       // WebSocket viewers at once; more are refused (503)
  std::size_t max_connections = 32;  // open TCP connections at once (HTTP and viewers)
  std::size_t max_request_header_bytes = 8 * 1024;  // beyond: 431, connection closed
  std::size_t max_request_body_bytes = 1024;        // beyond: 413 (no request needs a body)
  std::size_t max_message_bytes = 4 * 1024;         // viewer -> server; beyond: closed (1009)
  std::size_t max_pending_replies = 32;  // unsent action replies; beyond: the viewer is dropped
  double write_stall_timeout_s = 5.0;    // one message not written by then: viewer dropped
  double request_timeout_s = 10.0;       // a whole HTTP request, or the WebSocket handshake
  int socket_send_buffer_bytes = 0;      // SO_SNDBUF of accepted sockets; 0 = system default
  int max_map_side_px = 2048;            // larger maps are downscaled (walls kept)
  int png_compression_level = 3;
  std::size_t max_page_errors = 100;  // kept for page_errors(); more are counted only
  EncodeOptions encode;
};

// Called on the server's I/O thread with an action that passed the token check and
// ValidateAction() against the latest view's robots. It must not block (queue the action for
// the station's control thread); an error is shown to the operator.
using ActionSink = std::function<Status(const Action&)>;

struct ServerStats {
  std::size_t viewers = 0;              // connected now
  std::size_t viewers_total = 0;        // ever accepted
  std::size_t viewers_refused = 0;      // cap, token, host or origin
  std::size_t viewers_dropped = 0;      // stalled, or too many replies pending
  std::size_t connections_refused = 0;  // beyond max_connections
  std::uint64_t views_published = 0, views_encoded = 0, maps_encoded = 0;
  std::uint64_t messages_sent = 0, bytes_sent = 0;
  std::uint64_t actions_accepted = 0, actions_refused = 0;
  std::uint64_t bad_messages = 0;  // not JSON, unknown type, missing fields
  std::uint64_t page_errors = 0;
  double encode_s = 0.0, max_encode_s = 0.0;  // views, total and worst (encoder thread)
  double map_encode_s = 0.0;                  // PNG, total
};

class Server {
 public:
  Server(ServerOptions options, ActionSink sink);
  ~Server();  // Stop()
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Binds (with the port fallback), then starts the I/O and encoder threads. Errors name the
  // address. Call once.
  Status Start();
  // Closes every connection and joins the threads; idempotent, thread-safe.
  void Stop();

  std::uint16_t port() const;  // after Start()
  const std::string& token() const;
  // http://HOST:PORT/ (read-only on a loopback bind) and the same with ?token=... (can act).
  std::string url() const;
  std::string operator_url() const;

  // Hands the latest view to the server; thread-safe, never blocks on encoding or sockets.
  void Publish(View view);

  ServerStats stats() const;
  // The newest page errors the viewers reported ({"type":"page_error"}), oldest first.
  std::vector<std::string> page_errors() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manifold::web
