#include "station/mission.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "common/text.h"
#include "graph/graph.h"
#include "station/abort_watch.h"
#include "station/autosaver.h"
#include "station/exploration_control.h"
#include "station/exploration_debug.h"
#include "station/mission_report.h"
#include "station/mission_web.h"
#include "station/online_closer.h"
#include "station/previous_outputs.h"
#include "station/reconnection.h"
#include "station/robot_session.h"
#include "station/session_recorder.h"
#include "station/sim_clock.h"
#include "station/startup.h"
#include "station/tag_drop.h"
#include "station/team_board.h"
#include "station/team_mask_log.h"
#include "station/watchdog.h"
#include "usarsim/messages.h"

namespace manifold::station {

namespace {

using usarsim::client::ConnectionState;

// The mission's SLAM settings with what they leave to the input chosen: live robots report
// odometry, and the team is known before the first scan.
config::MissionConfig WithSlamChosen(config::MissionConfig c) {
  const std::size_t robots =
      c.robots.empty() ? static_cast<std::size_t>(c.robot_count) : c.robots.size();
  c.slam = config::ChooseForInput(c.slam, {true, robots});
  return c;
}

// The control loop of one mission: the units (startup, reconnection, exploration control, tag
// drops, status and summary, autosaver) in the order the loop runs them.
class MissionRun {
 public:
  explicit MissionRun(const MissionOptions& options)
      : options_(options),
        config_(WithSlamChosen(options.config)),
        clock_(options.clock != nullptr ? *options.clock : SteadyMissionClock()),
        t0_s_(clock_.NowS()),
        autosaver_(options.out_dir, config_.slam, options.report),
        web_(options.web, "mission on " + Server(), robots_, life_, drops_, statuses_) {}

  Result<MissionSummary> Run();

 private:
  bool StopRequested() const { return options_.stop != nullptr && options_.stop->load(); }
  void EmitStatus(const std::string& line) const {
    if (options_.status) {
      options_.status(line);
    } else {
      spdlog::info("{}", line);
    }
  }
  std::string Server() const { return config_.host + ":" + std::to_string(config_.port); }
  // Creates the output folder and the session log; the robots as far as known before the server.
  Result<std::vector<config::MissionRobot>> OpenRecorder();
  void MakeRobots(const std::vector<config::MissionRobot>& robots);
  Status SpawnTeam();
  std::string LoopUntilStopped();
  void ControlStep();
  void DropTags(const graph::GraphData& data);
  void PrintStatus();
  void RefreshStatuses();
  MissionProgress Progress() const;
  std::vector<RobotReport> Reports() const;
  OutputJob MakeJob(const std::string& stop_reason);
  void WatchRobots();
  void RetrySpawn(std::size_t i);  // robot i did not spawn: ask again, a bounded number of times
  // The mission's sim time since the first reading (sim_clock.h: jumps left out).
  double SimElapsed() const { return sim_clock_.elapsed_s(); }
  // The operator's view: actions applied (true: the operator ended the mission), a view
  // published when due.
  bool OperatorStep();
  void PublishView(bool ended, const std::vector<graph::Link>& closures);

