#include "web/server.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "web/asio.h"
#include "web/auth.h"
#include "web/http_session.h"
#include "web/json_reader.h"
#include "web/png.h"
#include "web/viewer.h"

namespace manifold::web {

namespace {

using Clock = std::chrono::steady_clock;

double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::chrono::milliseconds Millis(double s) {
  return std::chrono::milliseconds(static_cast<long long>(s * 1000.0));
}

constexpr std::size_t kMaxPageErrorBytes = 500;

// One encoded view, shared by every viewer (encoded once, whatever the number of viewers).
struct Frame {
  std::uint64_t sequence = 0;
  std::shared_ptr<const View> view;
  std::shared_ptr<const std::string> view_message;
  std::uint64_t map_revision = 0;                  // 0: no map yet
  std::shared_ptr<const std::string> map_message;  // the latest map, maybe of an older view
};

}  // namespace

class Server::Impl {
 public:
  Impl(ServerOptions options, ActionSink sink)
      : options_(std::move(options)), sink_(std::move(sink)), token_(options_.token) {}
  ~Impl() { Stop(); }

  Status Start();
  void Stop();
  void Publish(View view);
  std::uint16_t port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string Url(bool with_token) const;
  ServerStats stats() const {
    std::lock_guard<std::mutex> lock(stats_mu_);
    return stats_;
  }
  std::vector<std::string> page_errors() const {
    std::lock_guard<std::mutex> lock(stats_mu_);
    return {page_errors_.begin(), page_errors_.end()};
  }

 private:
  Status Bind();
  Status BindPort(std::uint16_t port);
  void DoAccept();
  void OnAccept(const ErrorCode& ec, tcp::socket socket);
  UpgradeVerdict Upgrade(tcp::socket& socket, Request& request);
  void OnMessage(ViewerId id, const std::string& text);
  void HandleAction(Viewer& viewer, const ActionRequest& request);
  void OnPageError(Viewer& viewer, std::string message);
  void SendScan(Viewer& viewer);
  void EncoderLoop();
  std::shared_ptr<const Frame> Encode(View view);
  void OnFrame(std::shared_ptr<const Frame> frame);
  void Shutdown();
  template <typename F>
  void Count(F&& f) {
    std::lock_guard<std::mutex> lock(stats_mu_);
    f(stats_);
  }

  ServerOptions options_;
  ActionSink sink_;
  std::string token_;
  std::uint16_t port_ = 0;
  bool started_ = false;

  // The I/O thread: everything below, up to the encoder's part, is touched only there.
  asio::io_context io_{1};
  tcp::acceptor acceptor_{io_};
  std::thread io_thread_;
  std::map<ViewerId, std::shared_ptr<Viewer>> viewers_;
  std::map<std::uint64_t, std::weak_ptr<HttpSession>> http_sessions_;
  std::uint64_t next_id_ = 1;
  std::size_t open_connections_ = 0;
  std::shared_ptr<const Frame> frame_;
  std::map<std::string, std::shared_ptr<const std::string>> scans_;  // of frame_, by robot
  std::map<ViewerId, std::size_t> page_errors_by_viewer_;

  // The encoder thread and its handoff (mu_ guards pending_, discarded_ and stopping_).
  std::thread encoder_thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::optional<View> pending_;
  std::vector<View> discarded_;  // replaced before the encoder took them; it frees them
  bool stopping_ = false;
  std::uint64_t sequence_ = 0;                      // encoder thread
  std::uint64_t map_revision_ = 0;                  // encoder thread
  std::shared_ptr<const std::string> map_message_;  // encoder thread

