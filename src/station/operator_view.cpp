#include "station/operator_view.h"

#include <chrono>
#include <thread>

namespace manifold::station {

namespace {

double SteadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

web::ServerOptions ServerOptionsOf(const config::WebConfig& web) {
  web::ServerOptions o;
  o.bind_address = web.host;
  o.port = static_cast<std::uint16_t>(web.port);
  o.port_fallback = web.port_fallback;
  o.token = web.token;
  o.max_viewers = static_cast<std::size_t>(web.max_viewers);
  return o;
}

OperatorView::OperatorView(OperatorViewOptions options)
    : options_(std::move(options)),
      queue_(options_.actions),
      // The sink runs on the server's I/O thread: it only queues.
      server_(options_.server,
              [this](const web::Action& action) { return queue_.Push(action, SteadyNowS()); }) {}

OperatorView::~OperatorView() { Stop(); }

Status OperatorView::Start() { return server_.Start(); }

void OperatorView::Stop() { server_.Stop(); }

void OperatorView::Publish(web::View view) { server_.Publish(std::move(view)); }

void OperatorView::PublishFinal(web::View view, double timeout_s) {
  const std::uint64_t sent_before = server_.stats().messages_sent;
  server_.Publish(std::move(view));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  // Encoded, then (with viewers) at least one more message out; a stalled viewer is not waited
  // for beyond the deadline.
  while (std::chrono::steady_clock::now() < deadline) {
    const web::ServerStats s = server_.stats();
    if (s.views_encoded >= s.views_published && (s.viewers == 0 || s.messages_sent > sent_before)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace manifold::station
