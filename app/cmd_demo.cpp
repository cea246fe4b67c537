// `manifold demo [--robots N] [--duration S] [--out DIR]`: the main job in one command. Starts
// the simulator in this process on a free loopback port with the default world, runs a team
// mission against it (station/mission.h) at a time-scale that makes 300 simulated seconds take
// about a minute, then scores the map and the trajectories against the simulator's truth.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "command.h"
#include "common/text.h"
#include "io/atomic_file.h"
#include "io/flat_yaml.h"
#include "config/mission_config.h"
#include "config/world_config.h"
#include "mission_cli.h"
#include "sim/server/host_impl.h"
#include "sim/server/server.h"
#include "sim/truth_files.h"
#include "station/mission.h"
#include "evaluation/cleared_truth.h"
#include "evaluation/landmark_score.h"
#include "evaluation/scoring.h"

namespace {

struct Args {
  int robots = 4;
  double duration_s = 300.0;
  std::string out = "out/demo";
  std::string world = "maps/office/world.yaml";
  double time_scale = 5.0;
  std::uint64_t seed = 1;
  std::string web;
  std::string web_token;
};

void Add(CLI::App& sub, Args& args) {
  sub.add_option("--robots", args.robots, "team size")->check(CLI::Range(1, 8))->capture_default_str();
  sub.add_option("--duration", args.duration_s, "simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--out", args.out, "output folder (its previous outputs are replaced)")
      ->capture_default_str();
  sub.add_option("--world", args.world, "world file")->capture_default_str();
  sub.add_option("--time-scale", args.time_scale, "simulated seconds per wall second")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub.add_option("--seed", args.seed, "seed of the simulator's sensor noise")->capture_default_str();
  sub.add_option("--web", args.web,
                 "the operator's page: [HOST:]PORT, or off (default 127.0.0.1:8080, else the next "
                 "free port; the URL is printed)");
  sub.add_option("--web-token", args.web_token, "the operator's token (default: generated)");
  sub.footer(
      "Writes the mission's outputs to DIR (map.png, map.pgm + map.yaml, trajectories/,\n"
      "graph.g2o, landmarks.csv, summary.yaml, session.log), the judges' report to DIR/report/\n"
      "(GeoTIFF maps, jury layer, annotated map, victims.txt, ...: `manifold export --help`),\n"
      "the simulator's truth to DIR/truth/ and the score (map, trajectories, victims, tags,\n"
      "cleared layer) to DIR/score.yaml. Ctrl-C ends the mission early (outputs are still\n"
      "written and scored).");
}

// The judges' report (DIR/report/) against the simulator's truth: victims and tags
// (evaluation/landmark_score.h), the victims that were in the sensor's view and the cleared
// layer (evaluation/cleared_truth.h); lines to print and score.yaml's lines.
struct ReportScore {
  std::string text, yaml;
};

// The cleared layer and the victims in view, when the simulator's victim sensor ran (a world
// without one, e.g. office-udk, has no victim-sensor truth: those lines say so).
struct ClearedPart {
  std::string text;
  std::vector<std::pair<std::string, std::string>> yaml;
  std::optional<std::vector<std::int64_t>> victims_in_view;
};

ClearedPart ScoreCleared(const std::string& out, const std::string& world,
                         const std::string& truth_dir) {
  using namespace manifold;
  auto truth = evaluation::LoadClearedTruth(world, truth_dir);
  if (!truth) return {"cleared layer: not scored (" + truth.error().Message() + ")\n", {}, {}};
  auto cleared = evaluation::ScoreJuryLayer(out + "/report/jury.tif", *truth);
  if (!cleared) return {"cleared layer: not scored (" + cleared.error().Message() + ")\n", {}, {}};
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "cleared layer: %.1f m² marked, %.1f%% of it truly in the victim sensor's view "
                "(%.1f%% of the area truly in view marked)\n",
                cleared->estimate_m2, 100.0 * cleared->precision, 100.0 * cleared->recall);
  return {buf,
          {{"cleared_m2", FixedDecimals(cleared->estimate_m2, 1)},
           {"cleared_precision", FixedDecimals(cleared->precision, 4)},
           {"cleared_recall", FixedDecimals(cleared->recall, 4)}},
          truth->victims_in_view};
}

