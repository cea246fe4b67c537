#include "station/mission.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <set>
#include <thread>

#include "common/text.h"
#include "exploration/explorer.h"
#include "graph/graph.h"
#include "io/atomic_file.h"
#include "station/exploration_debug.h"
#include "station/live_map.h"
#include "station/outputs.h"
#include "station/robot_worker.h"
#include "station/session_recorder.h"
#include "usarsim/messages.h"

namespace manifold::station {

namespace {

using Clock = std::chrono::steady_clock;
using usarsim::client::ConnectionState;

std::string Num(double v, int decimals = 2) { return FixedDecimals(v, decimals); }

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

double Elapsed(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// Free area of a grid, m².
double FreeArea(const grid::OccupancyGrid& grid) {
  std::size_t free = 0;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.State({x, y}) == grid::CellState::kFree) ++free;
    }
  }
  return static_cast<double>(free) * grid.resolution_m() * grid.resolution_m();
}

struct RobotControl {
  std::string state = "starting";
  double distance_at_last_drop = 0.0;
  int drops_requested = 0;
  bool spawned = false;
  bool gone = false;                      // failed for good (no reconnect)
  Clock::time_point reconnect_at{};       // when a lost robot reconnects
  bool reconnect_pending = false;
  bool warned_waiting = false;
};

// Everything a set of outputs needs, captured on the control thread.
struct OutputJob {
  std::shared_ptr<const graph::GraphData> graph;
  std::vector<TrackEntries> tracks;
  std::string summary;
};

class MissionRun {
 public:
  explicit MissionRun(const MissionOptions& options)
      : options_(options), config_(options.config), live_map_(options.live_map) {}

  Result<MissionSummary> Run();

 private:
  bool StopRequested() const { return options_.stop != nullptr && options_.stop->load(); }
  void Say(const std::string& line) const {
    if (options_.status) {
      options_.status(line);
    } else {
      spdlog::info("{}", line);
    }
  }
  Result<std::map<std::string, geometry::SE2>> WaitForStartPoses(std::vector<std::string>* tags);
  void ControlStep();
  void HandleLostRobots();
  void DropTags(const graph::GraphData& data);
  void PrintStatus();
  OutputJob MakeJob(const std::string& stop_reason);
  std::string SummaryYaml(const std::string& stop_reason, const graph::GraphData& data,
                          double explored_m2);
  void StartAutosave();
  void JoinAutosave();
  double SimTime() const;
  double SlamTime() const;

  MissionOptions options_;
  config::MissionConfig config_;
  Clock::time_point t0_ = Clock::now();
  std::unique_ptr<SessionRecorder> recorder_;
  graph::Graph graph_;
  std::vector<std::unique_ptr<RobotWorker>> workers_;
  std::vector<RobotControl> control_;
  std::vector<WorkerStatus> statuses_;
  std::map<std::string, geometry::SE2> start_poses_;
  std::unique_ptr<exploration::ExplorationPlanner> planner_;
  LiveMap live_map_;
  double sim_start_s_ = -1.0;
  double last_plan_sim_s_ = -1e300;
  double last_autosave_sim_s_ = 0.0;
  double last_landmark_check_s_ = -1e300;
  std::vector<LandmarkEstimate> landmarks_;
  std::thread autosave_;
  std::atomic<bool> autosave_busy_{false};
  std::size_t autosaves_ = 0;
  double max_lag_s_ = 0.0;
  // Where the control thread's time goes (wall seconds).
  double live_map_s_ = 0.0, planner_s_ = 0.0, final_outputs_s_ = 0.0;
  std::atomic<double> autosave_s_{0.0};
  // MANIFOLD_DEBUG_EXPLORE set: every status also dumps the planner's view (exploration_debug.h).
  bool debug_explore_ = std::getenv("MANIFOLD_DEBUG_EXPLORE") != nullptr;
  int debug_index_ = 0;
};

double MissionRun::SlamTime() const {
  double t = 0.0;
  for (const auto& s : statuses_) t += s.slam_time_s;
  return t;
}

double MissionRun::SimTime() const {
  double t = -1.0;
  for (const auto& s : statuses_) t = std::max(t, s.sim_time_s);
  return t;
}

