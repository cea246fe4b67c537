// CONF / GEO replies (PROTOCOL.md Part 2 §6.4) for the robot and the sensors it carries, in
// each dialect: the robot as UDK's WheeledVehicle/SkidSteeredVehicle or as UT2004 (MOAST)
// describe a P2AT, each sensor as its Item/Sensor class does (GetConfData, GetGeoData).
#include <string>
#include <vector>

#include "sim/server/wire_encoding.h"
#include "usarsim/dialect.h"
#include "usarsim/frames.h"
#include "usarsim/numbers.h"

namespace manifold::sim::server {

namespace {

using usarsim::Dialect;
using usarsim::EqualsIgnoreCase;
using usarsim::Segment;
using usarsim::Vec3;

// P2AT body (UT2004 USARSim 3.x, PROTOCOL.md Part 2 §6.4).
constexpr double kP2atMassKg = 14.0;
constexpr double kP2atMaxTorque = 60.0;
constexpr Vec3 kP2atDimensionsM{0.5238, 0.4968, 0.2913};
constexpr double kP2atWheelBaseM = 0.2884;

// One sensor a robot carries: what GETCONF and GETGEO say about it.
struct Item {
  const char* type;   // ItemType, as SEN writes it
  const char* alias;  // another spelling a client may ask for, or ""
  std::string name;
  std::vector<Segment> conf;  // after {Name n}
  usarsim::Pose3 pose;        // GEO, relative to the robot centre, wire frame
};

std::string Num(double v) { return usarsim::FormatReal(v, 4); }
// Item.GetConfData of the time-stamped sensors: "{ScanInterval " $ ScanInterval $ "}".
Segment Interval(double rate_hz) { return {"ScanInterval", Num(rate_hz > 0 ? 1.0 / rate_hz : 0)}; }

std::vector<Item> Carried(const SimOptions& o) {
  std::vector<Item> items;
  if (o.laser.enabled) {
    usarsim::Pose3 mount = usarsim::WorldSE2ToWire(
        geometry::SE2(o.laser.mount_x_m, o.laser.mount_y_m, o.laser.mount_yaw_rad));
    mount.location.z = -kSensorMountHeightM;
    items.push_back({"RangeScanner", "", o.laser.name, {}, mount});
  }
  if (o.odometry.enabled) {
    items.push_back({"Odometry", "", o.odometry.name, {Interval(o.odometry.rate_hz)}, {}});
  }
  if (o.ins.enabled) {
    items.push_back({"INS",
                     "",
                     o.ins.name,
                     {Interval(o.ins.rate_hz)},
                     usarsim::Pose3{{0, 0, -kSensorMountHeightM}, {}}});
  }
  if (o.ground_truth.enabled) {
    items.push_back(
        {"GroundTruth", "", o.ground_truth.name, {Interval(o.ground_truth.rate_hz)}, {}});
  }
  if (o.rfid.enabled) {
    items.push_back({"RFID", "RFIDTag", o.rfid.name, {{"MaxRange", Num(o.rfid.range_m)}}, {}});
  }
  if (o.victim.enabled) {
    items.push_back({"VictRFID",
                     "",
                     o.victim.name,
                     {{"MaxRange", Num(o.victim.range_m)}, {"FOV", Num(o.victim.fov_rad)}},
                     {}});
  }
  if (o.victim_parts.enabled) {  // MOAST: {MaxRange 6.0000} {HorizontalFOV 0.6981} {VerticalFOV ..}
    const std::string fov = Num(o.victim_parts.fov_rad);
    items.push_back(
        {"VictSensor",
         "",
         o.victim_parts.name,
         {{"MaxRange", Num(o.victim_parts.range_m)}, {"HorizontalFOV", fov}, {"VerticalFOV", fov}},
         {}});
  }
  return items;
}

std::vector<const Item*> Matching(const std::vector<Item>& items, std::string_view type,
                                  const std::optional<std::string>& name) {
  std::vector<const Item*> out;
  for (const Item& i : items) {
    const bool type_ok =
        EqualsIgnoreCase(type, i.type) || (*i.alias && EqualsIgnoreCase(type, i.alias));
    if (type_ok && (!name || EqualsIgnoreCase(*name, i.name))) out.push_back(&i);
  }
  return out;
}

std::string Line(const usarsim::Message& m, const WireContext& w) {
  return usarsim::Encode(m, usarsim::ServerFormat(w.dialect(), m));
}

// UDK echoes the type the client asked for ("CONF {Type " $ itemType $ "}"), UT2004 writes
// the item's own; without a match UT2004 still answers with the bare header.
std::string HeaderType(std::string_view asked, const std::vector<const Item*>& found,
                       const WireContext& w) {
  if (w.dialect() == Dialect::kUdk || found.empty()) return std::string(asked);
  return found.front()->type;
}

std::string NoMatch(const char* command, std::string_view type,
                    const std::optional<std::string>& name, const WireContext& w) {
  if (w.dialect() == Dialect::kUdk) return {};
  std::vector<usarsim::ConfItem> items;
  if (name) items.push_back({*name, {}});
  return Line(usarsim::GenericConf{command, std::string(type), items}, w);
}

}  // namespace

std::string ConfLine(std::string_view type, const std::optional<std::string>& name,
                     const WireContext& w) {
  const SimOptions& o = *w.options;
  if (type == "Robot") {
    return Line(usarsim::RobotConf{"GroundVehicle", w.robot_class, "SkidSteered", kP2atMassKg,
                                   o.robot.max_wheel_spin_rad_s, kP2atMaxTorque, 0.0, 0.0},
                w);
  }
  const std::vector<Item> carried = Carried(o);
  const auto found = Matching(carried, type, name);
  if (found.empty()) return NoMatch("CONF", type, name, w);
  if (EqualsIgnoreCase(found.front()->type, "RangeScanner")) {
    usarsim::RangeScannerConf conf;
    for (const Item* i : found) {
      conf.items.push_back({i->name, o.laser.max_range_m, o.laser.min_range_m,
                            o.laser.resolution_rad, o.laser.fov_rad, true, false});
    }
    return Line(conf, w);  // {Panning True}: the scanner yaws (bYaw=true)
  }
  usarsim::GenericConf conf{"CONF", HeaderType(type, found, w), {}};
  for (const Item* i : found) conf.items.push_back({i->name, i->conf});
  return Line(conf, w);
}

std::string GeoLine(std::string_view type, const std::optional<std::string>& name,
                    const WireContext& w) {
  const SimOptions& o = *w.options;
  const bool udk = w.dialect() == Dialect::kUdk;
  if (type == "Robot") {
    // UDK's WheeledVehicle: Dimensions = (wheel base, wheel separation, 0) from the wheels.
    const Vec3 dims =
        udk ? Vec3{kP2atWheelBaseM, o.robot.wheel_separation_m, 0.0} : kP2atDimensionsM;
    return Line(
        usarsim::RobotGeo{"GroundVehicle", w.robot_class, dims, Vec3{}, o.robot.wheel_radius_m,
                          o.robot.wheel_separation_m, kP2atWheelBaseM},
        w);
  }
  const std::vector<Item> carried = Carried(o);
  const auto found = Matching(carried, type, name);
  if (found.empty()) return NoMatch("GEO", type, name, w);
  // UDK names the platform class as the mount ({Mount P3AT}); UT2004 writes HARD.
  usarsim::SensorGeo geo{HeaderType(type, found, w), {}};
  for (const Item* i : found) {
    geo.items.push_back({i->name, i->pose, udk ? w.robot_class : "HARD", std::nullopt});
  }
  return Line(geo, w);
}

}  // namespace manifold::sim::server
