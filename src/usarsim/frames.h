// The one place where USARSim's wire frame meets manifold's world frame (PROTOCOL.md Part 1,
// "Frames and units"; Part 2 §3). The wire frame is USARSim's: x forward, y right, z down,
// roll/pitch/yaw about x/y/z, positive yaw clockwise seen from above. manifold's world frame is
// REP-103: x forward/right, y left/up, z up, yaw counter-clockwise. The map between them is its
// own inverse: y' = -y, z' = -z, roll' = roll, pitch' = -pitch, yaw' = -yaw (what Player's
// usarsim driver and OpenRDK do). Angles come out normalised to (-pi, pi].
#pragma once

#include "geometry/se2.h"

namespace manifold::usarsim {

// A 3-vector as on the wire: a location (m) or a roll,pitch,yaw triple (rad).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

// A 6-DoF pose: location (m) and orientation roll, pitch, yaw (rad) in x, y, z of `orientation`.
struct Pose3 {
  Vec3 location;
  Vec3 orientation;
};

// Wire (x fwd, y right, z down, yaw cw) -> world (REP-103). Angles normalised to (-pi, pi].
Pose3 WireToWorld(const Pose3& wire);
Pose3 WireToWorld(double x, double y, double z, double roll, double pitch, double yaw);
// World -> wire; the same map (it is an involution), angles normalised to (-pi, pi].
Pose3 WorldToWire(const Pose3& world);

// Points and directions (no angles): y and z negated.
Vec3 WireToWorldPoint(const Vec3& wire);
Vec3 WorldToWirePoint(const Vec3& world);

// Planar poses: wire (x, y, yaw) -> world SE2 (x, -y, -yaw), and back. Used for Odometry
// {Pose x,y,theta}, for the yaw of INS/GroundTruth and for sensor mounts from GEO.
geometry::SE2 WireToWorldSE2(double x, double y, double yaw);
geometry::SE2 WireToWorldSE2(const Pose3& wire);  // drops z, roll, pitch
// Returns {x, y, yaw} in the wire frame as a Pose3 with z = roll = pitch = 0.
Pose3 WorldSE2ToWire(const geometry::SE2& world);

}  // namespace manifold::usarsim
