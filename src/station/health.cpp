#include "station/health.h"

#include <algorithm>

#include "common/text.h"
#include "io/flat_yaml.h"

namespace manifold::station {

Health AssessHealth(const HealthInputs& in, const HealthLimits& limits) {
  Health h;
  h.failed_share =
      in.scans > 0 ? static_cast<double>(in.failed_matches) / static_cast<double>(in.scans) : 0.0;
  h.new_components = in.components > in.tracks ? in.components - in.tracks : 0;
  // Per 100 m, with at least 100 m counted: a short run is not condemned for one split.
  h.new_components_per_100m =
      static_cast<double>(h.new_components) / (std::max(in.distance_m, 100.0) / 100.0);
  h.closures_accepted = in.closures_accepted;
  h.closures_rejected =
      in.closure_candidates > in.closures_accepted ? in.closure_candidates - in.closures_accepted : 0;
  if (h.failed_share > limits.max_failed_share) {
    h.warnings.push_back("WARNING: " + FixedDecimals(100.0 * h.failed_share, 1) +
                         "% of the scans failed to match (more than " +
                         FixedDecimals(100.0 * limits.max_failed_share, 0) +
                         "%): the trajectory has stretches the scans do not support");
  }
  if (h.new_components_per_100m > limits.max_new_components_per_100m) {
    h.warnings.push_back("WARNING: the map fell into " + std::to_string(h.new_components) +
                         " more pieces than there are robot tracks in " +
                         FixedDecimals(in.distance_m, 0) + " m driven (more than " +
                         FixedDecimals(limits.max_new_components_per_100m, 0) +
                         " per 100 m): parts of it are not placed against each other");
  }
  return h;
}

std::string HealthLine(const Health& h) {
  return "health: " + FixedDecimals(100.0 * h.failed_share, 1) + "% of the scans failed to match, " +
         std::to_string(h.new_components) + " new components, " +
         std::to_string(h.closures_accepted) + " loop closures accepted, " +
         std::to_string(h.closures_rejected) + " rejected";
}

std::string HealthYaml(const Health& h) {
  return "health:\n" +
         io::FormatFlatYaml({{"failed_match_share", FixedDecimals(h.failed_share, 4)},
                             {"new_components", std::to_string(h.new_components)},
                             {"new_components_per_100m", FixedDecimals(h.new_components_per_100m, 2)},
                             {"closures_accepted", std::to_string(h.closures_accepted)},
                             {"closures_rejected", std::to_string(h.closures_rejected)},
                             {"warnings", std::to_string(h.warnings.size())}},
                            2);
}

}  // namespace manifold::station
