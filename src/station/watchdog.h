// A watchdog per robot of a live mission (issue 13): a robot whose stream yields no accepted
// scan for stall_after_s, of wall time or of the server's own time (its other readings going
// on), is stalled: the mission sends it a stop DRIVE, drives it no more and says so in its
// status, until a good scan comes again. Without it a robot drove blind for 42 s on its last
// wheel command after its scans turned bad (NaN ranges, a beam-count mismatch, time going back)
// or its server went quiet after INIT. The watchdog looks only at the robot's status counters
// and the mission's wall clock (mission_clock.h), so its tests run on a ManualClock.
#pragma once

#include <cstddef>
#include <string>

#include "station/live_robot.h"

namespace manifold::station {

struct WatchdogOptions {
  double stall_after_s = 3.0;  // no accepted scan for this long (wall, or sim time) -> stalled
};

enum class WatchdogEvent { kNone, kStalled, kResumed };

class RobotWatchdog {
 public:
  // One look at the robot at wall time now_s (the mission clock): kStalled when it has just
  // stalled (reason() says why), kResumed when a good scan came back. A robot is watched while
  // its connection is up, from the moment it came up (a new session starts afresh).
  WatchdogEvent Step(const WatchdogOptions& options, const LiveRobotStatus& status, double now_s);

  // Watches again from now_s as if the session had just come up, keeping what it knows of the
  // session (spawned() and the counters): after the mission asked a silent server again to spawn
  // the robot, a second silence is reported again.
  void Rearm(double now_s) {
    stalled_ = false;
    since_s_ = now_s;
  }

  bool stalled() const { return stalled_; }
  // Whether the robot has sent any reading in this session. A server refuses an INIT silently
  // (UDK and UT2004 alike): a robot stalled without one did not spawn, and reason() says so.
  bool spawned() const { return spawned_; }
  std::size_t stalls() const { return stalls_; }
  const std::string& reason() const { return reason_; }

 private:
  bool watching_ = false;
  int session_ = -1;
  double since_s_ = 0.0;        // wall: the connection came up or the last scan was seen
  std::size_t scans_seen_ = 0;  // status.scans_received at since_s_
  double sim_since_s_ = -1.0;   // the server's time then (-1: none yet)
  std::size_t refused_seen_ = 0, malformed_seen_ = 0;
  bool spawned_ = false;
  std::size_t session_scans_ = 0;  // the status's counters when the session came up
  double session_reading_s_ = -1.0;
  bool stalled_ = false;
  std::size_t stalls_ = 0;
  std::string reason_;
};

}  // namespace manifold::station
