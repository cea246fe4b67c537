#include "station/reconnection.h"

#include "common/text.h"

namespace manifold::station {

void HandleLostRobot(LiveRobot& robot, RobotLife& life, const ReconnectPolicy& policy,
                     const std::map<std::string, geometry::SE2>& start_poses, double now_s,
                     const std::function<void(const std::string&)>& status) {
  if (!life.spawned || life.gone) return;
  const std::string& name = robot.spawn().name;
  if (life.reconnect_pending) {
    if (now_s < life.reconnect_at_s) return;
    life.reconnect_pending = false;
    status(name + ": reconnecting and respawning (session " +
           std::to_string(robot.status().sessions + 1) + ")");
    if (Status st = robot.Connect(); !st) {
      status(name + ": " + st.error().Message());
      life.gone = true;
    } else if (Status sp = robot.Spawn(start_poses); !sp) {
      status(name + ": " + sp.error().Message());
    }
    return;
  }
  if (!robot.SessionEnded()) return;
  robot.JoinEnded();  // its SLAM thread drained the queue and ended
  const LiveRobotStatus s = robot.status();
  const std::string why = s.last_error.empty() ? "connection ended" : s.last_error;
  if (policy.reconnect) {
    status(name + ": lost (" + why + "); its SLAM thread ended; reconnecting in " +
           FixedDecimals(policy.delay_s, 1) + " s");
    life.reconnect_pending = true;
    life.reconnect_at_s = now_s + policy.delay_s;
  } else {
    status(name + ": lost (" + why + "); its SLAM thread ended; not reconnecting");
    life.gone = true;
  }
  life.state = "lost";
}

}  // namespace manifold::station
