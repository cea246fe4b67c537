#include "usarsim/client/connection.h"

#include <spdlog/spdlog.h>

#include <cassert>
#include <chrono>
#include <exception>

#include "usarsim/client/connection_impl.h"

namespace manifold::usarsim::client {
double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

bool Ended(ConnectionState s) {
  return s == ConnectionState::kDisconnected || s == ConnectionState::kFailed ||
         s == ConnectionState::kStopped;
}

std::chrono::steady_clock::duration Seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

}  // namespace

const char* ToString(ConnectionState state) {
  switch (state) {
    case ConnectionState::kIdle:
      return "idle";
    case ConnectionState::kConnecting:
      return "connecting";
    case ConnectionState::kConnected:
      return "connected";
    case ConnectionState::kDisconnected:
      return "disconnected";
    case ConnectionState::kFailed:
      return "failed";
    case ConnectionState::kStopped:
      return "stopped";
  }
  return "?";
}

namespace {
thread_local const void* running_impl = nullptr;  // the Impl whose thread this is
}  // namespace

Connection::Impl::~Impl() {
  assert(running_impl != this && "a Connection must not be destroyed from its own callback");
  Stop();
}

Status Connection::Impl::Start() {
  if (Status valid = ValidateOptions(options_); !valid.ok()) return valid;
  std::lock_guard lock(mutex_);
  if (state_ != ConnectionState::kIdle || thread_.joinable()) {
    return Error{"Start() called twice or after Stop()", where_};
  }
  asio::post(io_, [this] { BeginConnecting(); });
  spdlog::default_logger();  // spdlog's lazily built registry: built before our thread exists
  thread_ = std::thread([this] {
    running_impl = this;
    try {
      io_.run();
    } catch (const std::exception& e) {  // a callback threw: the session cannot go on
      spdlog::error("{}: stopped by an exception from a callback: {}", where_, e.what());
      std::lock_guard lock(mutex_);
      state_ = ConnectionState::kFailed;
      last_error_ = Error{std::string("exception from a callback: ") + e.what(), where_};
    }
    running_impl = nullptr;
  });
  return OkStatus();
}

Status Connection::Impl::Send(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  if (line.find_first_of("\r\n") != std::string_view::npos) {
    return Error{"a line to send contains CR or LF inside", where_};
  }
  std::string data;
  data.reserve(line.size() + 2);
  data.append(line).append("\r\n");
  bool overflow = false;
  {
    std::lock_guard lock(mutex_);
    if (Ended(state_) || stop_requested_.load()) {
      return Error{std::string("cannot send: session ") + ToString(state_), where_};
    }
    if (queue_.size() >= options_.max_queued_lines ||
        queue_bytes_ + data.size() > options_.max_queued_bytes) {
      ++lines_dropped_;
      overflow = true;
    } else {
      queue_bytes_ += data.size();
      queue_.push_back(std::move(data));
      if (state_ == ConnectionState::kConnected && !writing_) {
        writing_ = true;
        asio::post(io_, [this] { StartWrite(); });
      }
    }
  }
  if (!overflow) return OkStatus();
  const std::string what = "send queue full (" + std::to_string(options_.max_queued_lines) +
                           " lines / " + std::to_string(options_.max_queued_bytes) + " bytes)";
  if (options_.close_on_overflow) {
    asio::post(io_, [this, what] { EndSession(ConnectionState::kDisconnected, what); });
  }
  return Error{what + ", line dropped", where_};
}

void Connection::Impl::Stop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
    if (state_ == ConnectionState::kIdle) state_ = ConnectionState::kStopped;
  }
  asio::post(io_, [this] { DoStop(); });
  if (running_impl == this) return;  // from a callback: the join happens later
  std::lock_guard join(join_mutex_);
  if (thread_.joinable()) thread_.join();
}

