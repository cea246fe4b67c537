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

namespace {

Status WriteTumFiles(const std::string& dir,
                     const std::map<std::string, std::vector<TruthPose>>& by_robot) {
  for (const auto& [name, poses] : by_robot) {
    std::vector<io::StampedPose> tum;
    tum.reserve(poses.size());
    for (const auto& p : poses) tum.push_back({p.time_s, p.world_T_robot});
    const Status s =
        io::WriteFileAtomically(dir + "/" + io::SafeFileName(name) + ".tum", io::FormatTum(tum));
    if (!s.ok()) return s.error().In("truth output");
  }
  return OkStatus();
}

}  // namespace

Status WriteTruthFiles(const std::string& dir, const Truth& truth) {
  if (Status s = WriteTumFiles(dir, truth.trajectories); !s) return s;
  if (Status s = WriteTumFiles(dir + "/victim_sensor", truth.victim_sensor_poses); !s) return s;
  const Status s = io::WriteFileAtomically(dir + "/landmarks.csv", TruthLandmarksCsv(truth));
  if (!s.ok()) return s.error().In("truth output");
  return OkStatus();
}

}  // namespace manifold::sim
