#include "station/replay.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <unordered_map>

#include "common/text.h"
#include "graph/graph.h"
#include "io/atomic_file.h"
#include "io/flat_yaml.h"
#include "slam/loop_closure.h"
#include "slam/online_refit.h"
#include "slam/robot_slam.h"
#include "station/health.h"
#include "station/outputs.h"
#include "station/previous_outputs.h"
#include "station/replay_view.h"
#include "station/graph_report.h"
#include "station/robot_tracks.h"
#include "station/scan_source.h"

namespace manifold::station {

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::string Num(double v, int decimals = 3) { return FixedDecimals(v, decimals); }

std::string SummaryText(const ReplaySummary& s, const std::string& input) {
  io::YamlFields coarse;
  if (s.map_coarsened_to_m) coarse.push_back({"map_resolution_m", Num(*s.map_coarsened_to_m)});
  return io::FormatFlatYaml(coarse) + io::FormatFlatYaml({{"input", "\"" + input + "\""},
                            {"input_measured", "\"" + s.input + "\""},
                            {"motion_prior", s.motion_prior},
                            {"robots", std::to_string(s.robots)},
                            {"scans", std::to_string(s.scans)},
                            {"nodes", std::to_string(s.nodes)},
                            {"links", std::to_string(s.links)},
                            {"components", std::to_string(s.components)},
                            {"relocalizations", std::to_string(s.slam.relocalizations)},
                            {"match_failures", std::to_string(s.slam.failures)},
                            {"lost", std::to_string(s.slam.lost)},
                            {"fallback_matches", std::to_string(s.slam.fallbacks)},
                            {"scan_to_map_searches", std::to_string(s.slam.map_searches)},
                            {"scan_to_map_matches", std::to_string(s.slam.map_matches)},
                            {"odometry_bridges", std::to_string(s.slam.bridges)},
                            {"odometry_rejections", std::to_string(s.slam.odometry_rejections)},
                            {"reloc_searches", std::to_string(s.slam.reloc_searches)},
                            {"landmarks", std::to_string(s.landmarks)},
                            {"loop_closure_landmarks", std::to_string(s.loop_landmarks)},
                            {"loop_closure_candidates", std::to_string(s.loop_candidates)},
                            {"loop_closure_links", std::to_string(s.loop_links)},
                            {"proximity_closure_candidates",
                             std::to_string(s.proximity_candidates)},
                            {"proximity_closure_links", std::to_string(s.proximity_links)},
                            {"proximity_closures_refused", std::to_string(s.proximity_refused)},
                            {"proximity_closures_ambiguous", std::to_string(s.proximity_ambiguous)},
                            {"proximity_closures_contradicted",
                             std::to_string(s.proximity_unconfirmed)},
                            {"closures_dropped_after_refit", std::to_string(s.closures_dropped)},
                            {"sequential_links_stretched",
                             std::to_string(s.sequential_stretched)},
                            {"online_closings", std::to_string(s.online_closings)},
                            {"online_closure_links", std::to_string(s.online_closure_links)},
                            {"landmark_sightings", std::to_string(s.landmark_sightings)},
                            {"lines_skipped", std::to_string(s.lines_skipped)},
                            {"data_duration_s", Num(s.data_duration_s)},
                            {"slam_time_s", Num(s.slam_time_s)},
                            {"wall_time_s", Num(s.wall_time_s)},
                            {"real_time_factor",
                             s.times_usable ? Num(s.real_time_factor, 1) : "null"}}) +
         HealthYaml(s.health);
}

// Closes loops on the graph so far and applies the result to it: the closures become links, the
// refitted poses the nodes' poses. Returns the number of links added.
// Proximity closures are looked for from the nodes added since the last pass (*first_b).
Result<std::size_t> CloseLoopsOnline(graph::Graph& graph, const config::SlamConfig& config,
                                     bool shares_world_frame,
                                     std::map<RobotId, std::uint32_t>* first_b) {
  const auto snapshot = graph.Snapshot();
  auto closed =
      slam::CloseLoops(*snapshot, OnlineLoopClosureOptionsOf(config, shares_world_frame), *first_b);
  if (!closed) return closed.error();
  snapshot->ForEachNode([&](const graph::Node& n) {
    std::uint32_t& next = (*first_b)[n.id.robot];
    next = std::max(next, n.id.index + 1);
  });
  return slam::ApplyRefit(graph, *snapshot, *closed);  // nothing grew meanwhile
}

// The report's mission name: the log's folder for a session.log (a mission's output folder),
// else the log's file name without its extension.
std::string MissionNameOf(const std::string& log_path) {
  const std::filesystem::path p(log_path);
  if (p.filename() == "session.log" && p.has_parent_path()) {
    return std::filesystem::absolute(p).parent_path().filename().string();
  }
  return p.stem().string();
}

bool MadeANode(slam::ScanEvent e) {
  return e == slam::ScanEvent::kFirstNode || e == slam::ScanEvent::kNewNode ||
         e == slam::ScanEvent::kBridged || e == slam::ScanEvent::kLost;
}

}  // namespace

