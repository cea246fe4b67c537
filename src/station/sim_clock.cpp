#include "station/sim_clock.h"

#include <algorithm>
#include <cmath>

#include "common/text.h"

namespace manifold::station {

std::optional<std::string> SimClock::Update(const std::vector<double>& robot_time_s, double wall_s,
                                            const std::vector<std::string>& names) {
  if (last_s_.size() < robot_time_s.size()) {
    last_s_.resize(robot_time_s.size(), -1.0);
    count_s_.resize(robot_time_s.size(), 0.0);
  }
  const double wall_step = started_ ? std::max(0.0, wall_s - last_wall_s_) : 0.0;
  const double cap = std::max(options_.min_step_cap_s, options_.max_time_scale * wall_step);
  std::optional<std::string> report;
  for (std::size_t i = 0; i < robot_time_s.size(); ++i) {
    const double t = robot_time_s[i];
    if (t < 0.0) continue;
    double& last = last_s_[i];
    double& count = count_s_[i];
    const std::string who = i < names.size() ? names[i] : "robot " + std::to_string(i + 1);
    if (!started_) {  // the first reading of the mission: its time is 0 from here
      first_s_ = t;
      count = 0.0;
      started_ = true;
    } else if (last < 0.0) {
      // A robot's first reading: on the server's clock as the others, unless that clock is not
      // the one they read (a restarted server); then it counts on from the mission's time.
      count = t - first_s_;
      if (std::abs(count - elapsed_s_) > cap) count = elapsed_s_;
    } else if (const double d = t - last; d < 0.0) {
      ++backwards_;
      report = who + ": the server's time went back by " + FixedDecimals(-d, 3) + " s (from " +
               FixedDecimals(last, 3) + " to " + FixedDecimals(t, 3) +
               " s); the mission's time follows it from there";
      count = elapsed_s_;
    } else if (d > cap) {
      ++jumps_;
      report = who + ": the server's time jumped by " + FixedDecimals(d, 1) + " s; counted as " +
               FixedDecimals(cap, 1) + " s";
      count += cap;
    } else {
      count += d;
    }
    last = t;
    elapsed_s_ = std::max(elapsed_s_, count);
  }
  last_wall_s_ = wall_s;
  return report;
}

}  // namespace manifold::station
