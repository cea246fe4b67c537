// `manifold sim`: the USARSim-compatible simulator server (PROTOCOL.md Part 1) on a world file.
// Loads the world (and optional sim config), serves in the UDK or UT2004 dialect
// (usarsim/dialect.h; --dialect or the config's `dialect`) until --duration sim seconds or
// SIGINT / SIGTERM, then writes the truth files when --truth-out is given.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>

#include "command.h"
#include "io/atomic_file.h"
#include "config/sim_config.h"
#include "config/world_config.h"
#include "sim/server/host_impl.h"
#include "sim/server/server.h"
#include "sim/truth_files.h"

namespace {

using manifold::app::kExitBadInput;
using manifold::app::kExitFailure;
using manifold::app::kExitOk;
namespace server = manifold::sim::server;

struct Args {
  std::string world;
  std::string config;
  std::string bind = "127.0.0.1";
  int port = 3000;
  double time_scale = 1.0;
  std::uint64_t seed = 1;
  std::string truth_out;
  double duration_s = 0.0;
  std::string port_file;
  std::string dialect;  // empty: the config's (udk by default)
};


void Add(CLI::App& sub, Args& args) {
  sub.add_option("--world", args.world, "World file, e.g. maps/office/world.yaml")->required();
  sub.add_option("--port", args.port, "TCP port (0 = pick a free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  sub.add_option("--bind", args.bind, "Address to listen on")->capture_default_str();
  sub.add_option("--time-scale", args.time_scale, "Simulation seconds per wall second")
      ->capture_default_str();
  sub.add_option("--seed", args.seed, "Seed of the sensor noise")->capture_default_str();
  sub.add_option("--truth-out", args.truth_out,
                 "Write <robot>.tum and landmarks.csv (ground truth) here at the end");
  sub.add_option("--duration", args.duration_s,
                 "Stop after this many simulation seconds "
                 "(0 = until SIGINT/SIGTERM)")
      ->capture_default_str();
  sub.add_option("--config", args.config, "Simulator options, e.g. config/sim.yaml");
  sub.add_option("--port-file", args.port_file, "Write the bound port number to this file");
  sub.add_option("--dialect", args.dialect,
                 "Wire dialect: udk (USARSim for UDK, the default) or ut2004 (USARSim 3.x); "
                 "overrides the config's sim.dialect")
      ->check(CLI::IsMember({"udk", "ut2004"}, CLI::ignore_case));
}

int Fail(int code, const std::string& message) {
  std::fprintf(stderr, "manifold sim: %s\n", message.c_str());
  return code;
}

int Run(const Args& args) {
  if (!(args.time_scale > 0.0) || !std::isfinite(args.time_scale)) {
    return Fail(kExitBadInput, "--time-scale must be a positive number");
  }
  if (!(args.duration_s >= 0.0) || !std::isfinite(args.duration_s)) {
    return Fail(kExitBadInput, "--duration must be >= 0");
  }
  manifold::sim::SimOptions sim_options;
  if (!args.config.empty()) {
    auto loaded = manifold::config::LoadSimConfig(args.config);
    if (!loaded.ok()) return Fail(kExitBadInput, loaded.error().Message());
    sim_options = *loaded;
  }
  auto world = manifold::config::LoadWorld(args.world, &sim_options);
  if (!world.ok()) return Fail(kExitBadInput, world.error().Message());
  if (!args.dialect.empty()) {  // udk or ut2004 in any case (checked by the option)
    sim_options.dialect = args.dialect;
    for (char& c : sim_options.dialect)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  const std::string world_name = world->name;
  const std::string example_tag =
      world->start_poses.empty() ? std::string("Start1") : world->start_poses.front().tag;

  server::ServerOptions options;
  options.bind_address = args.bind;
  options.port = static_cast<std::uint16_t>(args.port);
  options.time_scale = args.time_scale;
  options.physics_step_s = sim_options.physics_step_s;
  options.duration_s = args.duration_s;
  options.handle_signals = true;
  if (!args.truth_out.empty()) {
    options.write_truth = [dir = args.truth_out](const manifold::sim::Truth& truth) {
      return manifold::sim::WriteTruthFiles(dir, truth);
    };
  }
  options.max_connections = sim_options.server.max_connections;
  options.idle_timeout_s = sim_options.server.idle_timeout_s;
  options.write_per_line = sim_options.server.write_per_line;
  server::HostOptions host_options;
  host_options.time_limit_min = static_cast<std::int64_t>(std::ceil(args.duration_s / 60.0));
  // A restarted world's released tags must not take an earlier run's ids (issue 13): each
  // run gets its own block of ids, picked by the wall clock.
  host_options.run_index = static_cast<std::int64_t>(std::time(nullptr) % 100000);
  auto host =
      std::make_unique<server::SimHost>(std::move(*world), sim_options, args.seed, host_options);
  spdlog::info("sim: {} dialect; released RFID tags get ids from {}", sim_options.dialect,
               host->first_released_id());
  server::Server sim_server(std::move(host), options);
  if (const auto listening = sim_server.Listen(); !listening.ok()) {
    return Fail(kExitFailure, listening.error().Message());
  }
  std::printf(
      "manifold sim: serving world '%s' on %s:%u (time-scale %g, %s dialect) — connect with a "
      "USARSim client, e.g. INIT {ClassName USARBot.P2AT} {Name R1} {Start %s}\n",
      world_name.c_str(), args.bind.c_str(), static_cast<unsigned>(sim_server.port()),
      args.time_scale, sim_options.dialect.c_str(), example_tag.c_str());
  std::fflush(stdout);
  if (!args.port_file.empty()) {
    const auto written =
        manifold::io::WriteFileAtomically(args.port_file, std::to_string(sim_server.port()) + "\n");
    if (!written.ok()) return Fail(kExitFailure, written.error().Message());
  }
  if (const auto ran = sim_server.Run(); !ran.ok())
    return Fail(kExitFailure, ran.error().Message());
  if (!args.truth_out.empty()) spdlog::info("sim: truth written to {}", args.truth_out);
  return kExitOk;
}

const bool kRegistered =
    manifold::app::RegisterCommand({"sim", "Serve a world as a USARSim-compatible simulator",
                                    manifold::app::WithArgs(Add, Run), 30});

}  // namespace
