// SimHost: the Host of `manifold sim` over the simulator core (sim/simulation.h) and the
// USARSim codec (usarsim/messages.h), in the dialect of SimOptions::dialect (usarsim/dialect.h;
// what each dialect does and where manifold departs: src/usarsim/PROTOCOL-NOTES.md). One
// session per client; a session owns at most one robot (PROTOCOL.md Part 1, "Session").
// World -> wire conversion goes through usarsim/frames.h only. Records the truth (pose at every
// scan, landmarks) for --truth-out.
//
// As both real servers do, a robot's commands (DRIVE, SET, GETCONF, GETGEO) are served only
// while it lives (spawned, battery not empty); before INIT they get no reply. UDK reads DRIVE
// {Normalized} and {Light} as true only when written "true", and Normalized stays until a later
// DRIVE changes it; UT2004 takes any case and resets Normalized when it is absent.
#pragma once

#include <cstdint>
#include <optional>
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

// Released tag ids of run r start at first_id + r * kTagIdsPerRun (ReleaserOptions::per_run_ids).
inline constexpr std::int64_t kTagIdsPerRun = 10000;

struct HostOptions {
  std::int64_t time_limit_min = 0;  // NFO {TimeLimit}
  // Which run this is (e.g. wall seconds mod 100000, picked by the caller): released tags get
  // ids from first_id + run_index * kTagIdsPerRun when the options ask for per-run ids.
  std::int64_t run_index = 0;
};

class SimHost final : public Host {
 public:
  SimHost(World world, SimOptions options, std::uint64_t seed, HostOptions host_options = {});

  std::string Connect(ClientId client) override;
  void HandleLine(ClientId client, std::string_view line, std::string* reply) override;
  void Disconnect(ClientId client) override;
  // Spawned, or waiting out SimOptions::server.spawn_delay_s after its INIT.
  bool Spawned(ClientId client) const override;
  std::vector<ClientId> ClientsOfRobot(const std::string& name) const override;
  void Step(double dt_s, std::vector<ClientOutput>* outputs) override;
  double time_s() const override { return sim_.time_s(); }
  std::string world_name() const override { return sim_.world().name; }
  std::size_t robot_count() const override { return sim_.robot_count(); }
  Truth truth() const override;

  const Simulation& simulation() const { return sim_; }
  // The robot a client owns, if any.
  std::optional<RobotHandle> RobotOf(ClientId client) const;
  // The first id a released tag gets in this run.
  std::int64_t first_released_id() const { return first_released_id_; }

 private:
  struct PendingSpawn {  // an INIT waiting for spawn_delay_s
    std::string name;
    geometry::SE2 world_T_robot;
    std::string robot_class;
    double due_s = 0.0;
  };
  struct Session {
    ClientId client = 0;
    std::optional<PendingSpawn> pending;
    std::string label;  // "client 3" or the robot's name, for logs
    std::optional<RobotHandle> robot;
    std::string robot_name;
    WireContext wire;         // robot class and headlights, for its lines
    bool normalized = false;  // DRIVE {Normalized}, sticky in UDK
    RateLimitedLog log;
  };
  struct Received {
    usarsim::ParsedLine line;  // for the raw text of DRIVE's flags
    usarsim::Message message;
  };
  Session& SessionOf(ClientId client);
  bool Alive(const Session& s) const;
  void Dispatch(Session& s, const Received& r, std::string* reply);
  void OnInit(Session& s, const usarsim::Init& init);
  void SpawnNow(Session& s, const PendingSpawn& spawn);
  void SpawnDue();
  void OnDrive(Session& s, const usarsim::ParsedLine& line, const usarsim::Drive& drive);
  void OnSet(Session& s, const usarsim::Set& set, std::string* reply);
  void OnRelease(Session& s, const usarsim::Set& set, std::string* reply);
  std::string StartPosesLine() const;
  std::string Res(const std::string& type, const std::string& name, bool ok) const;

  Simulation sim_;
  HostOptions options_;
  std::int64_t first_released_id_ = 0;
  std::unordered_map<ClientId, Session> sessions_;
  std::unordered_map<std::uint32_t, ClientId> owners_;    // robot handle -> client
  std::unordered_map<std::uint32_t, std::string> names_;  // robot handle -> name
  TruthRecorder truth_;
  std::vector<SensorEvent> events_;  // reused by Step()
};

}  // namespace manifold::sim::server
