// `manifold replay LOG --out DIR [--config FILE]`: the SLAM on a recorded log, offline.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "command.h"
#include "config/mission_config.h"
#include "config/slam_config.h"
#include "progress.h"
#include "station/replay.h"
#include "station/scan_source.h"

namespace {

struct Args {
  std::string log;
  std::string out;
  std::string config;
  std::string motion_prior;
  bool report = false;
};

void Add(CLI::App& sub, Args& args) {
  sub.add_option("LOG", args.log,
                 "CARMEN log (FLASER/ROBOTLASER1/ODOM, plain or .gz) or manifold session.log")
      ->required();
  sub.add_option("--out", args.out, "output folder (created if missing)")->required();
  sub.add_option("--config", args.config,
                 "SLAM configuration YAML (default: for a session log the live missions' settings, "
                 "as in config/missions/slam-live.yaml; else the built-in defaults, as in "
                 "config/slam.yaml; config/slam-keyframes.yaml for logs of sparse keyframes, "
                 "such as the GMapping-corrected Intel and ACES logs)");
  sub.add_option("--motion-prior", args.motion_prior,
                 "override slam.motion_prior (default constant_velocity: the last scan-matched\n"
                 "displacement; none: the paper's way; odometry: the log's odometry)")
      ->check(CLI::IsMember({"none", "constant_velocity", "odometry"}));
  sub.add_flag("--report", args.report,
               "also the judges' report in DIR/report/ (as `manifold export LOG --out DIR/report`)");
  sub.footer(
      "Writes DIR/trajectory.tum (or trajectories/<robot>.tum for several robots), graph.g2o,\n"
      "map.pgm + map.yaml (map_server), map.png and summary.yaml. Loops are closed before\n"
      "the outputs (loop_closure in the config; enabled: false turns it off), and also\n"
      "while replaying when loop_closure.online_every_nodes > 0. Corrupt log lines are\n"
      "reported with their line number and skipped.");
}

int Run(const Args& args) {
  using namespace manifold;
  station::ReplayOptions options;
  if (!args.config.empty()) {
    auto c = config::LoadSlamConfig(args.config);
    if (!c) {
      spdlog::error("{}", c.error().Message());
      return app::kExitBadInput;
    }
    options.config = *c;
  } else if (station::IsSessionLog(args.log)) {
    options.config = config::DefaultMissionSlamConfig();  // reproduce the live mission
  }
  if (!args.motion_prior.empty()) {
    options.config.slam.motion_prior = *config::ParseMotionPrior(args.motion_prior);  // CLI-checked
  }
  options.write_report = args.report;
  app::ProgressBar bar("replay");
  options.progress = [&bar](double f) { bar.Update(f); };
  auto result = station::Replay(args.log, args.out, options);
  bar.Finish();
  if (!result) {
    spdlog::error("{}", result.error().Message());
    return app::kExitBadInput;
  }
  const auto& s = *result;
  for (const auto& n : s.report_notes) spdlog::info("report: {}", n);
  for (const auto& w : s.warnings) spdlog::warn("{}: {}", args.log, w);
  if (s.lines_skipped > s.warnings.size()) {
    spdlog::warn("{} more lines skipped", s.lines_skipped - s.warnings.size());
  }
  std::printf(
      "replayed %zu scans (%.1f s of data) in %.3f s (SLAM %.3f s): %.1fx real time\n"
      "graph: %zu nodes, %zu links, %zu components; %zu relocalizations, %zu failed matches, "
      "%zu lost, %zu correlative fallbacks, %zu old-node searches; %zu lines skipped; "
      "%zu loop-closure links (landmarks), %zu (nearby nodes)\n"
      "outputs in %s\n",
      s.scans, s.data_duration_s, s.wall_time_s, s.slam_time_s, s.real_time_factor, s.nodes,
      s.links, s.components, s.slam.relocalizations, s.slam.failures, s.slam.lost,
      s.slam.fallbacks, s.slam.reloc_searches, s.lines_skipped, s.loop_links, s.proximity_links,
      args.out.c_str());
  std::printf("%s\n", manifold::station::HealthLine(s.health).c_str());
  for (const auto& w : s.health.warnings) std::printf("%s\n", w.c_str());
  if (s.map_coarsened_to_m) {
    std::printf("note: the map is written at %.2f m per pixel, not %.2f: finer it would be over "
                "%.0f Mpx (map.max_megapixels)\n",
                *s.map_coarsened_to_m, options.config.map.resolution_m,
                options.config.map_max_megapixels);
  }
  if (s.online_closings > 0) {
    std::printf("online loop closing: %zu passes added %zu links\n", s.online_closings,
                s.online_closure_links);
  }
  return app::kExitOk;
}

const bool kRegistered = manifold::app::RegisterCommand(
    {"replay", "Run the SLAM offline on a CARMEN log or a session log", manifold::app::WithArgs(Add, Run), 20});

}  // namespace
