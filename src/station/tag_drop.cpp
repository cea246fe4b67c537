#include "station/tag_drop.h"

#include <algorithm>

namespace manifold::station {

bool ShouldDropTag(const config::RfidDropPolicy& policy, const TagDropState& state,
                   double distance_m, geometry::Point2 here,
                   const std::vector<LandmarkEstimate>& landmarks) {
  if (!policy.enabled || state.drops_requested >= policy.max_tags) return false;
  if (distance_m - state.distance_at_last_drop_m < policy.every_m) return false;
  return std::none_of(landmarks.begin(), landmarks.end(), [&](const LandmarkEstimate& l) {
    return l.id.type == LandmarkType::kRfid && (l.world_p - here).Norm() < policy.min_spacing_m;
  });
}

}  // namespace manifold::station
