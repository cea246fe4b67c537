// RFID tags across a server restart (issue 13): a restarted simulator may give its tags IDs an
// earlier run gave (ours counted dropped tags from 10000 in every run), and the station merged
// two different tags into one landmark, a vertex of the graph tying both runs' nodes together.
// So a robot's sightings are numbered by the server run they came in (robot_tracks.h: a new
// track whose clock went back starts a new run), and a tag's graph landmark is its ID in that
// run (InRun): the graph never ties two runs through a tag. The outputs then report the runs of
// one ID as one landmark where their positions agree within max_apart_m (the same tag, seen
// before and after the restart: the world's own tags), and as separate landmarks, each with the
// server's ID, where they do not. Victims keep their IDs (a restarted world has the same
// victims). Pure.
#pragma once

#include <cstdint>
#include <map>

#include "common/ids.h"
#include "geometry/se2.h"

namespace manifold::station {

// Server IDs are below this; a run's landmarks are offset by run times it.
inline constexpr std::int64_t kRunIdStride = std::int64_t{1} << 40;

// The graph's landmark of `id` seen in server run `run` (0, 1, ...): RFID tags of run > 0 are
// offset; victims and run 0 unchanged.
LandmarkId InRun(LandmarkId id, int run);
// The ID the server gave (InRun undone), and the run.
LandmarkId ServerIdOf(LandmarkId id);
int RunOf(LandmarkId id);

// For each graph landmark (its mean position given), the graph landmark it is reported as: the
// earliest run's of the runs of its server ID linked by positions within max_apart_m (single
// linkage); itself when none agrees.
std::map<LandmarkId, LandmarkId> MergeAgreeingRuns(
    const std::map<LandmarkId, geometry::Point2>& means, double max_apart_m = 1.5);

}  // namespace manifold::station
