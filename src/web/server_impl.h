// The web server's insides (server.h), shared by server.cpp (binding, threads, accepting,
// upgrades) and server_messages.cpp (views to viewers, viewers' messages to the station).
// Threads: the caller's (Publish, Stop, stats), the encoder thread (FrameEncoder), and one I/O
// thread that runs every handler, so the I/O state needs no lock. Internal: includes Asio.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "web/asio.h"
#include "web/frame.h"
#include "web/http_session.h"
#include "web/server.h"
#include "web/viewer.h"

namespace manifold::web {

class Server::Impl {
 public:
  Impl(ServerOptions options, ActionSink sink);
  ~Impl() { Stop(); }

  Status Start();
  void Stop();
  void Publish(View view);
  std::uint16_t port() const { return port_; }
  const std::string& token() const { return token_; }
  std::string Url(bool with_token) const;
  ServerStats stats() const;
  std::vector<std::string> page_errors() const;

 private:
  // server.cpp
  Status Bind();
  Status BindPort(std::uint16_t port);
  void DoAccept();
  void OnAccept(const ErrorCode& ec, tcp::socket socket);
  UpgradeVerdict Upgrade(tcp::socket& socket, Request& request);
  UpgradeVerdict CheckUpgrade(const Request& request, bool authorized) const;
  void AddViewer(tcp::socket& socket, Request& request, bool authorized);
  void Shutdown();
  // server_messages.cpp
  void OnMessage(ViewerId id, const std::string& text);
  void HandleAction(Viewer& viewer, const ActionRequest& request);
  void OnPageError(Viewer& viewer, std::string message);
  bool LogBudget(const Viewer& viewer);
  void SendScan(Viewer& viewer);
  void EncoderLoop();
  std::shared_ptr<const Frame> Encode(View view);
  void OnFrame(std::shared_ptr<const Frame> frame);

  template <typename F>
  void Count(F&& f) {
    std::lock_guard<std::mutex> lock(stats_mu_);
    f(stats_);
  }

  ServerOptions options_;
  ActionSink sink_;
  std::string token_;
  std::uint16_t port_ = 0;
  bool started_ = false;

  // The I/O thread: everything down to the encoder's part is touched only there.
  asio::io_context io_{1};
  tcp::acceptor acceptor_{io_};
  std::thread io_thread_;
  std::map<ViewerId, std::shared_ptr<Viewer>> viewers_;
  std::map<std::uint64_t, std::weak_ptr<HttpSession>> http_sessions_;
  std::uint64_t next_id_ = 1;
  std::size_t open_connections_ = 0;
  std::shared_ptr<const Frame> frame_;
  std::map<std::string, std::shared_ptr<const std::string>> scans_;  // of frame_, by robot
  std::map<ViewerId, std::size_t> log_lines_by_viewer_;

  // The encoder thread and its handoff (mu_ guards pending_, discarded_ and stopping_).
  std::thread encoder_thread_;
  FrameEncoder encoder_;  // encoder thread
  std::mutex mu_;
  std::condition_variable cv_;
  std::optional<View> pending_;
  std::vector<View> discarded_;  // replaced before the encoder took them; it frees them
  bool stopping_ = false;

  mutable std::mutex stats_mu_;  // guards stats_ and page_errors_
  ServerStats stats_;
  std::deque<std::string> page_errors_;
  std::mutex stop_mu_;  // serialises Stop()
};

}  // namespace manifold::web
