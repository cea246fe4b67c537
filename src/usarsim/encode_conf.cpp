// Encode() of the CONF/GEO replies (PROTOCOL.md Part 2 §6.4) in the layout of
// EncodeOptions::dialect, and of the client commands (§5), which both dialects share.
#include "usarsim/encode_line.h"
#include "usarsim/laser.h"
#include "usarsim/messages.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim {
namespace {

using detail::Line;
using detail::Num;

bool Udk(const EncodeOptions& o) { return o.dialect == Dialect::kUdk; }

}  // namespace

std::string Encode(const RobotConf& m, const EncodeOptions& o) {
  Line l("CONF");
  if (Udk(o)) {  // BaseVehicle.GetConfData starts with {Name <class>}, the rest follows
    l.Str("Name", m.name).Str("Type", m.type);
  } else {
    l.Str("Type", m.type).Str("Name", m.name);
  }
  l.Str("SteeringType", m.steering_type)
      .Real("Mass", m.mass_kg, o)
      .Real("MaxSpeed", m.max_speed, o)
      .Real("MaxTorque", m.max_torque, o);
  // SkidSteeredVehicle appends the literal " {MaxFrontSteer 0} {MaxRearSteer 0}".
  auto steer = [&](double v) { return Udk(o) && v == 0.0 ? std::string("0") : Num(v, o); };
  return l.Str("MaxFrontSteer", steer(m.max_front_steer_rad))
      .Str("MaxRearSteer", steer(m.max_rear_steer_rad))
      .Done();
}

std::string Encode(const RobotGeo& m, const EncodeOptions& o) {
  return Line("GEO")
      .Str("Type", m.type)
      .Str("Name", m.name)
      .Vector("Dimensions", m.dimensions_m, o)
      .Vector("COG", m.cog_m, o)
      .Real("WheelRadius", m.wheel_radius_m, o)
      .Real("WheelSeparation", m.wheel_separation_m, o)
      .Real("WheelBase", m.wheel_base_m, o)
      .Done();
}

std::string Encode(const RangeScannerConf& m, const EncodeOptions& o) {
  Line l("CONF");
  l.Str("Type", "RangeScanner");
  for (const RangeScannerConfItem& i : m.items) {
    const int d = AngleDecimals(i.fov_rad, i.resolution_rad, BeamCount(i.fov_rad, i.resolution_rad),
                                o.decimals);
    l.Str("Name", i.name)
        .Real("MaxRange", i.max_range_m, o)
        .Real("MinRange", i.min_range_m, o)
        .Str("Resolution", FormatRealTruncated(i.resolution_rad, d))
        .Str("Fov", FormatRealTruncated(i.fov_rad, d));
    if (i.panning) l.Bool(Udk(o) ? "Panning" : "Paning", *i.panning);
    if (i.tilting) l.Bool("Tilting", *i.tilting);
  }
  return l.Done();
}

std::string Encode(const SensorGeo& m, const EncodeOptions& o) {
  Line l("GEO");
  l.Str("Type", m.type);
  for (const GeoItem& i : m.items) {
    if (!Udk(o)) {  // MOAST: {Name Scanner1 Location 0.1439,0.0000,-0.0920 Orientation .. Mount
                    // HARD}
      std::vector<std::pair<std::string_view, std::string>> fields = {
          {"Location", detail::Vec(i.pose.location, o)},
          {"Orientation", detail::Vec(i.pose.orientation, o)}};
      if (!i.mount.empty()) fields.emplace_back("Mount", i.mount);
      if (i.mount_link) fields.emplace_back("MountLink", std::to_string(*i.mount_link));
      l.Group(i.name, fields);
      continue;
    }
    // Sensor.GetGeoData: "... {Orientation o}" $ "{Mount m}" with no space (UDK-trace).
    l.Str("Name", i.name)
        .Vector("Location", i.pose.location, o)
        .Vector("Orientation", i.pose.orientation, o);
    if (!i.mount.empty()) l.Touch("Mount", i.mount);
    if (i.mount_link) l.Touch("MountLink", std::to_string(*i.mount_link));
  }
  return l.Done();
}

std::string Encode(const GenericConf& m, const EncodeOptions&) {
  Line l(m.command == "GEO" ? "GEO" : "CONF");
  l.Str("Type", m.type);
  for (const ConfItem& i : m.items) l.Str("Name", i.name).Segments(i.fields);
  return l.Done();
}

std::string Encode(const Init& m, const EncodeOptions& o) {
  Line l("INIT");
  l.Str("ClassName", m.class_name);
  if (!m.name.empty()) l.Str("Name", m.name);
  if (m.start) l.Str("Start", *m.start);
  if (m.location) l.Vector("Location", *m.location, o);
  if (m.rotation) l.Vector("Rotation", *m.rotation, o);
  return l.Done();
}

std::string Encode(const Drive& m, const EncodeOptions& o) {
  Line l("DRIVE");
  l.Real("Left", m.left, o).Real("Right", m.right, o);
  if (m.normalized) l.Str("Normalized", *m.normalized ? "true" : "false");
  if (m.light) l.Str("Light", *m.light ? "true" : "false");  // UDK compares with "true"
  if (m.flip) l.Bool("Flip", *m.flip);
  return l.Done();
}

std::string Encode(const GetStartPoses&, const EncodeOptions&) { return "GETSTARTPOSES\r\n"; }

namespace {

template <typename T>
std::string EncodeGet(const char* command, const T& m) {
  Line l(command);
  l.Str("Type", m.type);
  if (m.name) l.Str("Name", *m.name);
  return l.Done();
}

}  // namespace

std::string Encode(const GetConf& m, const EncodeOptions&) { return EncodeGet("GETCONF", m); }
std::string Encode(const GetGeo& m, const EncodeOptions&) { return EncodeGet("GETGEO", m); }

std::string Encode(const Set& m, const EncodeOptions&) {
  Line l("SET");
  l.Str("Type", m.type).Str("Name", m.name).Str("Opcode", m.opcode);
  if (m.params) l.Str("Params", *m.params);
  return l.Done();
}

}  // namespace manifold::usarsim
