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
  auto lines = LineReader::Open(path);
  if (!lines.ok()) return lines.error();
  std::vector<StampedPose> poses;
  while (const auto line = lines->Next()) {
    const auto f = SplitFields(*line);
    if (f.empty() || f[0].front() == '#') continue;
    const std::string where = path + ":" + std::to_string(lines->line_no());
    if (f.size() != 8) {
      return Error{"expected 8 fields 't x y z qx qy qz qw', found " + std::to_string(f.size()),
                   where};
    }
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const auto d = ParseDouble(f[i]);
      if (!d) return Error{"field " + std::to_string(i + 1) + " is not a number", where};
      v[i] = *d;
    }
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    const double norm2 = qx * qx + qy * qy + qz * qz + qw * qw;
    if (norm2 < 1e-12) return Error{"zero quaternion", where};
    // Yaw of a (possibly non-planar) rotation; the ratio is scale-free, so no normalisation.
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), norm2 - 2.0 * (qy * qy + qz * qz));
    poses.push_back({v[0], geometry::SE2(v[1], v[2], yaw)});
  }
  if (lines->error()) return lines->error().value();
  return poses;
}

}  // namespace manifold::io
