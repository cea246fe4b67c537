#include "station/mission_report.h"

#include "io/flat_yaml.h"
#include "common/text.h"
#include "station/outputs.h"

namespace manifold::station {

namespace {

std::string Num(double v, int decimals = 2) { return FixedDecimals(v, decimals); }
std::string KiB(std::size_t bytes) { return std::to_string((bytes + 1023) / 1024) + " KiB"; }

std::string RobotLine(const RobotReport& r, double now_s) {
  const LiveRobotStatus& s = r.status;
  std::string line = "  " + r.name + ": " + ToString(s.connection) + ", " + r.state;
  line += "; nodes " + std::to_string(s.mapping.slam.nodes) + ", " + Num(s.mapping.distance_m, 1) +
          " m, queue " + std::to_string(s.queue_depth) + " (" + KiB(s.queue_bytes) + "), lag " + Num(s.last_lag_s, 2) +
          " s (max " + Num(s.max_lag_s, 2) + ")";
  line += ", last scan " + (s.last_scan_receive_s < 0 ? std::string("never")
                                                      : Num(now_s - s.last_scan_receive_s, 1) +
                                                            " s ago");
  if (s.scans_dropped > 0) {
    line += ", " + std::to_string(s.scans_dropped) + " scans dropped";
    if (s.scans_dropped_for_bytes > 0) {
      line += " (" + std::to_string(s.scans_dropped_for_bytes) + " over the queue's byte bound)";
    }
  }
  if (s.late_scans > 0) line += ", FALLING BEHIND (" + std::to_string(s.late_scans) + " late)";
  if (s.malformed_lines > 0) line += ", " + std::to_string(s.malformed_lines) + " malformed";
  if (s.validation.rejected > 0) {
    line += ", " + std::to_string(s.validation.rejected) + " readings refused (latest " +
            s.validation.last_problem + ")";
  }
  return line;
}

std::string RobotYaml(const RobotReport& r) {
  const LiveRobotStatus& s = r.status;
  return "  " + r.name + ": {distance_m: " + Num(s.mapping.distance_m, 2) +
         ", scans: " + std::to_string(s.scans_processed) +
         ", scans_dropped: " + std::to_string(s.scans_dropped) +
         ", scans_dropped_for_bytes: " + std::to_string(s.scans_dropped_for_bytes) +
         ", max_queue_bytes: " + std::to_string(s.max_queue_bytes) +
         ", nodes: " + std::to_string(s.mapping.slam.nodes) +
         ", tracks: " + std::to_string(s.mapping.tracks) +
         ", sessions: " + std::to_string(s.sessions) +
         ", sightings: " + std::to_string(s.mapping.sightings) +
         ", tags_released: " + std::to_string(s.tags_released) +
         ", malformed_lines: " + std::to_string(s.malformed_lines) +
         ", readings_refused: " + std::to_string(s.validation.rejected) +
         ", stalls: " + std::to_string(r.stalls) + ", max_lag_s: " + Num(s.max_lag_s, 3) +
         ", late_scans: " + std::to_string(s.late_scans) +
         ", slam_time_s: " + Num(s.slam_time_s, 3) +
         ", dialect: " + (s.dialect.empty() ? "unknown" : s.dialect) + "}\n";
}

}  // namespace

std::vector<std::string> StatusLines(const MissionProgress& p, std::size_t nodes,
                                     const std::vector<RobotReport>& robots) {
  std::vector<std::string> lines;
  lines.push_back("t=" + Num(p.sim_elapsed_s, 1) + " s sim, " + Num(p.wall_elapsed_s, 1) +
                  " s wall; nodes " + std::to_string(nodes) + ", map " +
                  Num(p.free_area_m2, 0) + " m² free, " + std::to_string(p.frontiers) +
                  " frontiers");
  for (const RobotReport& r : robots) lines.push_back(RobotLine(r, p.session_clock_s));
  return lines;
}

std::string SummaryYaml(const std::string& stop_reason, const MissionProgress& p,
                        const graph::GraphData& data, const std::vector<RobotReport>& robots) {
  std::string out = io::FormatFlatYaml({{"stop_reason", "\"" + stop_reason + "\""},
                                       {"server", "\"" + p.server + "\""},
                                       {"robots", std::to_string(robots.size())},
                                       {"sim_duration_s", Num(p.sim_elapsed_s, 3)},
                                       {"wall_time_s", Num(p.wall_elapsed_s, 3)},
                                       {"nodes", std::to_string(data.num_nodes())},
                                       {"links", std::to_string(data.links().size())},
                                       {"components", std::to_string(data.components().size())},
                                       {"landmarks", std::to_string(EstimateLandmarks(data).size())},
                                       {"explored_area_m2", Num(p.free_area_m2, 1)},
                                       {"max_lag_s", Num(p.max_lag_s, 3)},
                                       {"time_slam_threads_s", Num(p.slam_threads_s, 3)},
                                       {"time_live_map_s", Num(p.live_map_s, 3)},
                                       {"time_planner_s", Num(p.planner_s, 3)},
                                       {"time_autosaves_s", Num(p.autosaves_s, 3)},
                                       {"online_closings", std::to_string(p.online_closings)},
                                       {"online_closure_links",
                                        std::to_string(p.online_closure_links)},
                                       {"time_online_closing_s", Num(p.online_closing_s, 3)},
                                       {"max_slam_parked_s", Num(p.max_slam_parked_s, 3)},
                                       {"session_records", std::to_string(p.session_records)}});
  out += "per_robot:\n";
  for (const RobotReport& r : robots) out += RobotYaml(r);
  return out;
}

std::string LoopClosureYaml(const slam::LoopClosureReport& loops, std::size_t components_after) {
  return io::FormatFlatYaml(
      {{"loop_closure_links", std::to_string(loops.links)},
       {"loop_closure_candidates", std::to_string(loops.candidates)},
       {"proximity_closure_links", std::to_string(loops.proximity_links)},
       {"proximity_closure_candidates", std::to_string(loops.proximity_candidates)},
       {"components_after_loop_closing", std::to_string(components_after)},
       {"loop_closure_time_s", Num(loops.time_s, 3)}});
}

MissionSummary MakeMissionSummary(const std::string& stop_reason, const MissionProgress& p,
                                  const graph::GraphData& data,
                                  const slam::LoopClosureReport& loops, std::size_t autosaves,
                                  const std::vector<RobotReport>& robots) {
  MissionSummary summary;
  summary.stop_reason = stop_reason;
  summary.sim_duration_s = p.sim_elapsed_s;
  summary.wall_time_s = p.wall_elapsed_s;
  summary.nodes = data.num_nodes();  // the live graph, before loop closing
  summary.links = data.links().size();
  summary.components = data.components().size();
  summary.landmarks = EstimateLandmarks(data).size();
  summary.autosaves = autosaves;
  summary.loop_links = loops.links + loops.proximity_links;
  summary.online_closings = p.online_closings;
  summary.online_closure_links = p.online_closure_links;
  summary.components_after_loop_closing =
      loops.components_after > 0 ? loops.components_after : summary.components;
  summary.session_records = p.session_records;
  summary.explored_area_m2 = p.free_area_m2;
  summary.max_lag_s = p.max_lag_s;
  for (const RobotReport& r : robots) {
    const LiveRobotStatus& s = r.status;
    RobotSummary out;
    out.name = r.name;
    out.distance_m = s.mapping.distance_m;
    out.scans_received = s.scans_received;
    out.scans_processed = s.scans_processed;
    out.scans_dropped = s.scans_dropped;
    out.nodes = s.mapping.slam.nodes;
    out.tracks = s.mapping.tracks;
    out.sessions = static_cast<std::size_t>(s.sessions);
    out.sightings = s.mapping.sightings;
    out.tags_released = s.tags_released;
    out.malformed_lines = s.malformed_lines;
    out.readings_refused = s.validation.rejected;
    out.stalls = r.stalls;
    out.late_scans = s.late_scans;
    out.max_lag_s = s.max_lag_s;
    out.final_state = r.state;
    summary.robots.push_back(out);
  }
  return summary;
}

}  // namespace manifold::station
