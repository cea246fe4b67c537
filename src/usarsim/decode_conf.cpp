// CONF and GEO replies (PROTOCOL.md Part 2 §6.4) and NFO (§6.1, the three StartPoses layouts).
#include <algorithm>
#include <array>
#include <initializer_list>

#include "usarsim/decode_util.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim::detail {
namespace {

bool IsOneOf(std::string_view type, std::initializer_list<std::string_view> names) {
  for (std::string_view n : names) {
    if (EqualsIgnoreCase(type, n)) return true;
  }
  return false;
}

// Robots other than ground vehicles, and jointed mission packages, have no sensor-like GEO.
bool IsNonSensor(std::string_view type) {
  return IsOneOf(type, {"MisPkg", "Actuator", "AerialVehicle", "NauticVehicle", "LeggedRobot",
                        "LeggedVehicle", "StaticPlatform", "BaseMachine"});
}

Error InItem(const ConfItem& item, const Error& e) {
  return Error{"item " + Quote(item.name) + ": " + e.what, ""};
}

Result<Message> RobotConfOf(const Head& h) {
  RobotConf m;
  m.type = h.type;
  USARSIM_ASSIGN(name, RequireString(h.rest, "Name"));
  USARSIM_ASSIGN(steering, RequireString(h.rest, "SteeringType"));
  USARSIM_ASSIGN(mass, RequireReal(h.rest, "Mass"));
  USARSIM_ASSIGN(speed, RequireReal(h.rest, "MaxSpeed"));
  USARSIM_ASSIGN(torque, RequireReal(h.rest, "MaxTorque"));
  USARSIM_ASSIGN(front, RequireReal(h.rest, "MaxFrontSteer"));
  USARSIM_ASSIGN(rear, RequireReal(h.rest, "MaxRearSteer"));
  m.name = name;
  m.steering_type = steering;
  m.mass_kg = mass;
  m.max_speed = speed;
  m.max_torque = torque;
  m.max_front_steer_rad = front;
  m.max_rear_steer_rad = rear;
  return Message(std::move(m));
}

Result<Message> RobotGeoOf(const Head& h) {
  RobotGeo m;
  m.type = h.type;
  USARSIM_ASSIGN(name, RequireString(h.rest, "Name"));
  USARSIM_ASSIGN(dims, RequireVec3(h.rest, "Dimensions"));
  USARSIM_ASSIGN(cog, RequireVec3(h.rest, "COG"));
  USARSIM_ASSIGN(radius, RequireReal(h.rest, "WheelRadius"));
  USARSIM_ASSIGN(separation, RequireReal(h.rest, "WheelSeparation"));
  USARSIM_ASSIGN(base, RequireReal(h.rest, "WheelBase"));
  m.name = name;
  m.dimensions_m = dims;
  m.cog_m = cog;
  m.wheel_radius_m = radius;
  m.wheel_separation_m = separation;
  m.wheel_base_m = base;
  return Message(std::move(m));
}

Result<RangeScannerConfItem> ScannerItem(const ConfItem& item) {
  RangeScannerConfItem c;
  c.name = item.name;
  USARSIM_ASSIGN(max_range, RequireReal(item.fields, "MaxRange"));
  USARSIM_ASSIGN(min_range, RequireReal(item.fields, "MinRange"));
  USARSIM_ASSIGN(resolution, RequireReal(item.fields, "Resolution"));
  USARSIM_ASSIGN(fov, RequireReal(item.fields, "Fov"));
  USARSIM_ASSIGN(panning, OptionalBool(item.fields, "Panning"));
  USARSIM_ASSIGN(paning, OptionalBool(item.fields, "Paning"));  // UT2004 spelling
  USARSIM_ASSIGN(tilting, OptionalBool(item.fields, "Tilting"));
  c.max_range_m = max_range;
  c.min_range_m = min_range;
  c.resolution_rad = resolution;
  c.fov_rad = fov;
  c.panning = panning ? panning : paning;
  c.tilting = tilting;
  return c;
}

Result<GeoItem> SensorGeoItem(const ConfItem& item) {
  GeoItem g;
  g.name = item.name;
  USARSIM_ASSIGN(location, RequireVec3(item.fields, "Location"));
  USARSIM_ASSIGN(orientation, RequireVec3(item.fields, "Orientation"));
  USARSIM_ASSIGN(link, OptionalInt(item.fields, "MountLink"));
  g.pose = Pose3{location, orientation};
  g.mount = OptionalString(item.fields, "Mount").value_or("");
  g.mount_link = link;
  return g;
}

Result<Message> Generic(const Head& h, const char* command) {
  USARSIM_ASSIGN(items, SplitItems(h.rest));
  return Message(GenericConf{command, h.type, std::move(items)});
}

// A StartPoses segment (key and value together) as tokens `tag n,n,n n,n,n tag ...`; numbers
// may also be space-separated, so each pose takes a tag and then six numbers.
Status AppendPoses(std::string_view text, std::vector<StartPose>& poses) {
  std::size_t pos = 0;
  auto next = [&]() {
    pos = text.find_first_not_of(" \t", pos);
    if (pos == std::string_view::npos) return std::string_view();
    const std::size_t end = std::min(text.find_first_of(" \t", pos), text.size());
    const std::string_view token = text.substr(pos, end - pos);
    pos = end;
    return token;
  };
  for (std::string_view tag = next(); !tag.empty(); tag = next()) {
    std::array<double, 6> v{};
    std::size_t n = 0;
    while (n < 6) {
      const std::string_view token = next();
      if (token.empty()) return Error{"start pose " + Quote(tag) + " has fewer than 6 numbers", ""};
      auto list = ParseRealList(token, 6 - n);
      if (!list) return Error{"start pose " + Quote(tag) + ": " + list.error().what, ""};
      for (double x : *list) v[n++] = x;
    }
    poses.push_back(StartPose{std::string(tag), {v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  }
  return OkStatus();
}

// MOAST's {Name tag Location x,y,z Orientation r,p,y}: the word after the tag is Location.
bool IsGroupedPose(std::string_view value) {
  const std::size_t gap = value.find_first_of(" \t");
  if (gap == std::string_view::npos) return false;
  const std::size_t start = value.find_first_not_of(" \t", gap);
  if (start == std::string_view::npos) return false;
  const std::size_t end = std::min(value.find_first_of(" \t", start), value.size());
  return EqualsIgnoreCase(value.substr(start, end - start), "Location");
}

Result<StartPose> GroupedPose(const Segment& s) {
  USARSIM_ASSIGN(parts, SplitGrouped(s));
  StartPose p;
  p.tag = parts.front().value;
  USARSIM_ASSIGN(location, RequireVec3(parts, "Location"));
  const bool has_orientation = FindIn(parts, "Orientation") != nullptr;
  USARSIM_ASSIGN(rotation, RequireVec3(parts, has_orientation ? "Orientation" : "Rotation"));
  p.location = location;
  p.rotation = rotation;
  return p;
}

Result<Message> StartPoses(const Segments& segments, std::size_t index) {
  USARSIM_ASSIGN(count, Int(segments[index]));
  if (count < 0) return Error{"segment StartPoses: negative count", ""};
  NfoStartPoses m;
  for (std::size_t i = index + 1; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    if (EqualsIgnoreCase(s.key, "Name") && IsGroupedPose(s.value)) {
      auto pose = GroupedPose(s);
      if (!pose) return Error{"segment Name: " + pose.error().what, ""};
      m.poses.push_back(std::move(*pose));
      continue;
    }
    const std::string text = s.key + " " + s.value;
    if (auto ok = AppendPoses(text, m.poses); !ok) return ok.error();
  }
  if (static_cast<std::size_t>(count) != m.poses.size()) {
    return Error{"StartPoses says " + std::to_string(count) + " but " +
                     std::to_string(m.poses.size()) + " poses follow",
                 ""};
  }
  return Message(std::move(m));
}

}  // namespace

Result<Message> DecodeConf(const Head& h) {
  if (EqualsIgnoreCase(h.type, "GroundVehicle")) return RobotConfOf(h);
  if (!EqualsIgnoreCase(h.type, "RangeScanner")) return Generic(h, "CONF");
  USARSIM_ASSIGN(items, SplitItems(h.rest));
  RangeScannerConf m;
  for (const ConfItem& item : items) {
    auto c = ScannerItem(item);
    if (!c) return InItem(item, c.error());
    m.items.push_back(std::move(*c));
  }
  return Message(std::move(m));
}

Result<Message> DecodeGeo(const Head& h) {
  if (EqualsIgnoreCase(h.type, "GroundVehicle")) return RobotGeoOf(h);
  if (IsNonSensor(h.type)) return Generic(h, "GEO");
  USARSIM_ASSIGN(items, SplitItems(h.rest));
  SensorGeo m;
  m.type = h.type;
  for (const ConfItem& item : items) {
    auto g = SensorGeoItem(item);
    if (!g) return InItem(item, g.error());
    m.items.push_back(std::move(*g));
  }
  return Message(std::move(m));
}

Result<Message> DecodeNfo(const Segments& segments) {
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (EqualsIgnoreCase(segments[i].key, "StartPoses")) return StartPoses(segments, i);
  }
  if (FindIn(segments, "Gametype") == nullptr) return Error{"neither a banner nor StartPoses", ""};
  NfoBanner m;
  USARSIM_ASSIGN(gametype, RequireString(segments, "Gametype"));
  USARSIM_ASSIGN(level, RequireString(segments, "Level"));
  const Segment* limit = FindIn(segments, "TimeLimit");
  if (limit == nullptr) return Missing("TimeLimit");
  USARSIM_ASSIGN(minutes, Int(*limit));
  m.gametype = gametype;
  m.level = level;
  m.time_limit_min = minutes;
  return Message(std::move(m));
}

}  // namespace manifold::usarsim::detail