Result<std::map<std::string, geometry::SE2>> MissionRun::WaitForStartPoses(
    std::vector<std::string>* tags) {
  RobotWorker& first = *workers_.front();
  if (Status st = first.Connect(); !st) return st.error();
  if (Status st = first.Send(usarsim::GetStartPoses{}); !st) return st.error();
  usarsim::client::ConnectionOptions where;
  where.host = config_.host;
  where.port = config_.port;
  const std::string endpoint = usarsim::client::Endpoint(where);
  auto last_note = Clock::now();
  std::uint64_t noted_attempts = 0;
  while (true) {
    auto poses = first.StartPoses();
    if (!poses.empty()) {
      *tags = first.StartTags();
      return poses;
    }
    if (StopRequested()) return Error{"stopped before the server sent its start poses", endpoint};
    if (options_.startup_timeout_s > 0 && Elapsed(t0_) > options_.startup_timeout_s) {
      return Error{"no start poses from the server within " + Num(options_.startup_timeout_s, 0) +
                       " s (is the simulator running?)",
                   endpoint};
    }
    const WorkerStatus s = first.status();
    if (first.SessionEnded()) {
      // Lost before the NFO arrived (the server went away): start again.
      first.JoinEnded();
      if (Status st = first.Connect(); !st) return st.error();
      if (Status st = first.Send(usarsim::GetStartPoses{}); !st) {
        return st.error();
      }
    }
    if (std::chrono::duration<double>(Clock::now() - last_note).count() >= 2.0 &&
        s.connect_attempts > noted_attempts) {
      Say("waiting for the server at " + endpoint + " (attempt " +
          std::to_string(s.connect_attempts) + ", retrying with backoff)" +
          (s.last_error.empty() ? "" : ": " + s.last_error));
      noted_attempts = s.connect_attempts;
      last_note = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void MissionRun::HandleLostRobots() {
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    RobotWorker& w = *workers_[i];
    RobotControl& c = control_[i];
    if (!c.spawned || c.gone) continue;
    if (c.reconnect_pending) {
      if (Clock::now() >= c.reconnect_at) {
        c.reconnect_pending = false;
        Say(w.spawn().name + ": reconnecting and respawning (session " +
            std::to_string(statuses_[i].sessions + 1) + ")");
        if (Status st = w.Connect(); !st) {
          Say(w.spawn().name + ": " + st.error().Message());
          c.gone = true;
        } else if (Status sp = w.Spawn(start_poses_); !sp) {
          Say(w.spawn().name + ": " + sp.error().Message());
        }
      }
      continue;
    }
    if (w.SessionEnded()) {
      w.JoinEnded();  // its SLAM thread drained the queue and ended
      const WorkerStatus s = w.status();
      const std::string why = s.last_error.empty() ? "connection ended" : s.last_error;
      if (config_.reconnect) {
        Say(w.spawn().name + ": lost (" + why + "); its SLAM thread ended; reconnecting in " +
            Num(options_.reconnect_delay_s, 1) + " s");
        c.reconnect_pending = true;
        c.reconnect_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(options_.reconnect_delay_s));
      } else {
        Say(w.spawn().name + ": lost (" + why + "); its SLAM thread ended; not reconnecting");
        c.gone = true;
      }
      c.state = "lost";
    }
  }
}

void MissionRun::DropTags(const graph::GraphData& data) {
  const config::RfidDropPolicy& policy = config_.rfid_drop;
  if (!policy.enabled) return;
  const double now = recorder_->Now();
  if (now - last_landmark_check_s_ >= 1.0) {
    landmarks_ = EstimateLandmarks(data);
    last_landmark_check_s_ = now;
  }
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    const WorkerStatus& s = statuses_[i];
    RobotControl& c = control_[i];
    if (!s.world_T_robot || c.reconnect_pending || c.gone || c.drops_requested >= policy.max_tags) {
      continue;
    }
    if (s.mapper.distance_m - c.distance_at_last_drop < policy.every_m) continue;
    const geometry::Point2 here = s.world_T_robot->translation();
    const bool near_tag = std::any_of(landmarks_.begin(), landmarks_.end(), [&](const auto& l) {
      return l.id.type == LandmarkType::kRfid && (l.world_p - here).Norm() < policy.min_spacing_m;
    });
    if (near_tag) continue;
    usarsim::Set set{"RFIDReleaser", "Gun", "Release", std::nullopt};
    if (workers_[i]->Send(set)) {
      ++c.drops_requested;
      c.distance_at_last_drop = s.mapper.distance_m;
    }
  }
}

