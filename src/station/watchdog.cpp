#include "station/watchdog.h"

#include "common/text.h"

namespace manifold::station {

WatchdogEvent RobotWatchdog::Step(const WatchdogOptions& options, const LiveRobotStatus& s,
                                  double now_s) {
  if (s.connection != usarsim::client::ConnectionState::kConnected) {
    watching_ = false;  // the reconnection's business; a new session is watched afresh
    return WatchdogEvent::kNone;
  }
  const auto restart = [&] {
    since_s_ = now_s;
    scans_seen_ = s.scans_received;
    sim_since_s_ = s.scans_received > 0 ? s.sim_time_s : s.reading_sim_s;
    refused_seen_ = s.validation.rejected;
    malformed_seen_ = s.malformed_lines;
  };
  if (!watching_ || s.sessions != session_) {
    watching_ = true;
    session_ = s.sessions;
    stalled_ = false;
    spawned_ = false;
    session_scans_ = s.scans_received;
    session_reading_s_ = s.reading_sim_s;
    restart();
    return WatchdogEvent::kNone;
  }
  spawned_ = spawned_ || s.scans_received != session_scans_ ||
             s.reading_sim_s != session_reading_s_ || s.validation.rejected > refused_seen_;
  if (s.scans_received != scans_seen_) {  // a good scan came
    restart();
    if (!stalled_) return WatchdogEvent::kNone;
    stalled_ = false;
    return WatchdogEvent::kResumed;
  }
  if (stalled_) return WatchdogEvent::kNone;
  const double wall_s = now_s - since_s_;
  const double sim_s =
      s.reading_sim_s >= 0.0 && sim_since_s_ >= 0.0 ? s.reading_sim_s - sim_since_s_ : 0.0;
  const double limit = options.stall_after_s;
  if (wall_s <= limit && sim_s <= limit) return WatchdogEvent::kNone;
  stalled_ = true;
  ++stalls_;
  if (!spawned_) {
    reason_ = "did not spawn: no reading " + FixedDecimals(wall_s, 1) +
              " s after the session began (a server refuses an INIT without a word)";
    return WatchdogEvent::kStalled;
  }
  reason_ = "no accepted scan for " + FixedDecimals(wall_s > limit ? wall_s : sim_s, 1) + " s" +
            (wall_s > limit ? "" : " of sim time");
  if (s.validation.rejected > refused_seen_) {
    reason_ += "; " + std::to_string(s.validation.rejected - refused_seen_) +
               " readings refused, the latest " + s.validation.last_problem;
  }
  if (s.malformed_lines > malformed_seen_) {
    reason_ += "; " + std::to_string(s.malformed_lines - malformed_seen_) + " malformed lines";
  }
  return WatchdogEvent::kStalled;
}

}  // namespace manifold::station
