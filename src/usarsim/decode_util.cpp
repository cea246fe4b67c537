#include "usarsim/decode_util.h"

#include "usarsim/numbers.h"

namespace manifold::usarsim::detail {

const Segment* FindIn(const Segments& segments, std::string_view key) {
  for (const Segment& s : segments) {
    if (EqualsIgnoreCase(s.key, key)) return &s;
  }
  return nullptr;
}

Error SegmentError(const Segment& segment, const Error& inner) {
  return Error{"segment " + Quote(segment.key) + ": " + inner.what, ""};
}

Error Missing(std::string_view key) { return Error{"missing segment " + std::string(key), ""}; }

template <typename T>
Result<T> Wrap(const Segment& s, Result<T> r) {
  if (!r) return SegmentError(s, r.error());
  return r;
}

Result<double> Real(const Segment& s) { return Wrap(s, ParseReal(s.value)); }
Result<std::int64_t> Int(const Segment& s) { return Wrap(s, ParseInt(s.value)); }
Result<bool> Bool(const Segment& s) { return Wrap(s, ParseBool(s.value)); }
Result<Vec3> Vector3(const Segment& s) { return Wrap(s, ParseVec3(s.value)); }

Result<double> RequireReal(const Segments& segments, std::string_view key) {
  const Segment* s = FindIn(segments, key);
  if (s == nullptr) return Missing(key);
  return Real(*s);
}

Result<Vec3> RequireVec3(const Segments& segments, std::string_view key) {
  const Segment* s = FindIn(segments, key);
  if (s == nullptr) return Missing(key);
  return Vector3(*s);
}

Result<std::string> RequireString(const Segments& segments, std::string_view key) {
  const Segment* s = FindIn(segments, key);
  if (s == nullptr) return Missing(key);
  return s->value;
}

template <typename T, typename F>
Result<std::optional<T>> Optional(const Segments& segments, std::string_view key, F parse) {
  const Segment* s = FindIn(segments, key);
  if (s == nullptr) return std::optional<T>();
  Result<T> r = parse(*s);
  if (!r) return r.error();
  return std::optional<T>(std::move(*r));
}

Result<std::optional<double>> OptionalReal(const Segments& segments, std::string_view key) {
  return Optional<double>(segments, key, Real);
}
Result<std::optional<std::int64_t>> OptionalInt(const Segments& segments, std::string_view key) {
  return Optional<std::int64_t>(segments, key, Int);
}
Result<std::optional<bool>> OptionalBool(const Segments& segments, std::string_view key) {
  return Optional<bool>(segments, key, Bool);
}
Result<std::optional<Vec3>> OptionalVec3(const Segments& segments, std::string_view key) {
  return Optional<Vec3>(segments, key, Vector3);
}
std::optional<std::string> OptionalString(const Segments& segments, std::string_view key) {
  const Segment* s = FindIn(segments, key);
  if (s == nullptr) return std::nullopt;
  return s->value;
}

Result<Head> SplitHead(const Segments& segments, bool type_required) {
  Head head;
  bool have_time = false;
  bool have_type = false;
  for (const Segment& s : segments) {
    if (!have_time && EqualsIgnoreCase(s.key, "Time")) {
      auto t = Real(s);
      if (!t) return t.error();
      head.time_s = *t;
      have_time = true;
    } else if (!have_type && EqualsIgnoreCase(s.key, "Type")) {
      if (s.value.empty()) return Error{"segment Type: empty value", ""};
      head.type = s.value;
      have_type = true;
    } else {
      head.rest.push_back(s);
    }
  }
  if (type_required && !have_type) return Missing("Type");
  return head;
}

Result<std::vector<ConfItem>> SplitItems(const Segments& segments) {
  std::vector<ConfItem> items;
  for (const Segment& s : segments) {
    if (!EqualsIgnoreCase(s.key, "Name")) {
      if (items.empty()) return Error{"segment " + Quote(s.key) + " before the first Name", ""};
      items.back().fields.push_back(s);
      continue;
    }
    ConfItem item;
    if (s.value.find_first_of(" \t") == std::string::npos) {
      item.name = s.value;
    } else {  // UT2004 grouped: {Name F1 Range 2.5}
      auto parts = SplitGrouped(s);
      if (!parts) return Error{"segment Name: " + parts.error().what, ""};
      item.name = parts->front().value;
      item.fields.assign(parts->begin() + 1, parts->end());
    }
    items.push_back(std::move(item));
  }
  return items;
}

}  // namespace manifold::usarsim::detail
