// Test helpers for the USARSim client: a one-client fake server on plain blocking POSIX sockets
// (loopback, ephemeral port, every wait bounded) and a thread-safe recorder of the callbacks.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "usarsim/client/connection.h"

namespace manifold::usarsim::client::testing {

using namespace std::chrono_literals;

class FakeServer {
 public:
  // Listens on 127.0.0.1:port (0 = ephemeral, SO_REUSEADDR set). With backlog 0 one pending
  // connection fills the accept queue and further connects hang (Linux): a connect timeout.
  explicit FakeServer(std::uint16_t port = 0, int backlog = 4);
  ~FakeServer();
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;

  bool listening() const { return listen_fd_ >= 0; }
  std::uint16_t port() const { return port_; }
  // Accepts one client within the timeout.
  bool Accept(std::chrono::milliseconds timeout = 2000ms);
  bool SendRaw(std::string_view bytes);
  // Reads into the received buffer until it contains `needle` or the timeout passes.
  bool ReadUntil(std::string_view needle, std::chrono::milliseconds timeout = 2000ms);
  const std::string& received() const { return received_; }
  void CloseClient();

 private:
  int listen_fd_ = -1;
  int client_fd_ = -1;
  std::uint16_t port_ = 0;
  std::string received_;
};

// A loopback port that was free a moment ago (bound, then released).
std::uint16_t FreePort();

// Records every callback of a Connection; all waits are bounded.
class Recorder {
 public:
  ConnectionCallbacks Callbacks();
  // Waits until pred() holds (evaluated under the lock) or the timeout passes.
  bool WaitFor(const std::function<bool()>& pred, std::chrono::milliseconds timeout = 2000ms);
  bool WaitForState(ConnectionState s, std::chrono::milliseconds timeout = 2000ms);
  bool WaitForLines(std::size_t n, std::chrono::milliseconds timeout = 2000ms);
  // The first recorded line for which match() holds, waiting up to the timeout.
  std::optional<std::string> WaitForLine(const std::function<bool(const std::string&)>& match,
                                         std::chrono::milliseconds timeout = 3000ms);

  std::vector<std::string> lines() const;
  std::vector<ConnectionState> states() const;
  std::vector<Error> errors() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> lines_;       // guarded by mutex_
  std::vector<double> times_;            // guarded by mutex_
  std::vector<ConnectionState> states_;  // guarded by mutex_
  std::vector<Error> errors_;            // guarded by mutex_
};

}  // namespace manifold::usarsim::client::testing