  mutable std::mutex stats_mu_;  // guards stats_ and page_errors_
  ServerStats stats_;
  std::deque<std::string> page_errors_;
  std::mutex stop_mu_;  // serialises Stop()
};

Status Server::Impl::BindPort(std::uint16_t port) {
  const std::string where = "web: listen on " + options_.bind_address + ":" + std::to_string(port);
  ErrorCode ec;
  const auto address = asio::ip::make_address(options_.bind_address, ec);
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
  HttpLimits limits;
  limits.max_header_bytes = options_.max_request_header_bytes;
  limits.max_body_bytes = options_.max_request_body_bytes;
  limits.request_timeout = Millis(options_.request_timeout_s);
  limits.loopback_bind = AnonymousViewingAllowed(options_.bind_address);
  HttpHooks hooks;
  hooks.upgrade = [this](tcp::socket& s, Request& r) { return Upgrade(s, r); };
  hooks.on_closed = [this, id] {
    http_sessions_.erase(id);
    --open_connections_;  // a viewer made from it counts itself
  };
  auto session = std::make_shared<HttpSession>(std::move(socket), limits, std::move(hooks));
  http_sessions_[id] = session;
  session->Start();
  DoAccept();
}

// The checks of auth.h, then the viewer cap; an accepted viewer takes the socket.
UpgradeVerdict Server::Impl::Upgrade(tcp::socket& socket, Request& request) {
  const auto field = [&](http::field f) {
    const auto v = request[f];
    return std::string(v.data(), v.size());
  };
  const std::string target(request.target().data(), request.target().size());
  const bool authorized = TokenMatches(QueryParameter(target, "token").value_or(""), token_);
  UpgradeVerdict verdict;
  if (!OriginAllowed(field(http::field::origin), field(http::field::host))) {
    verdict = {http::status::forbidden, "origin not allowed"};
  } else if (!authorized && !AnonymousViewingAllowed(options_.bind_address)) {
    verdict = {http::status::unauthorized, "this server needs the operator token (?token=...)"};
  } else if (viewers_.size() >= options_.max_viewers) {
    verdict = {http::status::service_unavailable,
               "too many viewers (" + std::to_string(options_.max_viewers) + ")"};
  }
  if (verdict.status != http::status::ok) {
    Count([](ServerStats& s) { ++s.viewers_refused; });
    return verdict;
  }
  const ViewerId id = next_id_++;
  ViewerLimits limits;
  limits.max_message_bytes = options_.max_message_bytes;
  limits.max_pending_replies = options_.max_pending_replies;
  limits.write_stall_timeout = Millis(options_.write_stall_timeout_s);
  limits.handshake_timeout = Millis(options_.request_timeout_s);
  ViewerHooks hooks;
  hooks.on_message = [this](ViewerId v, std::string text) { OnMessage(v, text); };
  hooks.on_sent = [this](ViewerId, std::uint64_t bytes) {
    Count([bytes](ServerStats& s) { ++s.messages_sent, s.bytes_sent += bytes; });
  };
  hooks.on_closed = [this](ViewerId v, bool dropped) {
    viewers_.erase(v);
    page_errors_by_viewer_.erase(v);
    --open_connections_;
    Count([&](ServerStats& s) { s.viewers = viewers_.size(), s.viewers_dropped += dropped; });
  };
  auto viewer = std::make_shared<Viewer>(std::move(socket), id, limits, std::move(hooks));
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
  return verdict;
}

void Server::Impl::OnMessage(ViewerId id, const std::string& text) {
  const auto it = viewers_.find(id);
  if (it == viewers_.end()) return;
  Viewer& viewer = *it->second;
  auto message = ParseClientMessage(text);
  if (!message) {
    spdlog::warn("web: viewer {} sent a bad message: {}", viewer.peer(), message.error().Message());
    Count([](ServerStats& s) { ++s.bad_messages; });
    // Echo the id when there is one, so the page can tell which request failed.
    std::uint64_t id = 0;
    if (auto json = ParseJson(text); json.ok()) {
      const JsonValue* n = json->Find("id");
      if (n != nullptr && n->number() != nullptr && *n->number() >= 0 && *n->number() < 9e15) {
        id = static_cast<std::uint64_t>(*n->number());
      }
    }
    return viewer.SendReply(EncodeReply(id, message.error()));
  }
  if (const auto* action = std::get_if<ActionRequest>(&*message))
    return HandleAction(viewer, *action);
  if (const auto* report = std::get_if<PageErrorReport>(&*message)) {
    return OnPageError(viewer, report->message);
  }
  viewer.selected_robot = std::get<SelectRequest>(*message).robot;
  SendScan(viewer);
}

void Server::Impl::HandleAction(Viewer& viewer, const ActionRequest& request) {
  Status status = OkStatus();
  if (!TokenMatches(request.token, token_)) {
    status = Error{"needs the operator token", ToString(request.action.kind)};
  } else if (!frame_) {
    status = Error{"no view published yet", ToString(request.action.kind)};
  } else {
    std::vector<std::string> robots;
    for (const RobotView& r : frame_->view->robots) robots.push_back(r.name);
    status = ValidateAction(request.action, robots);
    if (status && !sink_) status = Error{"this server takes no actions", "web"};
    if (status) status = sink_(request.action);
  }
  spdlog::info("web: action '{}' from {}: {}", FormatAction(request.action), viewer.peer(),
               status ? "accepted" : status.error().Message());
  const bool ok = status.ok();
  Count([ok](ServerStats& s) { ok ? ++s.actions_accepted : ++s.actions_refused; });
  viewer.SendReply(EncodeReply(request.id, status));
}

void Server::Impl::OnPageError(Viewer& viewer, std::string message) {
  if (message.size() > kMaxPageErrorBytes) message.resize(kMaxPageErrorBytes);
  const std::size_t from_viewer = ++page_errors_by_viewer_[viewer.id()];
  if (from_viewer <= 5) spdlog::warn("web: page error at viewer {}: {}", viewer.peer(), message);
  std::lock_guard<std::mutex> lock(stats_mu_);
  ++stats_.page_errors;
  page_errors_.push_back(std::move(message));
  while (page_errors_.size() > options_.max_page_errors) page_errors_.pop_front();
}

// The selected robot's scan of the current frame, encoded once per frame and robot.
void Server::Impl::SendScan(Viewer& viewer) {
  if (!frame_ || viewer.selected_robot.empty()) return;
  auto it = scans_.find(viewer.selected_robot);
  if (it == scans_.end()) {
    for (const RobotView& r : frame_->view->robots) {
      if (r.name != viewer.selected_robot) continue;
      std::string scan = EncodeScan(r, frame_->sequence, options_.encode);
      if (scan.empty()) return;
      it = scans_.emplace(r.name, std::make_shared<const std::string>(std::move(scan))).first;
    }
    if (it == scans_.end()) return;
  }
  viewer.SendScan(it->second);
}

// Moves only: a view the encoder never took goes to discarded_, which the encoder frees, so the
// caller pays neither for encoding nor for freeing.
void Server::Impl::Publish(View view) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (pending_) discarded_.push_back(std::move(*pending_));
    pending_ = std::move(view);
  }
  cv_.notify_one();
  Count([](ServerStats& s) { ++s.views_published; });
}