  MissionOptions options_;
  config::MissionConfig config_;
  MissionClock& clock_;
  double t0_s_;
  std::unique_ptr<SessionRecorder> recorder_;
  graph::Graph graph_;
  TeamBoard team_;  // the robots' positions, to mask them out of each other's scans
  std::vector<std::unique_ptr<LiveRobot>> robots_;
  std::vector<RobotLife> life_;
  std::vector<TagDropState> drops_;
  std::vector<LiveRobotStatus> statuses_;
  std::map<std::string, geometry::SE2> start_poses_;
  std::unique_ptr<ExplorationControl> control_;
  Autosaver autosaver_;
  OnlineCloser closer_{&graph_, &robots_, config_.slam};  // after robots_: joined before they go
  MissionWeb web_;
  bool export_pending_ = false;  // the operator asked for the outputs now
  SimClock sim_clock_;
  std::vector<RobotWatchdog> watchdogs_;
  double last_plan_sim_s_ = -1e300;
  double last_autosave_sim_s_ = 0.0;
  double last_landmark_check_s_ = -1e300;
  std::vector<LandmarkEstimate> landmarks_;
  double max_lag_s_ = 0.0;
  // MANIFOLD_DEBUG_EXPLORE set: every status also dumps the planner's view (exploration_debug.h).
  bool debug_explore_ = std::getenv("MANIFOLD_DEBUG_EXPLORE") != nullptr;
  int debug_index_ = 0;
  // Last, so that it stops first: it uses recorder_.
  std::unique_ptr<AbortWatch> abort_watch_;
};

void MissionRun::RefreshStatuses() {
  std::vector<double> times;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    statuses_[i] = robots_[i]->status();
    max_lag_s_ = std::max(max_lag_s_, statuses_[i].max_lag_s);
    times.push_back(statuses_[i].reading_sim_s);
    names.push_back(robots_[i]->spawn().name);
  }
  if (auto note = sim_clock_.Update(times, clock_.NowS(), names)) EmitStatus(*note);
  web_.Track();
}

bool MissionRun::OperatorStep() {
  const OperatorRequests asked = web_.ApplyActions(control_.get(), *recorder_,
                                                   [this](const std::string& l) { EmitStatus(l); });
  export_pending_ = export_pending_ || asked.export_now;
  if (export_pending_ && !autosaver_.busy()) {
    export_pending_ = false;
    autosaver_.Start(MakeJob("running"));
    EmitStatus("operator export: writing the outputs to " + options_.out_dir);
  }
  if (web_.Due(clock_.NowS())) PublishView(false, autosaver_.closures());
  return asked.end_mission;
}

void MissionRun::PublishView(bool ended, const std::vector<graph::Link>& closures) {
  MissionMoment m;
  m.wall_s = clock_.NowS();
  m.clock_s = SimElapsed();
  m.time_left_s = std::max(0.0, config_.duration_s - SimElapsed());
  m.session_s = recorder_->Now();
  m.ended = ended;
  web_.Publish(m, control_.get(), *graph_.Snapshot(), closures);
}

// A robot without an accepted scan for stall_after_s is stopped until good scans come back.
void MissionRun::WatchRobots() {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const WatchdogEvent e =
        watchdogs_[i].Step({config_.stall_after_s}, statuses_[i], clock_.NowS());
    const std::string& name = robots_[i]->spawn().name;
    if (e == WatchdogEvent::kStalled && !watchdogs_[i].spawned()) {
      RetrySpawn(i);
    } else if (e == WatchdogEvent::kStalled) {
      static_cast<void>(robots_[i]->Send(usarsim::Drive{}));
      life_[i].state = "stalled";
      EmitStatus(name + ": stalled, stopped (" + watchdogs_[i].reason() + ")");
    } else if (e == WatchdogEvent::kResumed) {
      life_[i].state = "resuming";
      EmitStatus(name + ": good scans again, driving on");
    }
  }
}

// A server refuses an INIT without a word, for instance when another robot stands on the start
// (a respawn after a lost connection, its teammate driving by): ask again, at most
// kMaxSpawnAsks times a session, each after another stall_after_s of silence.
void MissionRun::RetrySpawn(std::size_t i) {
  constexpr int kMaxSpawnAsks = 3;
  RobotLife& life = life_[i];
  if (life.session != statuses_[i].sessions) {
    life.session = statuses_[i].sessions;
    life.spawn_asks = 0;
  }
  life.state = "not spawned";
  std::string line = robots_[i]->spawn().name + ": " + watchdogs_[i].reason() +
                     "; its start: " + DescribeStart(robots_[i]->spawn());
  if (life.spawn_asks < kMaxSpawnAsks) {
    ++life.spawn_asks;
    line += "; asking again (" + std::to_string(life.spawn_asks) + " of " +
            std::to_string(kMaxSpawnAsks) + ")";
    if (Status st = robots_[i]->Spawn(start_poses_); !st) line += ": " + st.error().Message();
    watchdogs_[i].Rearm(clock_.NowS());
  }
  EmitStatus(line);
}

