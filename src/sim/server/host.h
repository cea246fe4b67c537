// The protocol side of the simulator server, free of sockets and threads (STYLE.md practice 8):
// a Host owns the simulation and one session per client. It turns a received line into
// simulation commands and reply lines, and a simulation step into the STA/SEN lines of each
// client's robot, converting world -> wire frame with the codec's one conversion function.
// The Asio server only moves these strings; tests and benchmarks drive a Host directly.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "sim/truth.h"

namespace manifold::sim::server {

using ClientId = std::uint64_t;

// Lines produced for one client by one call, CR LF terminated, concatenated.
struct ClientOutput {
  ClientId client = 0;
  std::string bytes;
};

class Host {
 public:
  virtual ~Host() = default;

  // The NFO banner sent on connect (CR LF terminated).
  virtual std::string Connect(ClientId client) = 0;
  // Handles one received line; appends reply lines to `reply`. Malformed and unknown lines are
  // logged (rate-limited) and ignored.
  virtual void HandleLine(ClientId client, std::string_view line, std::string* reply) = 0;
  // The client is gone: its robot is removed.
  virtual void Disconnect(ClientId client) = 0;
  // True once the client's INIT spawned a robot (and until that robot is removed).
  virtual bool Spawned(ClientId client) const = 0;
  // The clients whose robot was spawned under `name` (INIT {Name name}); empty when none.
  virtual std::vector<ClientId> ClientsOfRobot(const std::string& name) const = 0;
  // Advances the simulation by dt_s; appends each client's new lines to `outputs`.
  virtual void Step(double dt_s, std::vector<ClientOutput>* outputs) = 0;
  virtual double time_s() const = 0;
  virtual std::string world_name() const = 0;
  virtual std::size_t robot_count() const = 0;
  // The truth so far: every robot's pose at each of its laser scans, the tags and victims.
  virtual Truth truth() const = 0;
};

}  // namespace manifold::sim::server