void MissionRun::ControlStep() {
  const auto snapshot = graph_.Snapshot();
  std::vector<std::pair<RobotId, geometry::Point2>> robots_now;
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    if (statuses_[i].world_T_robot) {
      robots_now.push_back({workers_[i]->id(), statuses_[i].world_T_robot->translation()});
    }
  }
  auto t_map = Clock::now();
  live_map_.Update(*snapshot, robots_now);
  live_map_s_ += Elapsed(t_map);
  const std::size_t n = workers_.size();
  std::vector<geometry::SE2> poses(n);
  std::vector<const scan::LaserScan*> scans(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    const WorkerStatus& s = statuses_[i];
    if (s.world_T_robot) {
      poses[i] = *s.world_T_robot;
    } else if (auto it = start_poses_.find(workers_[i]->spawn().start_tag.value_or(""));
               it != start_poses_.end()) {
      poses[i] = it->second;
    } else if (workers_[i]->spawn().world_T_start) {
      poses[i] = *workers_[i]->spawn().world_T_start;
    }
    const bool live = s.connection == ConnectionState::kConnected && !control_[i].reconnect_pending;
    if (live) scans[i] = s.last_scan.get();
  }
  const double sim_t = SimTime();
  const auto t_plan = Clock::now();
  const auto commands = planner_->Update(live_map_.grid(), poses, scans, sim_t);
  planner_s_ += Elapsed(t_plan);
  for (std::size_t i = 0; i < n; ++i) {
    if (scans[i] == nullptr) continue;  // not connected or no scan yet: no command
    control_[i].state = commands[i].state;
    usarsim::Drive drive;
    drive.left = commands[i].wheels.left_radps;
    drive.right = commands[i].wheels.right_radps;
    static_cast<void>(workers_[i]->Send(drive));
  }
  DropTags(*snapshot);
}

void MissionRun::PrintStatus() {
  if (debug_explore_) {
    std::vector<std::optional<geometry::Point2>> robots;
    for (const auto& st : statuses_) {
      robots.push_back(st.world_T_robot ? std::optional(st.world_T_robot->translation())
                                        : std::nullopt);
    }
    DebugExploration(live_map_.grid(), config_.exploration, robots,
                     options_.out_dir + "/debug_live_" + std::to_string(debug_index_++),
                     [this](const std::string& l) { Say(l); });
  }
  const double sim_t = SimTime();
  const double now = recorder_->Now();
  Say("t=" + Num(std::max(0.0, sim_t - sim_start_s_), 1) + " s sim, " + Num(Elapsed(t0_), 1) +
      " s wall; nodes " + std::to_string(graph_.Snapshot()->num_nodes()) + ", map " +
      Num(FreeArea(live_map_.grid()), 0) + " m² free, " +
      std::to_string(planner_->frontiers().size()) + " frontiers");
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    const WorkerStatus& s = statuses_[i];
    std::string line = "  " + workers_[i]->spawn().name + ": " + ToString(s.connection);
    line += ", " + control_[i].state;
    line += "; nodes " + std::to_string(s.mapper.slam.nodes) + ", " +
            Num(s.mapper.distance_m, 1) + " m, queue " + std::to_string(s.queue_depth) +
            ", lag " + Num(s.last_lag_s, 2) + " s (max " + Num(s.max_lag_s, 2) + ")";
    line += ", last scan " +
            (s.last_scan_receive_s < 0 ? std::string("never") : Num(now - s.last_scan_receive_s, 1) + " s ago");
    if (s.scans_dropped > 0) line += ", " + std::to_string(s.scans_dropped) + " scans dropped";
    if (s.late_scans > 0) line += ", FALLING BEHIND (" + std::to_string(s.late_scans) + " late)";
    if (s.malformed_lines > 0) line += ", " + std::to_string(s.malformed_lines) + " malformed";
    Say(line);
  }
}