MissionProgress MissionRun::Progress() const {
  MissionProgress p;
  p.server = Server();
  p.sim_elapsed_s = SimElapsed();
  p.wall_elapsed_s = clock_.NowS() - t0_s_;
  p.session_clock_s = recorder_->Now();
  p.frontiers = control_ ? control_->planner().frontiers().size() : 0;
  p.free_area_m2 = control_ ? FreeAreaM2(control_->live_map().grid()) : 0.0;
  p.max_lag_s = max_lag_s_;
  p.session_records = recorder_->records();
  for (const auto& s : statuses_) p.slam_threads_s += s.slam_time_s;
  p.live_map_s = control_ ? control_->live_map_time_s() : 0.0;
  p.planner_s = control_ ? control_->planner_time_s() : 0.0;
  p.autosaves_s = autosaver_.time_s();
  const OnlineClosingStats online = closer_.stats();
  p.online_closings = online.passes;
  p.online_closure_links = online.links;
  p.online_closing_s = online.search_s;
  p.max_slam_parked_s = online.max_parked_s;
  return p;
}

std::vector<RobotReport> MissionRun::Reports() const {
  std::vector<RobotReport> out;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    out.push_back({robots_[i]->spawn().name, life_[i].state, statuses_[i], watchdogs_[i].stalls()});
  }
  return out;
}

void MissionRun::DropTags(const graph::GraphData& data) {
  if (!config_.rfid_drop.enabled) return;
  const double now = recorder_->Now();
  if (now - last_landmark_check_s_ >= 1.0) {
    landmarks_ = EstimateLandmarks(data);
    last_landmark_check_s_ = now;
  }
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const LiveRobotStatus& s = statuses_[i];
    if (!s.world_T_robot || life_[i].reconnect_pending || life_[i].gone) continue;
    if (!ShouldDropTag(config_.rfid_drop, drops_[i], s.mapping.distance_m,
                       s.world_T_robot->translation(), landmarks_)) {
      continue;
    }
    if (robots_[i]->Send(usarsim::Set{"RFIDReleaser", "Gun", "Release", std::nullopt})) {
      NoteTagDropped(drops_[i], s.mapping.distance_m);
    }
  }
}

void MissionRun::ControlStep() {
  const auto snapshot = graph_.Snapshot();
  std::vector<ExploringRobot> team;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const LiveRobotStatus& s = statuses_[i];
    const RobotSpawn& spawn = robots_[i]->spawn();
    ExploringRobot r{robots_[i]->id(), s.world_T_robot, {}, nullptr};
    if (auto it = start_poses_.find(spawn.start_tag.value_or("")); it != start_poses_.end()) {
      r.world_T_spawn = it->second;
    } else if (spawn.world_T_start) {
      r.world_T_spawn = *spawn.world_T_start;
    }
    const bool live = s.connection == ConnectionState::kConnected && !life_[i].reconnect_pending &&
                      !watchdogs_[i].stalled();
    if (live) r.live_scan = s.last_scan.get();
    team.push_back(r);
  }
  for (const DriveCommand& d : control_->Step(*snapshot, team, SimElapsed())) {
    life_[d.robot].state = d.command.state;
    usarsim::Drive drive;
    drive.left = d.command.wheels.left_radps;
    drive.right = d.command.wheels.right_radps;
    static_cast<void>(robots_[d.robot]->Send(drive));
  }
  // How an operator's goal ended goes to the status too: the view shows it only for a while.
  const auto& commands = control_->last_commands();
  for (std::size_t i = 0; i < commands.size() && i < life_.size(); ++i) {
    if (commands[i].note != life_[i].note && !commands[i].note.empty()) {
      EmitStatus(robots_[i]->spawn().name + ": " + commands[i].note);
    }
    life_[i].note = commands[i].note;
  }
  DropTags(*snapshot);
}

void MissionRun::PrintStatus() {
  if (debug_explore_) {
    std::vector<std::optional<geometry::Point2>> positions;
    for (const auto& st : statuses_) {
      positions.push_back(st.world_T_robot ? std::optional(st.world_T_robot->translation())
                                           : std::nullopt);
    }
    DebugExploration(control_->live_map().grid(), config_.exploration, positions,
                     options_.out_dir + "/debug_live_" + std::to_string(debug_index_++),
                     [this](const std::string& l) { EmitStatus(l); });
  }
  for (const auto& line : StatusLines(Progress(), graph_.Snapshot()->num_nodes(), Reports())) {
    EmitStatus(line);
  }
}