manifold::Result<ReportScore> ScoreReport(const std::string& out, const std::string& world,
                                          const std::string& truth_dir) {
  using namespace manifold;
  auto lm = evaluation::ScoreLandmarkFiles(out + "/report", truth_dir + "/landmarks.csv");
  if (!lm) return lm.error();
  const ClearedPart cleared = ScoreCleared(out, world, truth_dir);
  const auto& v = lm->victims;
  std::string in_view_text = "(no victim-sensor truth)";
  std::vector<std::pair<std::string, std::string>> rows = {
      {"victims_truth", std::to_string(v.truth)}};
  if (cleared.victims_in_view) {
    const auto& ids = *cleared.victims_in_view;
    std::size_t close = 0;  // victims in view reported within 0.5 m
    for (const auto& p : v.pairs) {
      const bool in_view = std::binary_search(ids.begin(), ids.end(), p.truth.id);
      if (in_view && p.error_m <= 0.5) ++close;
    }
    in_view_text = std::to_string(ids.size()) + " of " + std::to_string(v.truth) +
                   " true victims were in the victim sensor's view; " + std::to_string(close) +
                   " of them reported within 0.5 m;";
    rows.push_back({"victims_in_view", std::to_string(ids.size())});
    rows.push_back({"victims_in_view_within_0_5m", std::to_string(close)});
  }
  // An error over no pairs is no figure: "none" on the screen, null in score.yaml (not 0).
  using Kind = evaluation::KindScore;
  const auto shown = [](const Kind& k, double m) {
    return k.pairs.empty() ? std::string("none") : FixedDecimals(m, 3) + " m";
  };
  const auto yaml = [](const Kind& k, double m) {
    return k.pairs.empty() ? std::string("null") : FixedDecimals(m, 4);
  };
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "report: %s/report/ (victims.txt, jury.tif, annotated.png, ...)\n"
                "victims vs truth: %s %zu reported, %zu false; RMS %s, max %s\n"
                "RFID tags vs truth: %zu reported, %zu found, %zu false; RMS %s\n",
                out.c_str(), in_view_text.c_str(), v.estimates, v.false_reports,
                shown(v, v.rms_m).c_str(), shown(v, v.max_m).c_str(), lm->tags.estimates,
                lm->tags.found, lm->tags.false_reports, shown(lm->tags, lm->tags.rms_m).c_str());
  rows.insert(rows.end(), {{"victims_reported", std::to_string(v.estimates)},
                           {"victims_false", std::to_string(v.false_reports)},
                           {"victims_rms_m", yaml(v, v.rms_m)},
                           {"victims_max_m", yaml(v, v.max_m)},
                           {"tags_reported", std::to_string(lm->tags.estimates)},
                           {"tags_found", std::to_string(lm->tags.found)},
                           {"tags_false", std::to_string(lm->tags.false_reports)},
                           {"tags_rms_m", yaml(lm->tags, lm->tags.rms_m)}});
  rows.insert(rows.end(), cleared.yaml.begin(), cleared.yaml.end());
  return ReportScore{buf + cleared.text, io::FormatFlatYaml(rows)};
}

// Removes what an earlier demo left in `dir` (only the files a demo writes).
void ClearOutputs(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* f : {"session.log", "map.png", "map.pgm", "map.yaml", "graph.g2o",
                        "landmarks.csv", "summary.yaml", "score.yaml"}) {
    fs::remove(fs::path(dir) / f, ec);
  }
  fs::remove_all(fs::path(dir) / "trajectories", ec);
  fs::remove_all(fs::path(dir) / "report", ec);
  fs::remove_all(fs::path(dir) / "truth", ec);
}

