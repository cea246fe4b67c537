// TUM trajectory files (Sturm et al., "A benchmark for the evaluation of RGB-D SLAM systems",
// IROS 2012): one pose per line, `t x y z qx qy qz qw`, '#' comments. manifold writes planar
// poses: z = 0 and a yaw-only quaternion (qx = qy = 0, qz = sin(yaw/2), qw = cos(yaw/2)); the
// time with 6 decimals (%.6f, µs for epoch seconds), positions with 6, quaternions with 9.
// Reading takes the yaw of any unit quaternion and ignores z.
#pragma once

#include <string>
#include <vector>

#include "common/result.h"
#include "geometry/se2.h"

namespace manifold::io {

struct StampedPose {
  double timestamp_s = 0.0;
  geometry::SE2 pose;
};

// The file's text (one line per pose, in the given order).
std::string FormatTum(const std::vector<StampedPose>& poses);
// Writes atomically (io/atomic_file.h).
Status WriteTum(const std::string& path, const std::vector<StampedPose>& poses);
// Reads a TUM file; an Error naming path:line for a corrupt line.
Result<std::vector<StampedPose>> ReadTum(const std::string& path);

}  // namespace manifold::io
