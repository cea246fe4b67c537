#include "sim/server/server.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <csignal>
#include <future>
#include <mutex>
#include <unordered_map>

#include "sim/server/asio.h"
#include "sim/server/connection.h"

namespace manifold::sim::server {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

class Server::Impl {
 public:
  Impl(std::unique_ptr<Host> host, ServerOptions options)
      : sim_strand_(asio::make_strand(io_)),
        acceptor_(sim_strand_),
        timer_(sim_strand_),
        accept_timer_(sim_strand_),
        idle_timer_(sim_strand_),
        signals_(io_),
        host_(std::move(host)),
        options_(std::move(options)) {}

  Status Listen();
  Status Run();
  void Stop() {
    asio::post(sim_strand_, [this] { Shutdown(); });
  }
  std::uint16_t port() const { return port_; }
  double sim_time_s() const { return sim_time_s_.load(); }
  std::size_t connection_count() const { return connection_count_.load(); }
  std::size_t DisconnectRobot(const std::string& name);

 private:
  void DoAccept();
  void OnAccept(const ErrorCode& ec, tcp::socket socket);
  void AcceptFailed(const ErrorCode& ec);
  void Admit(tcp::socket socket);
  void ScheduleIdleCheck();
  void DropIdle();
  void SendTo(Connection& connection, std::string bytes);
  void OnLine(ClientId id, const std::string& line);
  void OnClosed(ClientId id);
  std::size_t CloseRobot(const std::string& name);
  void ScheduleTick();
  void OnTick();
  void RunDueSteps();
  void Flush();
  void Shutdown();

  asio::io_context io_{1};
  asio::strand<asio::io_context::executor_type> sim_strand_;  // guards everything below
  tcp::acceptor acceptor_;
  asio::steady_timer timer_;
  asio::steady_timer accept_timer_;  // the backoff after a failed accept
  asio::steady_timer idle_timer_;    // the check for connections that never INIT
  asio::signal_set signals_;
  std::unique_ptr<Host> host_;
  ServerOptions options_;
  std::unordered_map<ClientId, std::shared_ptr<Connection>> connections_;
  std::unordered_map<ClientId, Clock::time_point> connected_at_;
  double accept_delay_s_ = 0.0;  // current accept backoff; 0 after a good accept
  RateLimitedLog accept_log_;
  std::vector<ClientOutput> outputs_;
  ClientId next_id_ = 1;
  Clock::time_point start_wall_;
  Clock::time_point last_behind_log_;
  std::uint64_t steps_done_ = 0;
  bool stopping_ = false;
  std::uint16_t port_ = 0;
  std::atomic<double> sim_time_s_{0.0};
  std::atomic<std::size_t> connection_count_{0};
  std::mutex serving_mutex_;  // guards serving_
  bool serving_ = false;      // Run() is in io_.run() (or about to drain it)
};

Status Server::Impl::Listen() {
  const std::string where =
      "sim server: listen on " + options_.bind_address + ":" + std::to_string(options_.port);
  ErrorCode ec;
  const auto address = asio::ip::make_address(options_.bind_address, ec);
  if (ec) return Error{"bad bind address: " + ec.message(), where};
  const tcp::endpoint endpoint(address, options_.port);
  if (acceptor_.open(endpoint.protocol(), ec); ec) return Error{ec.message(), where};
  acceptor_.set_option(tcp::acceptor::reuse_address(true), ec);
  if (acceptor_.bind(endpoint, ec); ec) return Error{ec.message(), where};
  if (acceptor_.listen(asio::socket_base::max_listen_connections, ec); ec) {
    return Error{ec.message(), where};
  }
  port_ = acceptor_.local_endpoint().port();
  return OkStatus();
}

Status Server::Impl::Run() {
  if (!acceptor_.is_open()) return Error{"Listen() was not called", "sim server"};
  if (options_.handle_signals) {
    signals_.add(SIGINT);
    signals_.add(SIGTERM);
    signals_.async_wait(asio::bind_executor(sim_strand_, [this](const ErrorCode& ec, int sig) {
      if (ec) return;
      spdlog::info("sim server: signal {} received, stopping", sig);
      Shutdown();
    }));
  }
  asio::post(sim_strand_, [this] {
    if (stopping_) return;  // Stop() came first
    start_wall_ = Clock::now();
    DoAccept();
    ScheduleTick();
    ScheduleIdleCheck();
  });
  {
    std::lock_guard<std::mutex> lock(serving_mutex_);
    serving_ = true;
  }
  io_.run();
  {
    std::lock_guard<std::mutex> lock(serving_mutex_);
    serving_ = false;
  }
  // A DisconnectRobot() posted while run() was returning still gets its answer.
  io_.restart();
  io_.poll();
  spdlog::info("sim server: stopped at sim time {:.3f} s", host_->time_s());
  if (!options_.write_truth) return OkStatus();
  return options_.write_truth(host_->truth());
}

void Server::Impl::DoAccept() {
  acceptor_.async_accept(
      asio::make_strand(io_),
      asio::bind_executor(sim_strand_, [this](const ErrorCode& ec, tcp::socket socket) {
        OnAccept(ec, std::move(socket));
      }));
}

void Server::Impl::OnAccept(const ErrorCode& ec, tcp::socket socket) {
  if (stopping_) return;
  if (ec) return AcceptFailed(ec);
  accept_delay_s_ = 0.0;
  Admit(std::move(socket));
  DoAccept();
}

// At the fd limit accept fails at once, again and again: wait, doubling the wait, so the
// loop neither spins at 100% CPU nor floods the log (issue 13).
void Server::Impl::AcceptFailed(const ErrorCode& ec) {
  accept_delay_s_ = accept_delay_s_ > 0.0
                        ? std::min(2.0 * accept_delay_s_, options_.max_accept_backoff_s)
                        : options_.accept_backoff_s;
  accept_log_.Warn("sim server", "accept failed: " + ec.message() + "; retrying in " +
                                     std::to_string(static_cast<int>(accept_delay_s_ * 1000)) +
                                     " ms");
  accept_timer_.expires_after(
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(accept_delay_s_)));
  accept_timer_.async_wait([this](const ErrorCode& wait_ec) {
    if (!wait_ec && !stopping_) DoAccept();
  });
}

