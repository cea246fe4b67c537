#include "mapping/report_input.h"

namespace manifold::mapping {

double PathLength(const RobotPath& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.poses.size(); ++i) {
    length +=
        (path.poses[i].world_T_robot.translation() - path.poses[i - 1].world_T_robot.translation())
            .Norm();
  }
  return length;
}

}  // namespace manifold::mapping
