// Scoring a mission's outputs against the simulator's truth (`manifold sim --truth-out`), as the
// demo, the end-to-end tests and the benchmark scripts do: the map's coverage of the reachable
// free space and the precision of its occupied cells (mapping/map_quality.h), and each robot's
// trajectory RMSE against its true poses, matched by timestamp (slam/evaluation.h).
#pragma once

#include <string>
#include <vector>

#include "common/result.h"
#include "mapping/map_quality.h"
#include "slam/evaluation.h"

namespace manifold::station {

struct RobotScore {
  std::string name;
  bool has_truth = false;
  slam::PoseAgreement agreement;
};

struct MissionScore {
  mapping::MapQuality map;
  std::vector<RobotScore> robots;
  double worst_rmse_m = 0.0;  // over the robots with truth
};

// out_dir: the mission's folder (map.yaml, trajectories/); world_yaml: the world it ran in;
// truth_dir: the simulator's truth folder (<robot>.tum).
Result<MissionScore> ScoreMission(const std::string& out_dir, const std::string& world_yaml,
                                  const std::string& truth_dir, double wall_tolerance_m = 0.10);

}  // namespace manifold::station
