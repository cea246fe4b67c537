#include "sim/server/truth_recorder.h"

#include <fmt/format.h>

#include "io/atomic_file.h"

namespace manifold::sim::server {

void TruthRecorder::AddPose(const std::string& name, double time_s,
                            const geometry::SE2& world_T_robot) {
  trajectories_[name].push_back({time_s, world_T_robot});
}

std::vector<std::string> TruthRecorder::robots() const {
  std::vector<std::string> names;
  for (const auto& [name, poses] : trajectories_) names.push_back(name);
  return names;
}

std::size_t TruthRecorder::pose_count(const std::string& name) const {
  const auto it = trajectories_.find(name);
  return it == trajectories_.end() ? 0 : it->second.size();
}

std::string TruthRecorder::TumText(const std::string& name) const {
  const auto it = trajectories_.find(name);
  return it == trajectories_.end() ? std::string() : io::FormatTum(it->second);
}

Status TruthRecorder::Write(const std::string& dir, const std::vector<TagInfo>& tags,
                            const std::vector<Victim>& victims) const {
  for (const auto& name : robots()) {
    const Status s =
        io::WriteFileAtomically(dir + "/" + io::SafeFileName(name) + ".tum", TumText(name));
    if (!s.ok()) return s.error().In("truth output");
  }
  const Status s = io::WriteFileAtomically(dir + "/landmarks.csv", LandmarksCsv(tags, victims));
  if (!s.ok()) return s.error().In("truth output");
  return OkStatus();
}

std::string LandmarksCsv(const std::vector<TagInfo>& tags, const std::vector<Victim>& victims) {
  std::string text = "type,id,x,y\n";
  for (const auto& tag : tags) {
    fmt::format_to(std::back_inserter(text), "rfid,{},{:.4f},{:.4f}\n", tag.id, tag.position.x,
                   tag.position.y);
  }
  for (const auto& victim : victims) {
    fmt::format_to(std::back_inserter(text), "victim,{},{:.4f},{:.4f}\n", victim.id,
                   victim.position.x, victim.position.y);
  }
  return text;
}

}  // namespace manifold::sim::server
