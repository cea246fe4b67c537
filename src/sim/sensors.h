// The simulated sensors of PROTOCOL.md Part 1: a ray-cast range scanner (grid traversal plus
// ray-disc intersection for the other robots), the RFID reader (radius and line of sight),
// VictRFID (range, 40 degree cone, line of sight) and the VictSensor part detector. Each reads
// the robot's own noise stream.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/robot_state.h"
#include "sim/sim_options.h"
#include "sim/simulation.h"
#include "sim/world.h"

namespace manifold::sim {

// Distance along a unit ray from o to the first crossing of a disc, or max_range_m.
double RayDisc(geometry::Point2 o, geometry::Point2 dir, geometry::Point2 centre, double radius_m,
               double max_range_m);

scan::LaserScan SimulateLaser(const World& world, const SimOptions& options,
                              const std::vector<RobotState>& robots, std::size_t i, double time_s,
                              Rng& rng);

std::vector<RfidDetection> SenseRfid(const World& world, const RfidOptions& options,
                                     const std::vector<TagInfo>& tags, const geometry::SE2& pose,
                                     Rng& rng);

std::vector<VictimDetection> SenseVictims(const World& world, const VictimOptions& options,
                                          const geometry::SE2& pose, Rng& rng);

std::vector<VictimPart> SenseVictimParts(const World& world, const VictimPartsOptions& options,
                                         const geometry::SE2& pose, Rng& rng);

}  // namespace manifold::sim