void Server::Impl::Admit(tcp::socket socket) {
  ErrorCode ignored;
  const auto remote = socket.remote_endpoint(ignored);
  const std::string peer = remote.address().to_string() + ":" + std::to_string(remote.port());
  if (options_.max_connections > 0 &&
      connections_.size() >= static_cast<std::size_t>(options_.max_connections)) {
    accept_log_.Warn("sim server", "refused " + peer + ": " + std::to_string(connections_.size()) +
                                       " connections open (max_connections " +
                                       std::to_string(options_.max_connections) + ")");
    socket.close(ignored);
    return;
  }
  if (options_.socket_send_buffer_bytes > 0) {
    socket.set_option(asio::socket_base::send_buffer_size(options_.socket_send_buffer_bytes),
                      ignored);
  }
  const ClientId id = next_id_++;
  ConnectionHooks hooks;
  hooks.on_line = [this](ClientId client, std::string line) {
    asio::post(sim_strand_, [this, client, l = std::move(line)] { OnLine(client, l); });
  };
  hooks.on_closed = [this](ClientId client) {
    asio::post(sim_strand_, [this, client] { OnClosed(client); });
  };
  auto connection =
      std::make_shared<Connection>(std::move(socket), id, options_.max_queued_bytes, hooks);
  spdlog::info("sim server: {} connected (client {})", connection->peer(), id);
  connections_[id] = connection;
  connected_at_[id] = Clock::now();
  connection_count_ = connections_.size();
  connection->Start(host_->Connect(id));
}

void Server::Impl::ScheduleIdleCheck() {
  if (!(options_.idle_timeout_s > 0.0)) return;
  idle_timer_.expires_after(std::chrono::milliseconds(250));
  idle_timer_.async_wait([this](const ErrorCode& ec) {
    if (ec || stopping_) return;
    DropIdle();
    ScheduleIdleCheck();
  });
}

void Server::Impl::DropIdle() {
  const auto now = Clock::now();
  std::vector<ClientId> idle;
  for (const auto& [id, since] : connected_at_) {
    if (!host_->Spawned(id) &&
        std::chrono::duration<double>(now - since).count() >= options_.idle_timeout_s) {
      idle.push_back(id);
    }
  }
  for (const ClientId id : idle) {
    const auto it = connections_.find(id);
    if (it == connections_.end()) continue;
    const std::shared_ptr<Connection> connection = it->second;
    spdlog::warn("sim server: dropping {} (client {}): no INIT in {} s (idle_timeout_s)",
                 connection->peer(), id, options_.idle_timeout_s);
    OnClosed(id);
    connection->Close();
  }
}

// With write_per_line each CR LF line goes to the socket as its own write.
void Server::Impl::SendTo(Connection& connection, std::string bytes) {
  if (!options_.write_per_line) return connection.Send(std::move(bytes));
  std::size_t start = 0;
  while (start < bytes.size()) {
    std::size_t end = bytes.find("\r\n", start);
    end = end == std::string::npos ? bytes.size() : end + 2;
    connection.Send(bytes.substr(start, end - start));
    start = end;
  }
}

