// Decode(): dispatch on the command word, and the decoders for NFO, STA, RES and the client
// commands. SEN, CONF and GEO bodies are in decode_sen.cpp / decode_conf.cpp.
#include "usarsim/decode_util.h"
#include "usarsim/messages.h"

namespace manifold::usarsim {
namespace {

using detail::Segments;

Result<Message> DecodeSta(const Segments& segments) {
  USARSIM_ASSIGN(head, detail::SplitHead(segments));
  Sta m;
  m.time_s = head.time_s;
  m.type = head.type;
  for (const Segment& s : head.rest) {
    auto is = [&s](std::string_view key) { return EqualsIgnoreCase(s.key, key); };
    if (is("Battery") && !m.battery_s) {
      USARSIM_ASSIGN(v, detail::Int(s));
      m.battery_s = v;
    } else if (is("LightToggle") && !m.light_toggle) {
      USARSIM_ASSIGN(v, detail::Bool(s));
      m.light_toggle = v;
    } else if (is("LightIntensity") && !m.light_intensity) {
      USARSIM_ASSIGN(v, detail::Real(s));
      m.light_intensity = v;
    } else if (is("FrontSteer") && !m.front_steer_rad) {
      USARSIM_ASSIGN(v, detail::Real(s));
      m.front_steer_rad = v;
    } else if (is("RearSteer") && !m.rear_steer_rad) {
      USARSIM_ASSIGN(v, detail::Real(s));
      m.rear_steer_rad = v;
    } else if (is("View") && !m.view) {
      USARSIM_ASSIGN(v, detail::Int(s));
      m.view = v;
    } else {
      m.extra.push_back(s);
    }
  }
  return Message(std::move(m));
}

Result<Message> DecodeRes(const Segments& segments) {
  USARSIM_ASSIGN(head, detail::SplitHead(segments));
  Res m;
  m.time_s = head.time_s;
  m.type = head.type;
  USARSIM_ASSIGN(name, detail::RequireString(head.rest, "Name"));
  USARSIM_ASSIGN(status, detail::RequireString(head.rest, "Status"));
  m.name = name;
  m.status = status;
  bool name_seen = false, status_seen = false;
  for (const Segment& s : head.rest) {
    if (!name_seen && EqualsIgnoreCase(s.key, "Name")) {
      name_seen = true;
    } else if (!status_seen && EqualsIgnoreCase(s.key, "Status")) {
      status_seen = true;
    } else {
      m.extra.push_back(s);
    }
  }
  return Message(std::move(m));
}

Result<Message> DecodeInit(const Segments& segments) {
  Init m;
  USARSIM_ASSIGN(class_name, detail::RequireString(segments, "ClassName"));
  if (class_name.empty()) return Error{"segment ClassName: empty value", ""};
  m.class_name = class_name;
  m.name = detail::OptionalString(segments, "Name").value_or("");
  m.start = detail::OptionalString(segments, "Start");
  USARSIM_ASSIGN(location, detail::OptionalVec3(segments, "Location"));
  USARSIM_ASSIGN(rotation, detail::OptionalVec3(segments, "Rotation"));
  m.location = location;
  m.rotation = rotation;
  if (m.start && m.start->empty()) return Error{"segment Start: empty value", ""};
  if (!m.start && !m.location) return Error{"needs a Start or a Location segment", ""};
  return Message(std::move(m));
}

Result<Message> DecodeDrive(const Segments& segments) {
  Drive m;
  if (detail::FindIn(segments, "Left") == nullptr && detail::FindIn(segments, "Right") == nullptr) {
    return Error{"only the skid-steer form {Left l} {Right r} is supported", ""};
  }
  USARSIM_ASSIGN(left, detail::RequireReal(segments, "Left"));
  USARSIM_ASSIGN(right, detail::RequireReal(segments, "Right"));
  USARSIM_ASSIGN(normalized, detail::OptionalBool(segments, "Normalized"));
  USARSIM_ASSIGN(light, detail::OptionalBool(segments, "Light"));
  USARSIM_ASSIGN(flip, detail::OptionalBool(segments, "Flip"));
  m.left = left;
  m.right = right;
  m.normalized = normalized;
  m.light = light;
  m.flip = flip;
  return Message(m);
}

template <typename T>
Result<Message> DecodeGet(const Segments& segments) {
  T m;
  USARSIM_ASSIGN(type, detail::RequireString(segments, "Type"));
  if (type.empty()) return Error{"segment Type: empty value", ""};
  m.type = type;
  m.name = detail::OptionalString(segments, "Name");
  return Message(std::move(m));
}

Result<Message> DecodeSet(const Segments& segments) {
  Set m;
  USARSIM_ASSIGN(type, detail::RequireString(segments, "Type"));
  USARSIM_ASSIGN(name, detail::RequireString(segments, "Name"));
  USARSIM_ASSIGN(opcode, detail::RequireString(segments, "Opcode"));
  m.type = type;
  m.name = name;
  m.opcode = opcode;
  m.params = detail::OptionalString(segments, "Params");
  return Message(std::move(m));
}

// "SEN RangeScanner", "CONF Robot", "DRIVE": where errors happen.
std::string Where(const ParsedLine& line) {
  if (line.command.empty()) return "(no command)";
  std::string where = Quote(line.command);
  for (char& c : where) c = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  const bool typed = line.CommandIs("SEN") || line.CommandIs("CONF") || line.CommandIs("GEO") ||
                     line.CommandIs("RES") || line.CommandIs("STA");
  if (const Segment* type = line.Find("Type"); typed && type != nullptr) {
    where.append(" ").append(Quote(type->value));
  }
  return where;
}

Result<Message> Dispatch(const ParsedLine& line) {
  const Segments& s = line.segments;
  if (line.CommandIs("SEN") || line.CommandIs("CONF") || line.CommandIs("GEO")) {
    USARSIM_ASSIGN(head, detail::SplitHead(s));
    if (line.CommandIs("SEN")) return detail::DecodeSen(head);
    return line.CommandIs("CONF") ? detail::DecodeConf(head) : detail::DecodeGeo(head);
  }
  if (line.CommandIs("STA")) return DecodeSta(s);
  if (line.CommandIs("NFO")) return detail::DecodeNfo(s);
  if (line.CommandIs("RES")) return DecodeRes(s);
  if (line.CommandIs("INIT")) return DecodeInit(s);
  if (line.CommandIs("DRIVE")) return DecodeDrive(s);
  if (line.CommandIs("GETSTARTPOSES")) return Message(GetStartPoses{});
  if (line.CommandIs("GETCONF")) return DecodeGet<GetConf>(s);
  if (line.CommandIs("GETGEO")) return DecodeGet<GetGeo>(s);
  if (line.CommandIs("SET")) return DecodeSet(s);
  return Error{"unknown command '" + Quote(line.command) + "'", ""};
}

}  // namespace

Result<Message> Decode(const ParsedLine& line) {
  auto m = Dispatch(line);
  if (!m) return Error{m.error().what, Where(line)};
  return m;
}

Result<Message> Decode(std::string_view line) {
  auto parsed = ParseLine(line);
  if (!parsed) {
    const std::string_view word = line.substr(0, line.find_first_of(" \t{"));
    return parsed.error().In(word.empty() ? std::string("line") : Quote(word));
  }
  return Decode(*parsed);
}

}  // namespace manifold::usarsim
