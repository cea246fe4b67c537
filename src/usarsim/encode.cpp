// Encode() of what a server sends: NFO, STA, SEN readings and RES, in the layout of
// EncodeOptions::dialect (messages.h lists the differences), CR LF line ends, locale-free
// numbers. CONF/GEO and the client commands are in encode_conf.cpp.
#include <type_traits>

#include "usarsim/encode_line.h"
#include "usarsim/laser.h"
#include "usarsim/messages.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim {
namespace {

using detail::Line;
using detail::Num;

bool Udk(const EncodeOptions& o) { return o.dialect == Dialect::kUdk; }

// SEN [{Time t}] {Type type} [{Name name}]
Line Sen(const std::optional<double>& time_s, std::string_view type, std::string_view name,
         const EncodeOptions& o) {
  Line l("SEN");
  l.Time(time_s, o).Str("Type", type);
  if (!name.empty()) l.Str("Name", name);
  return l;
}

// A location a rescue sensor reports; the UDK dialect adds a zero Orientation (messages.h).
void Located(Line& l, const Vec3& location, const EncodeOptions& o) {
  l.Vector("Location", location, o);
  if (Udk(o)) l.Vector("Orientation", Vec3{}, o);
}

// A start-pose tag travels inside a space-separated segment: no spaces, never empty.
std::string Tag(std::string_view tag) {
  std::string t(tag.empty() ? std::string_view("_") : tag);
  for (char& c : t) c = (c == ' ') ? '_' : c;
  return t;
}

// UDK's SkidSteeredVehicle writes its zero steer angles as the literal "0".
std::string Steer(double v, const EncodeOptions& o) {
  return Udk(o) && v == 0.0 ? std::string("0") : Num(v, o);
}

// A key Sta decodes into a field of its own: an extra segment with it (a repeated key, which
// decoding keeps as extra) must come after that field, or decoding would take it instead.
bool IsStaField(std::string_view key) {
  for (const char* k : {"Time", "Type", "Battery", "LightToggle", "LightIntensity", "FrontSteer",
                        "RearSteer", "View"}) {
    if (EqualsIgnoreCase(key, k)) return true;
  }
  return false;
}

std::string EncodeUt2004(const Sta& m, const EncodeOptions& o) {
  Line l("STA");
  l.Str("Type", m.type).Time(m.time_s, o);
  if (m.front_steer_rad) l.Str("FrontSteer", Steer(*m.front_steer_rad, o));
  if (m.rear_steer_rad) l.Str("RearSteer", Steer(*m.rear_steer_rad, o));
  // Flippers and other extras sit between the steer angles and the lights (MOAST).
  for (const Segment& s : m.extra) {
    if (!IsStaField(s.key)) l.Str(s.key, s.value);
  }
  if (m.light_toggle) l.Bool("LightToggle", *m.light_toggle);
  if (m.light_intensity) l.Str("LightIntensity", FormatReal(*m.light_intensity, 0));
  if (m.battery_s) l.Int("Battery", *m.battery_s);
  if (m.view) l.Int("View", *m.view);
  for (const Segment& s : m.extra) {
    if (IsStaField(s.key)) l.Str(s.key, s.value);
  }
  return l.Done();
}

}  // namespace

std::string Encode(const NfoBanner& m, const EncodeOptions&) {
  return Line("NFO")
      .Str("Gametype", m.gametype)
      .Str("Level", m.level)
      .Int("TimeLimit", m.time_limit_min)
      .Done();
}

std::string Encode(const NfoStartPoses& m, const EncodeOptions& o) {
  Line l("NFO");
  l.Int("StartPoses", static_cast<std::int64_t>(m.poses.size()));
  if (m.poses.empty()) return l.Done();
  if (!Udk(o)) {  // MOAST: {Name UnitLoader1 Location 10.24,3.54,10.05 Orientation 0.00,...}
    for (const StartPose& p : m.poses) {
      l.Group(Tag(p.tag), {{"Location", detail::Vec(p.location, o)},
                           {"Orientation", detail::Vec(p.rotation, o)}});
    }
    return l.Done();
  }
  std::string value;
  for (std::size_t i = 0; i < m.poses.size(); ++i) {
    const StartPose& p = m.poses[i];
    if (i > 0) value += ' ' + Tag(p.tag) + ' ';
    value += detail::Vec(p.location, o) + ' ' + detail::Vec(p.rotation, o);
  }
  return l.Str(Tag(m.poses.front().tag), value).Done();
}

std::string Encode(const Sta& m, const EncodeOptions& o) {
  if (!Udk(o)) return EncodeUt2004(m, o);
  Line l("STA");
  l.Time(m.time_s, o);
  if (m.battery_s) l.Int("Battery", *m.battery_s);
  l.Str("Type", m.type);
  if (m.light_toggle) l.Bool("LightToggle", *m.light_toggle);
  if (m.light_intensity) l.Str("LightIntensity", FormatReal(*m.light_intensity, 0));
  if (m.front_steer_rad) l.Str("FrontSteer", Steer(*m.front_steer_rad, o));
  if (m.rear_steer_rad) l.Str("RearSteer", Steer(*m.rear_steer_rad, o));
  if (m.view) l.Int("View", *m.view);
  return l.Segments(m.extra).Done();
}

std::string Encode(const RangeScannerReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "RangeScanner", m.name, o);
  const int beams = static_cast<int>(m.ranges_m.size());
  const int d = AngleDecimals(m.fov_rad, m.resolution_rad, beams, o.decimals);
  l.Str("Resolution", FormatRealTruncated(m.resolution_rad, d))
      .Str("FOV", FormatRealTruncated(m.fov_rad, d));
  std::string ranges;
  ranges.reserve(m.ranges_m.size() * 8);
  for (std::size_t i = 0; i < m.ranges_m.size(); ++i) {
    if (i > 0) ranges += ',';
    ranges += Num(m.ranges_m[i], o.range_decimals, o.truncate);
  }
  return l.Str("Range", ranges).Done();
}

