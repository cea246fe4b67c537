#include "sim/server/wire_encoding.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "usarsim/dialect.h"
#include "usarsim/frames.h"
#include "usarsim/laser.h"

namespace manifold::sim::server {

namespace {

using usarsim::Dialect;
using usarsim::Vec3;

usarsim::Pose3 WirePose(const geometry::SE2& world) { return usarsim::WorldSE2ToWire(world); }

Vec3 WirePoint(const geometry::Point2& world) {
  return usarsim::WorldToWirePoint(Vec3{world.x, world.y, 0.0});
}

// [0, 2 pi), as UDK's INS (normRad_ZeroTo2PI) and every UT2004 orientation are written.
double ZeroTo2Pi(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  double r = std::fmod(a, two_pi);
  if (r < 0.0) r += two_pi;
  return r >= two_pi ? 0.0 : r;
}

std::string Line(const usarsim::Message& m, const WireContext& w) {
  return usarsim::Encode(m, usarsim::ServerFormat(w.dialect(), m));
}

std::string Encode(const StatusReading& r, const WireContext& w) {
  usarsim::Sta sta;
  sta.time_s = r.time_s;
  sta.battery_s = static_cast<std::int64_t>(std::floor(std::max(0.0, r.battery_s)));
  sta.light_toggle = w.light;
  // UDK's WheeledVehicle writes a constant {LightIntensity 100}; UT2004 (MOAST) shows 0.
  sta.light_intensity = w.dialect() == Dialect::kUdk ? 100.0 : 0.0;
  sta.front_steer_rad = 0.0;
  sta.rear_steer_rad = 0.0;
  if (w.dialect() == Dialect::kUt2004) sta.view = -1;  // no MultiView camera tile
  return Line(sta, w);
}

std::string Encode(const LaserReading& r, const WireContext& w) {
  const LaserOptions& o = w.options->laser;
  usarsim::RangeScannerReading wire = usarsim::FromLaserScan(r.scan, o.name);
  wire.time_s = r.time_s;
  // The configured Resolution and FOV ({Resolution 0.0174} {FOV 3.1415}), written with the
  // digits that give the beam count back (usarsim::AngleDecimals).
  wire.resolution_rad = o.resolution_rad;
  wire.fov_rad = o.fov_rad;
  return Line(wire, w);
}

std::string Encode(const OdometryReading& r, const WireContext& w) {
  const usarsim::Pose3 p = WirePose(r.odom_T_robot);
  return Line(usarsim::OdometryReading{r.time_s, w.options->odometry.name, p.location.x,
                                       p.location.y, p.orientation.z},
              w);
}

// The INS reports where it is mounted, 0.2 m above the centre (UDK INS.GetData starts from the
// item's own Location), its yaw in [0, 2 pi), and no Time (bWithTimeStamp=false).
std::string Encode(const InsReading& r, const WireContext& w) {
  usarsim::Pose3 p = WirePose(r.world_T_robot);
  p.location.z = -kSensorMountHeightM;
  p.orientation.z = ZeroTo2Pi(p.orientation.z);
  return Line(usarsim::InsReading{std::nullopt, w.options->ins.name, p}, w);
}

std::string Encode(const GroundTruthReading& r, const WireContext& w) {
  usarsim::Pose3 p = WirePose(r.world_T_robot);
  if (w.dialect() == Dialect::kUt2004) p.orientation.z = ZeroTo2Pi(p.orientation.z);
  return Line(usarsim::GroundTruthReading{r.time_s, w.options->ground_truth.name, p}, w);
}

std::string Encode(const RfidReading& r, const WireContext& w) {
  const bool ut2004 = w.dialect() == Dialect::kUt2004;
  // UT2004: {Type RFIDTag}, no Time; a line only when a tag is in range (maldo's parser needs
  // one, and the sources do not show an empty one).
  if (ut2004 && r.tags.empty()) return {};
  usarsim::RfidReading wire{ut2004 ? std::nullopt : std::optional<double>(r.time_s),
                            w.options->rfid.name,
                            {},
                            ut2004 ? "RFIDTag" : "RFID"};
  for (const auto& tag : r.tags) wire.tags.push_back({tag.id, WirePoint(tag.robot_p_tag), {}});
  return Line(wire, w);
}

std::string Encode(const VictimReading& r, const WireContext& w) {
  usarsim::VictRfidReading wire{r.time_s, w.options->victim.name, {}};
  for (const auto& v : r.victims) {
    wire.victims.push_back({v.id, v.name, v.status, WirePoint(v.robot_p_victim)});
  }
  return Line(wire, w);
}

std::string Encode(const VictimPartsReading& r, const WireContext& w) {
  usarsim::VictSensorReading wire{r.time_s, w.options->victim_parts.name, {}, r.parts.empty()};
  for (const auto& p : r.parts) wire.parts.push_back({p.part_name, WirePoint(p.robot_p_part)});
  return Line(wire, w);
}

}  // namespace

void AppendEvent(const SensorEvent& event, const WireContext& wire, std::string* out) {
  out->append(std::visit([&](const auto& r) { return Encode(r, wire); }, event));
}

}  // namespace manifold::sim::server
