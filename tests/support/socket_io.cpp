#include "support/socket_io.h"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>

namespace manifold::testing {

int MillisLeft(SocketClock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - SocketClock::now());
  return left.count() < 0 ? 0 : static_cast<int>(left.count());
}

bool SendAll(int fd, std::string_view bytes, std::chrono::milliseconds timeout) {
  const auto deadline = SocketClock::now() + timeout;
  while (!bytes.empty() && fd >= 0) {
    const ssize_t n = ::send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, MillisLeft(deadline)) != 1) return false;
  }
  return bytes.empty();
}

bool ReceiveSome(int fd, SocketClock::time_point deadline, std::string* buffer, bool* eof) {
  if (fd < 0 || *eof) return false;
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, MillisLeft(deadline)) != 1) return false;
  char chunk[65536];
  const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
  if (n <= 0) {
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) *eof = true;
    return false;
  }
  buffer->append(chunk, static_cast<std::size_t>(n));
  return true;
}

}  // namespace manifold::testing
