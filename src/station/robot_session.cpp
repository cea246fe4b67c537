#include "station/robot_session.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

#include "usarsim/dialect.h"
#include "usarsim/frames.h"
#include "usarsim/messages.h"

namespace manifold::station {

using usarsim::client::ConnectionState;

namespace {

// Appends what `from` has beyond `to` (both only grow).
template <typename T>
void AppendNew(const std::vector<T>& from, std::vector<T>& to) {
  to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(to.size()), from.end());
}

// The same for every list of the report poses; takes the latest settings.
void CopyNewReportPoses(const ReportPoses& from, ReportPoses& to) {
  AppendNew(from.victim_sensor, to.victim_sensor);
  AppendNew(from.victim_parts, to.victim_parts);
  AppendNew(from.tag_releases, to.tag_releases);
  to.victim_sensor_settings = from.victim_sensor_settings;
}

std::string_view StripLineEnd(std::string_view line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  return line;
}

}  // namespace

RobotSession::RobotSession(RobotId id, RobotSpawn spawn, RobotSessionOptions options,
                           graph::Graph* graph, const slam::SlamOptions& slam,
                           SessionRecorder* recorder, TeamBoard* team)
    : id_(id),
      spawn_(std::move(spawn)),
      options_(std::move(options)),
      recorder_(recorder),
      mapper_(id, spawn_.name, graph, slam, team),
      queue_(InputQueueOptions{options_.max_queued_events, options_.max_queued_bytes}) {
  options_.connection.label = spawn_.name;
  if (recorder_ != nullptr && team != nullptr) {
    // The positions each scan is masked with go into the session log, for an exact replay.
    mapper_.RecordMasksWith([this](double time_s, const std::vector<geometry::Point2>& others) {
      recorder_->RecordComment(FormatTeamMask(spawn_.name, time_s, others));
    });
  }
}

RobotSession::~RobotSession() { StopSession(); }

Status RobotSession::Connect() {
  StopSession();
  {
    std::lock_guard lock(mu_);
    session_ended_ = false;
    connection_ended_ = false;
    ++status_.sessions;
    status_.session_running = true;
    status_.connection = ConnectionState::kConnecting;
  }
  usarsim::client::ConnectionCallbacks callbacks;
  callbacks.on_line = [this](std::string_view line, double) { OnLine(line); };
  callbacks.on_state = [this](ConnectionState state) { OnState(state); };
  callbacks.on_error = [this](const Error& error) {
    spdlog::warn("{}", error.Message());
    std::lock_guard lock(mu_);
    status_.last_error = error.Message();
  };
  connection_ = std::make_unique<usarsim::client::Connection>(options_.connection, callbacks);
  slam_thread_ = std::thread([this] { SlamLoop(); });
  if (Status st = connection_->Start(); !st) {
    StopSession();
    return st;
  }
  return OkStatus();
}

Status RobotSession::Spawn(const std::map<std::string, geometry::SE2>& start_poses) {
  {
    std::lock_guard lock(stream_mu_);
    decoder_.SetStartPoses(start_poses);
    reask_ = LaserReask{};  // a new spawn: its own asks
  }
  usarsim::Init init;
  init.class_name = spawn_.class_name;
  init.name = spawn_.name;
  if (spawn_.start_tag) {
    init.start = spawn_.start_tag;
  } else if (spawn_.world_T_start) {
    const usarsim::Pose3 wire = usarsim::WorldSE2ToWire(*spawn_.world_T_start);
    init.location = wire.location;
    init.rotation = wire.orientation;
  }
  if (Status st = Send(init); !st) return st;
  return AskSensorDescriptions();
}

Status RobotSession::AskSensorDescriptions() {
  // The laser's CONF and GEO (its limits and mount), then the victim sensors' (their range, field
  // of view and mount: the cleared area of the report). A server without the sensor says nothing.
  for (const char* type : {"RangeScanner", "VictRFID", "VictSensor"}) {
    if (Status st = Send(usarsim::GetConf{type, std::nullopt}); !st) return st;
    if (Status st = Send(usarsim::GetGeo{type, std::nullopt}); !st) return st;
  }
  return OkStatus();
}

