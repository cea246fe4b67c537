// One robot of a live mission as the mission's control units see it (startup, reconnection,
// tag drops, driving, status): its spawn, its sessions with the server and what it reports.
// RobotSession (robot_session.h) is the real one, over TCP with a SLAM thread; the units' tests
// drive fakes.
//
// Threads: every method is for the control thread only (the one that runs the mission), but
// StartPoses(), StartTags(), TrajectoryPoses() and ReportedPoses(), which any thread may call (they
// return copies under the robot's locks), and ParkSlam() / ResyncSlam(), for the online loop
// closer's thread (online_closer.h).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/ids.h"
#include "common/result.h"
#include "geometry/se2.h"
#include "graph/graph_data.h"
#include "scan/laser_scan.h"
#include "slam/robot_slam.h"
#include "station/reading_validator.h"
#include "station/robot_tracks.h"
#include "usarsim/client/connection.h"
#include "usarsim/messages.h"

namespace manifold::station {

struct RobotSpawn {
  std::string name;
  std::string class_name = "USARBot.P2AT";
  std::optional<std::string> start_tag;        // INIT {Start tag}...
  std::optional<geometry::SE2> world_T_start;  // ...or INIT {Location} {Rotation}
};

struct LiveRobotStatus {
  usarsim::client::ConnectionState connection = usarsim::client::ConnectionState::kIdle;
  bool session_running = false;  // connected or connecting, or its SLAM thread still draining
  int sessions = 0;
  std::uint64_t connect_attempts = 0;  // of the current session
  std::size_t lines_received = 0, malformed_lines = 0;
  std::string dialect;  // the server's ("udk" or "ut2004"), once its lines have told it
  std::size_t server_commands = 0;  // client commands the server sent (recorded, not decoded)
  ValidationStats validation;       // readings refused by the edge check (reading_validator.h)
  std::size_t scans_received = 0, scans_processed = 0, scans_dropped = 0;
  std::size_t queue_depth = 0, max_queue_depth = 0;
  std::size_t queue_bytes = 0, max_queue_bytes = 0;  // input_queue.h's InputBytes
  std::size_t scans_dropped_for_bytes = 0;           // of scans_dropped: over the byte bound
  std::size_t tags_released = 0, releases_failed = 0;
  std::size_t laser_reasks = 0;  // GETCONF/GETGEO of the laser sent again (laser_reask.h)
  MappingStats mapping;
  double last_lag_s = 0.0, max_lag_s = 0.0;  // receipt -> processed, wall seconds
  double slam_time_s = 0.0;  // wall time the SLAM thread spent processing (not waiting)
  std::size_t late_scans = 0;
  double last_scan_receive_s = -1.0;  // mission clock
  double sim_time_s = -1.0;           // the latest scan's sensor time (this session's clock)
  double reading_sim_s = -1.0;        // the latest accepted reading's sensor time, any kind
  std::optional<geometry::SE2> world_T_robot;
  std::shared_ptr<const scan::LaserScan> last_scan;
  std::string last_error;
};

class LiveRobot {
 public:
  virtual ~LiveRobot() = default;

  // Opens a new session (connection retried with backoff; its SLAM thread started). No INIT.
  virtual Status Connect() = 0;
  // Sends INIT at the spawn (`start_poses`: the server's, by tag), then asks for the laser's
  // and the victim sensors' (VictRFID, VictSensor) CONF and GEO.
  virtual Status Spawn(const std::map<std::string, geometry::SE2>& start_poses) = 0;
  // Encodes, records and queues one message for the server. An error when no session runs.
  virtual Status Send(const usarsim::Message& message) = 0;
  // Ends the session: closes the connection, lets the SLAM thread drain its queue, joins it.
  virtual void StopSession() = 0;
  // True when the session's connection has ended (lost or failed) or none was opened.
  virtual bool SessionEnded() const = 0;
  // Joins the SLAM thread of an ended session (after it drained the queue).
  virtual void JoinEnded() = 0;

  virtual LiveRobotStatus status() const = 0;
  // The start poses the server announced on this robot's connection (empty until they come),
  // and their tags in the server's order.
  virtual std::map<std::string, geometry::SE2> StartPoses() const = 0;
  virtual std::vector<std::string> StartTags() const = 0;
  // Every processed scan's pose relative to its node (all sessions), a copy.
  virtual std::vector<slam::TrajectoryEntry> TrajectoryPoses() const = 0;
  // The victim-sensor and tag-release poses and the victim sensor's view (all sessions), a copy
  // (none for a robot that keeps no report, as the units' fakes).
  virtual ReportPoses ReportedPoses() const { return {}; }

  // Online loop closing: the robot's SLAM thread stays parked between two inputs while the
  // returned lock is held (an empty lock for a robot without one, as the units' fakes).
  virtual std::unique_lock<std::mutex> ParkSlam() { return {}; }
  // With ParkSlam's lock held: the graph's poses were refitted (`refitted`, a snapshot of the
  // live graph after the refit); the SLAM goes on from its node's new pose.
  virtual void ResyncSlam(const graph::GraphData& refitted) { static_cast<void>(refitted); }

  virtual RobotId id() const = 0;
  virtual const RobotSpawn& spawn() const = 0;
  // Where the next Spawn() puts the robot (same name).
  virtual void set_spawn(RobotSpawn spawn) = 0;
};

}  // namespace manifold::station
