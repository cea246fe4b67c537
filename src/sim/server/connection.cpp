#include "sim/server/connection.h"

#include <spdlog/spdlog.h>

namespace manifold::sim::server {

Connection::Connection(tcp::socket socket, ClientId id, std::size_t max_queued_bytes,
                       ConnectionHooks hooks)
    : socket_(std::move(socket)),
      id_(id),
      max_queued_bytes_(max_queued_bytes),
      hooks_(std::move(hooks)) {
  ErrorCode ec;
  const auto endpoint = socket_.remote_endpoint(ec);
  peer_ = ec ? "client " + std::to_string(id)
             : endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
  socket_.set_option(tcp::no_delay(true), ec);
}

void Connection::Start(std::string greeting) {
  asio::post(socket_.get_executor(),
             [self = shared_from_this(), g = std::move(greeting)]() mutable {
               self->Enqueue(std::move(g));
               self->DoRead();
             });
}

void Connection::Send(std::string data) {
  asio::post(socket_.get_executor(), [self = shared_from_this(), d = std::move(data)]() mutable {
    self->Enqueue(std::move(d));
  });
}

void Connection::Close() {
  asio::post(socket_.get_executor(), [self = shared_from_this()] { self->Shutdown(); });
}

void Connection::DoRead() {
  socket_.async_read_some(
      asio::buffer(read_buffer_),
      [self = shared_from_this()](const ErrorCode& ec, std::size_t n) { self->OnRead(ec, n); });
}

void Connection::OnRead(const ErrorCode& ec, std::size_t n) {
  if (ec) return Fail(ec, "read");
  framer_.Feed(std::string_view(read_buffer_.data(), n), [this](const usarsim::FramedLine& line) {
    if (closed_) return;
    if (line.too_long) {
      log_.Warn(peer_, "discarded a line of " + std::to_string(line.length) + " bytes (limit " +
                           std::to_string(framer_.max_line_bytes()) + ")");
      return;
    }
    hooks_.on_line(id_, std::string(line.text));
  });
  if (!closed_) DoRead();
}

void Connection::Enqueue(std::string data) {
  if (closed_ || data.empty()) return;
  queued_bytes_ += data.size();
  queue_.push_back(std::move(data));
  if (queued_bytes_ > max_queued_bytes_) {
    spdlog::warn("sim server: {} stopped reading ({} bytes queued > {}); cutting it off", peer_,
                 queued_bytes_, max_queued_bytes_);
    return Shutdown();
  }
  if (!writing_) DoWrite();
}

void Connection::DoWrite() {
  writing_ = true;
  asio::async_write(
      socket_, asio::buffer(queue_.front()),
      [self = shared_from_this()](const ErrorCode& ec, std::size_t n) { self->OnWrite(ec, n); });
}

void Connection::OnWrite(const ErrorCode& ec, std::size_t) {
  writing_ = false;
  if (ec) return Fail(ec, "write");
  if (closed_) return;
  queued_bytes_ -= queue_.front().size();
  queue_.pop_front();
  if (!queue_.empty()) DoWrite();
}

// The one error funnel: end-of-stream and our own cancellation are not worth a warning.
void Connection::Fail(const ErrorCode& ec, const char* what) {
  if (closed_) return;  // the other direction already reported it
  if (ec == asio::error::eof || ec == asio::error::connection_reset ||
      ec == asio::error::operation_aborted || ec == asio::error::broken_pipe) {
    spdlog::info("sim server: {} disconnected", peer_);
  } else {
    spdlog::warn("sim server: {} {} failed: {}", peer_, what, ec.message());
  }
  Shutdown();
}

void Connection::Shutdown() {
  if (closed_) return;
  closed_ = true;
  ErrorCode ignored;
  socket_.shutdown(tcp::socket::shutdown_both, ignored);
  socket_.close(ignored);
  hooks_.on_closed(id_);
}

}  // namespace manifold::sim::server
