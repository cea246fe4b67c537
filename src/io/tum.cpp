#include "io/tum.h"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.h"
#include "io/line_reader.h"

namespace manifold::io {

std::string FormatTum(const std::vector<StampedPose>& poses) {
  std::string out;
  out.reserve(poses.size() * 80);
  char line[160];
  for (const auto& p : poses) {
    const double half = 0.5 * p.pose.theta();
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.timestamp_s, p.pose.x(),
                  p.pose.y(), std::sin(half), std::cos(half));
    out += line;
  }
  return out;
}

Status WriteTum(const std::string& path, const std::vector<StampedPose>& poses) {
  return WriteFileAtomically(path, FormatTum(poses));
}

Result<std::vector<StampedPose>> ReadTum(const std::string& path) {
  std::vector<StampedPose> poses;
  const Status s = ReadNumberRows(
      path, 8, "t x y z qx qy qz qw", [&](std::span<const double> v, const std::string& where) {
        const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
        const double norm2 = qx * qx + qy * qy + qz * qz + qw * qw;
        if (norm2 < 1e-12) return Status(Error{"zero quaternion", where});
        // Yaw of a (possibly non-planar) rotation; the ratio is scale-free, so no normalisation.
        const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), norm2 - 2.0 * (qy * qy + qz * qz));
        poses.push_back({v[0], geometry::SE2(v[1], v[2], yaw)});
        return OkStatus();
      });
  if (!s) return s.error();
  return poses;
}

}  // namespace manifold::io
