// `manifold export SOURCE --out DIR`: the judges' report bundle (station/report_export.h) of a
// mission's output folder or of a session log (replayed into its final graph first, with the
// replay's own outputs written only when asked).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "command.h"
#include "common/text.h"
#include "config/mission_config.h"
#include "config/slam_config.h"
#include "io/mission_folder.h"
#include "progress.h"
#include "station/graph_report.h"
#include "station/replay.h"
#include "station/report_export.h"
#include "station/scan_source.h"

namespace {

namespace fs = std::filesystem;
using namespace manifold;

struct Args {
  std::string source;
  std::string out;
  double pixels_per_m = 30.0;
  int epsg = 0;
  std::string mission;
  std::string config;
  std::string replay_out;
};

void Add(CLI::App& sub, Args& a) {
  sub.add_option("SOURCE", a.source,
                 "a mission's or replay's output folder (map.yaml, trajectories/, landmarks.csv), "
                 "or a log to replay first (a manifold session.log, or a CARMEN log)")
      ->required();
  sub.add_option("--out", a.out, "the report folder (created if missing; its files replaced)")
      ->required();
  sub.add_option("--pixels-per-m", a.pixels_per_m, "resolution of the TIFFs and the PNG")
      ->check(CLI::Range(1.0, 200.0))
      ->capture_default_str();
  sub.add_option("--epsg", a.epsg,
                 "EPSG code of a projected CRS whose easting/northing the world frame is taken to "
                 "be (e.g. a UTM zone); 0 = a local engineering frame in metres")
      ->check(CLI::Range(0, 999999))
      ->capture_default_str();
  sub.add_option("--mission", a.mission, "mission name in the title (default: SOURCE's name)");
  sub.add_option("--config", a.config,
                 "SLAM configuration of a replayed log (default: as `manifold replay`: the live "
                 "missions' settings for a session log, the built-in defaults otherwise)");
  sub.add_option(
      "--replay-out", a.replay_out,
      "a replayed log's own outputs (map, trajectories, graph, summary) into this folder too");
  sub.footer(
      "Writes into DIR, every file atomically: map.tif + .tfw (GeoTIFF), jury.tif + .tfw (only\n"
      "blue unknown, white free, black obstacles, green cleared), annotated.png, annotated.tif +\n"
      ".tfw, victims.txt (`id, x, y, 0, method` per victim, then END; victims within 2 m are\n"
      "one), victims.csv, tags.csv, paths/victims/tags.geojson and report.yaml.\n"
      "A log gives the full report: victims' names, status, first-seen times and sightings,\n"
      "the tags the team dropped, and the cleared area from the poses at which the victim\n"
      "sensor reported, with the view its server described (GETCONF/GETGEO; else 6 m, 40 deg).\n"
      "An output folder keeps less: victims without status or sightings, tags without their\n"
      "dropper, and the victim sensor taken to have run at every trajectory pose with that\n"
      "default view. A mission writes this same report into its DIR/report/ by itself.");
}

station::BundleOptions BundleOf(const Args& a) {
  station::BundleOptions o;
  o.pixels_per_m = a.pixels_per_m;
  o.projected_epsg = a.epsg;
  return o;
}

// Prints the error and returns the exit code for it.
int Fail(const Error& e, int code) {
  spdlog::error("{}", e.Message());
  return code;
}

int Report(const Args& a, const Result<io::ReportSummary>& summary,
           std::chrono::steady_clock::time_point t0) {
  if (!summary) return Fail(summary.error(), app::kExitFailure);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const io::ReportSummary& r = *summary;
  std::printf(
      "report of %s in %s (%zu files, %.2f s): %zu victims, %zu RFID tags, explored "
      "%.1f m², cleared %.1f m²\n",
      a.source.c_str(), a.out.c_str(), r.files.size(), s, r.victims_found, r.rfid_tags,
      r.explored_m2, r.cleared_m2);
  return app::kExitOk;
}

int ExportFolder(const Args& a, std::chrono::steady_clock::time_point t0) {
  auto folder = io::ReadMissionFolder(a.source);
  if (!folder) return Fail(folder.error(), app::kExitBadInput);
  if (!a.mission.empty()) folder->report.info.mission = a.mission;
  folder->report.info.date_time = FormatWallClockNow("%Y-%m-%dT%H:%M:%SZ", true);
  const station::BundleOptions options = BundleOf(a);
  const std::vector<station::VictimSensorSweep> sweeps = {
      {options.default_victim_sensor, std::move(folder->victim_sensor_poses)}};
  return Report(a, station::WriteReportBundle(a.out, folder->grid, folder->report, sweeps, options),
                t0);
}

int ExportLog(const Args& a, std::chrono::steady_clock::time_point t0) {
  station::ReplayOptions options;
  if (!a.config.empty()) {
    auto c = config::LoadSlamConfig(a.config);
    if (!c) return Fail(c.error(), app::kExitBadInput);
    options.config = *c;
  } else if (station::IsSessionLog(a.source)) {
    options.config = config::DefaultMissionSlamConfig();  // as `manifold replay` does
  }
  app::ProgressBar bar("replay");
  options.progress = [&bar](double f) { bar.Update(f); };
  auto replayed = station::ReplayToGraph(a.source, options);
  bar.Finish();
  if (!replayed) return Fail(replayed.error(), app::kExitBadInput);
  if (!a.mission.empty()) replayed->info.mission = a.mission;
  if (!a.replay_out.empty()) {
    auto written = station::WriteReplayOutputs(a.source, a.replay_out, *replayed, options);
    if (!written) return Fail(written.error(), app::kExitFailure);
  }
  const station::OutputGraph& out = replayed->output;
  const station::MapOptions map{options.config.map, options.config.map_margin_m, "",
                                options.config.map_max_megapixels * 1e6};
  std::vector<std::string> notes;
  auto summary =
      station::WriteGraphReport(a.out, station::RenderMap(*out.graph, map, out.tracks), out,
                                replayed->tracks, replayed->info, BundleOf(a), &notes);
  for (const auto& n : notes) spdlog::info("report: {}", n);
  return Report(a, summary, t0);
}

int Run(const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  const bool folder = fs::is_directory(a.source, ec);
  if (!folder && !fs::is_regular_file(a.source, ec)) {
    spdlog::error("{}: no such folder or file", a.source);
    return app::kExitBadInput;
  }
  if (folder && !fs::exists(fs::path(a.source) / "map.yaml")) {
    spdlog::error(
        "{}: not an output folder of a mission or replay (no map.yaml); pass its "
        "session.log or a log file to replay instead",
        a.source);
    return app::kExitBadInput;
  }
  return folder ? ExportFolder(a, t0) : ExportLog(a, t0);
}

const bool kRegistered = app::RegisterCommand(
    {"export",
     "The judges' report (GeoTIFF maps, jury layer, victims, tags) of an output folder or a log",
     app::WithArgs(Add, Run), 25});

}  // namespace
