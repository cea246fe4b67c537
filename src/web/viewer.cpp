#include "web/viewer.h"

#include <spdlog/spdlog.h>

namespace manifold::web {

Viewer::Viewer(tcp::socket socket, ViewerId id, ViewerLimits limits, ViewerHooks hooks)
    : ws_(std::move(socket)),
      id_(id),
      limits_(limits),
      hooks_(std::move(hooks)),
      stall_timer_(ws_.get_executor()) {
  ErrorCode ec;
  const auto endpoint = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
  peer_ = ec ? "viewer " + std::to_string(id)
             : endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
  beast::get_lowest_layer(ws_).socket().set_option(tcp::no_delay(true), ec);
}

void Viewer::Start(Request upgrade, std::string hello) {
  auto timeouts = websocket::stream_base::timeout::suggested(beast::role_type::server);
  timeouts.handshake_timeout = limits_.handshake_timeout;
  ws_.set_option(timeouts);
  ws_.set_option(websocket::stream_base::decorator(
      [](websocket::response_type& r) { r.set(http::field::server, "manifold"); }));
  ws_.read_message_max(limits_.max_message_bytes);
  pending_hello_ = std::make_shared<const std::string>(std::move(hello));
  auto request = std::make_shared<Request>(std::move(upgrade));
  ws_.async_accept(
      *request, [self = shared_from_this(), request](const ErrorCode& ec) { self->OnAccept(ec); });
}

void Viewer::OnAccept(const ErrorCode& ec) {
  if (ec) return Fail(ec, "handshake");
  if (closed_) return;
  open_ = true;
  DoRead();
  Pump();
}

void Viewer::DoRead() {
  ws_.async_read(read_buffer_, [self = shared_from_this()](const ErrorCode& ec, std::size_t) {
    self->OnRead(ec);
  });
}

void Viewer::OnRead(const ErrorCode& ec) {
  if (ec) return Fail(ec, "read");
  if (closed_) return;
  if (ws_.got_text()) hooks_.on_message(id_, beast::buffers_to_string(read_buffer_.data()));
  read_buffer_.consume(read_buffer_.size());
  if (!closed_) DoRead();
}

void Viewer::SendView(std::shared_ptr<const std::string> view) {
  pending_view_ = std::move(view);
  Pump();
}

void Viewer::SendMap(std::uint64_t revision, std::shared_ptr<const std::string> map) {
  if (!map || (has_map_ && revision == map_revision_)) return;
  has_map_ = true;
  map_revision_ = revision;
  pending_map_ = std::move(map);
  Pump();
}

void Viewer::SendScan(std::shared_ptr<const std::string> scan) {
  pending_scan_ = std::move(scan);
  Pump();
}

void Viewer::SendReply(std::string reply) {
  if (closed_) return;
  if (replies_.size() >= limits_.max_pending_replies) {
    spdlog::warn("web: viewer {} does not take its replies ({} pending); dropping it", peer_,
                 replies_.size());
    return Shutdown(true);
  }
  replies_.push_back(std::move(reply));
  Pump();
}

// The next message: the greeting, replies, the map (before the view that refers to it), the
// view, the selected robot's scan.
void Viewer::Pump() {
  if (!open_ || closed_ || writing_) return;
  if (pending_hello_) return Write(std::move(pending_hello_), false);
  if (!replies_.empty()) {
    auto reply = std::make_shared<const std::string>(std::move(replies_.front()));
    replies_.pop_front();
    return Write(std::move(reply), false);
  }
  if (pending_map_) return Write(std::move(pending_map_), true);
  if (pending_view_) return Write(std::move(pending_view_), false);
  if (pending_scan_) return Write(std::move(pending_scan_), false);
}

void Viewer::Write(std::shared_ptr<const std::string> message, bool binary) {
  writing_ = true;
  in_flight_ = std::move(message);
  ws_.binary(binary);
  const std::uint64_t number = ++writes_started_;
  stall_timer_.expires_after(limits_.write_stall_timeout);
  stall_timer_.async_wait(
      [self = shared_from_this(), number](const ErrorCode& ec) { self->OnStall(ec, number); });
  ws_.async_write(asio::buffer(*in_flight_),
                  [self = shared_from_this()](const ErrorCode& ec, std::size_t bytes) {
                    self->OnWrite(ec, bytes);
                  });
}

void Viewer::OnWrite(const ErrorCode& ec, std::size_t bytes) {
  writing_ = false;
  in_flight_.reset();
  stall_timer_.cancel();
  if (ec) return Fail(ec, "write");
  if (closed_) return;
  hooks_.on_sent(id_, bytes);
  Pump();
}

void Viewer::OnStall(const ErrorCode& ec, std::uint64_t write_number) {
  if (ec || closed_ || !writing_ || write_number != writes_started_) return;
  spdlog::warn("web: viewer {} took no data for {} ms; dropping it", peer_,
               limits_.write_stall_timeout.count());
  Shutdown(true);
}

// The one error funnel: the peer leaving and our own cancellation are not worth a warning.
void Viewer::Fail(const ErrorCode& ec, const char* what) {
  if (closed_) return;
  if (ec == websocket::error::closed || ec == asio::error::eof ||
      ec == asio::error::connection_reset || ec == asio::error::operation_aborted ||
      ec == asio::error::broken_pipe) {
    spdlog::info("web: viewer {} left", peer_);
  } else {
    spdlog::warn("web: viewer {} {} failed: {}", peer_, what, ec.message());
  }
  Shutdown(false);
}

void Viewer::Close() { Shutdown(false); }

void Viewer::Shutdown(bool dropped) {
  if (closed_) return;
  closed_ = true;
  open_ = false;
  stall_timer_.cancel();
  ErrorCode ignored;
  auto& socket = beast::get_lowest_layer(ws_).socket();
  socket.shutdown(tcp::socket::shutdown_both, ignored);
  socket.close(ignored);
  hooks_.on_closed(id_, dropped);
}

}  // namespace manifold::web