std::string MissionRun::SummaryYaml(const std::string& stop_reason, const graph::GraphData& data,
                                    double explored_m2) {
  std::vector<std::pair<std::string, std::string>> f = {
      {"stop_reason", "\"" + stop_reason + "\""},
      {"server", "\"" + config_.host + ":" + std::to_string(config_.port) + "\""},
      {"robots", std::to_string(workers_.size())},
      {"sim_duration_s", Num(std::max(0.0, SimTime() - sim_start_s_), 3)},
      {"wall_time_s", Num(Elapsed(t0_), 3)},
      {"nodes", std::to_string(data.num_nodes())},
      {"links", std::to_string(data.links().size())},
      {"components", std::to_string(data.components().size())},
      {"landmarks", std::to_string(EstimateLandmarks(data).size())},
      {"explored_area_m2", Num(explored_m2, 1)},
      {"max_lag_s", Num(max_lag_s_, 3)},
      {"time_slam_threads_s", Num(SlamTime(), 3)},
      {"time_live_map_s", Num(live_map_s_, 3)},
      {"time_planner_s", Num(planner_s_, 3)},
      {"time_autosaves_s", Num(autosave_s_.load(), 3)},
      {"session_records", std::to_string(recorder_->records())}};
  std::string out = FormatSummaryYaml(f);
  out += "per_robot:\n";
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    const WorkerStatus& s = statuses_[i];
    out += "  " + workers_[i]->spawn().name + ": {distance_m: " + Num(s.mapper.distance_m, 2) +
           ", scans: " + std::to_string(s.scans_processed) +
           ", scans_dropped: " + std::to_string(s.scans_dropped) +
           ", nodes: " + std::to_string(s.mapper.slam.nodes) +
           ", tracks: " + std::to_string(s.mapper.tracks) +
           ", sessions: " + std::to_string(s.sessions) +
           ", sightings: " + std::to_string(s.mapper.sightings) +
           ", tags_released: " + std::to_string(s.tags_released) +
           ", malformed_lines: " + std::to_string(s.malformed_lines) +
           ", max_lag_s: " + Num(s.max_lag_s, 3) + ", late_scans: " + std::to_string(s.late_scans) +
           ", slam_time_s: " + Num(s.slam_time_s, 3) +
           "}\n";
  }
  return out;
}

OutputJob MissionRun::MakeJob(const std::string& stop_reason) {
  OutputJob job;
  job.graph = graph_.Snapshot();
  for (const auto& w : workers_) {
    job.tracks.push_back({w->spawn().name, w->id(), w->TrajectoryEntries()});
  }
  job.summary = SummaryYaml(stop_reason, *job.graph, FreeArea(live_map_.grid()));
  return job;
}

// Loop closing on a copy of the snapshot (slam/loop_closure.h), then every output file.
Result<slam::LoopClosureReport> WriteOutputs(const std::string& dir, const OutputJob& job,
                                             const config::SlamConfig& slam) {
  auto final_graph = Finalize(job.graph, job.tracks, slam, true);
  if (!final_graph) return final_graph.error();
  const slam::LoopClosureReport& loops = final_graph->loops;
  MapOptions map{slam.map, slam.map_margin_m, "manifold mission"};
  if (Status st = WriteMapAndGraph(dir, *final_graph->graph, final_graph->tracks, map); !st) {
    return st.error();
  }
  if (Status st = WriteTrajectories(dir, final_graph->tracks, false); !st) return st.error();
  std::string summary = job.summary;
  summary += FormatSummaryYaml({{"loop_closure_links", std::to_string(loops.links)},
                                {"loop_closure_candidates", std::to_string(loops.candidates)},
                                {"proximity_closure_links", std::to_string(loops.proximity_links)},
                                {"proximity_closure_candidates",
                                 std::to_string(loops.proximity_candidates)},
                                {"components_after_loop_closing",
                                 std::to_string(final_graph->graph->components().size())},
                                {"loop_closure_time_s", Num(loops.time_s, 3)}});
  if (Status st = io::WriteFileAtomically(dir + "/summary.yaml", summary); !st) return st.error();
  return loops;
}

void MissionRun::StartAutosave() {
  if (autosave_busy_.load()) return;  // the last one is still writing: skip this one
  JoinAutosave();
  OutputJob job = MakeJob("running");
  autosave_busy_ = true;
  ++autosaves_;
  autosave_ = std::thread([this, job = std::move(job)] {
    const auto t = Clock::now();
    if (job.graph->num_nodes() > 0) {
      if (auto st = WriteOutputs(options_.out_dir, job, config_.slam); !st) {
        spdlog::warn("autosave: {}", st.error().Message());
      }
    }
    autosave_s_ = autosave_s_ + Elapsed(t);
    autosave_busy_ = false;
  });
}

void MissionRun::JoinAutosave() {
  if (autosave_.joinable()) autosave_.join();
}