Status RobotSession::Send(const usarsim::Message& message) {
  usarsim::client::Connection* connection = connection_.get();
  if (connection == nullptr || SessionEnded()) {
    return Error{"no session", spawn_.name};
  }
  const std::string encoded = usarsim::Encode(message);
  const std::string_view line = StripLineEnd(encoded);
  std::vector<StreamInput> events;
  {
    std::lock_guard lock(stream_mu_);
    if (recorder_ != nullptr) recorder_->Record(spawn_.name, io::Direction::kSent, line);
    // The decoder gets the line as the replay will read it back (numbers rounded as sent),
    // not `message`: a location spawn must give the same start pose live and in replay.
    static_cast<void>(decoder_.Feed(spawn_.name, line, &events));
  }
  // A sent INIT may release readings the decoder held for the previous spawn (stream_decoder.h):
  // they go to the SLAM thread as the replay of this line gives them.
  const double now = Now();
  for (auto& e : events) Push(std::move(e), now);
  return connection->Send(line);
}

void RobotSession::OnLine(std::string_view line) {
  const double now = Now();
  std::unique_lock stream(stream_mu_);
  decoded_.clear();
  auto message = usarsim::Decode(line);
  const bool command = message && IsClientCommand(*message);  // from a server: not decoded
  Status st = !message  ? Status(message.error())
              : command ? OkStatus()
                        : decoder_.Feed(spawn_.name, *message, &decoded_);
  RecordReceived(line, st.ok(), now);
  const ValidationStats* validation = decoder_.validation(spawn_.name);
  const std::optional<double> reading_s = st && message ? ReadingTime(*message) : std::nullopt;
  const bool ask_again =
      reading_s && reask_.Step(decoder_.AwaitingLaserReplies(spawn_.name), *reading_s);
  bool res_ok = false, res_failed = false;
  if (message) {
    if (const auto* res = std::get_if<usarsim::Res>(&*message); res && res->type == "RFIDReleaser") {
      (res->status == "OK" ? res_ok : res_failed) = true;
    }
  }
  {
    std::lock_guard lock(mu_);
    ++status_.lines_received;
    status_.server_commands += command ? 1 : 0;
    if (!st && !IsRejection(st.error())) {
      if (status_.malformed_lines++ < 5) {
        spdlog::warn("{}: skipped a malformed line: {}", spawn_.name, st.error().Message());
      }
    }
    if (status_.dialect.empty()) {
      if (const auto dialect = decoder_.dialect(spawn_.name)) {
        status_.dialect = std::string(usarsim::DialectName(*dialect));
        spdlog::info("{}: the server speaks the {} dialect", spawn_.name, status_.dialect);
      }
    }
    if (validation != nullptr) NoteValidation(*validation, now);
    if (reading_s) status_.reading_sim_s = *reading_s;
    status_.tags_released += res_ok ? 1 : 0;
    status_.releases_failed += res_failed ? 1 : 0;
    status_.laser_reasks += ask_again ? 1 : 0;
  }
  for (auto& e : decoded_) Push(std::move(e), now);
  const int asked = reask_.asked();
  stream.unlock();  // Send records and decodes under it
  if (ask_again) {
    spdlog::warn(
        "{}: the server has not answered GETCONF/GETGEO of the laser while it streams "
        "readings (sent before the robot existed?): asking again ({} of {})",
        spawn_.name, asked, LaserReaskOptions{}.max_asks);
    if (Status sent = AskSensorDescriptions(); !sent) spdlog::warn("{}", sent.error().Message());
  }
}

