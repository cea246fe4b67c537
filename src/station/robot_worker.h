// One robot of a live mission: its TCP session to the simulator (usarsim::client::Connection),
// its SLAM thread on the shared graph, and the bounded queue between them.
//
//   connection thread: line -> session log -> StreamDecoder -> queue (bounded; when full the
//                      oldest scan is dropped and counted, so memory never grows without bound)
//   SLAM thread:       queue -> RobotMapper (slam::RobotSlam + landmark sightings) -> graph
//   any thread:        Send() (recorded and fed to the decoder like received lines), status() (a copy)
//
// Every line is recorded and decoded under one per-robot lock, so the decoder sees this robot's
// lines in exactly the order of the session log, and a replay rebuilds the same track.
// A session ends when the connection is lost (or Stop); the SLAM thread then drains the queue
// and ends. StartSession() again reconnects and respawns: the new track is a new component.
// Readers (status, trajectory) take short copies and never wait for a SLAM step.
#pragma once

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "geometry/se2.h"
#include "graph/graph.h"
#include "scan/laser_scan.h"
#include "slam/robot_slam.h"
#include "station/robot_mapper.h"
#include "station/session_recorder.h"
#include "station/stream_decoder.h"
#include "usarsim/client/connection.h"

namespace manifold::station {

struct RobotSpawn {
  std::string name;
  std::string class_name = "USARBot.P2AT";
  std::optional<std::string> start_tag;        // INIT {Start tag}...
  std::optional<geometry::SE2> world_T_start;  // ...or INIT {Location} {Rotation}
};

struct WorkerOptions {
  usarsim::client::ConnectionOptions connection;
  std::size_t max_queued_events = 256;  // ~50 s of scans at 5 Hz
  double late_lag_s = 1.0;              // a scan processed later than this after receipt is late
};

struct WorkerStatus {
  usarsim::client::ConnectionState connection = usarsim::client::ConnectionState::kIdle;
  bool session_running = false;  // connected or connecting, or its SLAM thread still draining
  int sessions = 0;
  std::uint64_t connect_attempts = 0;  // of the current session
  std::size_t lines_received = 0, malformed_lines = 0;
  std::size_t scans_received = 0, scans_processed = 0, scans_dropped = 0;
  std::size_t queue_depth = 0, max_queue_depth = 0;
  std::size_t tags_released = 0, releases_failed = 0;
  MapperStats mapper;
  double last_lag_s = 0.0, max_lag_s = 0.0;  // receipt -> processed, wall seconds
  double slam_time_s = 0.0;  // wall time the SLAM thread spent processing (not waiting)
  std::size_t late_scans = 0;
  double last_scan_receive_s = -1.0;  // mission clock
  double sim_time_s = -1.0;           // latest sensor time
  std::optional<geometry::SE2> world_T_robot;
  std::shared_ptr<const scan::LaserScan> last_scan;
  std::string last_error;
};

class RobotWorker {
 public:
  RobotWorker(RobotId id, RobotSpawn spawn, WorkerOptions options, graph::Graph* graph,
              const slam::SlamOptions& slam, SessionRecorder* recorder);
  ~RobotWorker();  // StopSession()
  RobotWorker(const RobotWorker&) = delete;
  RobotWorker& operator=(const RobotWorker&) = delete;

  // Opens a new connection (retrying with backoff) and starts the SLAM thread. No INIT yet.
  Status Connect();
  // Sends INIT at the spawn (after the decoder learnt `start_poses`), then asks for the laser's
  // CONF and GEO. The lines wait in the send queue until the connection is up.
  Status Spawn(const std::map<std::string, geometry::SE2>& start_poses);
  // Encodes, records and queues one message for the server; the decoder reads the encoded line
  // too (INIT sets the start pose), in the session log's order. An error when no session runs.
  Status Send(const usarsim::Message& message);
  // Ends the session: closes the connection, lets the SLAM thread drain the queue, joins it.
  void StopSession();

  // True when the current session's connection has ended (lost or failed) or none was opened.
  bool SessionEnded() const;
  // Joins the SLAM thread of an ended session (after it drained the queue).
  void JoinEnded();

  // The start poses the server announced on this connection (empty until the NFO arrives).
  std::map<std::string, geometry::SE2> StartPoses() const;
  std::vector<std::string> StartTags() const;  // in the server's order
  // Connect, Spawn, Send, StopSession, JoinEnded and status: the control thread only.
  WorkerStatus status() const;
  // Every processed scan's pose relative to its node (all tracks), a copy.
  std::vector<slam::TrajectoryEntry> TrajectoryEntries() const;

  RobotId id() const { return id_; }
  const RobotSpawn& spawn() const { return spawn_; }
  // Where the next Spawn() puts the robot (same name).
  void set_spawn(RobotSpawn spawn) { spawn_ = std::move(spawn); }

 private:
  struct Queued {
    StreamEvent event;
    double receive_s = 0.0;
  };
  void OnLine(std::string_view line);
  void OnState(usarsim::client::ConnectionState state);
  void Push(StreamEvent event, double receive_s);
  // Releases the decoder's held readings of this robot into the queue (end of a session).
  void FlushDecoder();
  // The session clock (the recorder's), 0 without a recorder.
  double Now() const { return recorder_ != nullptr ? recorder_->Now() : 0.0; }
  void SlamLoop();

  RobotId id_;
  RobotSpawn spawn_;
  WorkerOptions options_;
  SessionRecorder* recorder_;
  RobotMapper mapper_;  // SLAM thread only (and after it is joined)

  std::unique_ptr<usarsim::client::Connection> connection_;
  std::thread slam_thread_;

  mutable std::mutex stream_mu_;  // recording + decoding order
  StreamDecoder decoder_;
  std::vector<StreamEvent> decoded_;

  mutable std::mutex mu_;  // queue and status
  std::condition_variable cv_;
  std::deque<Queued> queue_;
  bool session_ended_ = true;  // no more input for the SLAM thread
  bool connection_ended_ = true;
  WorkerStatus status_;
  std::vector<slam::TrajectoryEntry> trajectory_;
};

}  // namespace manifold::station