void Server::Impl::EncoderLoop() {
  while (true) {
    std::optional<View> view;
    std::vector<View> discarded;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      view.swap(pending_);
      discarded.swap(discarded_);
    }
    discarded.clear();
    auto frame = Encode(std::move(*view));
    asio::post(io_, [this, frame = std::move(frame)]() mutable { OnFrame(std::move(frame)); });
  }
}

std::shared_ptr<const Frame> Server::Impl::Encode(View view) {
  auto frame = std::make_shared<Frame>();
  frame->sequence = ++sequence_;
  const auto t0 = Clock::now();
  frame->view_message =
      std::make_shared<const std::string>(EncodeView(view, frame->sequence, options_.encode));
  const double view_s = Since(t0);
  double map_s = 0.0;
  if (view.map && !view.map->empty() && view.map->revision != map_revision_) {
    const auto t1 = Clock::now();
    const int factor = DownscaleFactor(*view.map, options_.max_map_side_px);
    const MapImage scaled = factor > 1 ? Downscale(*view.map, factor) : MapImage{};
    const MapImage& image = factor > 1 ? scaled : *view.map;
    map_message_ = std::make_shared<const std::string>(
        EncodeMapFrame(image, EncodeMapPng(image, options_.png_compression_level)));
    map_revision_ = view.map->revision;
    map_s = Since(t1);
  }
  frame->map_revision = map_revision_;
  frame->map_message = map_message_;
  frame->view = std::make_shared<const View>(std::move(view));
  Count([&](ServerStats& s) {
    ++s.views_encoded;
    s.encode_s += view_s;
    s.max_encode_s = std::max(s.max_encode_s, view_s);
    if (map_s > 0.0) ++s.maps_encoded, s.map_encode_s += map_s;
  });
  return frame;
}

void Server::Impl::OnFrame(std::shared_ptr<const Frame> frame) {
  frame_ = std::move(frame);
  scans_.clear();
  auto viewers = viewers_;  // a viewer may drop itself while sending
  for (auto& [id, viewer] : viewers) {
    viewer->SendMap(frame_->map_revision, frame_->map_message);
    viewer->SendView(frame_->view_message);
    SendScan(*viewer);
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
