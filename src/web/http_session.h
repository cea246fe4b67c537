// One HTTP connection of the web server: reads requests with size limits and a deadline, serves
// the embedded page (assets.h; nothing is read from disk, no path from a request reaches a
// file), and hands a WebSocket upgrade to the server, which checks it and makes a Viewer.
// Runs on the server's single I/O thread. Internal to src/web: includes Asio.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "web/asio.h"

namespace manifold::web {

struct HttpLimits {
  std::size_t max_header_bytes = 8 * 1024;
  std::size_t max_body_bytes = 1024;
  std::chrono::milliseconds request_timeout{10000};
  bool loopback_bind = true;  // requests must name a loopback Host
};

// The server's verdict on an upgrade request: accepted (the socket is taken) or an HTTP status.
struct UpgradeVerdict {
  http::status status = http::status::ok;  // ok = accepted
  std::string reason;
};

struct HttpHooks {
  // Checks a WebSocket upgrade and, when accepted, takes the socket and the request.
  std::function<UpgradeVerdict(tcp::socket&, Request&)> upgrade;
  std::function<void()> on_closed;  // once, when the connection ends (or is upgraded)
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, HttpLimits limits, HttpHooks hooks);
  void Start();
  void Close();

 private:
  void DoRead();
  void OnRead(const ErrorCode& ec);
  void Handle(Request request);
  void Respond(http::response<http::string_body> response, bool close);
  void Finish();

  beast::tcp_stream stream_;
  HttpLimits limits_;
  HttpHooks hooks_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<http::response<http::string_body>> response_;  // alive while written
  bool finished_ = false;
};

// A small text response with the server's headers (no caching, no sniffing, no framing).
http::response<http::string_body> TextResponse(http::status status, unsigned version,
                                               std::string body);

}  // namespace manifold::web
