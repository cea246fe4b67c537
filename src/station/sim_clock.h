// The mission's simulated time (issue 13): the server's Time as the robots' streams report it,
// counted from the first reading, robust to a clock that jumps or goes back. Each robot's latest
// sensor time is followed on its own, as that robot's count of the mission's time (the server's
// time since the first reading of any robot); the mission's time is the largest of these, never
// backwards. A robot's count never steps faster than max_time_scale times the wall time that
// passed (a +1e7 s jump ended a mission after 3 s, with sim_duration_s 10000005). A robot whose
// clock went back (a restarted server) or jumped goes on from the mission's time, and the event
// is reported once. Robots whose readings arrive in different looks are not added up: the
// largest step per look was, and two robots at 5 Hz counted 45 s while the server ran 38.7 s.
// Pure: the caller passes both clocks.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace manifold::station {

struct SimClockOptions {
  double max_time_scale = 100.0;  // sim seconds per wall second, at most
  double min_step_cap_s = 1.0;    // a step up to this is always taken whole
};

class SimClock {
 public:
  explicit SimClock(SimClockOptions options = {}) : options_(options) {}

  // One look at wall time wall_s: robot_time_s[i] is robot i's latest sensor time (< 0: none
  // yet). Returns a line to report when a robot's clock went back or jumped.
  std::optional<std::string> Update(const std::vector<double>& robot_time_s, double wall_s,
                                    const std::vector<std::string>& names = {});

  bool started() const { return started_; }
  double elapsed_s() const { return elapsed_s_; }  // sim seconds since the first reading
  std::size_t jumps() const { return jumps_; }
  std::size_t backwards() const { return backwards_; }

 private:
  SimClockOptions options_;
  std::vector<double> last_s_;   // per robot: its latest server time, < 0 none
  std::vector<double> count_s_;  // per robot: its count of the mission's time
  bool started_ = false;
  double first_s_ = 0.0;  // the server time of the first reading of any robot
  double elapsed_s_ = 0.0;
  double last_wall_s_ = 0.0;
  std::size_t jumps_ = 0, backwards_ = 0;
};

}  // namespace manifold::station