// Under stream_mu_, in stream order: a line the decoder took is recorded; one it refused or
// could not parse within the budget (record_budget.h), the rest said in a comment.
void RobotSession::RecordReceived(std::string_view line, bool usable, double now) {
  if (recorder_ == nullptr) return;
  if (usable || record_budget_.Allow(now, line.size())) {
    recorder_->Record(spawn_.name, io::Direction::kReceived, line);
  }
  NoteUnrecorded(record_budget_.TakeSkipped(now));
}

void RobotSession::NoteUnrecorded(const std::optional<RecordBudget::Skipped>& skipped) {
  if (!skipped || recorder_ == nullptr) return;
  const std::string text = spawn_.name + ": " + std::to_string(skipped->lines) +
                           " received lines the station refused or could not parse (" +
                           std::to_string(skipped->bytes) + " bytes) not recorded";
  recorder_->RecordComment(text);
  spdlog::warn("{} in session.log (at most {} such lines per {} s are)", text,
               RecordBudgetOptions{}.lines, RecordBudgetOptions{}.window_s);
}

void RobotSession::NoteValidation(const ValidationStats& v, double now) {
  const ValidationStats& before = status_.validation;
  if (v.rejected == before.rejected && v.reanchors == before.reanchors) return;
  const std::size_t rejected = v.rejected - before.rejected;
  status_.validation = v;
  // At most one line every few seconds per robot, saying how many were refused meanwhile.
  unlogged_rejections_ += rejected;
  if (now - last_validation_log_s_ < kValidationLogPeriodS && rejected > 0) return;
  last_validation_log_s_ = now;
  spdlog::warn("{}: {}{}", spawn_.name, v.last_problem,
               unlogged_rejections_ > 1
                   ? " (" + std::to_string(unlogged_rejections_) + " readings refused)"
                   : std::string());
  unlogged_rejections_ = 0;
}

void RobotSession::Push(StreamInput event, double receive_s) {
  {
    std::lock_guard lock(mu_);
    if (const auto* scan = std::get_if<ScanInput>(&event)) {
      ++status_.scans_received;
      status_.last_scan_receive_s = receive_s;
      // The latest, not the largest: a restarted server's clock starts again (sim_clock.h).
      status_.sim_time_s = scan->scan->timestamp_s;
    }
    queue_.Push(QueuedInput{std::move(event), receive_s});
    NoteQueue();
  }
  cv_.notify_one();
}

void RobotSession::NoteQueue() {
  const InputQueueStats& q = queue_.stats();
  status_.queue_depth = q.depth;
  status_.max_queue_depth = q.max_depth;
  status_.queue_bytes = q.bytes;
  status_.max_queue_bytes = q.max_bytes;
  status_.scans_dropped = q.scans_dropped;
  status_.scans_dropped_for_bytes = q.scans_dropped_for_bytes;
}

void RobotSession::FlushDecoder() {
  const double now = Now();
  std::vector<StreamInput> held;
  {
    std::lock_guard stream(stream_mu_);
    decoder_.Flush(spawn_.name, &held);
    NoteUnrecorded(record_budget_.TakeSkipped(now, true));
  }
  for (auto& e : held) Push(std::move(e), now);
}

void RobotSession::OnState(ConnectionState state) {
  // Readings still held for the laser's CONF / GEO, and the last scan held for its odometry,
  // go to this session's SLAM thread before it is told to end (the replay releases them at the
  // robot's next INIT or the end of the log).
  if (state == ConnectionState::kDisconnected || state == ConnectionState::kFailed) FlushDecoder();
  {
    std::lock_guard lock(mu_);
    status_.connection = state;
    if (state == ConnectionState::kDisconnected || state == ConnectionState::kFailed) {
      connection_ended_ = true;
      session_ended_ = true;
    }
  }
  if (state == ConnectionState::kDisconnected || state == ConnectionState::kFailed) {
    cv_.notify_all();
  }
}

