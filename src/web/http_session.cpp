#include "web/http_session.h"

#include "web/assets.h"
#include "web/auth.h"

namespace manifold::web {

namespace {

void SetCommonHeaders(http::response<http::string_body>* r) {
  r->set(http::field::server, "manifold");
  r->set(http::field::cache_control, "no-store");
  r->set("X-Content-Type-Options", "nosniff");
  r->set("X-Frame-Options", "DENY");
  r->set("Referrer-Policy", "no-referrer");
  // Only the page's own script, style and socket; images from the map's blob URLs.
  r->set("Content-Security-Policy",
         "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' blob:; "
         "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'");
}

}  // namespace

http::response<http::string_body> TextResponse(http::status status, unsigned version,
                                               std::string body) {
  http::response<http::string_body> r{status, version};
  SetCommonHeaders(&r);
  r.set(http::field::content_type, "text/plain; charset=utf-8");
  r.body() = std::move(body);
  r.prepare_payload();
  return r;
}

HttpSession::HttpSession(tcp::socket socket, HttpLimits limits, HttpHooks hooks)
    : stream_(std::move(socket)), limits_(limits), hooks_(std::move(hooks)) {}

void HttpSession::Start() { DoRead(); }

void HttpSession::Close() {
  ErrorCode ignored;
  stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
  stream_.close();
}

void HttpSession::DoRead() {
  parser_.emplace();
  parser_->header_limit(static_cast<std::uint32_t>(limits_.max_header_bytes));
  parser_->body_limit(limits_.max_body_bytes);
  stream_.expires_after(limits_.request_timeout);
  http::async_read(
      stream_, buffer_, *parser_,
      [self = shared_from_this()](const ErrorCode& ec, std::size_t) { self->OnRead(ec); });
}

void HttpSession::OnRead(const ErrorCode& ec) {
  if (ec == http::error::header_limit) {
    return Respond(TextResponse(http::status::request_header_fields_too_large, 11,
                                "request header too large\n"),
                   true);
  }
  if (ec == http::error::body_limit) {
    return Respond(TextResponse(http::status::payload_too_large, 11, "request body too large\n"),
                   true);
  }
  if (ec) return Finish();  // closed, timed out or malformed: nothing worth answering
  Handle(parser_->release());
}

void HttpSession::Handle(Request request) {
  const unsigned version = request.version();
  const auto host = request[http::field::host];
  if (limits_.loopback_bind &&
      !LoopbackHostHeaderAllowed(std::string_view(host.data(), host.size()))) {
    return Respond(TextResponse(http::status::forbidden, version, "host not allowed\n"), true);
  }
  const std::string_view target(request.target().data(), request.target().size());
  const std::string_view path = TargetPath(target);
  if (websocket::is_upgrade(request)) {
    if (path != "/ws")
      return Respond(TextResponse(http::status::not_found, version, "no such socket\n"), true);
    stream_.expires_never();
    const UpgradeVerdict verdict = hooks_.upgrade(stream_.socket(), request);
    if (verdict.status == http::status::ok) return Finish();  // the viewer owns the socket now
    return Respond(TextResponse(verdict.status, version, verdict.reason + "\n"), true);
  }
  if (request.method() != http::verb::get && request.method() != http::verb::head) {
    auto r = TextResponse(http::status::method_not_allowed, version, "GET only\n");
    r.set(http::field::allow, "GET, HEAD");
    return Respond(std::move(r), !request.keep_alive());
  }
  if (path == "/ws") {
    return Respond(TextResponse(http::status::upgrade_required, version, "WebSocket only\n"),
                   !request.keep_alive());
  }
  const Asset* asset = FindAsset(path);
  if (asset == nullptr) {
    return Respond(TextResponse(http::status::not_found, version, "not found\n"),
                   !request.keep_alive());
  }
  http::response<http::string_body> r{http::status::ok, version};
  SetCommonHeaders(&r);
  r.set(http::field::content_type, std::string(asset->content_type));
  if (request.method() == http::verb::get) r.body() = std::string(asset->body);
  r.prepare_payload();
  if (request.method() == http::verb::head) {
    r.content_length(asset->body.size());
  }
  Respond(std::move(r), !request.keep_alive());
}

void HttpSession::Respond(http::response<http::string_body> response, bool close) {
  response.keep_alive(!close);
  response_ = std::make_shared<http::response<http::string_body>>(std::move(response));
  stream_.expires_after(limits_.request_timeout);
  http::async_write(stream_, *response_,
                    [self = shared_from_this(), close](const ErrorCode& ec, std::size_t) {
                      self->response_.reset();
                      if (ec || close) {
                        ErrorCode ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                        return self->Finish();
                      }
                      self->DoRead();
                    });
}

void HttpSession::Finish() {
  if (finished_) return;
  finished_ = true;
  if (hooks_.on_closed) hooks_.on_closed();
}

}  // namespace manifold::web
