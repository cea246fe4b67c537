// `manifold mission [--config FILE] [--server HOST:PORT] [--robots N] [--out DIR]
// [--duration S] [--web [HOST:]PORT|off] [--web-token T]`: a live mission against a
// USARSim-compatible server (station/mission.h), with the operator's page (station/mission_web.h).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "command.h"
#include "config/mission_config.h"
#include "mission_cli.h"
#include "station/mission.h"

namespace {

struct Args {
  std::string config;
  std::string server;
  int robots = 0;
  std::string out;
  double duration_s = -1.0;
  bool force = false;
  double startup_timeout_s = 0.0;
  std::string web;
  std::string web_token;
};

void Add(CLI::App& sub, Args& args) {
  sub.add_option("--config", args.config,
                 "mission file, e.g. config/missions/office-4.yaml (default: built-in "
                 "defaults, 2 robots at 127.0.0.1:3000)");
  sub.add_option("--server", args.server, "simulator HOST:PORT (overrides the mission file)");
  sub.add_option("--robots", args.robots,
                 "spawn N P2ATs at the server's first N start poses (overrides the file's "
                 "robot list)")
      ->check(CLI::Range(1, 32));
  sub.add_option("--out", args.out,
                 "output folder (default out/mission-<date>-<time>); an existing session.log "
                 "there is an error unless --force");
  sub.add_option("--duration", args.duration_s,
                 "simulation seconds (the server's Time) until the mission ends (default 300)")
      ->check(CLI::PositiveNumber);
  sub.add_flag("--force", args.force,
               "replace a previous run in DIR: its session.log, and the outputs manifold wrote "
               "there (map.pgm, map.yaml, map.png, graph.g2o, landmarks.csv, summary.yaml, "
               "trajectory.tum, trajectories/*.tum, report/'s files) are removed at the start; "
               "other files in DIR stay");
  sub.add_option("--startup-timeout", args.startup_timeout_s,
                 "give up when the server has not answered after this many wall seconds "
                 "(default 0: keep retrying until Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--web", args.web,
                 "the operator's page: [HOST:]PORT, or off (default: the mission file's web "
                 "section, else 127.0.0.1:8080 or the next free port; the URL is printed)");
  sub.add_option("--web-token", args.web_token,
                 "the operator's token, needed to act (default: generated and printed); a bind "
                 "other than loopback needs it to view, too");
  sub.footer(
      "Connects one TCP session per robot, asks for the start poses, spawns the robots and\n"
      "explores autonomously, one SLAM thread per robot on the shared graph. Writes DIR/map.png,\n"
      "map.pgm + map.yaml, trajectories/<robot>.tum, graph.g2o, landmarks.csv, summary.yaml\n"
      "(autosaved during the mission and at its end) and session.log (every line sent and\n"
      "received; `manifold replay DIR/session.log` reproduces the mission). SIGINT/SIGTERM stop\n"
      "the robots, write the outputs and exit 0; a second one exits at once (code 130) with\n"
      "session.log closed, every record whole, and the final outputs not written (replay the\n"
      "log for them). The page shows the map, the robots, victims, tags, frontiers and loop\n"
      "closures live; with the token the operator can pause, resume or send a robot to a point,\n"
      "drop a tag, export the outputs and end the mission (every action is recorded in\n"
      "session.log).");
}

int Run(const Args& args) {
  using namespace manifold;
  station::MissionOptions options;
  options.config = config::DefaultMissionConfig();
  if (!args.config.empty()) {
    auto c = config::LoadMissionConfig(args.config);
    if (!c) {
      spdlog::error("{}", c.error().Message());
      return app::kExitBadInput;
    }
    options.config = *c;
  }
  if (!args.server.empty()) {
    if (Status st = config::ParseHostPort(args.server, &options.config.host, &options.config.port);
        !st) {
      spdlog::error("--server: {}", st.error().Message());
      return app::kExitBadInput;
    }
  }
  if (args.robots > 0) {
    options.config.robots.clear();
    options.config.robot_count = args.robots;
  }
  if (args.duration_s > 0) options.config.duration_s = args.duration_s;
  if (Status st = app::ApplyWebFlags(args.web, args.web_token, &options.config.web); !st) {
    spdlog::error("{}", st.error().Message());
    return app::kExitBadInput;
  }
  options.out_dir = args.out.empty() ? app::DefaultMissionOutDir() : args.out;
  options.overwrite = args.force;
  options.startup_timeout_s = args.startup_timeout_s;
  options.stop = app::InstallStopSignals();
  app::AbortOnSecondStopSignal(&options);
  if (!args.config.empty()) options.metadata.push_back({"mission", args.config});
  std::printf("manifold mission: %zu robot(s) on %s:%u for %.0f s simulated; outputs in %s\n",
              options.config.robots.empty() ? static_cast<std::size_t>(options.config.robot_count)
                                            : options.config.robots.size(),
              options.config.host.c_str(), static_cast<unsigned>(options.config.port),
              options.config.duration_s, options.out_dir.c_str());
  std::fflush(stdout);
  auto web = app::StartOperatorView(options.config.web);
  if (!web) {
    spdlog::error("{}", web.error().Message());
    return app::kExitFailure;
  }
  options.web = web->get();
  auto result = station::RunMission(options);
  web->reset();
  if (!result) {
    spdlog::error("{}", result.error().Message());
    return app::kExitFailure;
  }
  app::PrintMissionSummary(*result, options.out_dir);
  return app::kExitOk;
}

const bool kRegistered = manifold::app::RegisterCommand(
    {"mission", "Run a live multi-robot mission against a simulator", manifold::app::WithArgs(Add, Run), 10});

}  // namespace
