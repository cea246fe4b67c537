// Ground truth of a simulator run, for scoring a station's output: each robot's true pose at
// every laser scan time (TUM trajectory: `t x y z qx qy qz qw`, world frame, Sturm et al.,
// "A Benchmark for the Evaluation of RGB-D SLAM Systems", IROS 2012) and every landmark
// (`type,id,x,y`: RFID tags, including released ones, and victims). Written atomically.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"
#include "io/tum.h"
#include "sim/simulation.h"

namespace manifold::sim::server {

class TruthRecorder {
 public:
  // Records the pose of robot `name` at time_s (a robot that leaves and comes back under the
  // same name continues its trajectory).
  void AddPose(const std::string& name, double time_s, const geometry::SE2& world_T_robot);

  std::vector<std::string> robots() const;
  std::size_t pose_count(const std::string& name) const;
  // The TUM text of one robot ("" when unknown).
  std::string TumText(const std::string& name) const;

  // Writes <dir>/<robot>.tum for every robot seen and <dir>/landmarks.csv.
  Status Write(const std::string& dir, const std::vector<TagInfo>& tags,
               const std::vector<Victim>& victims) const;

 private:
  std::map<std::string, std::vector<io::StampedPose>> trajectories_;
};

// landmarks.csv text: header `type,id,x,y`, tags then victims.
std::string LandmarksCsv(const std::vector<TagInfo>& tags, const std::vector<Victim>& victims);

}  // namespace manifold::sim::server
