#include "fake_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>

namespace manifold::usarsim::client::testing {
namespace {

int Milliseconds(std::chrono::steady_clock::time_point end) {
  const auto left = end - std::chrono::steady_clock::now();
  return std::max<int>(0, std::chrono::duration_cast<std::chrono::milliseconds>(left).count());
}

bool Readable(int fd, int timeout_ms) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) == 1;
}

}  // namespace

FakeServer::FakeServer(std::uint16_t port, int backlog) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return;
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof(addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), len) != 0 || ::listen(fd, backlog) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    ::close(fd);
    return;
  }
  listen_fd_ = fd;
  port_ = ntohs(addr.sin_port);
}

FakeServer::~FakeServer() {
  CloseClient();
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

bool FakeServer::Accept(std::chrono::milliseconds timeout) {
  if (listen_fd_ < 0 || !Readable(listen_fd_, static_cast<int>(timeout.count()))) return false;
  client_fd_ = ::accept(listen_fd_, nullptr, nullptr);
  return client_fd_ >= 0;
}

bool FakeServer::SendRaw(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::send(client_fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n <= 0) return false;
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

bool FakeServer::ReadUntil(std::string_view needle, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  char buffer[4096];
  while (received_.find(needle) == std::string::npos) {
    if (client_fd_ < 0 || !Readable(client_fd_, Milliseconds(end))) return false;
    const ssize_t n = ::recv(client_fd_, buffer, sizeof(buffer), 0);
    if (n <= 0) return false;
    received_.append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

void FakeServer::CloseClient() {
  if (client_fd_ >= 0) ::close(client_fd_);
  client_fd_ = -1;
}

std::uint16_t FreePort() {
  FakeServer probe;
  return probe.port();  // released when probe goes away
}

ConnectionCallbacks Recorder::Callbacks() {
  ConnectionCallbacks c;
  c.on_line = [this](std::string_view line, double t) {
    std::lock_guard lock(mutex_);
    lines_.emplace_back(line);
    times_.push_back(t);
    changed_.notify_all();
  };
  c.on_state = [this](ConnectionState s) {
    std::lock_guard lock(mutex_);
    states_.push_back(s);
    changed_.notify_all();
  };
  c.on_error = [this](const Error& e) {
    std::lock_guard lock(mutex_);
    errors_.push_back(e);
    changed_.notify_all();
  };
  return c;
}

bool Recorder::WaitFor(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, timeout, pred);
}

bool Recorder::WaitForState(ConnectionState s, std::chrono::milliseconds timeout) {
  return WaitFor([&] { return std::find(states_.begin(), states_.end(), s) != states_.end(); },
                 timeout);
}

bool Recorder::WaitForLines(std::size_t n, std::chrono::milliseconds timeout) {
  return WaitFor([&] { return lines_.size() >= n; }, timeout);
}

std::optional<std::string> Recorder::WaitForLine(
    const std::function<bool(const std::string&)>& match, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  std::optional<std::string> found;
  changed_.wait_for(lock, timeout, [&] {
    const auto it = std::find_if(lines_.begin(), lines_.end(), match);
    if (it != lines_.end()) found = *it;
    return found.has_value();
  });
  return found;
}

std::vector<std::string> Recorder::lines() const {
  std::lock_guard lock(mutex_);
  return lines_;
}
std::vector<ConnectionState> Recorder::states() const {
  std::lock_guard lock(mutex_);
  return states_;
}
std::vector<Error> Recorder::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

}  // namespace manifold::usarsim::client::testing
