#include "sim/truth_files.h"

#include <set>
#include <vector>

#include "io/atomic_file.h"
#include "io/landmarks_csv.h"
#include "io/session_log.h"
#include "io/tum.h"

namespace manifold::sim {

std::string TruthLandmarksCsv(const Truth& truth) {
  std::vector<io::LandmarkRow> rows;
  for (const auto& tag : truth.tags) rows.push_back({"rfid", tag.id, tag.position});
  for (const auto& v : truth.victims) rows.push_back({"victim", v.id, v.position});
  return io::FormatLandmarksCsv(rows, 4);
}

namespace {

// The station's rules for robot names (io::ValidateRobotName: non-empty, at most 64 bytes, no
// spaces; io::FindFileNameClash: unique after sanitising), applied to every robot of the truth:
// the names that break one, each with why. A station could not have run such a robot, and a name
// longer than a file name may be would fail its file's write.
std::vector<std::pair<std::string, std::string>> RefusedNames(const Truth& truth) {
  std::set<std::string> all;
  for (const auto& [name, poses] : truth.trajectories) all.insert(name);
  for (const auto& [name, poses] : truth.victim_sensor_poses) all.insert(name);
  std::vector<std::pair<std::string, std::string>> refused;
  std::vector<std::string> valid;
  for (const std::string& name : all) {
    if (Status s = io::ValidateRobotName(name); !s) {
      refused.emplace_back(name, s.error().what);
    } else {
      valid.push_back(name);
    }
  }
  while (const auto clash = io::FindFileNameClash(valid)) {
    const std::string& name = valid[clash->index];
    refused.emplace_back(name, "robot name '" + name + "' makes the same file name '" +
                                   clash->file + "' as '" + valid[clash->earlier] + "'");
    valid.erase(valid.begin() + static_cast<std::ptrdiff_t>(clash->index));
  }
  return refused;
}

Status WriteTumFiles(const std::string& dir,
                     const std::map<std::string, std::vector<TruthPose>>& by_robot,
                     const std::set<std::string>& skip) {
  for (const auto& [name, poses] : by_robot) {
    if (skip.count(name) != 0) continue;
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
  const auto refused = RefusedNames(truth);
  std::set<std::string> skip;
  for (const auto& [name, why] : refused) skip.insert(name);
  // landmarks.csv first: it does not depend on the robots, and a robot's file that fails must
  // not take it along.
  const Status s = io::WriteFileAtomically(dir + "/landmarks.csv", TruthLandmarksCsv(truth));
  if (!s.ok()) return s.error().In("truth output");
  if (Status t = WriteTumFiles(dir, truth.trajectories, skip); !t) return t;
  if (Status t = WriteTumFiles(dir + "/victim_sensor", truth.victim_sensor_poses, skip); !t) {
    return t;
  }
  if (refused.empty()) return OkStatus();
  std::string what = "no truth files for " + std::to_string(refused.size()) + " robot(s): ";
  for (std::size_t i = 0; i < refused.size(); ++i) {
    what += (i == 0 ? "" : "; ") + refused[i].second;
  }
  return Error{what, "truth output " + dir};
}

}  // namespace manifold::sim
