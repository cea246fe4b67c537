// SEN messages of the USARSim protocol as plain structs, values as on the wire (wire frame:
// x forward, y right, z down; metres, radians, simulation seconds). Shapes: PROTOCOL.md Part 1
// (what manifold's server emits) and Part 2 §6.3 (UDK and UT2004 variants, all accepted).
// Decode/Encode live in messages.h.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "usarsim/frames.h"
#include "usarsim/segments.h"

namespace manifold::usarsim {

// SEN {Time t} {Type RangeScanner} {Name n} {Resolution r} {FOV f} {Range r0,r1,...}
// ranges_m[0] is the RIGHTMOST beam (UDK "from right to left"); no echo = MaxRange.
struct RangeScannerReading {
  std::optional<double> time_s;
  std::string name;
  double resolution_rad = 0.0;
  double fov_rad = 0.0;
  std::vector<double> ranges_m;
};

// SEN {Time t} {Type Odometry} {Name n} {Pose x,y,theta}: from the spawn pose, wire frame.
struct OdometryReading {
  std::optional<double> time_s;
  std::string name;
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

// SEN [{Time t}] {Type INS} {Name n} {Location x,y,z} {Orientation r,p,y}: drifting estimate.
struct InsReading {
  std::optional<double> time_s;
  std::string name;
  Pose3 pose;
};

// SEN {Time t} {Type GroundTruth} {Name n} {Location x,y,z} {Orientation r,p,y}: exact pose.
struct GroundTruthReading {
  std::optional<double> time_s;
  std::string name;
  Pose3 pose;
};

// One tag of an RFID reading: {ID k} {Location x,y,z} [{Mem m}]; Location relative to the
// robot, wire frame (Part 1).
struct RfidTag {
  std::int64_t id = 0;
  Vec3 location;
  std::optional<std::string> mem;
};
// SEN [{Time t}] {Type RFID} {Name n} {ID ..} {Location ..} ...; `type` is "RFID" (UDK-era
// RFIDSensor, UvA and SPQR clients) or "RFIDTag" (the UT2004 spelling maldo's client parses):
// Decode takes both, Encode writes this one.
struct RfidReading {
  std::optional<double> time_s;
  std::string name;
  std::vector<RfidTag> tags;
  std::string type = "RFID";
};

// 2006 victim RFID: {ID k} {Name Victim3} {Status alive} {Location x,y,z}, repeated.
struct VictimTag {
  std::int64_t id = 0;
  std::string name;
  std::string status;
  Vec3 location;
};
struct VictRfidReading {  // SEN {Time t} {Type VictRFID} {Name sensor} <VictimTag>...
  std::optional<double> time_s;
  std::string name;
  std::vector<VictimTag> victims;
};

// 2007+ victim sensor: {PartName p} {Location x,y,z} repeated, relative to the sensor; or
// {Status NoVictims} (then `parts` is empty and no_victims is true).
struct VictimPart {
  std::string part_name;
  Vec3 location;
};
struct VictSensorReading {
  std::optional<double> time_s;
  std::string name;  // may be empty (UT2004 NoVictims line has no Name)
  std::vector<VictimPart> parts;
  bool no_victims = false;
};

// Touch, Encoder, Sonar: several items per line, flat ({Name F1} {Range 2.5} ...) or UT2004
// grouped ({Name F1 Range 2.5} ...); both decode to the same list.
struct TouchItem {
  std::string name;
  bool touch = false;
};
struct TouchReading {
  std::optional<double> time_s;
  std::vector<TouchItem> items;
};
struct EncoderItem {
  std::string name;
  std::int64_t tick = 0;
};
struct EncoderReading {
  std::optional<double> time_s;
  std::vector<EncoderItem> items;
};
struct SonarItem {
  std::string name;
  double range_m = 0.0;
};
struct SonarReading {
  std::optional<double> time_s;
  std::vector<SonarItem> items;
};

// Any other SEN type (Camera, Tachometer, GPS, RangeImager, INU, ...): type, the first Name
// (empty if none) and every other segment in order (Time, Type and that Name removed).
struct GenericReading {
  std::string type;
  std::optional<double> time_s;
  std::string name;
  std::vector<Segment> segments;
};

}  // namespace manifold::usarsim
