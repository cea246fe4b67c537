#include "web/server.h"

#include <spdlog/spdlog.h>

#include "web/auth.h"
#include "web/server_impl.h"

namespace manifold::web {

namespace {

std::chrono::milliseconds Millis(double s) {
  return std::chrono::milliseconds(static_cast<long long>(s * 1000.0));
}

HttpLimits HttpLimitsOf(const ServerOptions& o) {
  HttpLimits limits;
  limits.max_header_bytes = o.max_request_header_bytes;
  limits.max_body_bytes = o.max_request_body_bytes;
  limits.request_timeout = Millis(o.request_timeout_s);
  limits.loopback_bind = AnonymousViewingAllowed(o.bind_address);
  return limits;
}

ViewerLimits ViewerLimitsOf(const ServerOptions& o) {
  ViewerLimits limits;
  limits.max_message_bytes = o.max_message_bytes;
  limits.max_pending_replies = o.max_pending_replies;
  limits.write_stall_timeout = Millis(o.write_stall_timeout_s);
  limits.handshake_timeout = Millis(o.request_timeout_s);
  return limits;
}

FrameOptions FrameOptionsOf(const ServerOptions& o) {
  FrameOptions f;
  f.encode = o.encode;
  f.max_map_side_px = o.max_map_side_px;
  f.png_compression_level = o.png_compression_level;
  return f;
}

}  // namespace

Server::Impl::Impl(ServerOptions options, ActionSink sink)
    : options_(std::move(options)),
      sink_(std::move(sink)),
      token_(options_.token),
      encoder_(FrameOptionsOf(options_)) {}

ServerStats Server::Impl::stats() const {
  std::lock_guard<std::mutex> lock(stats_mu_);
  return stats_;
}

std::vector<std::string> Server::Impl::page_errors() const {
  std::lock_guard<std::mutex> lock(stats_mu_);
  return {page_errors_.begin(), page_errors_.end()};
}

Status Server::Impl::BindPort(std::uint16_t port) {
  const std::string where = "web: listen on " + options_.bind_address + ":" + std::to_string(port);
  ErrorCode ec;
  // "localhost" is the one name taken (as 127.0.0.1); anything else must be an address.
  const auto address = asio::ip::make_address(
      options_.bind_address == "localhost" ? "127.0.0.1" : options_.bind_address, ec);
  if (ec) return Error{"bad bind address: " + ec.message(), where};
  const tcp::endpoint endpoint(address, port);
  if (acceptor_.is_open()) acceptor_.close(ec);
  if (acceptor_.open(endpoint.protocol(), ec); ec) return Error{ec.message(), where};
  acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (acceptor_.bind(endpoint, ec); ec) {
    acceptor_.close();
    return Error{ec.message(), where};
  }
  if (acceptor_.listen(asio::socket_base::max_listen_connections, ec); ec) {
    acceptor_.close();
    return Error{ec.message(), where};
  }
  port_ = acceptor_.local_endpoint().port();
  return OkStatus();
}

Status Server::Impl::Bind() {
  Status first = BindPort(options_.port);
  if (first || !options_.port_fallback || options_.port == 0) return first;
  for (int k = 1; k <= 9 && options_.port + k <= 65535; ++k) {
    if (BindPort(static_cast<std::uint16_t>(options_.port + k))) return OkStatus();
  }
  if (BindPort(0)) return OkStatus();
  return first;
}

Status Server::Impl::Start() {
  if (started_) return Error{"started twice", "web server"};
  if (Status bound = Bind(); !bound) return bound;
  if (port_ != options_.port && options_.port != 0) {
    spdlog::warn("web: port {} is taken; serving on port {} instead", options_.port, port_);
  }
  if (token_.empty()) token_ = GenerateToken();
  spdlog::info("web: operator view at {} ({})", Url(true),
               AnonymousViewingAllowed(options_.bind_address)
                   ? "without the token: view only, " + Url(false)
                   : "not a loopback address: every viewer needs the token");
  started_ = true;
  DoAccept();
  encoder_thread_ = std::thread([this] { EncoderLoop(); });
  io_thread_ = std::thread([this] { io_.run(); });
  return OkStatus();
}

void Server::Impl::Stop() {
  std::lock_guard<std::mutex> stop_lock(stop_mu_);
  if (!started_) return;
  started_ = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  encoder_thread_.join();
  asio::post(io_, [this] { Shutdown(); });
  io_thread_.join();
}

// Closes everything, then stops the loop: handlers of the closed sockets are destroyed with the
// io_context, not run.
void Server::Impl::Shutdown() {
  ErrorCode ignored;
  acceptor_.close(ignored);
  auto viewers = viewers_;
  for (auto& [id, viewer] : viewers) viewer->Close();
  for (auto& [id, weak] : http_sessions_) {
    if (auto session = weak.lock()) session->Close();
  }
  io_.stop();
}

std::string Server::Impl::Url(bool with_token) const {
  const bool v6 = options_.bind_address.find(':') != std::string::npos;
  std::string url = "http://" + (v6 ? "[" + options_.bind_address + "]" : options_.bind_address) +
                    ":" + std::to_string(port_) + "/";
  if (with_token) url += "?token=" + token_;
  return url;
}

void Server::Impl::DoAccept() {
  acceptor_.async_accept(
      io_, [this](const ErrorCode& ec, tcp::socket socket) { OnAccept(ec, std::move(socket)); });
}

void Server::Impl::OnAccept(const ErrorCode& ec, tcp::socket socket) {
  if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
  if (ec) {
    spdlog::warn("web: accept failed: {}", ec.message());
    return DoAccept();
  }
  if (open_connections_ >= options_.max_connections) {
    Count([](ServerStats& s) { ++s.connections_refused; });
    ErrorCode ignored;
    socket.close(ignored);
    return DoAccept();
  }
  if (options_.socket_send_buffer_bytes > 0) {
    ErrorCode ignored;
    socket.set_option(asio::socket_base::send_buffer_size(options_.socket_send_buffer_bytes),
                      ignored);
  }
  ++open_connections_;
  const std::uint64_t id = next_id_++;
  HttpHooks hooks;
  hooks.upgrade = [this](tcp::socket& s, Request& r) { return Upgrade(s, r); };
  hooks.on_closed = [this, id] {
    http_sessions_.erase(id);
    --open_connections_;  // a viewer made from it counts itself
  };
  auto session =
      std::make_shared<HttpSession>(std::move(socket), HttpLimitsOf(options_), std::move(hooks));
  http_sessions_[id] = session;
  session->Start();
  DoAccept();
}

// The checks of auth.h, then the viewer cap; an accepted viewer takes the socket.
UpgradeVerdict Server::Impl::Upgrade(tcp::socket& socket, Request& request) {
  const std::string target(request.target().data(), request.target().size());
  const bool authorized = TokenMatches(QueryParameter(target, "token").value_or(""), token_);
  const UpgradeVerdict verdict = CheckUpgrade(request, authorized);
  if (verdict.status != http::status::ok) {
    Count([](ServerStats& s) { ++s.viewers_refused; });
    return verdict;
  }
  AddViewer(socket, request, authorized);
  return verdict;
}

UpgradeVerdict Server::Impl::CheckUpgrade(const Request& request, bool authorized) const {
  const auto field = [&](http::field f) {
    const auto v = request[f];
    return std::string(v.data(), v.size());
  };
  if (!OriginAllowed(field(http::field::origin), field(http::field::host))) {
    return {http::status::forbidden, "origin not allowed"};
  }
  if (!authorized && !AnonymousViewingAllowed(options_.bind_address)) {
    return {http::status::unauthorized, "this server needs the operator token (?token=...)"};
  }
  if (viewers_.size() >= options_.max_viewers) {
    return {http::status::service_unavailable,
            "too many viewers (" + std::to_string(options_.max_viewers) + ")"};
  }
  return {};
}

void Server::Impl::AddViewer(tcp::socket& socket, Request& request, bool authorized) {
  const ViewerId id = next_id_++;
  ViewerHooks hooks;
  hooks.on_message = [this](ViewerId v, std::string text) { OnMessage(v, text); };
  hooks.on_sent = [this](ViewerId, std::uint64_t bytes) {
    Count([bytes](ServerStats& s) { ++s.messages_sent, s.bytes_sent += bytes; });
  };
  hooks.on_closed = [this](ViewerId v, bool dropped) {
    viewers_.erase(v);
    log_lines_by_viewer_.erase(v);
    --open_connections_;
    Count([&](ServerStats& s) { s.viewers = viewers_.size(), s.viewers_dropped += dropped; });
  };
  auto viewer =
      std::make_shared<Viewer>(std::move(socket), id, ViewerLimitsOf(options_), std::move(hooks));
  viewer->authorized = authorized;
  ++open_connections_;  // the HTTP session that carried it is about to count itself out
  viewers_[id] = viewer;
  Count([&](ServerStats& s) { s.viewers = viewers_.size(), ++s.viewers_total; });
  std::string hello = "{\"type\":\"hello\",\"version\":1,\"authorized\":";
  hello += authorized ? "true" : "false";
  hello += ",\"max_message_bytes\":" + std::to_string(options_.max_message_bytes) + "}";
  spdlog::info("web: viewer {} connected ({})", viewer->peer(),
               authorized ? "operator" : "view only");
  viewer->Start(std::move(request), std::move(hello));
  if (frame_) {
    viewer->SendMap(frame_->map_revision, frame_->map_message);
    viewer->SendView(frame_->view_message);
  }
}

Server::Server(ServerOptions options, ActionSink sink)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(sink))) {}
Server::~Server() = default;
Status Server::Start() { return impl_->Start(); }
void Server::Stop() { impl_->Stop(); }
std::uint16_t Server::port() const { return impl_->port(); }
const std::string& Server::token() const { return impl_->token(); }
std::string Server::url() const { return impl_->Url(false); }
std::string Server::operator_url() const { return impl_->Url(true); }
void Server::Publish(View view) { impl_->Publish(std::move(view)); }
ServerStats Server::stats() const { return impl_->stats(); }
std::vector<std::string> Server::page_errors() const { return impl_->page_errors(); }

}  // namespace manifold::web
