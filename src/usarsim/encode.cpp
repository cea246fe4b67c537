// Encode(): UDK layouts (PROTOCOL.md Part 1), CR LF line ends, locale-free numbers.
#include <type_traits>

#include "usarsim/messages.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim {
namespace {

class Line {
 public:
  explicit Line(std::string_view command) : out_(command) {}
  Line& Str(std::string_view key, std::string_view value) {
    // Names and types never hold spaces on the wire: a space would make {Name a b} read as
    // a UT2004 grouped segment.
    if (key == "Name" || key == "Type" || key == "ClassName") {
      std::string v(value);
      for (char& c : v) c = (c == ' ' || c == '\t') ? '_' : c;
      AppendSegment(out_, key, v);
    } else {
      AppendSegment(out_, key, value);
    }
    return *this;
  }
  Line& Real(std::string_view key, double v, int decimals) {
    return Str(key, FormatReal(v, decimals));
  }
  Line& Trunc(std::string_view key, double v, int decimals) {
    return Str(key, FormatRealTruncated(v, decimals));
  }
  Line& Int(std::string_view key, std::int64_t v) {
    std::string text;
    AppendInt(text, v);
    return Str(key, text);
  }
  Line& Bool(std::string_view key, bool v) { return Str(key, v ? "True" : "False"); }
  Line& Vec(std::string_view key, const Vec3& v, int decimals) {
    return Str(key, FormatVec3(v, decimals));
  }
  Line& Time(const std::optional<double>& t, int decimals) {
    return t ? Real("Time", *t, decimals) : *this;
  }
  Line& Segments(const std::vector<Segment>& segments) {
    for (const Segment& s : segments) Str(s.key, s.value);
    return *this;
  }
  std::string Done() { return std::move(out_) + "\r\n"; }

 private:
  std::string out_;
};

// SEN [{Time t}] {Type type} [{Name name}]
Line Sen(const std::optional<double>& time_s, std::string_view type, std::string_view name,
         const EncodeOptions& o) {
  Line l("SEN");
  l.Time(time_s, o.decimals).Str("Type", type);
  if (!name.empty()) l.Str("Name", name);
  return l;
}

// A start-pose tag travels inside a space-separated segment: no spaces, never empty.
std::string Tag(std::string_view tag) {
  std::string t(tag.empty() ? std::string_view("_") : tag);
  for (char& c : t) c = (c == ' ') ? '_' : c;
  return t;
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
  std::string value;
  for (std::size_t i = 0; i < m.poses.size(); ++i) {
    const StartPose& p = m.poses[i];
    if (i > 0) value += ' ' + Tag(p.tag) + ' ';
    AppendVec3(value, p.location, o.decimals);
    value += ' ';
    AppendVec3(value, p.rotation, o.decimals);
  }
  return l.Str(Tag(m.poses.front().tag), value).Done();
}

std::string Encode(const Sta& m, const EncodeOptions& o) {
  Line l("STA");
  l.Time(m.time_s, o.decimals);
  if (m.battery_s) l.Int("Battery", *m.battery_s);
  l.Str("Type", m.type);
  if (m.light_toggle) l.Bool("LightToggle", *m.light_toggle);
  if (m.light_intensity) l.Real("LightIntensity", *m.light_intensity, 0);
  if (m.front_steer_rad) l.Real("FrontSteer", *m.front_steer_rad, o.decimals);
  if (m.rear_steer_rad) l.Real("RearSteer", *m.rear_steer_rad, o.decimals);
  if (m.view) l.Int("View", *m.view);
  return l.Segments(m.extra).Done();
}

std::string Encode(const RangeScannerReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "RangeScanner", m.name, o);
  l.Trunc("Resolution", m.resolution_rad, o.decimals).Trunc("FOV", m.fov_rad, o.decimals);
  std::string ranges;
  ranges.reserve(m.ranges_m.size() * 8);
  for (std::size_t i = 0; i < m.ranges_m.size(); ++i) {
    if (i > 0) ranges += ',';
    AppendReal(ranges, m.ranges_m[i], o.range_decimals);
  }
  return l.Str("Range", ranges).Done();
}

std::string Encode(const OdometryReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, "Odometry", m.name, o)
      .Vec("Pose", {m.x_m, m.y_m, m.theta_rad}, o.decimals)
      .Done();
}

std::string Encode(const InsReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, "INS", m.name, o)
      .Vec("Location", m.pose.location, o.decimals)
      .Vec("Orientation", m.pose.orientation, o.decimals)
      .Done();
}

std::string Encode(const GroundTruthReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, "GroundTruth", m.name, o)
      .Vec("Location", m.pose.location, o.decimals)
      .Vec("Orientation", m.pose.orientation, o.decimals)
      .Done();
}

std::string Encode(const RfidReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "RFID", m.name, o);
  for (const RfidTag& t : m.tags) {
    l.Int("ID", t.id).Vec("Location", t.location, o.decimals);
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
    l.Vec("Location", v.location, o.decimals);
  }
  return l.Done();
}

