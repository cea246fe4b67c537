// How far a SLAM result can be trusted, judged from its own figures (no truth needed): the
// share of scans that failed to match, the components the map fell into beyond one per robot,
// per 100 m driven, and the loop closures accepted and rejected. A WARNING line says when the
// result should not be trusted, so that a run that went wrong does not pass for a good one.
// Pure.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace manifold::station {

struct HealthInputs {
  std::size_t scans = 0;
  std::size_t failed_matches = 0;  // scans whose match was not trusted (slam::SlamStats)
  std::size_t tracks = 0;          // robots' tracks that started (each begins a component)
  std::size_t components = 0;      // after loop closing
  double distance_m = 0.0;         // driven, all robots together
  std::size_t closure_candidates = 0;  // pairs matched by loop closing (all kinds, all passes)
  std::size_t closures_accepted = 0;   // links added
};

struct HealthLimits {
  double max_failed_share = 0.05;
  double max_new_components_per_100m = 1.0;
};

struct Health {
  double failed_share = 0.0;
  std::size_t new_components = 0;  // beyond one per track
  double new_components_per_100m = 0.0;
  std::size_t closures_accepted = 0, closures_rejected = 0;
  std::vector<std::string> warnings;  // each "WARNING: ..."; empty when nothing is suspect
};

Health AssessHealth(const HealthInputs& in, const HealthLimits& limits = {});

// One line for the terminal: "health: 0.2% of the scans failed to match, ...".
std::string HealthLine(const Health& health);

// The `health:` block of summary.yaml.
std::string HealthYaml(const Health& health);

}  // namespace manifold::station
