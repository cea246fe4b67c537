// The start of a live mission (PROTOCOL.md Part 1, "Session"): the first robot connects and asks
// the server for its start poses (GETSTARTPOSES -> NFO {StartPoses}), reconnecting while the
// server is not up yet and saying so now and then; then every robot of the mission is resolved
// to a start pose (a configured tag, a location, or the next free tag).
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/result.h"
#include "config/mission_config.h"
#include "geometry/se2.h"
#include "station/live_robot.h"
#include "station/mission_clock.h"

namespace manifold::station {

struct StartPoses {
  std::map<std::string, geometry::SE2> by_tag;  // world frame
  std::vector<std::string> tags;                // in the server's order
};

struct StartupOptions {
  std::string endpoint;         // "host:port", for messages
  double timeout_s = 0.0;       // no start poses within this (wall) -> error; 0 = wait forever
  double note_period_s = 2.0;   // "waiting for the server" at most this often
  double poll_period_s = 0.02;  // how often the reply is looked for
};

// Connects `first`, asks for the start poses and waits for them. Errors: stopped (*stop), the
// timeout, or a connection that cannot be opened.
Result<StartPoses> WaitForStartPoses(LiveRobot& first, const StartupOptions& options,
                                     MissionClock& clock, const std::atomic<bool>* stop,
                                     const std::function<void(const std::string&)>& status);

// The robots a config spawns: its `robots`, or robot_count robots named Robot1.. at the first
// start poses. Spawns without tag or location take the next unused tag of `start_tags`; a
// configured tag the server does not have is an error naming it and the tags there are.
Result<std::vector<config::MissionRobot>> ResolveRobots(const config::MissionConfig& config,
                                                        const std::vector<std::string>& start_tags);

// Where `spawn` asks to start, for messages: "start tag 'P1'", "location (1.50, -2.00, 0.30 rad)"
// or "the server's default".
std::string DescribeStart(const RobotSpawn& spawn);

}  // namespace manifold::station
