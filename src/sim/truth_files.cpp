#include "sim/truth_files.h"

#include "io/atomic_file.h"
#include "io/landmarks_csv.h"
#include "io/tum.h"

namespace manifold::sim {

std::string TruthLandmarksCsv(const Truth& truth) {
  std::vector<io::LandmarkRow> rows;
  for (const auto& tag : truth.tags) rows.push_back({"rfid", tag.id, tag.position});
  for (const auto& v : truth.victims) rows.push_back({"victim", v.id, v.position});
  return io::FormatLandmarksCsv(rows, 4);
}

Status WriteTruthFiles(const std::string& dir, const Truth& truth) {
  for (const auto& [name, poses] : truth.trajectories) {
    std::vector<io::StampedPose> tum;
    tum.reserve(poses.size());
    for (const auto& p : poses) tum.push_back({p.time_s, p.world_T_robot});
    const Status s =
        io::WriteFileAtomically(dir + "/" + io::SafeFileName(name) + ".tum", io::FormatTum(tum));
    if (!s.ok()) return s.error().In("truth output");
  }
  const Status s = io::WriteFileAtomically(dir + "/landmarks.csv", TruthLandmarksCsv(truth));
  if (!s.ok()) return s.error().In("truth output");
  return OkStatus();
}

}  // namespace manifold::sim
