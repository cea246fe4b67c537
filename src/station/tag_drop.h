// The RFID-drop policy of a mission (the paper's dropped tags are unique landmarks that reveal
// where maps overlap): a robot drops a tag after every `every_m` metres driven since its last
// drop, unless a known tag is within `min_spacing_m`, up to `max_tags`. Pure.
#pragma once

#include <vector>

#include "config/mission_config.h"
#include "geometry/se2.h"
#include "station/outputs.h"

namespace manifold::station {

struct TagDropState {
  double distance_at_last_drop_m = 0.0;
  int drops_requested = 0;
};

// Whether the robot, `distance_m` into its mission and now at `here`, should drop a tag.
bool ShouldDropTag(const config::RfidDropPolicy& policy, const TagDropState& state,
                   double distance_m, geometry::Point2 here,
                   const std::vector<LandmarkEstimate>& landmarks);

// Records a drop that was asked of the server.
inline void NoteTagDropped(TagDropState& state, double distance_m) {
  ++state.drops_requested;
  state.distance_at_last_drop_m = distance_m;
}

}  // namespace manifold::station