std::string Encode(const VictSensorReading& m, const EncodeOptions& o) {
  Line l = Sen(m.time_s, "VictSensor", m.name, o);
  if (m.no_victims || m.parts.empty()) return l.Str("Status", "NoVictims").Done();
  for (const VictimPart& p : m.parts) {
    l.Str("PartName", p.part_name).Vec("Location", p.location, o.decimals);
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
  for (const SonarItem& i : m.items) l.Str("Name", i.name).Real("Range", i.range_m, o.decimals);
  return l.Done();
}

std::string Encode(const GenericReading& m, const EncodeOptions& o) {
  return Sen(m.time_s, m.type, m.name, o).Segments(m.segments).Done();
}

std::string Encode(const RobotConf& m, const EncodeOptions& o) {
  return Line("CONF")
      .Str("Type", m.type)
      .Str("Name", m.name)
      .Str("SteeringType", m.steering_type)
      .Real("Mass", m.mass_kg, o.decimals)
      .Real("MaxSpeed", m.max_speed, o.decimals)
      .Real("MaxTorque", m.max_torque, o.decimals)
      .Real("MaxFrontSteer", m.max_front_steer_rad, o.decimals)
      .Real("MaxRearSteer", m.max_rear_steer_rad, o.decimals)
      .Done();
}

std::string Encode(const RobotGeo& m, const EncodeOptions& o) {
  return Line("GEO")
      .Str("Type", m.type)
      .Str("Name", m.name)
      .Vec("Dimensions", m.dimensions_m, o.decimals)
      .Vec("COG", m.cog_m, o.decimals)
      .Real("WheelRadius", m.wheel_radius_m, o.decimals)
      .Real("WheelSeparation", m.wheel_separation_m, o.decimals)
      .Real("WheelBase", m.wheel_base_m, o.decimals)
      .Done();
}

std::string Encode(const RangeScannerConf& m, const EncodeOptions& o) {
  Line l("CONF");
  l.Str("Type", "RangeScanner");
  for (const RangeScannerConfItem& i : m.items) {
    l.Str("Name", i.name)
        .Real("MaxRange", i.max_range_m, o.decimals)
        .Real("MinRange", i.min_range_m, o.decimals)
        .Trunc("Resolution", i.resolution_rad, o.decimals)
        .Trunc("Fov", i.fov_rad, o.decimals);
    if (i.panning) l.Bool("Panning", *i.panning);
    if (i.tilting) l.Bool("Tilting", *i.tilting);
  }
  return l.Done();
}

std::string Encode(const SensorGeo& m, const EncodeOptions& o) {
  Line l("GEO");
  l.Str("Type", m.type);
  for (const GeoItem& i : m.items) {
    l.Str("Name", i.name)
        .Vec("Location", i.pose.location, o.decimals)
        .Vec("Orientation", i.pose.orientation, o.decimals);
    if (!i.mount.empty()) l.Str("Mount", i.mount);
    if (i.mount_link) l.Int("MountLink", *i.mount_link);
  }
  return l.Done();
}

std::string Encode(const GenericConf& m, const EncodeOptions&) {
  Line l(m.command == "GEO" ? "GEO" : "CONF");
  l.Str("Type", m.type);
  for (const ConfItem& i : m.items) l.Str("Name", i.name).Segments(i.fields);
  return l.Done();
}

std::string Encode(const Res& m, const EncodeOptions& o) {
  Line l("RES");
  l.Time(m.time_s, o.decimals).Str("Type", m.type).Str("Name", m.name).Str("Status", m.status);
  return l.Segments(m.extra).Done();
}

std::string Encode(const Init& m, const EncodeOptions& o) {
  Line l("INIT");
  l.Str("ClassName", m.class_name);
  if (!m.name.empty()) l.Str("Name", m.name);
  if (m.start) l.Str("Start", *m.start);
  if (m.location) l.Vec("Location", *m.location, o.decimals);
  if (m.rotation) l.Vec("Rotation", *m.rotation, o.decimals);
  return l.Done();
}

std::string Encode(const Drive& m, const EncodeOptions& o) {
  Line l("DRIVE");
  l.Real("Left", m.left, o.decimals).Real("Right", m.right, o.decimals);
  if (m.normalized) l.Str("Normalized", *m.normalized ? "true" : "false");
  if (m.light) l.Bool("Light", *m.light);
  if (m.flip) l.Bool("Flip", *m.flip);
  return l.Done();
}

std::string Encode(const GetStartPoses&, const EncodeOptions&) { return "GETSTARTPOSES\r\n"; }

template <typename T>
std::string EncodeGet(const char* command, const T& m) {
  Line l(command);
  l.Str("Type", m.type);
  if (m.name) l.Str("Name", *m.name);
  return l.Done();
}

std::string Encode(const GetConf& m, const EncodeOptions&) { return EncodeGet("GETCONF", m); }
std::string Encode(const GetGeo& m, const EncodeOptions&) { return EncodeGet("GETGEO", m); }

std::string Encode(const Set& m, const EncodeOptions&) {
  Line l("SET");
  l.Str("Type", m.type).Str("Name", m.name).Str("Opcode", m.opcode);
  if (m.params) l.Str("Params", *m.params);
  return l.Done();
}

std::string Encode(const Message& m, const EncodeOptions& o) {
  return std::visit([&o](const auto& x) { return Encode(x, o); }, m);
}

}  // namespace manifold::usarsim

namespace manifold::usarsim {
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
  if constexpr (std::is_same_v<T, RfidReading>) return "SEN RFID";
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
