// The operator's live view of a mission or a replay (issue 16): the web server (web/server.h)
// and the queue that carries its actions to the control loop (action_queue.h). The server's
// sink only pushes into the queue; the control loop takes the actions and publishes views,
// neither of which waits for encoding or a socket.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "config/mission_config.h"
#include "station/action_queue.h"
#include "web/server.h"

namespace manifold::station {

struct OperatorViewOptions {
  web::ServerOptions server;
  ActionQueueOptions actions;
  double view_period_s = 0.5;  // wall seconds between views (2 Hz)
  double map_period_s = 1.0;   // wall seconds between map images, at least
};

// The server options of a mission file's web section.
web::ServerOptions ServerOptionsOf(const config::WebConfig& web);

class OperatorView {
 public:
  explicit OperatorView(OperatorViewOptions options);
  ~OperatorView();  // Stop()
  OperatorView(const OperatorView&) = delete;
  OperatorView& operator=(const OperatorView&) = delete;

  // Binds and starts serving; errors name the address.
  Status Start();
  void Stop();

  // Thread-safe; never blocks.
  void Publish(web::View view);
  // The last view (ended): published, then given up to timeout_s to be encoded and sent.
  void PublishFinal(web::View view, double timeout_s = 2.0);
  // The actions queued since the last call, oldest first.
  std::vector<web::Action> TakeActions() { return queue_.Drain(); }

  const web::Server& server() const { return server_; }
  const OperatorViewOptions& options() const { return options_; }
  const ActionQueue& queue() const { return queue_; }

 private:
  OperatorViewOptions options_;
  ActionQueue queue_;
  web::Server server_;
};

}  // namespace manifold::station
