// A scripted LiveRobot for the tests of the mission's units: it records what it was asked to do
// and answers as the test sets it up, with no socket and no thread.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "station/live_robot.h"

namespace manifold::station::testing {

class FakeRobot final : public LiveRobot {
 public:
  explicit FakeRobot(std::string name, RobotId id = RobotId{0}) : id_(id) { spawn_.name = name; }

  Status Connect() override {
    ++connects;
    if (!connect_ok) return Error{"refused", spawn_.name};
    session_ended = false;
    ++status_.sessions;
    ++status_.connect_attempts;
    return OkStatus();
  }
  Status Spawn(const std::map<std::string, geometry::SE2>& poses) override {
    spawned_with.push_back(poses);
    return OkStatus();
  }
  Status Send(const usarsim::Message& message) override {
    if (session_ended) return Error{"no session", spawn_.name};
    sent.push_back(message);
    return OkStatus();
  }
  void StopSession() override {
    ++stops;
    session_ended = true;
  }
  bool SessionEnded() const override { return session_ended; }
  void JoinEnded() override { ++joins; }
  LiveRobotStatus status() const override { return status_; }
  std::map<std::string, geometry::SE2> StartPoses() const override {
    ++start_pose_polls;
    if (start_pose_polls == end_session_at_poll) session_ended = true;
    return start_pose_polls > polls_before_start_poses ? start_poses
                                                       : std::map<std::string, geometry::SE2>{};
  }
  std::vector<std::string> StartTags() const override { return start_tags; }
  std::vector<slam::TrajectoryEntry> TrajectoryPoses() const override { return {}; }
  std::unique_lock<std::mutex> ParkSlam() override {
    if (park_log != nullptr) park_log->push_back(id_.value);
    return std::unique_lock(*slam_mu);
  }
  void ResyncSlam(const graph::GraphData& refitted) override {
    resynced_nodes.push_back(refitted.num_nodes());
  }
  RobotId id() const override { return id_; }
  const RobotSpawn& spawn() const override { return spawn_; }
  void set_spawn(RobotSpawn spawn) override { spawn_ = std::move(spawn); }

  // The script.
  bool connect_ok = true;
  mutable bool session_ended = true;  // no session before Connect
  int end_session_at_poll = -1;       // the connection is lost at this StartPoses() poll
  int polls_before_start_poses = 0;
  std::map<std::string, geometry::SE2> start_poses;
  std::vector<std::string> start_tags;
  LiveRobotStatus status_;
  // What it was asked.
  int connects = 0, stops = 0, joins = 0;
  mutable int start_pose_polls = 0;
  std::vector<usarsim::Message> sent;
  std::vector<std::map<std::string, geometry::SE2>> spawned_with;
  std::vector<std::uint32_t>* park_log = nullptr;  // robot ids, in the order ParkSlam was called
  std::shared_ptr<std::mutex> slam_mu = std::make_shared<std::mutex>();  // what ParkSlam locks
  std::vector<std::size_t> resynced_nodes;         // the graph's nodes at each ResyncSlam

 private:
  RobotId id_;
  RobotSpawn spawn_;
};

}  // namespace manifold::station::testing