ConnectionCounters Connection::Impl::counters() const {
  ConnectionCounters c;
  c.connect_attempts = connect_attempts_.load();
  c.lines_received = lines_received_.load();
  c.bytes_received = bytes_received_.load();
  c.lines_too_long = lines_too_long_.load();
  c.lines_sent = lines_sent_.load();
  c.bytes_sent = bytes_sent_.load();
  std::lock_guard lock(mutex_);
  c.lines_dropped = lines_dropped_;
  c.send_queue_depth = queue_.size() + in_flight_lines_;
  c.send_queue_bytes = queue_bytes_ + in_flight_bytes_;
  return c;
}

void Connection::Impl::BeginConnecting() {
  if (Quiet()) return;
  {
    std::lock_guard lock(mutex_);
    state_ = ConnectionState::kConnecting;
  }
  if (callbacks_.on_state) callbacks_.on_state(ConnectionState::kConnecting);
  StartAttempt();
}

void Connection::Impl::StartAttempt() {
  if (Quiet()) return;
  const int attempt = ++attempt_;
  ++connect_attempts_;
  attempt_open_ = true;
  timed_out_ = false;
  deadline_.expires_after(Seconds(options_.connect_timeout_s));
  deadline_.async_wait([this, attempt](const ErrorCode& ec) {
    if (ec || Quiet() || attempt != attempt_ || !attempt_open_) return;
    timed_out_ = true;  // aborting the resolve or connect makes it fail with this reason
    resolver_.cancel();
    ErrorCode ignored;
    socket_.close(ignored);
  });
  resolver_.async_resolve(
      options_.host, std::to_string(options_.port),
      [this, attempt](const ErrorCode& ec, const tcp::resolver::results_type& endpoints) {
        if (Quiet() || attempt != attempt_) return;
        if (ec || timed_out_) return OnConnected(ec ? ec : asio::error::timed_out, attempt);
        asio::async_connect(socket_, endpoints,
                            [this, attempt](const ErrorCode& ec2, const tcp::endpoint&) {
                              OnConnected(ec2, attempt);
                            });
      });
}

void Connection::Impl::OnConnected(const ErrorCode& ec, int attempt) {
  if (Quiet() || attempt != attempt_) return;
  attempt_open_ = false;
  deadline_.cancel();
  if (ec || timed_out_) {
    const std::string reason =
        timed_out_ ? fmt::format("connect timed out after {:g} s", options_.connect_timeout_s)
                   : ec.message();
    return AttemptFailed(reason);
  }
  ErrorCode ignored;
  socket_.set_option(tcp::no_delay(options_.tcp_no_delay), ignored);
  bool write_now = false;
  {
    std::lock_guard lock(mutex_);
    state_ = ConnectionState::kConnected;
    write_now = !queue_.empty() && !writing_;
    if (write_now) writing_ = true;
  }
  spdlog::info("{}: connected after {} attempt(s)", where_, attempt);
  if (callbacks_.on_state) callbacks_.on_state(ConnectionState::kConnected);
  DoRead();
  if (write_now) StartWrite();
}

void Connection::Impl::AttemptFailed(const std::string& reason) {
  ErrorCode ignored;
  socket_.close(ignored);
  if (options_.max_attempts > 0 && attempt_ >= options_.max_attempts) {
    return EndSession(
        ConnectionState::kFailed,
        "could not connect after " + std::to_string(attempt_) + " attempt(s): " + reason);
  }
  const double delay_s = RetryDelayS(options_, attempt_);
  spdlog::info("{}: server not up yet ({}), retrying in {:.2f} s (attempt {})", where_, reason,
               delay_s, attempt_);
  retry_.expires_after(Seconds(delay_s));
  retry_.async_wait([this](const ErrorCode& ec) {
    if (!ec) StartAttempt();
  });
}

void Connection::Impl::DoRead() {
  socket_.async_read_some(asio::buffer(read_buffer_),
                          [this](const ErrorCode& ec, std::size_t n) { OnRead(ec, n); });
}