Result<ReplayedGraph> ReplayToGraph(const std::string& log_path, const ReplayOptions& options) {
  const auto t0 = Clock::now();
  auto source = OpenScanSource(log_path);
  if (!source) return source.error();
  const InputFacts facts = (*source)->Facts();
  // A session log's robots report odometry, as they did live; a CARMEN log is measured.
  const bool choose_prior = options.config.motion_prior_auto;
  const config::SlamConfig config = config::ChooseForInput(
      options.config, {facts.measured ? facts.real_odometry : true,
                       std::max<std::size_t>(1, (*source)->RobotOrder().size())});

  graph::Graph graph;
  TeamBoard team;  // the log's order makes its masks the same every time (team_board.h)
  // A session log that recorded its live masks is masked with those (team_mask_log.h).
  RecordedTeamMasks masks = RecordedTeamMasks::Read(log_path);
  std::map<std::string, std::unique_ptr<RobotTracks>> robots;  // by name: deterministic
  std::uint32_t next_id = 0;
  auto tracks_of = [&](const std::string& name) -> RobotTracks& {
    auto& slot = robots[name];
    if (!slot) {
      slot = std::make_unique<RobotTracks>(RobotId{next_id++}, name, &graph, config.slam, &team);
      if (masks.recorded()) slot->UseRecordedMasks(&masks);
    }
    return *slot;
  };
  for (const auto& name : (*source)->RobotOrder()) tracks_of(name);
  const auto t_slam = Clock::now();
  std::size_t events = 0;
  bool any_scan = false;
  // Online loop closing: every online_every_nodes new nodes of the whole graph, as a live
  // mission does (config::OnlinePeriodNodes), so that a session log's replay reproduces it.
  const int every = config::OnlinePeriodNodes(config);
  std::map<RobotId, std::uint32_t> first_b;
  int new_nodes = 0;
  std::size_t online_links = 0, online_passes = 0;
  const bool watched = options.web != nullptr || options.speed > 0.0;
  ReplayView watch(options.web, "replay of " + std::filesystem::path(log_path).filename().string(),
                   options.speed);
  while (auto e = (*source)->Next()) {
    if (const auto event = tracks_of(RobotOf(*e)).OnInput(*e)) {
      any_scan = true;
      if (every > 0 && MadeANode(*event) && ++new_nodes >= every) {
        new_nodes = 0;
        auto added = CloseLoopsOnline(graph, config, (*source)->SharesWorldFrame(), &first_b);
        if (!added) return added.error();
        online_links += *added;
        ++online_passes;
        const auto refitted = graph.Snapshot();
        for (auto& [name, robot] : robots) robot->Resync(*refitted);
      }
    }
    if (watched) watch.OnInput(*e, (*source)->Progress(), graph, robots);
    if (options.progress && (++events % 64) == 0) options.progress((*source)->Progress());
  }
  for (auto& [name, robot] : robots) robot->FinishTrack();
  const auto t_slam_end = Clock::now();
  if (!any_scan) {
    if (auto error = (*source)->ReadError()) return *error;  // e.g. "line 3 too long"
    return Error{"no laser scans to replay", log_path};
  }

  ReplayedGraph r;
  ReplaySummary& s = r.summary;
  std::size_t tracks_started = 0;
  double distance_m = 0.0;
  for (const auto& [name, robot] : robots) {
    if (!robot->started()) continue;
    r.tracks.push_back({name, robot->robot(), robot->TrajectoryEntries(), robot->report_poses()});
    s.slam += robot->stats().slam;
    s.landmark_sightings += robot->stats().sightings;
    tracks_started += robot->stats().tracks;
    distance_m += robot->stats().distance_m;
  }
  auto output_graph =
      MakeOutputGraph(graph.Snapshot(), r.tracks, config, (*source)->SharesWorldFrame());
  if (!output_graph) return output_graph.error();
  r.output = std::move(*output_graph);
  const auto& snapshot = r.output.graph;
  s.graph = snapshot;
  s.online_closure_links = online_links;
  s.online_closings = online_passes;
  s.loop_links = r.output.loops.links;
  s.loop_candidates = r.output.loops.candidates;
  s.loop_landmarks = r.output.loops.landmarks;
  s.proximity_candidates = r.output.loops.proximity_candidates;
  s.proximity_links = r.output.loops.proximity_links;
  s.proximity_refused = r.output.loops.proximity_refused;
  s.proximity_ambiguous = r.output.loops.proximity_ambiguous;
  s.proximity_unconfirmed = r.output.loops.proximity_unconfirmed;
  s.closures_dropped = r.output.loops.closures_dropped;
  s.sequential_stretched = r.output.loops.sequential_stretched;
  const SourceStats& in = (*source)->stats();
  s.robots = r.output.tracks.size();
  s.landmarks = EstimateLandmarks(*snapshot).size();
  s.scans = in.scans;
  s.nodes = snapshot->num_nodes();
  s.links = snapshot->links().size();
  s.components = snapshot->components().size();
  s.lines_skipped = in.lines_skipped;
  s.warnings = in.warnings;
  s.health = AssessHealth({s.scans, s.slam.failures, tracks_started, s.components, distance_m,
                           s.loop_candidates + s.proximity_candidates,
                           s.loop_links + s.proximity_links});
  s.input = facts.description;
  s.motion_prior =
      std::string(config::MotionPriorName(config.slam.motion_prior)) +
      (choose_prior ? (facts.measured ? " (measured)" : " (the robots' own)") : "");
  s.times_usable = facts.times_usable;
  s.data_duration_s = facts.times_usable ? in.last_scan_time_s - in.first_scan_time_s : 0.0;
  s.slam_time_s = Seconds(t_slam, t_slam_end);
  s.wall_time_s = Seconds(t0, Clock::now());
  // A CARMEN log's one robot gets trajectory.tum; a session log's robots keep their names.
  r.single_file = (*source)->RobotOrder().empty() && r.output.tracks.size() == 1 &&
                  r.output.tracks.front().name == "robot";
  r.info.mission = MissionNameOf(log_path);
  r.info.date_time = FormatWallClockNow("%Y-%m-%dT%H:%M:%SZ", true);
  r.info.mission_time_s = s.data_duration_s;
  if (watched) watch.Finish(graph, robots);  // the last view: the replay's graph, before writing
  return r;
}

