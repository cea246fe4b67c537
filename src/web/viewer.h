// One WebSocket viewer of the web server: it only moves messages (STYLE.md practice 8). What it
// sends is bounded by construction: at most one unsent view, one unsent map and one unsent scan
// (a newer one replaces it: views are snapshots) and max_pending_replies action replies. A
// write that has not completed within the stall timeout drops the viewer (a stalled browser is
// dropped, not buffered). Runs on the server's single I/O thread. Internal: includes Asio.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "web/asio.h"

namespace manifold::web {

using ViewerId = std::uint64_t;

struct ViewerLimits {
  std::size_t max_message_bytes = 4096;
  std::size_t max_pending_replies = 32;
  std::chrono::milliseconds write_stall_timeout{5000};
  std::chrono::milliseconds handshake_timeout{10000};
};

struct ViewerHooks {
  std::function<void(ViewerId, std::string text)> on_message;  // a text message arrived
  std::function<void(ViewerId, std::uint64_t bytes)> on_sent;  // one message written
  // Once, when the viewer is gone; `dropped` when the server cut it off (stalled, flooded).
  std::function<void(ViewerId, bool dropped)> on_closed;
};

class Viewer : public std::enable_shared_from_this<Viewer> {
 public:
  Viewer(tcp::socket socket, ViewerId id, ViewerLimits limits, ViewerHooks hooks);

  // Completes the handshake of `upgrade`, then sends `hello` and reads.
  void Start(Request upgrade, std::string hello);
  // The newest view (replaces an unsent one), and the map when its revision is not yet sent.
  void SendView(std::shared_ptr<const std::string> view);
  void SendMap(std::uint64_t revision, std::shared_ptr<const std::string> map);
  void SendScan(std::shared_ptr<const std::string> scan);
  void SendReply(std::string reply);
  void Close();

  ViewerId id() const { return id_; }
  const std::string& peer() const { return peer_; }
  std::string selected_robot;  // whose scans it asked for; set by the server
  bool authorized = false;     // its handshake carried the operator token

 private:
  void OnAccept(const ErrorCode& ec);
  void DoRead();
  void OnRead(const ErrorCode& ec);
  void Pump();
  void Write(std::shared_ptr<const std::string> message, bool binary);
  void OnWrite(const ErrorCode& ec, std::size_t bytes);
  void OnStall(const ErrorCode& ec, std::uint64_t write_number);
  void Fail(const ErrorCode& ec, const char* what);
  void Shutdown(bool dropped);

  websocket::stream<beast::tcp_stream> ws_;
  ViewerId id_;
  std::string peer_;
  ViewerLimits limits_;
  ViewerHooks hooks_;
  asio::steady_timer stall_timer_;
  beast::flat_buffer read_buffer_;
  bool open_ = false;  // handshake done, not closed
  bool closed_ = false;
  bool writing_ = false;
  std::uint64_t writes_started_ = 0;
  std::shared_ptr<const std::string> in_flight_;
  std::deque<std::string> replies_;
  std::shared_ptr<const std::string> pending_hello_, pending_map_, pending_view_, pending_scan_;
  bool has_map_ = false;  // a map was sent or queued; map_revision_ is its revision
  std::uint64_t map_revision_ = 0;
};

}  // namespace manifold::web
