// SEN bodies (PROTOCOL.md Part 2 §6.3): typed readings for the sensors manifold uses, a
// GenericReading for any other type. Repeated keys (RFID, VictRFID, VictSensor) are walked in
// order: an ID or PartName opens an entry and the following Location/Mem/... attach to it.
#include "usarsim/decode_util.h"
#include "usarsim/numbers.h"

namespace manifold::usarsim::detail {
namespace {

bool Is(const Segment& s, std::string_view key) { return EqualsIgnoreCase(s.key, key); }

std::string NameOf(const Segments& rest) { return OptionalString(rest, "Name").value_or(""); }

Result<Message> RangeScanner(const Head& h) {
  RangeScannerReading m;
  m.time_s = h.time_s;
  m.name = NameOf(h.rest);
  USARSIM_ASSIGN(res, RequireReal(h.rest, "Resolution"));
  USARSIM_ASSIGN(fov, RequireReal(h.rest, "FOV"));
  const Segment* range = FindIn(h.rest, "Range");
  if (range == nullptr) return Missing("Range");
  auto ranges = ParseRealList(range->value);
  if (!ranges) return SegmentError(*range, ranges.error());
  m.resolution_rad = res;
  m.fov_rad = fov;
  m.ranges_m = std::move(*ranges);
  return Message(std::move(m));
}

Result<Message> Odometry(const Head& h) {
  OdometryReading m;
  m.time_s = h.time_s;
  m.name = NameOf(h.rest);
  USARSIM_ASSIGN(pose, RequireVec3(h.rest, "Pose"));
  m.x_m = pose.x;
  m.y_m = pose.y;
  m.theta_rad = pose.z;
  return Message(std::move(m));
}

template <typename T>
Result<Message> PoseReading(const Head& h) {
  T m;
  m.time_s = h.time_s;
  m.name = NameOf(h.rest);
  USARSIM_ASSIGN(location, RequireVec3(h.rest, "Location"));
  USARSIM_ASSIGN(orientation, RequireVec3(h.rest, "Orientation"));
  m.pose = Pose3{location, orientation};
  return Message(std::move(m));
}

Error NoEntry(const Segment& s, const char* opener) {
  return Error{"segment " + Quote(s.key) + " before any " + opener, ""};
}

Result<Message> Rfid(const Head& h) {
  RfidReading m;
  m.time_s = h.time_s;
  m.type = h.type;
  std::vector<bool> located;
  for (const Segment& s : h.rest) {
    if (Is(s, "ID")) {
      USARSIM_ASSIGN(id, Int(s));
      m.tags.push_back(RfidTag{id, {}, std::nullopt});
      located.push_back(false);
    } else if (Is(s, "Name") && m.tags.empty() && m.name.empty()) {
      m.name = s.value;
    } else if (Is(s, "Location") || Is(s, "Mem")) {
      if (m.tags.empty()) return NoEntry(s, "ID");
      if (Is(s, "Mem")) {
        m.tags.back().mem = s.value;
        continue;
      }
      USARSIM_ASSIGN(v, Vector3(s));
      m.tags.back().location = v;
      located.back() = true;
    }
  }
  for (std::size_t i = 0; i < m.tags.size(); ++i) {
    if (!located[i])
      return Error{"tag ID " + std::to_string(m.tags[i].id) + " has no Location", ""};
  }
  return Message(std::move(m));
}

Result<Message> VictRfid(const Head& h) {
  VictRfidReading m;
  m.time_s = h.time_s;
  std::vector<bool> located;
  for (const Segment& s : h.rest) {
    if (Is(s, "ID")) {
      USARSIM_ASSIGN(id, Int(s));
      m.victims.push_back(VictimTag{id, "", "", {}});
      located.push_back(false);
    } else if (Is(s, "Name") && m.victims.empty()) {
      m.name = s.value;
    } else if (Is(s, "Name") || Is(s, "Status") || Is(s, "Location")) {
      if (m.victims.empty()) return NoEntry(s, "ID");
      VictimTag& v = m.victims.back();
      if (Is(s, "Name")) {
        v.name = s.value;
      } else if (Is(s, "Status")) {
        v.status = s.value;
      } else {
        USARSIM_ASSIGN(loc, Vector3(s));
        v.location = loc;
        located.back() = true;
      }
    }
  }
  for (std::size_t i = 0; i < m.victims.size(); ++i) {
    if (!located[i])
      return Error{"victim ID " + std::to_string(m.victims[i].id) + " has no Location", ""};
  }
  return Message(std::move(m));
}

Result<Message> VictSensor(const Head& h) {
  VictSensorReading m;
  m.time_s = h.time_s;
  std::vector<bool> located;
  for (const Segment& s : h.rest) {
    if (Is(s, "PartName")) {
      m.parts.push_back(VictimPart{s.value, {}});
      located.push_back(false);
    } else if (Is(s, "Name") && m.parts.empty()) {
      m.name = s.value;
    } else if (Is(s, "Status")) {
      if (EqualsIgnoreCase(s.value, "NoVictims")) m.no_victims = true;
    } else if (Is(s, "Location")) {
      if (m.parts.empty()) return NoEntry(s, "PartName");
      USARSIM_ASSIGN(loc, Vector3(s));
      m.parts.back().location = loc;
      located.back() = true;
    }
  }
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    if (!located[i]) return Error{"part " + Quote(m.parts[i].part_name) + " has no Location", ""};
  }
  if (m.no_victims && !m.parts.empty()) return Error{"Status NoVictims with victim parts", ""};
  return Message(std::move(m));
}

// Touch, Encoder, Sonar: one value per {Name} item, flat or grouped.
template <typename Reading, typename Item, typename Parse>
Result<Message> Items(const Head& h, std::string_view key, Parse parse) {
  USARSIM_ASSIGN(items, SplitItems(h.rest));
  Reading m;
  m.time_s = h.time_s;
  for (const ConfItem& item : items) {
    const Segment* s = FindIn(item.fields, key);
    if (s == nullptr)
      return Error{"item " + Quote(item.name) + ": missing segment " + std::string(key), ""};
    auto v = parse(*s);
    if (!v) return Error{"item " + Quote(item.name) + ": " + v.error().what, ""};
    m.items.push_back(Item{item.name, *v});
  }
  return Message(std::move(m));
}

Result<Message> Generic(const Head& h) {
  GenericReading m;
  m.type = h.type;
  m.time_s = h.time_s;
  bool named = false;
  for (const Segment& s : h.rest) {
    if (!named && Is(s, "Name")) {
      m.name = s.value;
      named = true;
    } else {
      m.segments.push_back(s);
    }
  }
  return Message(std::move(m));
}

}  // namespace

Result<Message> DecodeSen(const Head& h) {
  const std::string& t = h.type;
  auto is = [&t](std::string_view type) { return EqualsIgnoreCase(t, type); };
  if (is("RangeScanner")) return RangeScanner(h);
  if (is("Odometry")) return Odometry(h);
  if (is("INS")) return PoseReading<InsReading>(h);
  if (is("GroundTruth")) return PoseReading<GroundTruthReading>(h);
  if (is("RFID") || is("RFIDTag")) return Rfid(h);  // RFIDTag: the UT2004 spelling (maldo)
  if (is("VictRFID")) return VictRfid(h);
  if (is("VictSensor")) return VictSensor(h);
  if (is("Touch")) return Items<TouchReading, TouchItem>(h, "Touch", Bool);
  if (is("Encoder")) return Items<EncoderReading, EncoderItem>(h, "Tick", Int);
  if (is("Sonar")) return Items<SonarReading, SonarItem>(h, "Range", Real);
  return Generic(h);
}

}  // namespace manifold::usarsim::detail
