// Ground truth of a simulator run, for scoring a station's output: each robot's true pose at
// every laser scan time and at every report of its victim sensor (VictRFID or VictSensor, with
// or without victims: where the sensor truly looked, the truth of the cleared area), and every
// landmark (RFID tags, including released ones, and victims).
// Pure values; writing them to files is sim/truth_files.h (it needs io, which sim does not use).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "geometry/se2.h"
#include "sim/simulation.h"
#include "sim/world.h"

namespace manifold::sim {

struct TruthPose {
  double time_s = 0.0;
  geometry::SE2 world_T_robot;
};

struct Truth {
  std::map<std::string, std::vector<TruthPose>> trajectories;  // by robot name
  std::vector<TagInfo> tags;
  std::vector<Victim> victims;
  std::map<std::string, std::vector<TruthPose>> victim_sensor_poses;  // by robot name
};

class TruthRecorder {
 public:
  // Records the pose of robot `name` at time_s (a robot that leaves and comes back under the
  // same name continues its trajectory).
  void AddPose(const std::string& name, double time_s, const geometry::SE2& world_T_robot) {
    trajectories_[name].push_back({time_s, world_T_robot});
  }
  std::size_t pose_count(const std::string& name) const {
    const auto it = trajectories_.find(name);
    return it == trajectories_.end() ? 0 : it->second.size();
  }
  const std::map<std::string, std::vector<TruthPose>>& trajectories() const {
    return trajectories_;
  }
  // Records the pose of robot `name` at a report of its victim sensor.
  void AddVictimSensorPose(const std::string& name, double time_s,
                           const geometry::SE2& world_T_robot) {
    victim_sensor_poses_[name].push_back({time_s, world_T_robot});
  }
  const std::map<std::string, std::vector<TruthPose>>& victim_sensor_poses() const {
    return victim_sensor_poses_;
  }

 private:
  std::map<std::string, std::vector<TruthPose>> trajectories_;
  std::map<std::string, std::vector<TruthPose>> victim_sensor_poses_;
};

}  // namespace manifold::sim