Result<MissionSummary> MissionRun::Run() {
  std::error_code ec;
  std::filesystem::create_directories(options_.out_dir, ec);
  if (ec) return Error{"cannot create the output folder: " + ec.message(), options_.out_dir};

  std::vector<std::string> tags;
  // Robot names are known before the start poses unless they come from robot_count.
  auto provisional = ResolveRobots(config_, {});
  std::vector<config::MissionRobot> robots;
  if (provisional) robots = *provisional;
  if (robots.empty()) return Error{"a mission needs at least one robot", "robots"};

  std::string names;
  for (const auto& r : robots) names += (names.empty() ? "" : ",") + r.name;
  io::SessionMetadata metadata = {{"start_utc", UtcNow()},
                                  {"server", config_.host + ":" + std::to_string(config_.port)},
                                  {"robots", names}};
  for (const auto& m : options_.metadata) metadata.push_back(m);
  auto recorder = SessionRecorder::Create(options_.out_dir + "/session.log", metadata,
                                          options_.overwrite);
  if (!recorder) return recorder.error();
  recorder_ = std::move(*recorder);

  WorkerOptions wo;
  wo.connection.host = config_.host;
  wo.connection.port = config_.port;
  wo.max_queued_events = options_.max_queued_events;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotSpawn spawn{robots[i].name, robots[i].class_name, robots[i].start_tag,
                     robots[i].world_T_start};
    workers_.push_back(std::make_unique<RobotWorker>(RobotId{static_cast<std::uint32_t>(i)},
                                                     spawn, wo, &graph_, config_.slam.slam,
                                                     recorder_.get()));
  }
  control_.resize(workers_.size());
  statuses_.resize(workers_.size());

  auto fail = [this](const Error& error) -> Result<MissionSummary> {
    for (auto& w : workers_) w->StopSession();
    static_cast<void>(recorder_->Close());
    return error;
  };
  auto poses = WaitForStartPoses(&tags);
  if (!poses) return fail(poses.error());
  start_poses_ = *poses;
  auto resolved = ResolveRobots(config_, tags);
  if (!resolved) return fail(resolved.error());
  Say("server " + config_.host + ":" + std::to_string(config_.port) + " has " +
      std::to_string(tags.size()) + " start poses; spawning " + std::to_string(workers_.size()) +
      " robots");
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    // The resolved spawn fills in the start tags; the first robot is connected already (it
    // asked for the start poses).
    const config::MissionRobot& r = (*resolved)[i];
    workers_[i]->set_spawn({r.name, r.class_name, r.start_tag, r.world_T_start});
    if (i > 0) {
      if (Status st = workers_[i]->Connect(); !st) return fail(st.error());
    }
    if (Status st = workers_[i]->Spawn(start_poses_); !st) {
      Say(r.name + ": " + st.error().Message());
    }
    control_[i].spawned = true;
  }
  planner_ = std::make_unique<exploration::ExplorationPlanner>(workers_.size(), config_.exploration);

  std::string stop_reason;
  auto last_flush = Clock::now();
  auto last_status = Clock::now();
  while (true) {
    for (std::size_t i = 0; i < workers_.size(); ++i) statuses_[i] = workers_[i]->status();
    for (const auto& s : statuses_) max_lag_s_ = std::max(max_lag_s_, s.max_lag_s);
    const double sim_t = SimTime();
    if (sim_start_s_ < 0 && sim_t >= 0) {
      sim_start_s_ = sim_t;
      last_autosave_sim_s_ = sim_t;
    }
    if (StopRequested()) {
      stop_reason = "stop requested";
      break;
    }
    if (sim_start_s_ >= 0 && sim_t - sim_start_s_ >= config_.duration_s) {
      stop_reason = "duration";
      break;
    }
    if (std::all_of(control_.begin(), control_.end(), [](const auto& c) { return c.gone; })) {
      stop_reason = "all robots lost";
      break;
    }
    HandleLostRobots();
    const bool plan = sim_t >= 0 && sim_t - last_plan_sim_s_ >= options_.plan_period_sim_s;
    if (plan) last_plan_sim_s_ = sim_t;
    if (plan) ControlStep();
    if (Elapsed(last_flush) >= 0.5) {
      if (Status st = recorder_->Flush(); !st) spdlog::warn("{}", st.error().Message());
      last_flush = Clock::now();
    }
    if (config_.status_period_s > 0 && Elapsed(last_status) >= config_.status_period_s) {
      PrintStatus();
      last_status = Clock::now();
    }
    if (config_.autosave_period_s > 0 && sim_start_s_ >= 0 &&
        sim_t - last_autosave_sim_s_ >= config_.autosave_period_s) {
      last_autosave_sim_s_ = sim_t;
      StartAutosave();
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.control_period_s));
  }

  // Stop the robots, let the DRIVE reach the server, then end every session (each SLAM thread
  // drains its queue) and write the final outputs.
  Say("stopping (" + stop_reason + ")");
  for (auto& w : workers_) static_cast<void>(w->Send(usarsim::Drive{}));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (auto& w : workers_) w->StopSession();
  JoinAutosave();
  for (std::size_t i = 0; i < workers_.size(); ++i) statuses_[i] = workers_[i]->status();
  for (const auto& s : statuses_) max_lag_s_ = std::max(max_lag_s_, s.max_lag_s);
  live_map_.Update(*graph_.Snapshot(), {});
  OutputJob job = MakeJob(stop_reason);
  const Status closed = recorder_->Close();
  slam::LoopClosureReport loops;
  if (job.graph->num_nodes() > 0) {
    auto written = WriteOutputs(options_.out_dir, job, config_.slam);
    if (!written) return written.error();
    loops = *written;
  }
  if (!closed) return closed.error();

  MissionSummary summary;
  summary.stop_reason = stop_reason;
  summary.sim_duration_s = std::max(0.0, SimTime() - sim_start_s_);
  summary.wall_time_s = Elapsed(t0_);
  summary.nodes = job.graph->num_nodes();  // the live graph, before loop closing
  summary.links = job.graph->links().size();
  summary.components = job.graph->components().size();
  summary.landmarks = EstimateLandmarks(*job.graph).size();
  summary.autosaves = autosaves_;
  summary.loop_links = loops.links + loops.proximity_links;
  summary.components_after_loop_closing =
      loops.components_after > 0 ? loops.components_after : summary.components;
  summary.session_records = recorder_->records();
  summary.explored_area_m2 = FreeArea(live_map_.grid());
  summary.max_lag_s = max_lag_s_;
  for (std::size_t i = 0; i < workers_.size(); ++i) {
    const WorkerStatus& s = statuses_[i];
    RobotSummary r;
    r.name = workers_[i]->spawn().name;
    r.distance_m = s.mapper.distance_m;
    r.scans_received = s.scans_received;
    r.scans_processed = s.scans_processed;
    r.scans_dropped = s.scans_dropped;
    r.nodes = s.mapper.slam.nodes;
    r.tracks = s.mapper.tracks;
    r.sessions = static_cast<std::size_t>(s.sessions);
    r.sightings = s.mapper.sightings;
    r.tags_released = s.tags_released;
    r.malformed_lines = s.malformed_lines;
    r.late_scans = s.late_scans;
    r.max_lag_s = s.max_lag_s;
    r.final_state = control_[i].state;
    summary.robots.push_back(r);
  }
  return summary;
}

}  // namespace