Result<ReplaySummary> Replay(const std::string& log_path, const std::string& out_dir,
                             const ReplayOptions& options) {
  // The output folder before the work, not after it (issue 13); one made here and left empty by
  // a replay that failed is removed again.
  std::error_code ec;
  const bool existed = std::filesystem::exists(out_dir, ec);
  if (Status st = io::PrepareOutputFolder(out_dir); !st) return st.error();
  auto replayed = ReplayToGraph(log_path, options);
  if (!replayed) {
    if (!existed && std::filesystem::is_empty(out_dir, ec)) std::filesystem::remove(out_dir, ec);
    return replayed.error();
  }
  return WriteReplayOutputs(log_path, out_dir, *replayed, options);
}

Result<ReplaySummary> WriteReplayOutputs(const std::string& log_path, const std::string& out_dir,
                                         const ReplayedGraph& replayed,
                                         const ReplayOptions& options) {
  const auto t0 = Clock::now();
  ReplaySummary s = replayed.summary;
  const OutputGraph& out = replayed.output;
  const MapOptions map{options.config.map, options.config.map_margin_m, "manifold replay",
                       options.config.map_max_megapixels * 1e6};
  const grid::OccupancyGrid grid = RenderMap(*out.graph, map, out.tracks);
  // This replay's outputs replace a previous run's, all of them (issue 13): cleared only now,
  // after the work, so that a replay that failed leaves the previous outputs as they were.
  auto removed = ClearPreviousOutputs(out_dir);
  if (!removed) return removed.error();
  s.previous_outputs_removed = *removed;
  auto written = WriteMapAndGraph(
      out_dir, grid, *out.graph, out.tracks, map.title,
      PartsVictimLandmarks(*out.graph, replayed.tracks, options.report.victim_parts));
  if (!written) return written.error();
  if (*written > map.grid.resolution_m) s.map_coarsened_to_m = *written;
  if (Status st = WriteTrajectories(out_dir, out.tracks, replayed.single_file); !st) {
    return st.error();
  }
  if (options.write_report) {
    auto report = WriteGraphReport(out_dir + "/report", grid, out, replayed.tracks, replayed.info,
                                   options.report, &s.report_notes);
    if (!report) return report.error().In("report");
  }
  s.wall_time_s += Seconds(t0, Clock::now());
  s.real_time_factor =
      s.times_usable && s.wall_time_s > 0 ? s.data_duration_s / s.wall_time_s : 0.0;
  if (Status st = io::WriteFileAtomically(out_dir + "/summary.yaml", SummaryText(s, log_path));
      !st) {
    return st.error();
  }
  if (options.progress) options.progress(1.0);
  return s;
}

}  // namespace manifold::station
