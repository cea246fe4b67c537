#include "usarsim/frames.h"

namespace manifold::usarsim {

using geometry::NormalizeAngle;

Pose3 WireToWorld(const Pose3& wire) {
  // The REP-103 <-> USARSim map is a reflection of y and z; applying it twice is the identity.
  Pose3 out;
  out.location = WireToWorldPoint(wire.location);
  out.orientation = {NormalizeAngle(wire.orientation.x), NormalizeAngle(-wire.orientation.y),
                     NormalizeAngle(-wire.orientation.z)};
  return out;
}

Pose3 WireToWorld(double x, double y, double z, double roll, double pitch, double yaw) {
  return WireToWorld(Pose3{{x, y, z}, {roll, pitch, yaw}});
}

Pose3 WorldToWire(const Pose3& world) { return WireToWorld(world); }

Vec3 WireToWorldPoint(const Vec3& wire) { return {wire.x, -wire.y, -wire.z}; }

Vec3 WorldToWirePoint(const Vec3& world) { return WireToWorldPoint(world); }

geometry::SE2 WireToWorldSE2(double x, double y, double yaw) { return {x, -y, -yaw}; }

geometry::SE2 WireToWorldSE2(const Pose3& wire) {
  return WireToWorldSE2(wire.location.x, wire.location.y, wire.orientation.z);
}

Pose3 WorldSE2ToWire(const geometry::SE2& world) {
  return Pose3{{world.x(), -world.y(), 0.0}, {0.0, 0.0, NormalizeAngle(-world.theta())}};
}

}  // namespace manifold::usarsim
