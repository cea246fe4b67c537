// SimHost: the Host of `manifold sim` over the simulator core (sim/simulation.h) and the
// USARSim codec (usarsim/messages.h). One session per client; a session owns at most one
// robot (PROTOCOL.md Part 1, "Session"). World -> wire conversion goes through usarsim/frames.h
// only. Records the truth (pose at every scan, landmarks) for --truth-out.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "sim/server/host.h"
#include "sim/server/rate_limited_log.h"
#include "sim/truth.h"
#include "sim/server/wire_encoding.h"
#include "sim/simulation.h"
#include "usarsim/messages.h"

namespace manifold::sim::server {

struct HostOptions {
  std::int64_t time_limit_min = 0;      // NFO {TimeLimit}
  std::string laser_name = "Scanner1";  // SEN/CONF/GEO RangeScanner {Name}
  std::string robot_model = "P2AT";     // CONF/GEO Robot {Name}
  usarsim::EncodeOptions encode;
};

class SimHost final : public Host {
 public:
  SimHost(World world, SimOptions options, std::uint64_t seed, HostOptions host_options = {});

  std::string Connect(ClientId client) override;
  void HandleLine(ClientId client, std::string_view line, std::string* reply) override;
  void Disconnect(ClientId client) override;
  std::vector<ClientId> ClientsOfRobot(const std::string& name) const override;
  void Step(double dt_s, std::vector<ClientOutput>* outputs) override;
  double time_s() const override { return sim_.time_s(); }
  std::string world_name() const override { return sim_.world().name; }
  std::size_t robot_count() const override { return sim_.robot_count(); }
  Truth truth() const override;

  const Simulation& simulation() const { return sim_; }
  // The robot a client owns, if any.
  std::optional<RobotHandle> RobotOf(ClientId client) const;

 private:
  struct Session {
    ClientId client = 0;
    std::string label;  // "client 3" or the robot's name, for logs
    std::optional<RobotHandle> robot;
    std::string robot_name;
    RateLimitedLog log;
  };
  Session& SessionOf(ClientId client);
  void Dispatch(Session& s, const usarsim::Message& m, std::string* reply);
  void OnInit(Session& s, const usarsim::Init& init);
  void OnDrive(Session& s, const usarsim::Drive& drive);
  void OnSet(Session& s, const usarsim::Set& set, std::string* reply);
  void OnGetConf(const usarsim::GetConf& get, std::string* reply) const;
  void OnGetGeo(const usarsim::GetGeo& get, std::string* reply) const;
  std::string StartPosesLine() const;
  void EncodeEvent(const SensorEvent& event, std::string* out);

  Simulation sim_;
  HostOptions options_;
  std::unordered_map<ClientId, Session> sessions_;
  std::unordered_map<std::uint32_t, ClientId> owners_;    // robot handle -> client
  std::unordered_map<std::uint32_t, std::string> names_;  // robot handle -> name
  TruthRecorder truth_;
  std::vector<SensorEvent> events_;  // reused by Step()
};

}  // namespace manifold::sim::server