std::string Encode(const OdometryReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, "Odometry", m.name, o).Vector("Pose", {m.x_m, m.y_m, m.theta_rad}, o).Done();
}

std::string Encode(const InsReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, "INS", m.name, o)
      .Vector("Location", m.pose.location, o)
      .Vector("Orientation", m.pose.orientation, o)
      .Done();
}

std::string Encode(const GroundTruthReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, "GroundTruth", m.name, o)
      .Vector("Location", m.pose.location, o)
      .Vector("Orientation", m.pose.orientation, o)
      .Done();
}

std::string Encode(const RfidReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, m.type.empty() ? std::string_view("RFID") : m.type, m.name, o);
  for (const RfidTag& t : m.tags) {
    l.Int("ID", t.id);
    Located(l, t.location, o);
    if (t.mem) l.Str("Mem", *t.mem);
  }
  return l.Done();
}

std::string Encode(const VictRfidReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "VictRFID", m.name, o);
  for (const VictimTag& v : m.victims) {
    l.Int("ID", v.id);
    if (!v.name.empty()) l.Str("Name", v.name);
    if (!v.status.empty()) l.Str("Status", v.status);
    Located(l, v.location, o);
  }
  return l.Done();
}

std::string Encode(const VictSensorReading& m, const EncodeOptions& o) {
  if (m.no_victims || m.parts.empty()) {
    // UT2004 VictSensor.GetData returns "{Status NoVictims}" alone (MOAST, MRL quote it so).
    return Sen(m.time_s, "VictSensor", Udk(o) ? m.name : "", o).Str("Status", "NoVictims").Done();
  }
  Line l = Sen(m.time_s, "VictSensor", m.name, o);
  for (const VictimPart& p : m.parts) {
    l.Str("PartName", p.part_name);
    Located(l, p.location, o);
  }
  return l.Done();
}

std::string Encode(const TouchReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "Touch", "", o);
  for (const TouchItem& i : m.items) l.Str("Name", i.name).Bool("Touch", i.touch);
  return l.Done();
}

std::string Encode(const EncoderReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "Encoder", "", o);
  for (const EncoderItem& i : m.items) l.Str("Name", i.name).Int("Tick", i.tick);
  return l.Done();
}

std::string Encode(const SonarReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "Sonar", "", o);
  for (const SonarItem& i : m.items) l.Str("Name", i.name).Real("Range", i.range_m, o);
  return l.Done();
}

std::string Encode(const GenericReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, m.type, m.name, o).Segments(m.segments).Done();
}

std::string Encode(const Res& m, const EncodeOptions& o) {
  Line l("RES");
  l.Time(m.time_s, o).Str("Type", m.type).Str("Name", m.name).Str("Status", m.status);
  return l.Segments(m.extra).Done();
}

std::string Encode(const Message& m, const EncodeOptions& o) {
  return std::visit([&o](const auto& x) { return Encode(x, o); }, m);
}

namespace {

template <typename T>
std::string NameOf(const T& m) {
  if constexpr (std::is_same_v<T, NfoBanner>) return "NFO";
  if constexpr (std::is_same_v<T, NfoStartPoses>) return "NFO StartPoses";
  if constexpr (std::is_same_v<T, Sta>) return "STA";
  if constexpr (std::is_same_v<T, RangeScannerReading>) return "SEN RangeScanner";
  if constexpr (std::is_same_v<T, OdometryReading>) return "SEN Odometry";
  if constexpr (std::is_same_v<T, InsReading>) return "SEN INS";
  if constexpr (std::is_same_v<T, GroundTruthReading>) return "SEN GroundTruth";
  if constexpr (std::is_same_v<T, RfidReading>) return "SEN " + (m.type.empty() ? "RFID" : m.type);
  if constexpr (std::is_same_v<T, VictRfidReading>) return "SEN VictRFID";
  if constexpr (std::is_same_v<T, VictSensorReading>) return "SEN VictSensor";
  if constexpr (std::is_same_v<T, TouchReading>) return "SEN Touch";
  if constexpr (std::is_same_v<T, EncoderReading>) return "SEN Encoder";
  if constexpr (std::is_same_v<T, SonarReading>) return "SEN Sonar";
  if constexpr (std::is_same_v<T, GenericReading>) return "SEN " + m.type;
  if constexpr (std::is_same_v<T, RobotConf>) return "CONF Robot";
  if constexpr (std::is_same_v<T, RobotGeo>) return "GEO Robot";
  if constexpr (std::is_same_v<T, RangeScannerConf>) return "CONF RangeScanner";
  if constexpr (std::is_same_v<T, SensorGeo>) return "GEO " + m.type;
  if constexpr (std::is_same_v<T, GenericConf>) return m.command + " " + m.type;
  if constexpr (std::is_same_v<T, Res>) return "RES";
  if constexpr (std::is_same_v<T, Init>) return "INIT";
  if constexpr (std::is_same_v<T, Drive>) return "DRIVE";
  if constexpr (std::is_same_v<T, GetStartPoses>) return "GETSTARTPOSES";
  if constexpr (std::is_same_v<T, GetConf>) return "GETCONF";
  if constexpr (std::is_same_v<T, GetGeo>) return "GETGEO";
  if constexpr (std::is_same_v<T, Set>) return "SET";
  return "?";
}

}  // namespace

std::string MessageName(const Message& m) {
  return std::visit([](const auto& x) { return NameOf(x); }, m);
}

}  // namespace manifold::usarsim
