// Loads a mission file (config/missions/<name>.yaml) in one validating layer, like every config
// (io/yaml_fields.h): unknown keys, wrong types and out-of-range values are errors naming the
// file and the key ("config/missions/office.yaml: robots[2].start").
//
//   server: {host: 127.0.0.1, port: 3000}
//   duration_s: 300            # simulation seconds (the server's Time)
//   autosave_period_s: 30      # simulation seconds; 0 = only at the end
//   status_period_s: 5         # wall seconds between status lines
//   stall_after_s: 3           # a robot with no accepted scan this long (wall or sim) is stopped
//   max_wall_s: 0              # wall-clock bound of the mission; 0 = 2 * duration_s + 60
//   slam_config: ../slam.yaml  # optional; relative to the mission file; default: built-in
//   reconnect: true            # a robot whose connection is lost reconnects and respawns
//   robots:                    # optional; without it --robots N picks the first N start poses
//     - {name: Alpha, class: USARBot.P2AT, start: Start1}
//     - {name: Bravo, location: [1.0, 2.0, 0.0]}   # world frame x, y (m), yaw (rad)
//   rfid_drop: {enabled: true, every_m: 6.0, min_spacing_m: 4.0, max_tags: 20}
//   robot_count: 2             # 1..32, used without `robots`; with them, their number
//   exploration:               # exploration::ExplorerOptions, one section per options struct
//     replan_period_s, retry_period_s, blacklist_radius_m, current_goal_bonus_m,
//     goal_explored_radius_m, scan_turn_radps
//     controller: {wheel_radius_m, wheel_separation_m, max_wheel_speed_radps, max_speed_mps,
//                  max_turn_radps, lookahead_m, goal_tolerance_m, rotate_in_place_rad,
//                  robot_radius_m, safety_distance_m, slow_distance_m, arc_horizon_s,
//                  min_arc_length_m, num_arcs, obstacle_range_m, stuck_window_s,
//                  stuck_progress_m, recovery_backup_s, recovery_backup_mps, recovery_turn_s,
//                  recovery_turn_radps}
//     cost_grid: {resolution_m, robot_radius_m, inflation_margin_m, penalty_distance_m,
//                 penalty_weight, unknown_is_traversable}
//     frontier: {eight_neighbour_unknown, min_size_cells, min_size_m, goal_search_radius_m}
//     plan: {snap_radius_m}
//     assignment: {gain_per_m, max_gain_m, spread_radius_m, spread_penalty_m, share_frontiers}
//   web:                       # the operator's live view (issue 16), a page at http://host:port/
//     enabled: true            # false: no web server
//     host: 127.0.0.1          # bind address; another than loopback needs the token to view
//     port: 8080               # 0: any free port
//     port_fallback: true      # port taken: the next 9, then any free one (the URL tells)
//     token: ""                # the operator's token for actions; empty: generated, printed
//     max_viewers: 8
//
// Every key is optional; absent keys keep the defaults of the structs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "exploration/explorer.h"
#include "config/yaml_fields.h"
#include "geometry/se2.h"
#include "config/slam_config.h"

