#include "station/startup.h"

#include <algorithm>
#include <set>

#include "common/text.h"
#include "usarsim/messages.h"

namespace manifold::station {

Result<StartPoses> WaitForStartPoses(LiveRobot& first, const StartupOptions& options,
                                     MissionClock& clock, const std::atomic<bool>* stop,
                                     const std::function<void(const std::string&)>& status) {
  const double t0 = clock.NowS();
  if (Status st = first.Connect(); !st) return st.error();
  if (Status st = first.Send(usarsim::GetStartPoses{}); !st) return st.error();
  double last_note = clock.NowS();
  std::uint64_t noted_attempts = 0;
  while (true) {
    if (auto poses = first.StartPoses(); !poses.empty()) return StartPoses{poses, first.StartTags()};
    if (stop != nullptr && stop->load()) {
      return Error{"stopped before the server sent its start poses", options.endpoint};
    }
    if (options.timeout_s > 0 && clock.NowS() - t0 > options.timeout_s) {
      return Error{"no start poses from the server within " + FixedDecimals(options.timeout_s, 0) +
                       " s (is the simulator running?)",
                   options.endpoint};
    }
    const LiveRobotStatus s = first.status();
    if (first.SessionEnded()) {
      // Lost before the NFO arrived (the server went away): start again.
      first.JoinEnded();
      if (Status st = first.Connect(); !st) return st.error();
      if (Status st = first.Send(usarsim::GetStartPoses{}); !st) return st.error();
    }
    if (clock.NowS() - last_note >= options.note_period_s && s.connect_attempts > noted_attempts) {
      status("waiting for the server at " + options.endpoint + " (attempt " +
             std::to_string(s.connect_attempts) + ", retrying with backoff)" +
             (s.last_error.empty() ? "" : ": " + s.last_error));
      noted_attempts = s.connect_attempts;
      last_note = clock.NowS();
    }
    clock.SleepS(options.poll_period_s);
  }
}

Result<std::vector<config::MissionRobot>> ResolveRobots(const config::MissionConfig& config,
                                                        const std::vector<std::string>& start_tags) {
  std::vector<config::MissionRobot> robots = config.robots;
  if (robots.empty()) {
    for (int i = 0; i < config.robot_count; ++i) {
      config::MissionRobot r;
      r.name = "Robot" + std::to_string(i + 1);
      robots.push_back(r);
    }
  }
  std::set<std::string> used;
  for (const auto& r : robots) {
    if (r.start_tag) used.insert(*r.start_tag);
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    config::MissionRobot& r = robots[i];
    if (r.start_tag) {
      if (!start_tags.empty() &&
          std::find(start_tags.begin(), start_tags.end(), *r.start_tag) == start_tags.end()) {
        std::string known;
        for (const auto& t : start_tags) known += (known.empty() ? "" : ", ") + t;
        return Error{"the server has no start pose '" + *r.start_tag + "' (it has: " + known + ")",
                     "robots[" + std::to_string(i) + "].start"};
      }
      continue;
    }
    if (r.world_T_start || start_tags.empty()) continue;
    auto free = std::find_if(start_tags.begin(), start_tags.end(),
                             [&](const std::string& t) { return !used.count(t); });
    if (free == start_tags.end()) {
      return Error{"more robots (" + std::to_string(robots.size()) +
                       ") than free start poses on the server (" +
                       std::to_string(start_tags.size()) + ")",
                   "robots"};
    }
    r.start_tag = *free;
    used.insert(*free);
  }
  return robots;
}

std::string DescribeStart(const RobotSpawn& spawn) {
  if (spawn.start_tag) return "start tag '" + *spawn.start_tag + "'";
  if (spawn.world_T_start) {
    const geometry::SE2& p = *spawn.world_T_start;
    return "location (" + FixedDecimals(p.x(), 2) + ", " + FixedDecimals(p.y(), 2) + ", " +
           FixedDecimals(p.theta(), 2) + " rad)";
  }
  return "the server's default";
}

}  // namespace manifold::station
