#include "sim/server/wire_encoding.h"

#include <cmath>
#include <type_traits>

#include "usarsim/frames.h"
#include "usarsim/laser.h"
#include "usarsim/numbers.h"

namespace manifold::sim::server {

namespace {

using usarsim::EqualsIgnoreCase;
using usarsim::Vec3;

// P2AT body (UT2004 USARSim 3.x, PROTOCOL.md Part 2 §6.4).
constexpr double kP2atMassKg = 14.0;
constexpr double kP2atMaxTorque = 60.0;
constexpr Vec3 kP2atDimensionsM{0.5238, 0.4968, 0.2913};
constexpr double kP2atWheelBaseM = 0.2884;
constexpr double kLaserMountZM = 0.2;  // above the robot centre: wire z = -0.2

usarsim::Pose3 WirePose(const geometry::SE2& world) { return usarsim::WorldSE2ToWire(world); }

Vec3 WirePoint(const geometry::Point2& world) {
  return usarsim::WorldToWirePoint(Vec3{world.x, world.y, 0.0});
}

std::string Encode(const StatusReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  usarsim::Sta sta;
  sta.time_s = r.time_s;
  sta.battery_s = static_cast<std::int64_t>(std::floor(std::max(0.0, r.battery_s)));
  sta.light_toggle = false;
  sta.light_intensity = 0.0;
  sta.front_steer_rad = 0.0;
  sta.rear_steer_rad = 0.0;
  return usarsim::Encode(sta, e);
}

std::string Encode(const LaserReading& r, const SimOptions& o, const WireNames& n,
                   const usarsim::EncodeOptions& e) {
  usarsim::RangeScannerReading wire = usarsim::FromLaserScan(r.scan, n.laser);
  wire.time_s = r.time_s;
  // Part 1 writes the configured Resolution and FOV ({Resolution 0.0174} {FOV 3.1415}).
  wire.resolution_rad = o.laser.resolution_rad;
  wire.fov_rad = o.laser.fov_rad;
  return usarsim::Encode(wire, e);
}

std::string Encode(const OdometryReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  const usarsim::Pose3 p = WirePose(r.odom_T_robot);
  return usarsim::Encode(
      usarsim::OdometryReading{r.time_s, "Odometry", p.location.x, p.location.y, p.orientation.z},
      e);
}

std::string Encode(const InsReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  return usarsim::Encode(usarsim::InsReading{std::nullopt, "INS", WirePose(r.world_T_robot)}, e);
}

std::string Encode(const GroundTruthReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  return usarsim::Encode(
      usarsim::GroundTruthReading{r.time_s, "GroundTruth", WirePose(r.world_T_robot)}, e);
}

std::string Encode(const RfidReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  usarsim::RfidReading wire{r.time_s, "RFID", {}};
  for (const auto& tag : r.tags) wire.tags.push_back({tag.id, WirePoint(tag.robot_p_tag), {}});
  return usarsim::Encode(wire, e);
}

std::string Encode(const VictimReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  usarsim::VictRfidReading wire{r.time_s, "VictRFID", {}};
  for (const auto& v : r.victims) {
    wire.victims.push_back({v.id, v.name, v.status, WirePoint(v.robot_p_victim)});
  }
  return usarsim::Encode(wire, e);
}

std::string Encode(const VictimPartsReading& r, const SimOptions&, const WireNames&,
                   const usarsim::EncodeOptions& e) {
  usarsim::VictSensorReading wire{r.time_s, "VictSensor", {}, r.parts.empty()};
  for (const auto& p : r.parts) wire.parts.push_back({p.part_name, WirePoint(p.robot_p_part)});
  return usarsim::Encode(wire, e);
}

bool NameMatches(const std::optional<std::string>& wanted, std::string_view name) {
  return !wanted || EqualsIgnoreCase(*wanted, name);
}

usarsim::Segment Real(std::string key, double v, const usarsim::EncodeOptions& e) {
  return {std::move(key), usarsim::FormatReal(v, e.decimals)};
}

usarsim::GeoItem LaserGeo(const SimOptions& o, const WireNames& n) {
  const geometry::SE2 mount(o.laser.mount_x_m, o.laser.mount_y_m, o.laser.mount_yaw_rad);
  usarsim::Pose3 pose = WirePose(mount);
  pose.location.z = -kLaserMountZM;
  return {n.laser, pose, "HARD", std::nullopt};
}

}  // namespace

void AppendEvent(const SensorEvent& event, const SimOptions& options, const WireNames& names,
                 const usarsim::EncodeOptions& encode, std::string* out) {
  out->append(std::visit([&](const auto& r) { return Encode(r, options, names, encode); }, event));
}

std::string ConfLine(std::string_view type, const std::optional<std::string>& name,
                     const SimOptions& o, const WireNames& n, const usarsim::EncodeOptions& e) {
  if (EqualsIgnoreCase(type, "Robot") || EqualsIgnoreCase(type, "GroundVehicle")) {
    if (!NameMatches(name, n.robot_model)) return {};
    return usarsim::Encode(
        usarsim::RobotConf{"GroundVehicle", n.robot_model, "SkidSteered", kP2atMassKg,
                           o.robot.max_wheel_spin_rad_s, kP2atMaxTorque, 0.0, 0.0},
        e);
  }
  if (EqualsIgnoreCase(type, "RangeScanner")) {
    if (!NameMatches(name, n.laser)) return {};
    usarsim::RangeScannerConf conf;
    conf.items.push_back({n.laser, o.laser.max_range_m, o.laser.min_range_m, o.laser.resolution_rad,
                          o.laser.fov_rad, false, false});
    return usarsim::Encode(conf, e);
  }
  if (EqualsIgnoreCase(type, "RFID")) {
    if (!NameMatches(name, "RFID")) return {};
    return usarsim::Encode(
        usarsim::GenericConf{"CONF", "RFID", {{"RFID", {Real("MaxRange", o.rfid.range_m, e)}}}}, e);
  }
  if (EqualsIgnoreCase(type, "VictRFID")) {
    if (!NameMatches(name, "VictRFID")) return {};
    return usarsim::Encode(
        usarsim::GenericConf{
            "CONF",
            "VictRFID",
            {{"VictRFID",
              {Real("MaxRange", o.victim.range_m, e), Real("FOV", o.victim.fov_rad, e)}}}},
        e);
  }
  return {};
}

std::string GeoLine(std::string_view type, const std::optional<std::string>& name,
                    const SimOptions& o, const WireNames& n, const usarsim::EncodeOptions& e) {
  if (EqualsIgnoreCase(type, "Robot") || EqualsIgnoreCase(type, "GroundVehicle")) {
    if (!NameMatches(name, n.robot_model)) return {};
    return usarsim::Encode(
        usarsim::RobotGeo{"GroundVehicle", n.robot_model, kP2atDimensionsM, Vec3{},
                          o.robot.wheel_radius_m, o.robot.wheel_separation_m, kP2atWheelBaseM},
        e);
  }
  if (EqualsIgnoreCase(type, "RangeScanner")) {
    if (!NameMatches(name, n.laser)) return {};
    return usarsim::Encode(usarsim::SensorGeo{"RangeScanner", {LaserGeo(o, n)}}, e);
  }
  for (const char* sensor : {"RFID", "VictRFID"}) {
    if (!EqualsIgnoreCase(type, sensor)) continue;
    if (!NameMatches(name, sensor)) return {};
    return usarsim::Encode(
        usarsim::SensorGeo{sensor, {{sensor, usarsim::Pose3{}, "HARD", std::nullopt}}}, e);
  }
  return {};
}

}  // namespace manifold::sim::server