OutputJob MissionRun::MakeJob(const std::string& stop_reason) {
  OutputJob job;
  job.graph = graph_.Snapshot();
  for (const auto& r : robots_) {
    job.tracks.push_back({r->spawn().name, r->id(), r->TrajectoryPoses(), r->ReportedPoses()});
  }
  job.summary = SummaryYaml(stop_reason, Progress(), *job.graph, Reports());
  for (const auto& s : statuses_) {
    job.health.scans += s.scans_processed;
    job.health.failed_matches += s.mapping.slam.failures;
    job.health.tracks += s.mapping.tracks;
    job.health.distance_m += s.mapping.distance_m;
  }
  job.info.mission =
      options_.mission_name.empty() ? "mission at " + Server() : options_.mission_name;
  job.info.date_time = FormatWallClockNow("%Y-%m-%dT%H:%M:%SZ", true);
  job.info.mission_time_s = SimElapsed();
  return job;
}

Result<std::vector<config::MissionRobot>> MissionRun::OpenRecorder() {
  std::error_code ec;
  std::filesystem::create_directories(options_.out_dir, ec);
  if (ec) return Error{"cannot create the output folder: " + ec.message(), options_.out_dir};
  // Robot names are known before the start poses unless they come from robot_count.
  auto provisional = ResolveRobots(config_, {});
  if (!provisional || provisional->empty()) {
    return Error{"a mission needs at least one robot", "robots"};
  }
  std::string names;
  for (const auto& r : *provisional) names += (names.empty() ? "" : ",") + r.name;
  io::SessionMetadata metadata = {{"start_utc", FormatWallClockNow("%Y-%m-%dT%H:%M:%SZ", true)},
                                  {"server", Server()},
                                  {"robots", names},
                                  {kTeamMasksKey, "recorded"}};  // team_mask_log.h
  for (const auto& m : options_.metadata) metadata.push_back(m);
  auto recorder =
      SessionRecorder::Create(options_.out_dir + "/session.log", metadata, options_.overwrite);
  if (!recorder) return recorder.error();
  recorder_ = std::move(*recorder);
  // --force replaces the previous run: its log (above) and its other outputs, so that none of
  // its trajectories stays beside this run's (issue 13).
  if (options_.overwrite) {
    auto removed = ClearPreviousOutputs(options_.out_dir);
    if (!removed) return removed.error();
    if (const std::string line = ClearedOutputsLine(options_.out_dir, *removed); !line.empty()) {
      EmitStatus(line);
    }
  }
  if (options_.abort != nullptr && options_.on_abort) {
    abort_watch_ = std::make_unique<AbortWatch>(options_.abort, [this] {
      recorder_->RecordComment("aborted: the mission was given up at once");
      static_cast<void>(recorder_->Close());  // waits for a record being written, then seals
      options_.on_abort();
    });
  }
  return provisional;
}

void MissionRun::MakeRobots(const std::vector<config::MissionRobot>& robots) {
  RobotSessionOptions ro;
  ro.connection.host = config_.host;
  ro.connection.port = config_.port;
  ro.max_queued_events = options_.max_queued_events;
  ro.max_queued_bytes = options_.max_queued_bytes;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const config::MissionRobot& r = robots[i];
    robots_.push_back(std::make_unique<RobotSession>(
        RobotId{static_cast<std::uint32_t>(i)},
        RobotSpawn{r.name, r.class_name, r.start_tag, r.world_T_start}, ro, &graph_,
        config_.slam.slam, recorder_.get(), &team_));
  }
  life_.resize(robots_.size());
  drops_.resize(robots_.size());
  statuses_.resize(robots_.size());
  watchdogs_.resize(robots_.size());
}

// The start poses, then every robot resolved to one, connected and spawned.
Status MissionRun::SpawnTeam() {
  StartupOptions startup{Server(), options_.startup_timeout_s};
  auto poses = WaitForStartPoses(*robots_.front(), startup, clock_, options_.stop,
                                 [this](const std::string& l) { EmitStatus(l); });
  if (!poses) return poses.error();
  start_poses_ = poses->by_tag;
  auto resolved = ResolveRobots(config_, poses->tags);
  if (!resolved) return resolved.error();
  EmitStatus("server " + Server() + " has " + std::to_string(poses->tags.size()) +
             " start poses; spawning " + std::to_string(robots_.size()) + " robots");
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    // The resolved spawn fills in the start tags; the first robot is connected already (it
    // asked for the start poses).
    const config::MissionRobot& r = (*resolved)[i];
    robots_[i]->set_spawn({r.name, r.class_name, r.start_tag, r.world_T_start});
    if (i > 0) {
      if (Status st = robots_[i]->Connect(); !st) return st;
    }
    if (Status st = robots_[i]->Spawn(start_poses_); !st)
      EmitStatus(r.name + ": " + st.error().Message());
    life_[i].spawned = true;
  }
  control_ =
      std::make_unique<ExplorationControl>(robots_.size(), config_.exploration, options_.live_map);
  return OkStatus();
}

