// Relation files of the SLAM benchmark of Kümmerle, Steder, Dornhege, Ruhnke, Grisetti,
// Stachniss, Kleiner, "On measuring the accuracy of SLAM algorithms", Autonomous Robots 27(4),
// 2009: one relation per line, `t1 t2 x y z roll pitch yaw`, the pose at t2 in the frame of the
// pose at t1 (m, rad), timestamps matching the ipc_timestamp of the log's scans. Lines are not
// sorted; they are returned in file order. z, roll and pitch are read but dropped (2D).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"

namespace manifold::io {

struct Relation {
  double t1_s = 0.0;
  double t2_s = 0.0;
  geometry::SE2 t1_T_t2;  // (x, y, yaw)
};

// An Error naming path:line at the first corrupt line (relations are ground truth: a partly
// read file would silently change the score). Blank lines and '#' comments are skipped.
Result<std::vector<Relation>> ReadRelations(const std::string& path);

}  // namespace manifold::io
