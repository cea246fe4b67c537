// Readings the simulator core emits (PROTOCOL.md Part 1, "What the server sends"), one value
// type per USARSim message, in the REP-103 frame. Relative locations are in the robot frame
// (x forward, y left); the server converts them to the wire frame (y right).
#pragma once

#include <compare>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "geometry/se2.h"
#include "scan/laser_scan.h"

namespace manifold::sim {

// A robot of the simulation; never reused after Remove().
struct RobotHandle {
  std::uint32_t value = 0;
  auto operator<=>(const RobotHandle&) const = default;
};

struct StatusReading {  // STA
  RobotHandle robot;
  double time_s = 0.0;
  double battery_s = 0.0;  // seconds left
};

struct LaserReading {  // SEN RangeScanner; scan.ranges_m[0] is the rightmost beam
  RobotHandle robot;
  double time_s = 0.0;
  scan::LaserScan scan;  // timestamp_s == time_s; robot_T_laser is the mount
};

struct OdometryReading {  // SEN Odometry: pose relative to the spawn pose
  RobotHandle robot;
  double time_s = 0.0;
  geometry::SE2 odom_T_robot;
};

struct InsReading {  // SEN INS: drifting estimate of the world pose
  RobotHandle robot;
  double time_s = 0.0;
  geometry::SE2 world_T_robot;
};

struct GroundTruthReading {  // SEN GroundTruth
  RobotHandle robot;
  double time_s = 0.0;
  geometry::SE2 world_T_robot;
};

struct RfidDetection {
  std::int64_t id = 0;
  geometry::Point2 robot_p_tag;  // relative to the robot
};

struct RfidReading {  // SEN RFID; tags may be empty
  RobotHandle robot;
  double time_s = 0.0;
  std::vector<RfidDetection> tags;
};

struct VictimDetection {
  std::int64_t id = 0;
  std::string name;
  std::string status;
  geometry::Point2 robot_p_victim;  // relative to the robot
};

struct VictimReading {  // SEN VictRFID; victims may be empty
  RobotHandle robot;
  double time_s = 0.0;
  std::vector<VictimDetection> victims;
};

struct VictimPart {
  std::string part_name;          // Head, Arm, Hand, Chest, Pelvis, Leg, Foot
  geometry::Point2 robot_p_part;  // relative to the robot
};

struct VictimPartsReading {  // SEN VictSensor; empty parts = {Status NoVictims}
  RobotHandle robot;
  double time_s = 0.0;
  std::vector<VictimPart> parts;
};

using SensorEvent =
    std::variant<StatusReading, LaserReading, OdometryReading, InsReading, GroundTruthReading,
                 RfidReading, VictimReading, VictimPartsReading>;

// Robot and time of any event.
RobotHandle RobotOf(const SensorEvent& event);
double TimeOf(const SensorEvent& event);

}  // namespace manifold::sim