// The control loop; returns why it stopped.
std::string MissionRun::LoopUntilStopped() {
  const ReconnectPolicy reconnect{config_.reconnect, options_.reconnect_delay_s};
  const double loop_start_s = clock_.NowS();
  double last_flush = loop_start_s, last_status = loop_start_s;
  while (true) {
    RefreshStatuses();
    const double sim_t = SimElapsed();
    if (StopRequested()) return "stop requested";
    if (OperatorStep()) return "ended by the operator";
    if (sim_clock_.started() && sim_t >= config_.duration_s) return "duration";
    if (clock_.NowS() - loop_start_s >= config_.MaxWallS()) return "wall-clock limit";
    if (std::all_of(life_.begin(), life_.end(), [](const RobotLife& l) { return l.gone; })) {
      return "all robots lost";
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      HandleLostRobot(*robots_[i], life_[i], reconnect, start_poses_, clock_.NowS(),
                      [this](const std::string& l) { EmitStatus(l); });
    }
    WatchRobots();
    closer_.MaybeStart();
    if (sim_clock_.started() && sim_t - last_plan_sim_s_ >= options_.plan_period_sim_s) {
      last_plan_sim_s_ = sim_t;
      ControlStep();
    }
    if (clock_.NowS() - last_flush >= 0.5) {
      if (Status st = recorder_->Flush(); !st) spdlog::warn("{}", st.error().Message());
      last_flush = clock_.NowS();
    }
    if (config_.status_period_s > 0 && clock_.NowS() - last_status >= config_.status_period_s) {
      PrintStatus();
      last_status = clock_.NowS();
    }
    if (config_.autosave_period_s > 0 && sim_clock_.started() &&
        sim_t - last_autosave_sim_s_ >= config_.autosave_period_s) {
      last_autosave_sim_s_ = sim_t;
      if (!autosaver_.busy()) autosaver_.Start(MakeJob("running"));
    }
    clock_.SleepS(options_.control_period_s);
  }
}

Result<MissionSummary> MissionRun::Run() {
  auto robots = OpenRecorder();
  if (!robots) return robots.error();
  MakeRobots(*robots);
  if (Status st = SpawnTeam(); !st) {
    for (auto& r : robots_) r->StopSession();
    static_cast<void>(recorder_->Close());
    return st.error();
  }
  const std::string stop_reason = LoopUntilStopped();

  // Stop the robots, let the DRIVE reach the server, then end every session (each SLAM thread
  // drains its queue) and write the final outputs.
  EmitStatus(
      "stopping (" + stop_reason + ")" +
      (abort_watch_ ? "; a second stop exits at once, session.log kept, outputs not written" : ""));
  for (auto& r : robots_) static_cast<void>(r->Send(usarsim::Drive{}));
  clock_.SleepS(0.2);
  for (auto& r : robots_) r->StopSession();
  closer_.Join();
  autosaver_.Join();
  RefreshStatuses();
  control_->UpdateMap(*graph_.Snapshot());
  OutputJob job = MakeJob(stop_reason);
  const Status closed = recorder_->Close();
  WrittenOutputs written;
  if (job.graph->num_nodes() > 0) {
    auto outputs = autosaver_.Write(job);
    if (!outputs) return outputs.error();
    written = std::move(*outputs);
  }
  PublishView(true, written.closures);
  if (!closed) return closed.error();
  MissionSummary summary = MakeMissionSummary(stop_reason, Progress(), *job.graph, written.loops,
                                              autosaver_.started(), Reports());
  summary.health = written.health;
  return summary;
}

}  // namespace

Result<MissionSummary> RunMission(const MissionOptions& options) {
  MissionRun run(options);
  return run.Run();
}

}  // namespace manifold::station
