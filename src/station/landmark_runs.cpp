#include "station/landmark_runs.h"

#include <vector>

namespace manifold::station {

LandmarkId InRun(LandmarkId id, int run) {
  if (id.type != LandmarkType::kRfid || run <= 0) return id;
  return {id.type, id.id + static_cast<std::int64_t>(run) * kRunIdStride};
}

LandmarkId ServerIdOf(LandmarkId id) {
  if (id.type != LandmarkType::kRfid || id.id < kRunIdStride) return id;
  return {id.type, id.id % kRunIdStride};
}

int RunOf(LandmarkId id) {
  if (id.type != LandmarkType::kRfid || id.id < kRunIdStride) return 0;
  return static_cast<int>(id.id / kRunIdStride);
}

std::map<LandmarkId, LandmarkId> MergeAgreeingRuns(
    const std::map<LandmarkId, geometry::Point2>& means, double max_apart_m) {
  // The runs of each server ID, earliest first (the map orders run 0 first, then by offset).
  std::map<LandmarkId, std::vector<LandmarkId>> runs;
  for (const auto& [id, p] : means) runs[ServerIdOf(id)].push_back(id);
  std::map<LandmarkId, LandmarkId> out;
  for (const auto& [server_id, ids] : runs) {
    // Single linkage: each run joins the group of the earliest run it agrees with, directly
    // or through another; a group is named by its earliest run.
    std::vector<std::size_t> group(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) group[i] = i;
    const auto root = [&](std::size_t i) {
      while (group[i] != i) i = group[i];
      return i;
    };
    for (std::size_t i = 0; i < ids.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if ((means.at(ids[i]) - means.at(ids[j])).Norm() > max_apart_m) continue;
        const std::size_t a = root(i), b = root(j);
        group[std::max(a, b)] = std::min(a, b);
      }
    }
    for (std::size_t i = 0; i < ids.size(); ++i) out[ids[i]] = ids[root(i)];
  }
  return out;
}

}  // namespace manifold::station