void Server::Impl::OnLine(ClientId id, const std::string& line) {
  const auto it = connections_.find(id);
  if (it == connections_.end()) return;  // closed meanwhile
  std::string reply;
  host_->HandleLine(id, line, &reply);
  if (!reply.empty()) SendTo(*it->second, std::move(reply));
}

void Server::Impl::OnClosed(ClientId id) {
  connected_at_.erase(id);
  if (connections_.erase(id) == 0) return;
  connection_count_ = connections_.size();
  host_->Disconnect(id);
}

std::size_t Server::Impl::DisconnectRobot(const std::string& name) {
  if (sim_strand_.running_in_this_thread()) return CloseRobot(name);
  assert(!io_.get_executor().running_in_this_thread() && "would wait on its own thread");
  auto done = std::make_shared<std::promise<std::size_t>>();
  std::future<std::size_t> closed = done->get_future();
  {
    // Posted only while Run() serves, so that io_.run() or the drain after it runs it.
    std::lock_guard<std::mutex> lock(serving_mutex_);
    if (!serving_) return 0;
    asio::post(sim_strand_, [this, name, done] { done->set_value(CloseRobot(name)); });
  }
  return closed.get();
}

// On the sim strand. The robot is removed here, as OnClosed does for a peer that hung up;
// the connection's own on_closed then finds nothing left to remove.
std::size_t Server::Impl::CloseRobot(const std::string& name) {
  std::size_t closed = 0;
  for (const ClientId id : host_->ClientsOfRobot(name)) {
    const auto it = connections_.find(id);
    if (it == connections_.end()) continue;
    const std::shared_ptr<Connection> connection = it->second;
    spdlog::info("sim server: disconnecting robot '{}' ({}) on request", name, connection->peer());
    OnClosed(id);
    connection->Close();
    ++closed;
  }
  return closed;
}

void Server::Impl::ScheduleTick() {
  const double next_s =
      static_cast<double>(steps_done_ + 1) * options_.physics_step_s / options_.time_scale;
  timer_.expires_at(start_wall_ + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(next_s)));
  timer_.async_wait([this](const ErrorCode& ec) {
    if (!ec) OnTick();
  });
}

void Server::Impl::OnTick() {
  if (stopping_) return;
  RunDueSteps();
  Flush();
  if (options_.duration_s > 0.0 && sim_time_s_.load() >= options_.duration_s - 1e-9) {
    spdlog::info("sim server: duration of {} s reached", options_.duration_s);
    return Shutdown();
  }
  ScheduleTick();
}

// Steps until sim time catches up with time_scale x wall time, at most max_catch_up_steps.
void Server::Impl::RunDueSteps() {
  const auto now = Clock::now();
  const double wall_s = std::chrono::duration<double>(now - start_wall_).count();
  const auto due =
      static_cast<std::uint64_t>(wall_s * options_.time_scale / options_.physics_step_s + 1e-9);
  for (int n = 0; steps_done_ < due && n < options_.max_catch_up_steps; ++n) {
    host_->Step(options_.physics_step_s, &outputs_);
    ++steps_done_;
    sim_time_s_ = static_cast<double>(steps_done_) * options_.physics_step_s;
    if (options_.duration_s > 0.0 && sim_time_s_.load() >= options_.duration_s - 1e-9) break;
  }
  if (steps_done_ < due && now - last_behind_log_ > std::chrono::seconds(5)) {
    last_behind_log_ = now;
    spdlog::warn("sim server: simulation is {:.3f} sim s behind real time (time-scale {})",
                 static_cast<double>(due - steps_done_) * options_.physics_step_s,
                 options_.time_scale);
  }
}

void Server::Impl::Flush() {
  for (auto& output : outputs_) {
    const auto it = connections_.find(output.client);
    if (it != connections_.end() && !output.bytes.empty()) {
      SendTo(*it->second, std::move(output.bytes));
    }
  }
  outputs_.clear();
}

void Server::Impl::Shutdown() {
  if (stopping_) return;
  stopping_ = true;
  ErrorCode ignored;
  acceptor_.close(ignored);
  timer_.cancel();
  accept_timer_.cancel();
  idle_timer_.cancel();
  signals_.cancel(ignored);
  for (auto& [id, connection] : connections_) connection->Close();
}

Server::Server(std::unique_ptr<Host> host, ServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(host), std::move(options))) {}
Server::~Server() = default;
Status Server::Listen() { return impl_->Listen(); }
std::uint16_t Server::port() const { return impl_->port(); }
Status Server::Run() { return impl_->Run(); }
void Server::Stop() { impl_->Stop(); }
double Server::sim_time_s() const { return impl_->sim_time_s(); }
std::size_t Server::connection_count() const { return impl_->connection_count(); }
std::size_t Server::DisconnectRobot(const std::string& name) {
  return impl_->DisconnectRobot(name);
}

}  // namespace manifold::sim::server
