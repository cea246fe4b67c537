// manifold's USARSim-compatible simulator server (PROTOCOL.md Part 1): one TCP connection per
// robot, CR LF lines, NFO banner, INIT/DRIVE/SET/GETCONF/GETGEO/GETSTARTPOSES, and STA/SEN
// streams at each sensor's rate, all stamped with simulation time. The simulation advances in
// fixed physics steps driven by a steady timer; sim time = time_scale x wall time.
//
// Structure after Boost.Asio's cpp11/timeouts and Boost.Beast's websocket chat-multi examples:
// one io_context, a strand per connection with a bounded write queue, the simulation on its own
// strand, shutdown through Stop() or a signal_set. This header is Asio-free (pimpl).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/result.h"
#include "sim/server/host.h"

namespace manifold::sim::server {

struct ServerOptions {
  std::string bind_address = "127.0.0.1";
  std::uint16_t port = 3000;  // 0 = ephemeral; port() tells the one bound
  double time_scale = 1.0;    // sim seconds per wall second
  double physics_step_s = 0.01;
  // Steps run at most per timer tick when the server is late; beyond that it logs "behind".
  int max_catch_up_steps = 25;
  double duration_s = 0.0;  // stop after this much sim time; 0 = run until Stop() or a signal
  std::size_t max_queued_bytes = 1 << 20;  // per connection; a client beyond it is cut off
  int socket_send_buffer_bytes = 0;        // SO_SNDBUF of accepted sockets; 0 = system default
  bool handle_signals = false;             // stop on SIGINT / SIGTERM
  // When set, Run() hands it the truth at the end (e.g. sim::WriteTruthFiles) and returns its
  // status.
  std::function<Status(const Truth&)> write_truth;
  // Connections beyond this many are refused (accepted, logged and closed); 0 = no cap.
  int max_connections = 64;
  // A connection that has not spawned a robot this many wall seconds after connecting is
  // dropped (logged); 0 = never.
  double idle_timeout_s = 120.0;
  // One socket write per protocol line, as USARSim's SendLine does, instead of one per tick.
  bool write_per_line = false;
  // After a failed accept (e.g. no file descriptors left) the next one waits this long,
  // doubling up to max_accept_backoff_s, so the loop never spins.
  double accept_backoff_s = 0.01;
  double max_accept_backoff_s = 1.0;
};

class Server {
 public:
  // Takes ownership of the host (world + simulation). Nothing is bound yet.
  Server(std::unique_ptr<Host> host, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Binds and listens; an error names the address. Call once before Run().
  Status Listen();
  // The bound port (after Listen()).
  std::uint16_t port() const;
  // Serves until Stop(), a signal or the duration; then closes every connection and, when
  // write_truth is set, hands it the truth. Blocks the calling thread.
  Status Run();
  // Asks Run() to return; thread-safe, idempotent.
  void Stop();

  // Simulation time reached so far (thread-safe).
  double sim_time_s() const;
  // Number of connections currently open (thread-safe).
  std::size_t connection_count() const;

  // Test hook ("connection lost mid-mission"): closes the connection(s) whose robot was
  // spawned under `name` (INIT {Name name}). The robot leaves the simulation as on a normal
  // disconnect, before this returns, and the client reads end-of-stream. Returns how many
  // connections were closed: 0 for an unknown name or when Run() is not serving. Thread-safe;
  // blocks until the simulation's strand has done it (do not call it from a Host).
  std::size_t DisconnectRobot(const std::string& name);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manifold::sim::server