void Connection::Impl::OnRead(const ErrorCode& ec, std::size_t n) {
  if (Quiet()) return;
  if (ec) {
    // A partial line pending at the end is dropped: it may be a truncated reading.
    const bool eof = ec == asio::error::eof;
    return EndSession(ConnectionState::kDisconnected,
                      eof ? "server closed the connection" : "read failed: " + ec.message());
  }
  bytes_received_ += n;
  const double receive_time_s = options_.clock();
  framer_.Feed(std::string_view(read_buffer_.data(), n), [&](const FramedLine& line) {
    if (Quiet()) return;
    if (line.too_long) {
      ++lines_too_long_;
      spdlog::warn("{}: discarded a received line of {} bytes (limit {})", where_, line.length,
                   framer_.max_line_bytes());
      return;
    }
    ++lines_received_;
    if (callbacks_.on_line) callbacks_.on_line(line.text, receive_time_s);
  });
  if (!Quiet()) DoRead();
}

void Connection::Impl::StartWrite() {
  if (Quiet()) return;
  {
    std::lock_guard lock(mutex_);
    in_flight_.clear();
    for (const std::string& line : queue_) in_flight_ += line;
    in_flight_lines_ = queue_.size();
    in_flight_bytes_ = in_flight_.size();
    queue_.clear();
    queue_bytes_ = 0;
    if (in_flight_lines_ == 0) {
      writing_ = false;
      return;
    }
  }
  asio::async_write(socket_, asio::buffer(in_flight_),
                    [this](const ErrorCode& ec, std::size_t n) { OnWrite(ec, n); });
}

void Connection::Impl::OnWrite(const ErrorCode& ec, std::size_t n) {
  if (Quiet()) return;
  if (ec) return EndSession(ConnectionState::kDisconnected, "write failed: " + ec.message());
  bytes_sent_ += n;
  {
    std::lock_guard lock(mutex_);
    lines_sent_ += in_flight_lines_;
    in_flight_lines_ = 0;
    in_flight_bytes_ = 0;
    if (queue_.empty()) {
      writing_ = false;
      return;
    }
  }
  StartWrite();
}

void Connection::Impl::EndSession(ConnectionState state, const std::string& what) {
  if (Quiet()) return;
  ended_ = true;
  CloseAll();
  const Error error{what, where_};
  {
    std::lock_guard lock(mutex_);
    state_ = state;
    last_error_ = error;
    queue_.clear();
    queue_bytes_ = 0;
    in_flight_lines_ = 0;
    in_flight_bytes_ = 0;
  }
  spdlog::warn("{}: {} ({})", where_, what, ToString(state));
  if (callbacks_.on_error) callbacks_.on_error(error);
  if (callbacks_.on_state) callbacks_.on_state(state);
}

void Connection::Impl::DoStop() {
  if (!ended_) {
    ended_ = true;
    CloseAll();
    std::lock_guard lock(mutex_);
    state_ = ConnectionState::kStopped;
    queue_.clear();
    queue_bytes_ = 0;
    in_flight_lines_ = 0;
    in_flight_bytes_ = 0;
  }
  io_.stop();
}

void Connection::Impl::CloseAll() {
  ErrorCode ignored;
  resolver_.cancel();
  deadline_.cancel();
  retry_.cancel();
  socket_.close(ignored);
}

// ---- Connection: forwards to Impl ----------------------------------------------------------

Connection::Connection(ConnectionOptions options, ConnectionCallbacks callbacks)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(callbacks))) {}
Connection::~Connection() = default;  // Impl's destructor stops and joins
Status Connection::Start() { return impl_->Start(); }
Status Connection::Send(std::string_view line) { return impl_->Send(line); }
void Connection::Stop() { impl_->Stop(); }
ConnectionState Connection::state() const { return impl_->state(); }
ConnectionCounters Connection::counters() const { return impl_->counters(); }
Error Connection::last_error() const { return impl_->last_error(); }
const ConnectionOptions& Connection::options() const { return impl_->options(); }

}  // namespace manifold::usarsim::client