namespace manifold::config {

struct MissionRobot {
  std::string name;                           // a valid session-log robot name
  std::string class_name = "USARBot.P2AT";
  std::optional<std::string> start_tag;       // one of the server's start poses...
  std::optional<geometry::SE2> world_T_start;  // ...or an explicit world pose (not both)
};

struct RfidDropPolicy {
  bool enabled = true;
  double every_m = 6.0;        // distance travelled since the last drop
  double min_spacing_m = 4.0;  // no drop within this distance of a known tag
  int max_tags = 20;           // per robot (the server's releaser holds 20)
};

// Measured on recorded office missions (replayed with each variant; closing notes of the
// station issue and of issue 12), and kept apart from config/slam.yaml because the public logs
// measured otherwise (issue 12's note has both tables; scripts/slam_sweep.sh gives the logs'
// side), four settings (and online closing off):
//  - the prediction kept along corridors (intel 0.077 -> 0.562 m with it, 2 false closures);
//  - a match more than 0.15 m from the odometry's step refused, and one that never settled
//    (intel 0.077 -> 10.7 m, aces 0.185 -> 4.6 m with the 0.15 m gate: real odometry is off by
//    more per metre-long step; the recorded large1 mission 0.119 -> 0.150 m without it);
//  - proximity closures also to the own track's nodes 3 or more nodes back, not 30 (the
//    heading error of a lone robot's chain was behind the worst maps; on the keyframe logs,
//    whose nodes are a metre apart, closures 3 nodes apart slide along corridors: aces
//    0.185 -> 0.334 m, intel 2 and acapulco 3 false closures);
//  - online closing passes close through landmarks only: those proximity closures, found from
//    a graph that has not yet grown the nodes that would contradict a wrong one, stay in the
//    live graph where no later audit drops them (office, 4 robots, seeds 1-10 of
//    scripts/live_series.sh: with them online, mean worst RMSE 0.075 m live; those sessions
//    replayed: 0.060 m with landmark closures only online, 0.066 m with no online closing;
//    seeds 1 and 4 replayed with them online: 0.119 and 0.210 m). Replays of CARMEN logs
//    close online through proximity too (their figures are this stop's defaults).
//    And online closing is off by default in live missions (online_every_nodes 0; 25 turns
//    it on): replaying recorded live sessions with the final settings of issue 12's stop, on the
//    same inputs (scripts/replay_series.sh), landmark closing online gave maps/large mean worst
//    RMSE 0.094 m (seed 1: 0.361 m) against 0.065 m without, office 0.071 against 0.068 m.
// The rest (the motion prior, other robots left out of matching) is chosen from the input
// (ChooseForInput), as for any input.
inline SlamConfig DefaultMissionSlamConfig() {
  SlamConfig c = DefaultSlamConfig();
  c.slam.degenerate_keeps_prediction = true;
  c.slam.odometry_gate_m = 0.15;
  c.slam.odometry_gate_unsettled = true;
  c.loop_closure.proximity_min_node_gap = 3;
  c.online_proximity = false;
  c.online_every_nodes = 0;
  return c;
}

// Exploration defaults of live missions, measured on the office world (4 robots, 300 s;
// closing note of the station issue): faster driving, no chasing of frontiers under 1 m, a
// planning grid as fine as the map (gaps beside rubble are tight for a 0.6 m robot), and
// robots kept farther apart.
inline exploration::ExplorerOptions DefaultMissionExploration() {
  exploration::ExplorerOptions e;
  e.controller.max_speed_mps = 0.65;
  e.frontier.min_size_m = 1.0;
  e.cost_grid.resolution_m = 0.05;
  e.cost_grid.inflation_margin_m = 0.02;
  e.assignment.spread_radius_m = 8.0;
  e.assignment.spread_penalty_m = 20.0;
  e.assignment.max_gain_m = 10.0;
  return e;
}

// The operator's live web view of a mission (station/operator_view.h, web/server.h).
struct WebConfig {
  bool enabled = true;
  std::string host = "127.0.0.1";
  int port = 8080;  // 0 = any free port
  bool port_fallback = true;
  std::string token;  // empty: generated at start
  int max_viewers = 8;
};

struct MissionConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 3000;
  double duration_s = 300.0;
  double autosave_period_s = 30.0;
  double status_period_s = 5.0;
  // The watchdog (station/watchdog.h): no accepted scan for this long, of wall or sim time, and
  // the robot is sent a stop DRIVE until good data returns.
  double stall_after_s = 3.0;
  // The mission ends after this much wall time whatever the server's clock says; 0: twice the
  // duration plus a minute (a server at half speed still finishes). MaxWallS() resolves it.
  double max_wall_s = 0.0;
  double MaxWallS() const { return max_wall_s > 0.0 ? max_wall_s : 2.0 * duration_s + 60.0; }
  bool reconnect = true;
  std::vector<MissionRobot> robots;  // empty: spawn robot_count robots at the first start poses
  int robot_count = 2;               // used when `robots` is empty; else robots.size()
  RfidDropPolicy rfid_drop;
  WebConfig web;
  exploration::ExplorerOptions exploration = DefaultMissionExploration();
  // The mission's built-in SLAM defaults (DefaultMissionSlamConfig) differ from the replay's in
  // four settings, and close no loops online. A slam_config file replaces them (its absent keys
  // take config/slam.yaml's defaults; config/missions/slam-live.yaml holds these).
  // ChooseForInput then picks the rest.
  SlamConfig slam = DefaultMissionSlamConfig();
  std::string slam_config_path;  // as resolved, empty for the built-in defaults
};

// The defaults, unchanged.
MissionConfig DefaultMissionConfig();

// Reads a mission file over the defaults. Robot names must be unique and valid session-log
// names without braces (INIT's {Name ...} cannot carry one); a robot gives `start` or
// `location`, not both (neither: the next unused start pose); no start tag is given twice.
Result<MissionConfig> LoadMissionConfig(const std::string& yaml_path);

// The file's text for the table keys of `config` (not `robots`; `slam_config` as resolved),
// which LoadMissionConfig reads back to the same values.
std::string WriteMissionConfig(const MissionConfig& config);

// The key table over `c` (port and the slam_config path through `port` and `slam_config`).
Section MissionConfigSection(MissionConfig& c, int& port, std::string& slam_config);

// An operator token may hold letters, digits and -._~ (it travels in URLs); "" is fine.
Status CheckWebToken(const std::string& token);

// "host:port" -> host, port; an Error naming `text` when malformed (port 1..65535).
Status ParseHostPort(const std::string& text, std::string* host, std::uint16_t* port);

}  // namespace manifold::config
