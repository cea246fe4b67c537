#include "mission_cli.h"

#include <csignal>
#include <cstdio>

#include "common/text.h"

namespace manifold::app {

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void OnStopSignal(int) { g_stop.store(true); }

}  // namespace

const std::atomic<bool>* InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return &g_stop;
}

void PrintMissionSummary(const station::MissionSummary& s, const std::string& out_dir) {
  std::printf("mission ended (%s) after %.1f s simulated, %.1f s wall\n", s.stop_reason.c_str(),
              s.sim_duration_s, s.wall_time_s);
  std::printf("graph: %zu nodes, %zu links, %zu components, %zu landmarks; explored %.1f m²; "
              "max SLAM lag %.3f s; %zu autosaves; %zu lines recorded\n",
              s.nodes, s.links, s.components, s.landmarks, s.explored_area_m2, s.max_lag_s,
              s.autosaves, s.session_records);
  std::printf("loop closing (landmarks and nearby nodes): %zu links, %zu component(s) after "
              "refitting\n",
              s.loop_links, s.components_after_loop_closing);
  std::printf("%s\n", manifold::station::HealthLine(s.health).c_str());
  for (const auto& w : s.health.warnings) std::printf("%s\n", w.c_str());
  for (const auto& r : s.robots) {
    std::printf("  %-10s %7.1f m, %5zu scans (%zu dropped), %4zu nodes, %zu track(s), "
                "%zu tags dropped, %zu sightings, max lag %.3f s; %s\n",
                r.name.c_str(), r.distance_m, r.scans_processed, r.scans_dropped, r.nodes,
                r.tracks, r.tags_released, r.sightings, r.max_lag_s, r.final_state.c_str());
  }
  std::printf("outputs in %s (map.png, map.pgm + map.yaml, trajectories/, graph.g2o, "
              "landmarks.csv, summary.yaml, session.log)\n",
              out_dir.c_str());
  std::fflush(stdout);
}

std::string DefaultMissionOutDir() { return FormatWallClockNow("out/mission-%Y%m%d-%H%M%S", false); }

}  // namespace manifold::app