int Run(const Args& args) {
  using namespace manifold;
  namespace server = sim::server;
  sim::SimOptions sim_options;
  auto world = config::LoadWorld(args.world, &sim_options);
  if (!world) {
    spdlog::error("{} (run the demo from the manifold checkout, or pass --world)",
                  world.error().Message());
    return app::kExitBadInput;
  }
  if (static_cast<std::size_t>(args.robots) > world->start_poses.size()) {
    spdlog::error("{} has {} start poses; --robots {} is too many", args.world,
                  world->start_poses.size(), args.robots);
    return app::kExitBadInput;
  }
  config::WebConfig web_config = config::DefaultMissionConfig().web;
  if (Status st = app::ApplyWebFlags(args.web, args.web_token, &web_config); !st) {
    spdlog::error("{}", st.error().Message());
    return app::kExitBadInput;
  }
  const std::string world_name = world->name;
  ClearOutputs(args.out);
  const std::string truth_dir = args.out + "/truth";

  server::ServerOptions so;
  so.bind_address = "127.0.0.1";
  so.port = 0;
  so.time_scale = args.time_scale;
  so.physics_step_s = sim_options.physics_step_s;
  so.write_truth = [truth_dir](const sim::Truth& truth) {
    return sim::WriteTruthFiles(truth_dir, truth);
  };
  server::Server sim_server(std::make_unique<server::SimHost>(std::move(*world), sim_options,
                                                              args.seed),
                            so);
  if (Status st = sim_server.Listen(); !st) {
    spdlog::error("{}", st.error().Message());
    return app::kExitFailure;
  }
  Status served = OkStatus();
  std::thread sim_thread([&] { served = sim_server.Run(); });

  station::MissionOptions options;
  options.config = config::DefaultMissionConfig();
  options.config.host = "127.0.0.1";
  options.config.port = sim_server.port();
  options.config.robots.clear();
  options.config.robot_count = args.robots;
  options.config.duration_s = args.duration_s;
  options.out_dir = args.out;
  options.overwrite = true;
  options.startup_timeout_s = 30.0;
  options.stop = app::InstallStopSignals();
  app::AbortOnSecondStopSignal(&options);
  options.metadata.push_back({"world", args.world});
  options.mission_name = world_name + ", " + std::to_string(args.robots) + " robots, seed " +
                         std::to_string(args.seed);
  std::printf("manifold demo: simulator on 127.0.0.1:%u (world %s, time-scale %g); %d robots "
              "explore for %.0f simulated seconds (about %.0f s)\n",
              static_cast<unsigned>(sim_server.port()), args.world.c_str(), args.time_scale,
              args.robots, args.duration_s, args.duration_s / args.time_scale);
  std::fflush(stdout);
  options.config.web = web_config;
  auto web = app::StartOperatorView(options.config.web);
  if (!web) {
    spdlog::error("{}", web.error().Message());
    sim_server.Stop();
    sim_thread.join();
    return app::kExitFailure;
  }
  options.web = web->get();
  auto result = station::RunMission(options);
  web->reset();
  sim_server.Stop();
  sim_thread.join();
  if (!result) {
    spdlog::error("{}", result.error().Message());
    return app::kExitFailure;
  }
  if (!served) spdlog::warn("simulator: {}", served.error().Message());
  app::PrintMissionSummary(*result, args.out);

  auto score = evaluation::ScoreMission(args.out, args.world, truth_dir);
  if (!score) {
    spdlog::error("scoring: {}", score.error().Message());
    return app::kExitFailure;
  }
  io::YamlFields per_robot_rmse;
  std::string per_robot;
  for (const auto& r : score->robots) {
    if (!r.has_truth) continue;
    per_robot_rmse.push_back({r.name, FixedDecimals(r.agreement.ate_rmse_m, 4)});
    per_robot += (per_robot.empty() ? "" : ", ") + r.name + " " +
                 FixedDecimals(r.agreement.ate_rmse_m, 3) + " m";
  }
  auto report = ScoreReport(args.out, args.world, truth_dir);
  if (!report) {
    spdlog::error("scoring the report: {}", report.error().Message());
    return app::kExitFailure;
  }
  const std::string yaml =
      io::FormatFlatYaml({{"world", "\"" + args.world + "\""},
                          {"seed", std::to_string(args.seed)},
                          {"coverage", FixedDecimals(score->map.coverage, 4)},
                          {"precision", FixedDecimals(score->map.precision, 4)},
                          {"wall_recall", FixedDecimals(score->map.wall_recall, 4)},
                          {"wall_tolerance_m", "0.10"},
                          {"worst_trajectory_rmse_m", FixedDecimals(score->worst_rmse_m, 4)}}) +
      report->yaml + io::FormatFlatYaml({{"trajectory_rmse_m", ""}}) +
      io::FormatFlatYaml(per_robot_rmse, 2);
  if (Status st = io::WriteFileAtomically(args.out + "/score.yaml", yaml); !st) {
    spdlog::warn("{}", st.error().Message());
  }
  std::printf("trajectories vs truth (RMSE): %s; worst %.3f m\n", per_robot.c_str(),
              score->worst_rmse_m);
  std::printf("map: %s/map.png (map_server: %s/map.yaml)\n", args.out.c_str(), args.out.c_str());
  std::printf("map quality vs the simulator's truth: coverage %.1f%% of the reachable free space, "
              "precision %.1f%% of occupied cells within 0.10 m of a true wall, wall recall "
              "%.1f%%\n",
              100.0 * score->map.coverage, 100.0 * score->map.precision,
              100.0 * score->map.wall_recall);
  std::printf("%s", report->text.c_str());
  return app::kExitOk;
}

const bool kRegistered = manifold::app::RegisterCommand(
    {"demo", "Simulator + 4-robot mission + scoring, in one command", manifold::app::WithArgs(Add, Run), 5});

}  // namespace

