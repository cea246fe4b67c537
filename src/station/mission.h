// A live mission (ARCHITECTURE.md, "Data flow"; issue: the operator station): one TCP session
// and one SLAM thread per robot on the shared manifold graph (robot_worker.h), autonomous
// frontier exploration driving the robots (exploration::ExplorationPlanner on a live map of the
// graph, live_map.h), RFID tags dropped by a policy, every line recorded to DIR/session.log,
// outputs and the judges' report autosaved and written at the end, status lines while it runs.
//
// The control loop runs on the calling thread: it asks the server for its start poses, spawns
// the robots, then every few tens of milliseconds plans, drives, reconnects lost robots, flushes
// the recording, prints status and starts autosaves (on their own thread, from a snapshot). It
// stops after `duration_s` simulation seconds (the server's Time, counted from the first sensor
// reading, jumps left out: sim_clock.h), after config.MaxWallS() of wall time, when *stop
// becomes true (SIGINT/SIGTERM), when the operator ends it, or when every robot is gone for
// good; it then stops the robots, drains the SLAM queues and writes the final outputs. A robot
// without an accepted scan for config.stall_after_s is stopped until good scans return
// (watchdog.h). With an operator view it publishes views and applies the operator's actions.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "common/result.h"
#include "grid/occupancy_grid.h"
#include "config/mission_config.h"
#include "station/health.h"
#include "station/mission_clock.h"
#include "station/operator_view.h"
#include "station/report_export.h"

namespace manifold::station {

struct MissionOptions {
  config::MissionConfig config;
  std::string out_dir;
  bool overwrite = false;                   // an existing DIR/session.log is replaced
  const std::atomic<bool>* stop = nullptr;  // e.g. set by a signal handler
  // Set (e.g. by a second signal) to give the mission up at once, whatever it is doing: a thread
  // of the mission (abort_watch.h) then closes session.log, its records whole and on disk, and
  // calls on_abort, which should not return (app/ exits the process; src/ never does). Both or
  // neither; the outputs not yet written are not (a replay of the log writes them).
  const std::atomic<bool>* abort = nullptr;
  std::function<void()> on_abort;
  MissionClock* clock = nullptr;            // wall time; null = the steady clock
  double startup_timeout_s = 0.0;           // wall s without start poses -> error; 0 = none
  double control_period_s = 0.02;           // wall
  double plan_period_sim_s = 0.1;           // drive commands at most this often (sim time)
  double reconnect_delay_s = 1.0;           // wall, before a lost robot reconnects
  std::size_t max_queued_events = 256;      // per robot, between connection and SLAM
  std::size_t max_queued_bytes = std::size_t{4} << 20;  // the same queue's bytes (input_queue.h)
  // The exploration's map: as fine as the exported one (doorways and gaps beside rubble are
  // tight for a 0.6 m robot), but beams used up to 8 m only, so
  // the known free space is dense (no speckled ray fans whose frontiers cannot be reached).
  grid::GridOptions live_map = [] {
    grid::GridOptions o;
    o.resolution_m = 0.05;
    o.max_range_m = 8.0;
    return o;
  }();
  // Status lines (default: spdlog info).
  std::function<void(const std::string&)> status;
  // Extra header lines of the session log (e.g. the world file).
  std::vector<std::pair<std::string, std::string>> metadata;
  // The operator's live view (operator_view.h, started by the caller): views published, actions
  // applied (operator_actions.h; "end_mission" stops the mission as "ended by the operator",
  // "export" writes the outputs now, as an autosave). Null: none.
  OperatorView* web = nullptr;
  // The judges' report in DIR/report/ at every autosave and at the end (report_export.h), and
  // the mission's name in its title (default: "mission at HOST:PORT").
  BundleOptions report;
  std::string mission_name;
};

struct RobotSummary {
  std::string name;
  double distance_m = 0.0;
  std::size_t scans_received = 0, scans_processed = 0, scans_dropped = 0;
  std::size_t nodes = 0, tracks = 0, sessions = 0, sightings = 0;
  std::size_t tags_released = 0, malformed_lines = 0, late_scans = 0;
  std::size_t readings_refused = 0, stalls = 0;
  double max_lag_s = 0.0;
  std::string final_state;
};

struct MissionSummary {
  std::string stop_reason;  // "duration", "wall-clock limit", "stop requested", "ended by the
                            // operator", "all robots lost"
  double sim_duration_s = 0.0;
  double wall_time_s = 0.0;
  std::size_t nodes = 0, links = 0, components = 0, landmarks = 0, autosaves = 0;
  std::size_t loop_links = 0;  // added by loop closing before the final outputs (all kinds)
  std::size_t online_closings = 0, online_closure_links = 0;  // while it ran (online_closer.h)
  std::size_t components_after_loop_closing = 0;
  std::size_t session_records = 0;
  double explored_area_m2 = 0.0;  // free cells of the final map
  double max_lag_s = 0.0;
  std::vector<RobotSummary> robots;
  Health health;  // what the result's own figures say of it (health.h)
};

// Runs a mission to its end. Errors: the output folder or session log cannot be made, a
// configured start tag the server does not have, no start poses within startup_timeout_s.
Result<MissionSummary> RunMission(const MissionOptions& options);

}  // namespace manifold::station