Result<std::vector<config::MissionRobot>> ResolveRobots(const config::MissionConfig& config,
                                                    const std::vector<std::string>& start_tags) {
  std::vector<config::MissionRobot> robots = config.robots;
  if (robots.empty()) {
    for (int i = 0; i < config.robot_count; ++i) {
      config::MissionRobot r;
      r.name = "Robot" + std::to_string(i + 1);
      robots.push_back(r);
    }
  }
  std::set<std::string> used;
  for (const auto& r : robots) {
    if (r.start_tag) used.insert(*r.start_tag);
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    config::MissionRobot& r = robots[i];
    if (r.start_tag) {
      if (!start_tags.empty() &&
          std::find(start_tags.begin(), start_tags.end(), *r.start_tag) == start_tags.end()) {
        std::string known;
        for (const auto& t : start_tags) known += (known.empty() ? "" : ", ") + t;
        return Error{"the server has no start pose '" + *r.start_tag + "' (it has: " + known + ")",
                     "robots[" + std::to_string(i) + "].start"};
      }
      continue;
    }
    if (r.world_T_start || start_tags.empty()) continue;
    auto free = std::find_if(start_tags.begin(), start_tags.end(),
                             [&](const std::string& t) { return !used.count(t); });
    if (free == start_tags.end()) {
      return Error{"more robots (" + std::to_string(robots.size()) +
                       ") than free start poses on the server (" +
                       std::to_string(start_tags.size()) + ")",
                   "robots"};
    }
    r.start_tag = *free;
    used.insert(*free);
  }
  return robots;
}

Result<MissionSummary> RunMission(const MissionOptions& options) {
  MissionRun run(options);
  return run.Run();
}

}  // namespace manifold::station
