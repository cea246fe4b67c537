// The victim list of the report. The RoboCup Rescue Virtual Robots rules count victims reported
// within 2 m of each other as one victim, so the report merges them first: victims closer than
// radius_m are joined, transitively (single linkage), and a group becomes one victim at the
// sightings-weighted mean of its members' positions, with all their sightings, the smallest id,
// and the name, status and method of its most-sighted member. Pure.
#pragma once

#include <optional>
#include <vector>

#include "mapping/report_input.h"

namespace manifold::mapping {

// Ordered by id.
std::vector<VictimEstimate> MergeNearbyVictims(std::vector<VictimEstimate> victims,
                                               double radius_m = 2.0);

// The earliest sighting, if any.
std::optional<VictimSighting> FirstSighting(const VictimEstimate& victim);

// RMS distance of the sightings from the estimate, metres (0 without sightings).
double SightingSpread(const VictimEstimate& victim);

}  // namespace manifold::mapping
