// The tests' own HTTP and WebSocket client (RFC 6455), blocking, over plain POSIX sockets with
// poll(): every call returns within its timeout. It speaks just enough of the protocol to be a
// viewer (masked client frames, fragmented server messages, ping/pong, close) and to drive
// Chromium's DevTools socket; and it can misbehave on purpose (never read, send oversize frames).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace manifold::web::testing {

using namespace std::chrono_literals;

struct HttpResponse {
  int status = 0;                              // 0: no response (closed, timed out)
  std::map<std::string, std::string> headers;  // names lower-cased
  std::string body;
};

struct WsMessage {
  bool binary = false;
  std::string data;
};

class WsClient {
 public:
  WsClient() = default;
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  // TCP to 127.0.0.1:port; receive_buffer_bytes > 0 sets SO_RCVBUF first.
  bool ConnectTcp(std::uint16_t port, int receive_buffer_bytes = 0);
  // ConnectTcp + the upgrade of `target`; true on 101. `extra` headers are sent as given
  // ("Origin: http://x"); the Host header is 127.0.0.1:port unless `extra` has one.
  bool Connect(std::uint16_t port, const std::string& target = "/ws",
               const std::vector<std::string>& extra = {}, int receive_buffer_bytes = 0,
               std::chrono::milliseconds timeout = 3000ms);
  // The handshake's response (also when it was refused).
  const HttpResponse& handshake() const { return handshake_; }

  bool SendRaw(std::string_view bytes);
  bool SendText(std::string_view text) { return SendFrame(0x1, text, true); }
  bool SendFrame(int opcode, std::string_view payload, bool fin);
  // The next data message (pings are answered, a close is remembered); nullopt on timeout or
  // when the connection ended.
  std::optional<WsMessage> Read(std::chrono::milliseconds timeout = 3000ms);
  // Reads until the server closes (true) or the timeout; data read meanwhile is dropped.
  bool WaitForClose(std::chrono::milliseconds timeout);
  int close_code() const { return close_code_; }  // from the server's close frame; 0 = none
  bool closed() const { return eof_ || close_code_ != 0; }
  void Close();

  // One HTTP request (the raw text, "\r\n" line ends) and its response, on a new connection.
  static HttpResponse Request(std::uint16_t port, const std::string& raw,
                              std::chrono::milliseconds timeout = 3000ms);
  static HttpResponse Get(std::uint16_t port, const std::string& target,
                          const std::vector<std::string>& extra = {});

 private:
  bool Fill(std::chrono::steady_clock::time_point deadline);
  bool Need(std::size_t n, std::chrono::steady_clock::time_point deadline);
  std::optional<HttpResponse> ReadHttpResponse(std::chrono::steady_clock::time_point deadline);

  int fd_ = -1;
  bool eof_ = false;
  int close_code_ = 0;
  std::uint16_t port_ = 0;
  std::string buffer_;
  HttpResponse handshake_;
};

}  // namespace manifold::web::testing
