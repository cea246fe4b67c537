// Scoring a mission's outputs against the simulator's truth (`manifold sim --truth-out`), as the
// demo, the end-to-end tests and the benchmark scripts do: the map's coverage of the reachable
// free space and the precision of its occupied cells (mapping/map_quality.h), and each robot's
// trajectory RMSE against its true poses, matched by timestamp (slam/evaluation.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "evaluation/map_quality.h"
#include "evaluation/trajectory_metrics.h"

namespace manifold::evaluation {

struct RobotScore {
  std::string name;       // the TUM file's stem
  bool has_truth = false;  // TRUTH/<same file name> exists
  std::size_t truth_poses = 0;
  PoseAgreement agreement;                // as given
  std::optional<PoseAgreement> aligned;   // after a rigid alignment, when asked for
};

// The TUM files a trajectories argument names: the file itself, or the *.tum of a folder (of its
// trajectories/ subfolder when it holds none, so a mission's output folder works too), sorted.
Result<std::vector<std::string>> TrajectoryFiles(const std::string& path);

// A map_server map against a simulator world (Compare with the world's start poses).
Result<MapQuality> ScoreMap(const std::string& map_yaml, const std::string& world_yaml,
                                     double wall_tolerance_m = 0.10);

// One trajectory against the truth file of the same name in truth_dir, matched by timestamp.
// A missing truth file is has_truth = false, not an error; unreadable files are errors.
Result<RobotScore> ScoreTrajectory(const std::string& file, const std::string& truth_dir,
                                   double max_time_diff_s = 0.1, bool align = false);

struct MissionScore {
  MapQuality map;
  std::vector<RobotScore> robots;
  double worst_rmse_m = 0.0;  // over the robots with truth
};

// out_dir: the mission's folder (map.yaml, trajectories/); world_yaml: the world it ran in;
// truth_dir: the simulator's truth folder (<robot>.tum).
Result<MissionScore> ScoreMission(const std::string& out_dir, const std::string& world_yaml,
                                  const std::string& truth_dir, double wall_tolerance_m = 0.10);

}  // namespace manifold::evaluation
