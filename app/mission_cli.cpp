#include "mission_cli.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "command.h"
#include "common/text.h"
#include "web/auth.h"
#include "web/endpoint.h"

namespace manifold::app {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_abort{false};
static_assert(std::atomic<bool>::is_always_lock_free);

// The first signal asks for a clean stop; any later one for an exit at once.
extern "C" void OnStopSignal(int) {
  if (g_stop.exchange(true)) g_abort.store(true);
}

}  // namespace

const std::atomic<bool>* InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  return &g_stop;
}

const std::atomic<bool>* SecondStopSignal() { return &g_abort; }

void ExitAfterSecondStopSignal() {
  std::fprintf(stderr,
               "second stop signal: exiting at once; the session log is closed with every record "
               "whole (`manifold replay` of it writes the outputs)\n");
  std::fflush(stderr);
  // Not std::exit: other threads still run, and static destructors must not run under them.
  std::_Exit(kExitAborted);
}

void AbortOnSecondStopSignal(station::MissionOptions* options) {
  options->abort = SecondStopSignal();
  options->on_abort = ExitAfterSecondStopSignal;
}

void PrintMissionSummary(const station::MissionSummary& s, const std::string& out_dir) {
  std::printf("mission ended (%s) after %.1f s simulated, %.1f s wall\n", s.stop_reason.c_str(),
              s.sim_duration_s, s.wall_time_s);
  std::printf("graph: %zu nodes, %zu links, %zu components, %zu landmarks; explored %.1f m²; "
              "max SLAM lag %.3f s; %zu autosaves; %zu lines recorded\n",
              s.nodes, s.links, s.components, s.landmarks, s.explored_area_m2, s.max_lag_s,
              s.autosaves, s.session_records);
  std::printf("loop closing (landmarks and nearby nodes): %zu links online in %zu passes; "
              "before the outputs %zu links, %zu component(s) after refitting\n",
              s.online_closure_links, s.online_closings, s.loop_links,
              s.components_after_loop_closing);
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

Status ApplyWebFlags(const std::string& web_flag, const std::string& token_flag,
                     config::WebConfig* web) {
  if (web_flag == "off" || web_flag == "none" || web_flag == "no" || web_flag == "false") {
    web->enabled = false;
  } else if (!web_flag.empty()) {
    auto endpoint = web::ParseEndpoint(web_flag);
    if (!endpoint) return endpoint.error().In("--web");
    web->enabled = true;
    web->host = endpoint->host;
    web->port = endpoint->port;
    web->port_fallback = false;  // the operator named this port
  }
  if (!token_flag.empty()) {
    if (Status st = config::CheckWebToken(token_flag); !st) return st.error().In("--web-token");
    web->token = token_flag;
  }
  return OkStatus();
}

Result<std::unique_ptr<station::OperatorView>> StartOperatorView(const config::WebConfig& web) {
  if (!web.enabled) return std::unique_ptr<station::OperatorView>();
  station::OperatorViewOptions options;
  options.server = station::ServerOptionsOf(web);
  auto view = std::make_unique<station::OperatorView>(options);
  if (Status st = view->Start(); !st) return st.error();
  const web::Server& server = view->server();
  if (web::AnonymousViewingAllowed(web.host)) {
    std::printf("operator view: %s (view only: %s)\n", server.operator_url().c_str(),
                server.url().c_str());
  } else {
    std::printf(
        "operator view: %s\n  %s is not a loopback address: every viewer needs the "
        "token%s: %s\n",
        server.operator_url().c_str(), web.host.c_str(),
        web.token.empty() ? " (generated; --web-token sets one)" : "", server.token().c_str());
  }
  std::fflush(stdout);
  return view;
}

std::string DefaultMissionOutDir() { return FormatWallClockNow("out/mission-%Y%m%d-%H%M%S", false); }

}  // namespace manifold::app
