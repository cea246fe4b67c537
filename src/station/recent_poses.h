// The robot's pose at the time of a sighting, a victim-sensor report or a tag release, relative
// to a node so that a refitted graph moves it with the map. Such a reading comes between two
// laser scans (RFID and victims at 2 Hz, scans at 5 Hz, each at its own sensor Time), and often
// before the scan of its time has been processed (the decoder holds a scan until its odometry
// comes). Taking the pose of the last processed scan put a victim 0.66 m off while the robot
// turned (issue 14); this interpolates between the scans around the reading's time instead.
// Pure: values in, values out.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "geometry/se2.h"
#include "graph/graph_data.h"
#include "slam/robot_slam.h"

namespace manifold::station {

// The last kKept scan poses of one track, in time order.
class RecentPoses {
 public:
  static constexpr std::size_t kKept = 64;  // 12.8 s of a 5 Hz laser

  // A processed scan: its pose relative to its node, and its world pose as estimated then.
  void Add(const slam::TrajectoryEntry& entry, const geometry::SE2& world_T_robot);
  // A new track: the poses before it do not apply.
  void Clear() { samples_.clear(); }
  // The graph was refitted: the world poses follow their nodes' new poses.
  void Resync(const graph::GraphData& refitted);

  bool empty() const { return samples_.empty(); }
  double first_time_s() const { return samples_.front().entry.timestamp_s; }
  double last_time_s() const { return samples_.back().entry.timestamp_s; }

  // The pose at t (stamped t): interpolated between the two kept scans around t and anchored on
  // the node of the nearer one; outside the kept scans, the first or last one's pose. nullopt
  // when no scan is kept.
  std::optional<slam::TrajectoryEntry> At(double t) const;

 private:
  struct Sample {
    slam::TrajectoryEntry entry;
    geometry::SE2 world_T_robot;
  };
  std::deque<Sample> samples_;
};

// a * (f-th part of the motion from a to b), f in [0, 1]: the pose at a fraction of the way.
geometry::SE2 InterpolatePose(const geometry::SE2& a, const geometry::SE2& b, double f);

}  // namespace manifold::station
