// The station tests' scene of two robots in a long corridor, 3 m wide along x: a scan from one
// robot's pose with the other's 0.5 m body standing in it (the team board's and the recorded
// masks' case: a body left in a scan drags a still robot along).
#pragma once

#include <cstdint>
#include <memory>

#include "geometry/se2.h"
#include "scan/laser_scan.h"
#include "support/synthetic_world.h"

namespace manifold::testing {

inline std::shared_ptr<scan::LaserScan> ScanBesideTeammate(const geometry::SE2& pose,
                                                           const geometry::SE2& other, double t,
                                                           std::uint64_t seed) {
  World w;
  w.segments.push_back({{-100.0, -1.5}, {100.0, -1.5}});
  w.segments.push_back({{-100.0, 1.5}, {100.0, 1.5}});
  w.AddBox(other.x() - 0.25, other.y() - 0.25, other.x() + 0.25, other.y() + 0.25);
  auto scan = std::make_shared<scan::LaserScan>(Cast(w, pose, LaserSpec{}, seed));
  scan->timestamp_s = t;
  return scan;
}

}  // namespace manifold::testing
