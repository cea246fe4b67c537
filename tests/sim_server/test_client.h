// A small blocking TCP client with timeouts for the simulator server's integration tests.
// Plain POSIX sockets and poll(): every call returns within its timeout.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace manifold::sim::server::testing {

using namespace std::chrono_literals;

class TestClient {
 public:
  TestClient() = default;
  ~TestClient();
  TestClient(const TestClient&) = delete;
  TestClient& operator=(const TestClient&) = delete;

  // Connects to 127.0.0.1:port. receive_buffer_bytes > 0 sets SO_RCVBUF before connecting.
  bool Connect(std::uint16_t port, int receive_buffer_bytes = 0,
               std::chrono::milliseconds timeout = 2000ms);
  // Sends bytes as they are / one line with CR LF.
  bool SendRaw(std::string_view bytes);
  bool SendLine(std::string_view line) { return SendRaw(std::string(line) + "\r\n"); }
  // The next line (terminator stripped), or nullopt on timeout / close.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout = 2000ms);
  // Reads lines until one satisfies `match`; nullopt when none does within the timeout.
  std::optional<std::string> WaitFor(const std::function<bool(const std::string&)>& match,
                                     std::chrono::milliseconds timeout = 2000ms);
  // First line starting with `prefix`.
  std::optional<std::string> WaitForPrefix(std::string_view prefix,
                                           std::chrono::milliseconds timeout = 2000ms);
  // True when the server closed the connection within the timeout (data before EOF is skipped).
  bool WaitForClose(std::chrono::milliseconds timeout);
  void Close();
  bool connected() const { return fd_ >= 0; }
  std::size_t lines_read() const { return lines_read_; }

 private:
  // Reads more bytes into buffer_; false on timeout, error or EOF.
  bool Fill(std::chrono::steady_clock::time_point deadline);

  int fd_ = -1;
  bool eof_ = false;
  std::string buffer_;
  std::size_t lines_read_ = 0;
};

// Value of segment {key value} in a protocol line (first occurrence, key case-sensitive), or
// nullopt.
std::optional<std::string> Segment(const std::string& line, std::string_view key);
// Parses "a,b,c" into three doubles.
std::optional<std::array<double, 3>> Vector3(const std::string& text);

}  // namespace manifold::sim::server::testing
