// Robots that lose their connection during a mission (the server restarted, a network cut):
// the control loop notices the ended session, lets its SLAM thread drain and end, and, when the
// mission reconnects robots, opens a new session after a delay and spawns the robot again at its
// start pose (its new track is a new component); otherwise the robot is gone for good.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "geometry/se2.h"
#include "station/live_robot.h"

namespace manifold::station {

// Where one robot is in its life cycle, as the control loop keeps it.
struct RobotLife {
  std::string state = "starting";  // the planner's state, or "lost"
  bool spawned = false;
  bool gone = false;  // failed for good (no reconnect)
  bool reconnect_pending = false;
  double reconnect_at_s = 0.0;  // mission clock, when reconnect_pending
  int spawn_asks = 0;           // INITs sent again in this session (a refused spawn)
  int session = -1;             // the session spawn_asks counts for
  std::string note;             // the planner's last note (an operator goal's end), said once
};

struct ReconnectPolicy {
  bool reconnect = true;
  double delay_s = 1.0;  // wall, before a lost robot reconnects
};

// One control-loop step for one robot at wall time now_s (the mission clock): notices an ended
// session (joins it) and schedules or refuses the reconnection; connects and respawns when its
// time has come. Status lines go to `status`.
void HandleLostRobot(LiveRobot& robot, RobotLife& life, const ReconnectPolicy& policy,
                     const std::map<std::string, geometry::SE2>& start_poses, double now_s,
                     const std::function<void(const std::string&)>& status);

}  // namespace manifold::station
