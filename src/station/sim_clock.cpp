#include "station/sim_clock.h"

#include <algorithm>

#include "common/text.h"

namespace manifold::station {

std::optional<std::string> SimClock::Update(const std::vector<double>& robot_time_s, double wall_s,
                                            const std::vector<std::string>& names) {
  if (last_s_.size() < robot_time_s.size()) last_s_.resize(robot_time_s.size(), -1.0);
  const double wall_step = started_ ? std::max(0.0, wall_s - last_wall_s_) : 0.0;
  const double cap = std::max(options_.min_step_cap_s, options_.max_time_scale * wall_step);
  double step = 0.0;
  std::optional<std::string> report;
  for (std::size_t i = 0; i < robot_time_s.size(); ++i) {
    const double t = robot_time_s[i];
    if (t < 0.0) continue;
    double& last = last_s_[i];
    const double d = last < 0.0 ? 0.0 : t - last;
    const std::string who = i < names.size() ? names[i] : "robot " + std::to_string(i + 1);
    if (d < 0.0) {
      ++backwards_;
      report = who + ": the server's time went back by " + FixedDecimals(-d, 3) + " s (from " +
               FixedDecimals(last, 3) + " to " + FixedDecimals(t, 3) +
               " s); the mission's time follows it from there";
    } else if (d > cap) {
      ++jumps_;
      report = who + ": the server's time jumped by " + FixedDecimals(d, 1) + " s; counted as " +
               FixedDecimals(cap, 1) + " s";
      step = std::max(step, cap);
    } else {
      step = std::max(step, d);
    }
    last = t;
    started_ = true;
  }
  elapsed_s_ += step;
  last_wall_s_ = wall_s;
  return report;
}

}  // namespace manifold::station
