// One robot of a live mission: its TCP session to the simulator (usarsim::client::Connection),
// its SLAM thread on the shared graph, and the bounded queue between them (live_robot.h says
// which methods are for which thread).
//
//   connection thread: line -> session log -> StreamDecoder -> queue (bounded in events and in
//                      bytes, input_queue.h; over either the oldest scan is dropped and counted,
//                      so memory never grows without bound)
//   SLAM thread:       queue -> RobotTracks (slam::RobotSlam + landmark sightings) -> graph
//                      (at the session's end it places the readings still waiting for a scan)
//   control thread:    Connect, Spawn, Send (recorded and fed to the decoder like received
//                      lines), StopSession, JoinEnded
//   The connection thread sends too, through the same Send: the laser's and victim sensors'
//   GETCONF / GETGEO again while the decoder still waits for the laser's replies (laser_reask.h:
//   a server that dropped them because they came before the robot existed).
//
// Every line is recorded and decoded under one per-robot lock, so the decoder sees this robot's
// lines in exactly the order of the session log, and a replay rebuilds the same track.
// A session ends when the connection is lost (or StopSession); the SLAM thread then drains the
// queue and ends. Connect() again reconnects and respawns: the new track is a new component.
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
#include "station/input_queue.h"
#include "station/laser_reask.h"
#include "station/record_budget.h"
#include "station/live_robot.h"
#include "station/robot_tracks.h"
#include "station/session_recorder.h"
#include "station/stream_decoder.h"
#include "usarsim/client/connection.h"

namespace manifold::station {

struct RobotSessionOptions {
  usarsim::client::ConnectionOptions connection;
  std::size_t max_queued_events = 256;  // ~50 s of scans at 5 Hz
  std::size_t max_queued_bytes = InputQueueOptions{}.max_bytes;  // input_queue.h
  double late_lag_s = 1.0;              // a scan processed later than this after receipt is late
};

class RobotSession final : public LiveRobot {
 public:
  // `team`, when given, is the mission's board of the robots' positions (team_board.h).
  RobotSession(RobotId id, RobotSpawn spawn, RobotSessionOptions options, graph::Graph* graph,
               const slam::SlamOptions& slam, SessionRecorder* recorder, TeamBoard* team = nullptr);
  ~RobotSession() override;  // StopSession()
  RobotSession(const RobotSession&) = delete;
  RobotSession& operator=(const RobotSession&) = delete;

  Status Connect() override;
  Status Spawn(const std::map<std::string, geometry::SE2>& start_poses) override;
  // The decoder reads the encoded line too (INIT sets the start pose), in the session log's
  // order; the line waits in the send queue until the connection is up.
  Status Send(const usarsim::Message& message) override;
  void StopSession() override;
  bool SessionEnded() const override;
  void JoinEnded() override;

  LiveRobotStatus status() const override;
  std::map<std::string, geometry::SE2> StartPoses() const override;
  std::vector<std::string> StartTags() const override;
  std::vector<slam::TrajectoryEntry> TrajectoryPoses() const override;
  ReportPoses ReportedPoses() const override;

  std::unique_lock<std::mutex> ParkSlam() override { return std::unique_lock(slam_mu_); }
  void ResyncSlam(const graph::GraphData& refitted) override;

  RobotId id() const override { return id_; }
  const RobotSpawn& spawn() const override { return spawn_; }
  void set_spawn(RobotSpawn spawn) override { spawn_ = std::move(spawn); }

 private:
  void OnLine(std::string_view line);
  void OnState(usarsim::client::ConnectionState state);
  void Push(StreamInput event, double receive_s);
  // The queue's depth, bytes and drops into the status; under mu_.
  void NoteQueue();
  // Takes the decoder's validation counts into the status and logs refusals (rate-limited);
  // under mu_.
  void NoteValidation(const ValidationStats& validation, double now);
  void RecordReceived(std::string_view line, bool usable, double now);
  void NoteUnrecorded(const std::optional<RecordBudget::Skipped>& skipped);
  // Releases the decoder's held readings of this robot into the queue (end of a session).
  void FlushDecoder();
  // The session clock (the recorder's), 0 without a recorder.
  double Now() const { return recorder_ != nullptr ? recorder_->Now() : 0.0; }
  void SlamLoop();
  // GETCONF and GETGEO of the laser and the victim sensors (after INIT, and asked again).
  Status AskSensorDescriptions();

  RobotId id_;
  RobotSpawn spawn_;
  RobotSessionOptions options_;
  SessionRecorder* recorder_;
  // Held by the SLAM thread around each input (mapper_ and the status it gives), and by the
  // online closer while it applies a refit (ParkSlam). Taken before mu_, never while holding it.
  std::mutex slam_mu_;
  RobotTracks mapper_;  // under slam_mu_: the SLAM thread's, and the closer's while parked

  std::unique_ptr<usarsim::client::Connection> connection_;
  std::thread slam_thread_;

  mutable std::mutex stream_mu_;  // recording + decoding order
  StreamDecoder decoder_;
  LaserReask reask_;  // under stream_mu_
  RecordBudget record_budget_;  // under stream_mu_: what of the unusable lines is recorded
  std::vector<StreamInput> decoded_;

  mutable std::mutex mu_;  // queue and status
  std::condition_variable cv_;
  InputQueue queue_;
  bool session_ended_ = true;  // no more input for the SLAM thread
  bool connection_ended_ = true;
  LiveRobotStatus status_;
  static constexpr double kValidationLogPeriodS = 5.0;
  double last_validation_log_s_ = -1e300;  // session clock, under mu_
  std::size_t unlogged_rejections_ = 0;
  std::vector<slam::TrajectoryEntry> trajectory_;
  ReportPoses report_;  // mapper_'s, copied as it grows
};

}  // namespace manifold::station
