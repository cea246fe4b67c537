// Victims from the victim sensor's body parts (USARSim VictSensor, RoboCup Rescue Virtual Robots
// 2007-2010): the sensor reports no victim, only parts in view ({PartName Head} {Location ...},
// relative to the robot), so victims are made by clustering every part sighting in the world
// frame. Sightings closer than link_radius_m join one cluster (single linkage, through a spatial
// hash); a cluster becomes a victim when it holds at least min_sightings sightings of at least
// min_distinct_parts part names, which rejects a stray detection. Its position is the mean over
// part names of each name's mean sighting, so a part seen more often does not pull the estimate
// towards it (a left and a right arm share a name, and their mean lies on the body's axis).
// Victims are numbered 1, 2, ... in the order they were first seen. Pure and deterministic.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "geometry/se2.h"

namespace manifold::slam {

// One part in one reading, with the robot's pose at the reading's time (from its trajectory).
struct VictimPartSighting {
  std::string part_name;          // Head, Chest, Arm, Hand, Pelvis, Leg, Foot...
  geometry::Point2 robot_p_part;  // robot frame (REP-103)
  double time_s = 0.0;
  std::string robot;
  geometry::SE2 world_T_robot;
};

struct VictimPartsOptions {
  double link_radius_m = 0.5;  // the gate: neighbouring parts of one body lie within 0.4 m
  std::size_t min_sightings = 3;
  std::size_t min_distinct_parts = 2;
};

struct PartsVictim {
  int number = 0;  // 1, 2, ... by first sighting
  geometry::Point2 world_p;
  std::vector<std::size_t> sightings;  // indices into the input, in time order
  std::size_t distinct_parts = 0;
  double first_seen_s = 0.0;
  std::string first_robot;
};

std::vector<PartsVictim> ClusterVictimParts(const std::vector<VictimPartSighting>& sightings,
                                            const VictimPartsOptions& options = {});

}  // namespace manifold::slam
