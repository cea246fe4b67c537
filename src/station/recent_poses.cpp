#include "station/recent_poses.h"

#include <algorithm>

namespace manifold::station {

geometry::SE2 InterpolatePose(const geometry::SE2& a, const geometry::SE2& b, double f) {
  const geometry::SE2 d = Between(a, b);
  return a * geometry::SE2(f * d.x(), f * d.y(), f * d.theta());
}

void RecentPoses::Add(const slam::TrajectoryEntry& entry, const geometry::SE2& world_T_robot) {
  samples_.push_back({entry, world_T_robot});
  if (samples_.size() > kKept) samples_.pop_front();
}

void RecentPoses::Resync(const graph::GraphData& refitted) {
  for (Sample& s : samples_) {
    if (const graph::Node* n = refitted.FindNode(s.entry.node)) {
      s.world_T_robot = n->world_T_node * s.entry.node_T_robot;
    }
  }
}

std::optional<slam::TrajectoryEntry> RecentPoses::At(double t) const {
  if (samples_.empty()) return std::nullopt;
  const auto after =
      std::lower_bound(samples_.begin(), samples_.end(), t,
                       [](const Sample& s, double time) { return s.entry.timestamp_s < time; });
  if (after == samples_.begin() || after == samples_.end()) {
    const Sample& s = after == samples_.end() ? samples_.back() : samples_.front();
    return slam::TrajectoryEntry{t, s.entry.node, s.entry.node_T_robot};
  }
  const Sample& a = *(after - 1);
  const Sample& b = *after;
  const double span = b.entry.timestamp_s - a.entry.timestamp_s;
  const double f = span > 0.0 ? std::clamp((t - a.entry.timestamp_s) / span, 0.0, 1.0) : 1.0;
  // The motion between the two scans as estimated then (world poses of the same moment, so a
  // node made in between does not matter), applied from the nearer scan's node-relative pose.
  const geometry::SE2 world_T_t = InterpolatePose(a.world_T_robot, b.world_T_robot, f);
  const Sample& near = f <= 0.5 ? a : b;
  const geometry::SE2 near_T_t = Between(near.world_T_robot, world_T_t);
  return slam::TrajectoryEntry{t, near.entry.node, near.entry.node_T_robot * near_T_t};
}

}  // namespace manifold::station
