// `manifold replay LOG --out DIR [--config FILE] [--web [HOST:]PORT] [--speed X]`: the SLAM on
// a recorded log, offline, or paced and shown in the operator's page (station/replay_view.h).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "command.h"
#include "config/mission_config.h"
#include "config/slam_config.h"
#include "mission_cli.h"
#include "progress.h"
#include "station/operator_actions.h"
#include "station/previous_outputs.h"
#include "station/replay.h"
#include "station/scan_source.h"

namespace {

struct Args {
  std::string log;
  std::string out;
  std::string config;
  std::string motion_prior;
  std::string web;
  std::string web_token;
  double speed = -1.0;  // < 0: 1 with --web, else 0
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
                 "config/slam.yaml, one default for dense logs and sparse keyframe logs alike: "
                 "the log is measured first and the replay says what it chose)");
  sub.add_option("--motion-prior", args.motion_prior,
                 "override slam.motion_prior (default auto: a CARMEN log is measured first and\n"
                 "gets odometry when it has real odometry, else constant_velocity, the last\n"
                 "scan-matched displacement; none: the paper's way; odometry: the log's odometry)")
      ->check(CLI::IsMember({"auto", "none", "constant_velocity", "odometry"}));
  sub.add_option("--web", args.web,
                 "show the replay in the operator's page at [HOST:]PORT, as a live mission "
                 "(default: no page)");
  sub.add_option("--web-token", args.web_token,
                 "the page's token (default: generated); a bind other than loopback needs it");
  sub.add_option("--speed", args.speed,
                 "play at X times the log's own time (its scans' stamps); 0: as fast as "
                 "possible (default: 1 with --web, else 0)")
      ->check(CLI::NonNegativeNumber);
  sub.add_flag("--report", args.report,
               "also the judges' report in DIR/report/ (as `manifold export LOG --out DIR/report`)");
  sub.footer(
      "Writes DIR/trajectory.tum (or trajectories/<robot>.tum for several robots), graph.g2o,\n"
      "map.pgm + map.yaml (map_server), map.png and summary.yaml. Loops are closed before\n"
      "the outputs (loop_closure in the config; enabled: false turns it off), and also\n"
      "while replaying, every 25 new nodes of a CARMEN log (loop_closure.online_every_nodes;\n"
      "a session log as its mission did: live missions close only at the end unless their\n"
      "config says a period). Corrupt log lines are\n"
      "reported with their line number and skipped. A previous run's outputs in DIR are\n"
      "replaced, all of them: map.pgm, map.yaml, map.png, graph.g2o, landmarks.csv,\n"
      "summary.yaml, trajectory.tum, trajectories/*.tum and report/'s files are removed before\n"
      "the new ones are written (after the SLAM work); other files, session.log included, stay.");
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
    options.config.motion_prior_auto = args.motion_prior == "auto";
    if (!options.config.motion_prior_auto) {
      options.config.slam.motion_prior = *config::ParseMotionPrior(args.motion_prior);  // checked
    }
  }
  config::WebConfig web;
  web.enabled = false;
  if (Status st = app::ApplyWebFlags(args.web, args.web_token, &web); !st) {
    spdlog::error("{}", st.error().Message());
    return app::kExitBadInput;
  }
  options.speed = args.speed >= 0 ? args.speed : (web.enabled ? 1.0 : 0.0);
  auto view = app::StartOperatorView(web);
  if (!view) {
    spdlog::error("{}", view.error().Message());
    return app::kExitFailure;
  }
  options.web = view->get();
  options.write_report = args.report;
  app::ProgressBar bar("replay");
  options.progress = [&bar](double f) { bar.Update(f); };
  auto result = station::Replay(args.log, args.out, options);
  bar.Finish();
  view->reset();
  if (!result) {
    spdlog::error("{}", result.error().Message());
    return app::kExitBadInput;
  }
  const auto& s = *result;
  if (!s.input.empty()) std::printf("input: %s; motion prior %s\n", s.input.c_str(), s.motion_prior.c_str());
  if (const std::string line = station::ClearedOutputsLine(args.out, s.previous_outputs_removed);
      !line.empty()) {
    spdlog::info("{}", line);
  }
  for (const auto& n : s.report_notes) spdlog::info("report: {}", n);
  for (const auto& w : s.warnings) spdlog::warn("{}: {}", args.log, w);
  if (s.lines_skipped > s.warnings.size()) {
    spdlog::warn("{} more lines skipped", s.lines_skipped - s.warnings.size());
  }
  char pace[96] = "no real-time factor (time stamps unusable)";
  if (s.times_usable) {
    std::snprintf(pace, sizeof pace, "%.1fx real time", s.real_time_factor);
  }
  std::printf(
      "replayed %zu scans (%.1f s of data) in %.3f s (SLAM %.3f s): %s\n"
      "graph: %zu nodes, %zu links, %zu components; %zu relocalizations, %zu failed matches, "
      "%zu lost, %zu correlative fallbacks, %zu old-node searches; %zu lines skipped; "
      "%zu loop-closure links (landmarks), %zu (nearby nodes)\n"
      "outputs in %s\n",
      s.scans, s.data_duration_s, s.wall_time_s, s.slam_time_s, pace, s.nodes,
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
  if (station::IsSessionLog(args.log)) {
    // The operator's actions are in the log as comments (their effects as sent lines).
    if (auto actions = station::ReadSessionActions(args.log); actions && !actions->empty()) {
      std::printf("the session log records %zu operator action(s), the first: %s at %.1f s\n",
                  actions->size(), web::FormatAction(actions->front().action).c_str(),
                  actions->front().time_s);
    }
  }
  return app::kExitOk;
}

const bool kRegistered = manifold::app::RegisterCommand(
    {"replay", "Run the SLAM offline on a CARMEN log or a session log", manifold::app::WithArgs(Add, Run), 20});

}  // namespace
