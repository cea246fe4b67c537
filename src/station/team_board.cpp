#include "station/team_board.h"

#include <cmath>

namespace manifold::station {

void TeamBoard::Publish(RobotId robot, double time_s, geometry::Point2 world_p) {
  std::lock_guard lock(mu_);
  auto [it, added] = latest_.try_emplace(robot, Entry{time_s, world_p});
  if (!added && time_s >= it->second.time_s) it->second = Entry{time_s, world_p};
}

void TeamBoard::Withdraw(RobotId robot) {
  std::lock_guard lock(mu_);
  latest_.erase(robot);
}

std::vector<geometry::Point2> TeamBoard::Others(RobotId self, double time_s,
                                                double max_dt_s) const {
  std::lock_guard lock(mu_);
  std::vector<geometry::Point2> out;
  for (const auto& [robot, e] : latest_) {
    if (robot != self && std::abs(e.time_s - time_s) <= max_dt_s) out.push_back(e.world_p);
  }
  return out;
}

}  // namespace manifold::station
