#include "test_client.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include "support/socket_io.h"

namespace manifold::sim::server::testing {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

TestClient::~TestClient() { Close(); }

bool TestClient::Connect(std::uint16_t port, int receive_buffer_bytes,
                         std::chrono::milliseconds timeout) {
  Close();
  fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd_ < 0) return false;
  if (receive_buffer_bytes > 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(port);
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 &&
      errno != EINPROGRESS) {
    Close();
    return false;
  }
  pollfd p{fd_, POLLOUT, 0};
  int error = 0;
  socklen_t length = sizeof error;
  if (::poll(&p, 1, static_cast<int>(timeout.count())) != 1 ||
      ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &length) != 0 || error != 0) {
    Close();
    return false;
  }
  eof_ = false;
  buffer_.clear();
  return true;
}

bool TestClient::SendRaw(std::string_view bytes) {
  return manifold::testing::SendAll(fd_, bytes, 2s);
}

bool TestClient::Fill(Clock::time_point deadline) {
  return manifold::testing::ReceiveSome(fd_, deadline, &buffer_, &eof_);
}

std::optional<std::string> TestClient::ReadLine(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const auto end = buffer_.find('\n');
    if (end != std::string::npos) {
      std::string line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++lines_read_;
      return line;
    }
    if (Clock::now() >= deadline) return std::nullopt;
    if (!Fill(deadline) && (eof_ || fd_ < 0)) return std::nullopt;
  }
}

std::optional<std::string> TestClient::WaitFor(const std::function<bool(const std::string&)>& match,
                                               std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    auto line =
        ReadLine(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()));
    if (!line) return std::nullopt;
    if (match(*line)) return line;
  }
  return std::nullopt;
}

std::optional<std::string> TestClient::WaitForPrefix(std::string_view prefix,
                                                     std::chrono::milliseconds timeout) {
  return WaitFor([prefix](const std::string& l) { return l.starts_with(prefix); }, timeout);
}

bool TestClient::WaitForClose(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (!eof_ && Clock::now() < deadline) {
    Fill(deadline);
    buffer_.clear();
  }
  return eof_;
}

void TestClient::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::optional<std::string> Segment(const std::string& line, std::string_view key) {
  const std::string open = "{" + std::string(key) + " ";
  const auto start = line.find(open);
  if (start == std::string::npos) return std::nullopt;
  const auto value = start + open.size();
  const auto end = line.find('}', value);
  if (end == std::string::npos) return std::nullopt;
  return line.substr(value, end - value);
}

std::optional<std::array<double, 3>> Vector3(const std::string& text) {
  std::array<double, 3> v{};
  const char* p = text.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(p, &end);
    if (end == p) return std::nullopt;
    p = end;
    if (i < 2) {
      if (*p != ',') return std::nullopt;
      ++p;
    }
  }
  return v;
}

}  // namespace manifold::sim::server::testing
