// Teammates are obstacles in each other's scans: a robot standing in a corridor would be
// rendered as a wall, block the exploration's paths and cost the map precision. Before a
// node's scan is rendered, beams ending within `radius_m` of another robot's position at the
// scan's time are taken out (set to NaN, so they neither hit nor clear). Positions come from
// the robots' trajectories (exported map; deterministic, so a replay renders the same map) or
// from their latest estimates (the live exploration map). Pure.
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common/ids.h"
#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::station {

// One robot's positions over time, sorted by time.
struct TeammatePositions {
  RobotId robot;
  std::vector<std::pair<double, geometry::Point2>> positions;
};

// Positions of every robot but `self` within max_dt_s of time_s (nearest sample each).
std::vector<geometry::Point2> OthersAt(const std::vector<TeammatePositions>& team, RobotId self,
                                       double time_s, double max_dt_s = 0.3);

// Those of `others` that can be within radius_m of one of the scan's beam ends (within its
// maximum range of the laser, plus radius_m): the only ones MaskTeammates takes beams for.
std::vector<geometry::Point2> TeammatesInReach(const scan::LaserScan& scan,
                                               const geometry::SE2& world_T_robot,
                                               const std::vector<geometry::Point2>& others,
                                               double radius_m = 0.5);

// The scan with the beams ending within radius_m of any of `others` (world frame) set to NaN;
// the same pointer when nothing is masked.
std::shared_ptr<const scan::LaserScan> MaskTeammates(
    const std::shared_ptr<const scan::LaserScan>& scan, const geometry::SE2& world_T_robot,
    const std::vector<geometry::Point2>& others, double radius_m = 0.5);

}  // namespace manifold::station