void RobotSession::SlamLoop() {
  std::unique_lock lock(mu_);
  while (true) {
    cv_.wait(lock, [this] { return !queue_.empty() || session_ended_; });
    std::optional<QueuedInput> popped = queue_.Pop();
    if (!popped) break;
    QueuedInput q = std::move(*popped);
    NoteQueue();
    lock.unlock();
    {
      // Parked here, between inputs, while the online closer applies a refit.
      std::lock_guard park(slam_mu_);
      const bool is_scan = std::holds_alternative<ScanInput>(q.event);
      const auto work_start = std::chrono::steady_clock::now();
      mapper_.OnInput(q.event);
      MappingStats stats = mapper_.stats();
      const slam::TrajectoryEntry* entry = is_scan ? mapper_.last_entry() : nullptr;
      const double lag = recorder_ != nullptr ? Now() - q.receive_s : 0.0;
      const double work_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - work_start).count();

      lock.lock();
      status_.mapping = stats;
      status_.slam_time_s += work_s;
      if (is_scan) {
        ++status_.scans_processed;
        status_.last_lag_s = lag;
        status_.max_lag_s = std::max(status_.max_lag_s, lag);
        if (lag > options_.late_lag_s) ++status_.late_scans;
        status_.world_T_robot = mapper_.world_T_robot();
        status_.last_scan = mapper_.last_scan();
        if (entry != nullptr) trajectory_.push_back(*entry);
      }
      CopyNewReportPoses(mapper_.report_poses(), report_);
      lock.unlock();
    }
    lock.lock();
  }
  // No more scans of this spawn: what still waits for one takes the last scan's pose.
  lock.unlock();
  std::lock_guard park(slam_mu_);
  mapper_.FinishTrack();
  const MappingStats stats = mapper_.stats();
  lock.lock();
  status_.mapping = stats;
  CopyNewReportPoses(mapper_.report_poses(), report_);
  status_.session_running = false;
}

void RobotSession::ResyncSlam(const graph::GraphData& refitted) {
  // The closer holds slam_mu_ (ParkSlam): mapper_ is its own until it unparks.
  mapper_.Resync(refitted);
  if (!mapper_.started()) return;
  std::lock_guard lock(mu_);
  status_.world_T_robot = mapper_.world_T_robot();
}

bool RobotSession::SessionEnded() const {
  std::lock_guard lock(mu_);
  return connection_ended_;
}

void RobotSession::JoinEnded() {
  if (SessionEnded() && slam_thread_.joinable()) {
    {
      std::lock_guard lock(mu_);
      session_ended_ = true;
    }
    cv_.notify_all();
    slam_thread_.join();
    if (connection_) connection_->Stop();
  }
}

void RobotSession::StopSession() {
  if (connection_) connection_->Stop();
  FlushDecoder();
  {
    std::lock_guard lock(mu_);
    connection_ended_ = true;
    session_ended_ = true;
    if (status_.connection != ConnectionState::kDisconnected &&
        status_.connection != ConnectionState::kFailed && connection_) {
      status_.connection = ConnectionState::kStopped;
    }
  }
  cv_.notify_all();
  if (slam_thread_.joinable()) slam_thread_.join();
  {
    std::lock_guard lock(mu_);
    status_.session_running = false;
    if (connection_) status_.connect_attempts = connection_->counters().connect_attempts;
  }
}

std::map<std::string, geometry::SE2> RobotSession::StartPoses() const {
  std::lock_guard lock(stream_mu_);
  return decoder_.start_poses();
}

std::vector<std::string> RobotSession::StartTags() const {
  std::lock_guard lock(stream_mu_);
  return decoder_.start_tags();
}

LiveRobotStatus RobotSession::status() const {
  LiveRobotStatus s;
  {
    std::lock_guard lock(mu_);
    s = status_;
  }
  if (connection_ && s.session_running) s.connect_attempts = connection_->counters().connect_attempts;
  return s;
}

std::vector<slam::TrajectoryEntry> RobotSession::TrajectoryPoses() const {
  std::lock_guard lock(mu_);
  return trajectory_;
}


ReportPoses RobotSession::ReportedPoses() const {
  std::lock_guard lock(mu_);
  return report_;
}

}  // namespace manifold::station
